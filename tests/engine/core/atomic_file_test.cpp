// Files and directories written whole, temporaries of dead writers removed, and input files read
// up to a limit (a 45 MB preset or /dev/zero is refused in milliseconds, not read for ever).
#include "engine/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "engine/core/error.hpp"

namespace es {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("es_atomic_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expect_error(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error (expected one with '" << needle << "')";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, InputFilesAreReadUpToTheirLimit) {
  const fs::path dir = scratch("read");
  write_file_atomically(dir / "small.json", std::string(1000, ' '));
  EXPECT_EQ(read_file(dir / "small.json", 1000).size(), 1000u);
  expect_error([&] { read_file(dir / "small.json", 999); }, "larger than the limit of 999 bytes");
  expect_error([&] { read_file(dir, 1000); }, "is a directory");
  expect_error([&] { read_file(dir / "missing.json", 1000); }, "cannot read");
  const auto start = std::chrono::steady_clock::now();
  expect_error([&] { read_file("/dev/zero", 1u << 20); }, "larger than the limit of 1 MiB");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(AtomicFile, ADirectoryIsReplacedAsAWholeAndAFailedFillLeavesTheOldOne) {
  const fs::path parent = scratch("dir");
  const fs::path run = parent / "run";
  write_directory_atomically(run, [](const fs::path& d) {
    write_file_atomically(d / "a.txt", "old a");
    write_file_atomically(d / "b.txt", "old b");
  });
  EXPECT_EQ(slurp(run / "a.txt"), "old a");
  write_directory_atomically(run, [](const fs::path& d) { write_file_atomically(d / "a.txt", "new a"); });
  EXPECT_EQ(names(run), std::vector<std::string>{"a.txt"});  // b.txt went with the old directory
  EXPECT_EQ(slurp(run / "a.txt"), "new a");
  EXPECT_THROW(write_directory_atomically(run,
                                          [](const fs::path& d) {
                                            write_file_atomically(d / "a.txt", "half");
                                            throw std::runtime_error("disk full");
                                          }),
               std::runtime_error);
  EXPECT_EQ(slurp(run / "a.txt"), "new a");
  EXPECT_EQ(names(parent), std::vector<std::string>{"run"});  // no temporary left beside it
}

TEST(AtomicFile, TemporariesOfDeadWritersAreRemovedByTheNextWrite) {
  const fs::path dir = scratch("stale");
  // No process has a pid above 2^31; pid 1 (init) always runs.
  const std::string dead = ".out.json.tmp.4294967295.abcdef", dead_dir = ".run.tmp.4294967295.abcdef";
  const std::string live = ".out.json.tmp.1.abcdef", other = ".other.json.tmp.4294967295.abcdef";
  for (const auto& n : {dead, live, other}) write_file_atomically(dir / n, "x");
  fs::create_directories(dir / dead_dir / "rows");
  write_file_atomically(dir / "out.json", "{}");
  write_directory_atomically(dir / "run", [](const fs::path& d) { write_file_atomically(d / "f", "1"); });
  EXPECT_FALSE(fs::exists(dir / dead));
  EXPECT_FALSE(fs::exists(dir / dead_dir));
  EXPECT_TRUE(fs::exists(dir / live));   // its writer may still be at work
  EXPECT_TRUE(fs::exists(dir / other));  // another file's business
  EXPECT_TRUE(is_temporary_of(dead, "out.json"));
  EXPECT_TRUE(is_temporary_of(".out.json.Xa9b2Q", "out.json"));  // mkstemp's, of earlier versions
  EXPECT_FALSE(is_temporary_of("out.json", "out.json"));
  EXPECT_FALSE(is_temporary_of(".out.json.backup-copy", "out.json"));
}

TEST(AtomicFile, OutputTargetsAreCheckedBeforeTheWork) {
  const fs::path dir = scratch("targets");
  auto ours = [](const fs::path& e) { return e.filename() == "summary.json"; };
  EXPECT_NO_THROW(check_replaceable_directory(dir / "new" / "run", ours, "--out"));
  write_file_atomically(dir / "file", "x");
  expect_error([&] { check_replaceable_directory(dir / "file", ours, "--out"); }, "not a directory");
  fs::create_directories(dir / "mine");
  write_file_atomically(dir / "mine" / "summary.json", "{}");
  write_file_atomically(dir / "mine" / "notes.txt", "precious");
  expect_error([&] { check_replaceable_directory(dir / "mine", ours, "--out"); }, "notes.txt");
  expect_error([&] { check_replaceable_directory(fs::current_path(), ours, "--out"); }, "current");
  expect_error([&] { check_replaceable_directory("/proc/es_no_such/run", ours, "--out"); }, "--out");
  expect_error([&] { check_writable_file(dir / "no_dir" / "d.jsonl", "--dump"); }, "does not exist");
  expect_error([&] { check_writable_file(dir, "--dump"); }, "is a directory");
  EXPECT_NO_THROW(check_writable_file(dir / "d.jsonl", "--dump"));
  EXPECT_FALSE(fs::exists(dir / "d.jsonl"));  // a check writes nothing
}

}  // namespace
}  // namespace es
