#include "ui/export/png_sequence.hpp"

#include <system_error>
#include <utility>

#include "ui/export/png.hpp"

namespace es::ui {

PngSequenceWriter::~PngSequenceWriter() {
  if (pending_.valid()) pending_.wait();
}

void PngSequenceWriter::write(std::filesystem::path path, Image image) {
  finish();
  try {
    pending_ =
        std::async(std::launch::async, [path = std::move(path), image = std::move(image)] { write_png(path, image); });
  } catch (const std::system_error&) {
    // No thread to be had: the same file, written on this one.
    write_png(path, image);
  }
}

void PngSequenceWriter::finish() {
  if (pending_.valid()) pending_.get();
}

}  // namespace es::ui
