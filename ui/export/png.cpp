#include "ui/export/png.hpp"

#include <isa-l/igzip_lib.h>
#include <png.h>
#include <stb_image.h>

#include <algorithm>
#include <bit>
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
// Measured on the scanlines of 1280x720 reacher frames (2-core machine, same run): 50 arms of the
// initial policy, zlib level 1 9.5 ms and 118 kB, igzip level 1 1.16 ms and 120 kB (level 0:
// 1.04 ms, 147 kB; level 3: 15 ms, 113 kB); a run's last iteration, 6.9 against 0.50 ms. Before
// igzip, zlib deflated the rows in strips on every core, pigz's way, and was still 8 ms of an
// exported frame's 13.6 (render 5.2 ms); now a whole encoding is 2.2 ms. Frames are opaque, and
// an image whose alpha is 255 everywhere is written as RGB (a quarter fewer bytes; readers give
// the same RGBA back) with no row filter, which on flat colours and antialiased lines compresses
// as well as Up or Sub and costs nothing to apply.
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

// Rows [y0, y0 + n) as scanlines with filter byte 0 (None), RGB or RGBA, into dst_rows; false
// if packing RGB met an alpha other than 255 (the image needs RGBA).
bool pack_rows(const Image& image, bool rgb, std::size_t y0, std::size_t n, unsigned char* dst_rows) {
  std::uint32_t alpha = 0xffffffffu;  // the AND of every pixel packed as RGB
  const std::size_t w = static_cast<std::size_t>(image.width);
  const std::size_t row_bytes = 1 + w * (rgb ? 3 : 4);
  for (std::size_t y = y0; y < y0 + n; ++y) {
    unsigned char* row = dst_rows + (y - y0) * row_bytes;
    const std::uint8_t* src = image.rgba.data() + y * w * 4;
    row[0] = 0;
    if (!rgb) {
      std::memcpy(row + 1, src, w * 4);
      continue;
    }
    // Four pixels (16 bytes) become 12, as three words of shifted pixels on a little-endian
    // machine.
    unsigned char* dst = row + 1;
    std::size_t x = 0;
    if constexpr (std::endian::native == std::endian::little) {
      for (; x + 4 <= w; x += 4, src += 16, dst += 12) {
        std::uint32_t p[4];
        std::memcpy(p, src, 16);  // p[k] = R | G << 8 | B << 16 | A << 24
        alpha &= p[0] & p[1] & p[2] & p[3];
        // Built in registers and stored as 8 + 4 bytes: through a 12-byte array on the stack the
        // copy's 8-byte load could not be forwarded from the array's 4-byte stores, a stall per
        // four pixels.
        const std::uint64_t first = std::uint64_t{(p[0] & 0xffffffu) | (p[1] << 24)} |
                                    std::uint64_t{((p[1] >> 8) & 0xffffu) | (p[2] << 16)} << 32;
        const std::uint32_t last = ((p[2] >> 16) & 0xffu) | (p[3] << 8);
        std::memcpy(dst, &first, 8);
        std::memcpy(dst + 8, &last, 4);
      }
    }
    for (; x < w; ++x, src += 4, dst += 3) {
      std::memcpy(dst, src, 3);
      if (src[3] != 255) alpha = 0;
    }
  }
  if constexpr (std::endian::native == std::endian::little) return (alpha >> 24) == 255;
  return alpha != 0;
}

// The zlib stream (header, deflate, Adler-32) of the image's scanlines. They are packed and
// deflated a block of rows at a time, the block small enough to stay in cache between the two:
// packing all 2.8 MB of a frame first and deflating them after was memory-bound, 1.4 ms of a
// 2.2 ms reacher frame's encoding spent storing the packed rows.
// With `rgb`, false and `needs_alpha` set when a pixel is not opaque.
bool zlib_stream(const Image& image, bool rgb, std::string& out, bool& needs_alpha) {
  needs_alpha = false;
  const std::size_t h = static_cast<std::size_t>(image.height);
  const std::size_t row_bytes = 1 + static_cast<std::size_t>(image.width) * (rgb ? 3 : 4);
  constexpr std::size_t kBlockBytes = 128 * 1024;
  const std::size_t block_rows = std::max<std::size_t>(1, kBlockBytes / row_bytes);
  Bytes block(block_rows * row_bytes);
  Bytes level_buffer(ISAL_DEF_LVL1_DEFAULT);
  // 82 kB of stream state: on the heap, not on the stack of whichever thread encodes. Zeroed:
  // isal_deflate_init leaves next_in and avail_in as they were.
  const auto stream = std::make_unique<isal_zstream>();
  isal_zstream& z = *stream;
  isal_deflate_init(&z);
  z.level = kIgzipLevel;
  z.level_buf = level_buffer.data.get();
  z.level_buf_size = static_cast<std::uint32_t>(level_buffer.size);
  z.gzip_flag = IGZIP_ZLIB;
  z.flush = NO_FLUSH;
  out.clear();
  out.resize(row_bytes * h / 8 + 4096);
  std::size_t written = 0;
  for (std::size_t y = 0; y < h; y += block_rows) {
    const std::size_t n = std::min(block_rows, h - y);
    if (!pack_rows(image, rgb, y, n, block.data.get())) {
      needs_alpha = true;
      return false;
    }
    z.next_in = block.data.get();
    z.avail_in = static_cast<std::uint32_t>(n * row_bytes);
    z.end_of_stream = y + n == h ? 1 : 0;
    int stalled = 0;  // calls in a row that neither read nor wrote a byte
    // Until the block is read (and, after the last, until the stream has ended).
    while (z.avail_in > 0 || (z.end_of_stream && z.internal_state.state != ZSTATE_END)) {
      if (written == out.size()) out.resize(out.size() * 2);
      const std::size_t room = std::min<std::size_t>(out.size() - written, std::uint32_t{0xffffffffu});
      const std::uint32_t unread = z.avail_in;
      z.next_out = reinterpret_cast<std::uint8_t*>(out.data()) + written;
      z.avail_out = static_cast<std::uint32_t>(room);
      if (isal_deflate(&z) != COMP_OK) return false;
      written += room - z.avail_out;
      stalled = (z.avail_out == room && z.avail_in == unread) ? stalled + 1 : 0;
      if (stalled > 2) return false;  // never seen; a loop that could not end otherwise
    }
  }
  out.resize(written);
  return true;
}

bool encode(const Image& image, std::string& out, std::string& error) {
  // Frames are opaque, and an opaque image is written as RGB; RGBA from scratch as soon as a
  // pixel is not.
  std::string idat;
  bool rgb = true, needs_alpha = false;
  if (!zlib_stream(image, rgb, idat, needs_alpha)) {
    rgb = false;
    if (!needs_alpha || !zlib_stream(image, rgb, idat, needs_alpha)) {
      error = "igzip could not deflate the image";
      return false;
    }
  }
  return write_file(image, rgb, idat, out, error);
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
