#pragma once
// PNG files written one after another, each encoded and written on a second thread while the
// caller renders the next: in a sequence of frames (`export --frames`, a video's frames) the
// encoder's time hides behind the renderer's instead of adding to it.
#include <filesystem>
#include <future>

#include "ui/gl/image.hpp"

namespace es::ui {

class PngSequenceWriter {
 public:
  PngSequenceWriter() = default;
  PngSequenceWriter(const PngSequenceWriter&) = delete;
  PngSequenceWriter& operator=(const PngSequenceWriter&) = delete;
  // Waits for the file before (an exception may be left pending if finish() was not called).
  ~PngSequenceWriter();

  // Waits for the previous file, rethrowing its error, then starts encoding `image` to `path`
  // (written atomically) and returns at once.
  void write(std::filesystem::path path, Image image);
  // Waits for the last file; rethrows its error.
  void finish();

 private:
  std::future<void> pending_;
};

}  // namespace es::ui
