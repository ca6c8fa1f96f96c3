#pragma once
#include <filesystem>
#include <string_view>

namespace es {
// Writes `contents` to a temporary file beside `path`, flushes it and renames it over `path`,
// so a crash or a full disk never leaves a truncated file where a good one was.
// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// Reads a whole file; throws InputError naming the path if it is missing or unreadable.
std::string read_file(const std::filesystem::path& path);
}  // namespace es
