#include "ui/export/png.hpp"

#include <png.h>
#include <stb_image.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace es::ui {
namespace {

// libpng writes the file (signature, IHDR, IDAT, IEND); the IDAT's zlib stream is deflated by
// zlib in horizontal strips on several threads, pigz's way: each strip a raw deflate stream
// primed with the 32 kB of scanlines before it and ended on a byte boundary (Z_SYNC_FLUSH, the
// last one Z_FINISH), the strips' Adler-32s combined into the stream's. One standard, lossless
// PNG, readable by any decoder.
//
// Measured on a 1280x720 reacher frame (2-core machine): zlib at level 1 on RGBA rows with the
// Sub filter, one thread, 11.7 ms and 173 kB (level 3: 12.9 ms, 163 kB; Z_RLE: no faster and
// 35% larger; level 0: 1.5 ms and 3.7 MB). Deflate itself is the floor (zlib 1.2.13 has no SIMD),
// so the bytes it reads are cut: frames are opaque, and an image whose alpha is 255 everywhere is
// written as RGB (a quarter fewer bytes; readers give the same RGBA back), with no filter, which
// on flat colours and antialiased lines compresses better than Sub at level 1 (129 kB against
// 141 kB) and costs nothing to apply. Then the strips run in parallel.
constexpr int kZlibLevel = 1;
constexpr int kWindow = 32768;
// Rows per strip at least this many bytes: below it the threads cost more than they save.
constexpr std::size_t kMinStripBytes = 256 * 1024;

void fail(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message ? message : "libpng error";
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

void append(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}

// Uninitialised bytes: megabytes that are written at once need no zeroing first (it showed in
// the profile).
struct Bytes {
  std::unique_ptr<unsigned char[]> data;
  std::size_t size = 0;
  explicit Bytes(std::size_t n = 0) : data(std::make_unique_for_overwrite<unsigned char[]>(n)), size(n) {}
};

struct Strip {
  std::size_t begin = 0, end = 0;  // bytes of the scanlines
  bool last = false;
  Bytes deflated;
  std::size_t deflated_size = 0;
  uLong adler = 1;
  bool ok = false;
};

// Raw deflate of scanlines[begin, end), primed with the window before it.
void deflate_strip(const Bytes& scanlines, Strip& s) {
  z_stream z{};
  if (deflateInit2(&z, kZlibLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return;
  const std::size_t window = std::min<std::size_t>(s.begin, kWindow);
  if (window) deflateSetDictionary(&z, scanlines.data.get() + s.begin - window, static_cast<uInt>(window));
  const std::size_t n = s.end - s.begin;
  s.deflated = Bytes(deflateBound(&z, static_cast<uLong>(n)) + 16);
  z.next_in = scanlines.data.get() + s.begin;
  z.avail_in = static_cast<uInt>(n);
  z.next_out = s.deflated.data.get();
  z.avail_out = static_cast<uInt>(s.deflated.size);
  const int rc = deflate(&z, s.last ? Z_FINISH : Z_SYNC_FLUSH);
  s.ok = s.last ? rc == Z_STREAM_END : (rc == Z_OK && z.avail_in == 0);
  s.deflated_size = z.total_out;
  deflateEnd(&z);
  s.adler = adler32_z(1, scanlines.data.get() + s.begin, n);
}

// The zlib stream of the scanlines: header, the strips, Adler-32.
bool zlib_stream(const Bytes& scanlines, std::size_t row_bytes, std::string& out) {
  const std::size_t rows = scanlines.size / row_bytes;
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t strips =
      std::clamp<std::size_t>(scanlines.size / kMinStripBytes, 1, std::min<std::size_t>(cores, 8));
  std::vector<Strip> parts(strips);
  for (std::size_t k = 0; k < strips; ++k) {
    parts[k].begin = rows * k / strips * row_bytes;
    parts[k].end = rows * (k + 1) / strips * row_bytes;
    parts[k].last = k + 1 == strips;
  }
  std::vector<std::thread> threads;
  std::size_t started = 1;
  try {
    for (; started < strips; ++started) {
      threads.emplace_back(deflate_strip, std::cref(scanlines), std::ref(parts[started]));
    }
  } catch (const std::system_error&) {
    // No thread to be had: this one deflates the strips left (the same stream, more slowly).
  }
  for (std::size_t k = started; k < strips; ++k) deflate_strip(scanlines, parts[k]);
  deflate_strip(scanlines, parts[0]);
  for (auto& t : threads) t.join();
  std::size_t total = 6;
  for (const Strip& s : parts) total += s.deflated_size;
  out.clear();
  out.reserve(total);
  out.assign("\x78\x01", 2);  // deflate, 32 kB window, fastest level; (0x78 * 256 + 0x01) % 31 == 0
  uLong adler = 1;
  for (const Strip& s : parts) {
    if (!s.ok) return false;
    out.append(reinterpret_cast<const char*>(s.deflated.data.get()), s.deflated_size);
    adler = adler32_combine(adler, s.adler, static_cast<z_off_t>(s.end - s.begin));
  }
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((adler >> shift) & 0xff));
  return true;
}

// Everything libpng touches after setjmp lives outside this function's frame (no destructors
// skipped by the longjmp, no locals clobbered).
bool write_file(const Image& image, bool opaque, const std::string& idat, std::string& out, std::string& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, fail, ignore_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, append, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // IDAT chunks of at most 1 MB (any size up to 2^31 - 1 is valid; smaller ones are friendlier).
  constexpr std::size_t kChunk = 1 << 20;
  for (std::size_t at = 0; at < idat.size(); at += kChunk) {
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), reinterpret_cast<png_const_bytep>(idat.data() + at),
                    std::min(kChunk, idat.size() - at));
  }
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Scanlines with filter byte 0 (None): RGB while every alpha seen is 255, RGBA from scratch as
// soon as one is not.
bool scanlines_of(const Image& image, bool opaque, Bytes& out) {
  const std::size_t w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
  const std::size_t row_bytes = 1 + w * (opaque ? 3 : 4);
  out = Bytes(row_bytes * h + 1);  // one spare byte: the RGB rows are written 4 bytes at a time
  for (std::size_t y = 0; y < h; ++y) {
    unsigned char* row = out.data.get() + y * row_bytes;
    const std::uint8_t* src = image.rgba.data() + y * w * 4;
    row[0] = 0;
    if (!opaque) {
      std::memcpy(row + 1, src, w * 4);
      continue;
    }
    std::uint8_t alpha = 255;
    // Each pixel's 4 bytes stored at 3-byte steps: the next pixel overwrites the alpha (the last
    // one's lands on the next row's filter byte, written after it, or on the spare byte).
    for (std::size_t x = 0; x < w; ++x) {
      std::memcpy(row + 1 + 3 * x, src + 4 * x, 4);
      alpha &= src[4 * x + 3];
    }
    if (alpha != 255) return false;
  }
  out.size = row_bytes * h;
  return true;
}

bool encode(const Image& image, std::string& out, std::string& error) {
  Bytes scanlines;
  const bool opaque = scanlines_of(image, true, scanlines);
  if (!opaque) scanlines_of(image, false, scanlines);
  const std::size_t row_bytes = 1 + static_cast<std::size_t>(image.width) * (opaque ? 3 : 4);
  std::string idat;
  if (!zlib_stream(scanlines, row_bytes, idat)) {
    error = "zlib could not deflate the image";
    return false;
  }
  return write_file(image, opaque, idat, out, error);
}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
    throw std::runtime_error("PNG encoding failed: the image's pixels do not match its size " +
                             std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  std::string out, error;
  if (!encode(image, out, error)) throw std::runtime_error("PNG encoding failed: " + error);
  return out;
}

void write_png(const std::filesystem::path& path, const Image& image) {
  write_file_atomically(path, encode_png(image));
}

Image read_png(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                              static_cast<int>(bytes.size()), &w, &h, &channels, 4);
  if (!data) throw InputError("cannot decode PNG " + path.string() + ": " + stbi_failure_reason());
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace es::ui
