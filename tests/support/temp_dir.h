// Test helper: a fresh, empty folder under the system's temporary folder, removed with all it
// holds when the helper goes out of scope. Each one has its own name (tag, process id and a
// per-process counter), so tests of one binary running in parallel never share a folder.
#pragma once
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace wc::test_support {

struct TempDir {
  std::filesystem::path path;

  explicit TempDir(const std::string& tag = "wc_test") {
    static std::atomic<int> counter{0};
    path = std::filesystem::temp_directory_path() /
           (tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Entries of the folder (a failed write must leave none).
  std::size_t count() const {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(path)) (void)e, ++n;
    return n;
  }
  // Writes `text` to path/rel (folders created) and returns that path.
  std::filesystem::path write(const std::string& rel, const std::string& text) const {
    const std::filesystem::path p = path / rel;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
};

}  // namespace wc::test_support
