#include "ui/export/png.hpp"

#include <isa-l/igzip_lib.h>
#include <png.h>
#include <stb_image.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace es::ui {
namespace {

// libpng writes the file (signature, IHDR, IDAT, IEND); the IDAT's zlib stream is deflated by
// Intel's ISA-L (igzip, level 1, zlib framing with its Adler-32): one standard, lossless PNG that
// any decoder reads (the tests inflate it with zlib, which checks the checksum).
//
// Measured on a 1280x720 reacher frame (2-core machine, same run): zlib level 1 6.9 ms and 55 kB,
// igzip level 1 0.50 ms and 57 kB (level 0: 0.43 ms, 75 kB; level 3: 13.8 ms, 51 kB). Before
// igzip, zlib deflated the rows in strips on every core, pigz's way, and was still 8 ms of an
// exported frame's 13.6 (render 5.2 ms). Frames are opaque, and an image whose alpha is 255
// everywhere is written as RGB (a quarter fewer bytes; readers give the same RGBA back) with no
// row filter, which on flat colours and antialiased lines compresses as well as Up or Sub and
// costs nothing to apply.
constexpr int kIgzipLevel = 1;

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

// The zlib stream of the scanlines (header, deflate, Adler-32), grown as igzip asks for room.
bool zlib_stream(const Bytes& scanlines, std::string& out) {
  Bytes level_buffer(ISAL_DEF_LVL1_DEFAULT);
  isal_zstream z{};  // next_in and avail_in are left as they were by isal_deflate_init
  isal_deflate_init(&z);
  z.next_in = nullptr;
  z.avail_in = 0;
  z.level = kIgzipLevel;
  z.level_buf = level_buffer.data.get();
  z.level_buf_size = static_cast<std::uint32_t>(level_buffer.size);
  z.gzip_flag = IGZIP_ZLIB;
  z.flush = NO_FLUSH;
  // Input in pieces igzip's 32-bit counters hold; the last one ends the stream.
  constexpr std::size_t kPiece = std::size_t{1} << 30;
  out.clear();
  std::size_t written = 0, consumed = 0;
  out.resize(scanlines.size / 8 + 4096);
  while (true) {
    if (z.avail_in == 0 && consumed < scanlines.size) {
      const std::size_t n = std::min(kPiece, scanlines.size - consumed);
      z.next_in = scanlines.data.get() + consumed;
      z.avail_in = static_cast<std::uint32_t>(n);
      consumed += n;
      z.end_of_stream = consumed == scanlines.size ? 1 : 0;
    }
    if (written == out.size()) out.resize(out.size() * 2);
    const std::size_t room = std::min(out.size() - written, kPiece);
    z.next_out = reinterpret_cast<std::uint8_t*>(out.data()) + written;
    z.avail_out = static_cast<std::uint32_t>(room);
    if (isal_deflate(&z) != COMP_OK) return false;
    written += room - z.avail_out;
    if (z.internal_state.state == ZSTATE_END) break;
  }
  out.resize(written);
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
  std::string idat;
  if (!zlib_stream(scanlines, idat)) {
    error = "igzip could not deflate the image";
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
