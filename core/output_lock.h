// Locks on the files a run is about to write, so that two runs cannot write the same file at
// once (render's frames, docs/reliability.md "Locks"): the second is refused before any work
// with "<file>: another watercast is writing it". The lock is per file, so a farm's tasks,
// which write disjoint frames of one pattern, do not exclude each other.
//
// One lock file per output folder, `.watercast.lock`, holds an open-file-description lock
// (fcntl F_OFD_SETLK) on one byte per locked file name, at an offset hashed from the name.
// The kernel drops the locks when the process ends, however it ends (kill -9 included), so a
// killed run never blocks the next. The last run to let go removes the lock file. A file
// system without locks (ENOLCK, EINVAL: some network file systems) is written unlocked.
#pragma once
#include <filesystem>
#include <vector>

namespace wc {

class OutputLocks {
 public:
  // Locks every file of `files`; throws Error naming the first one another process holds
  // (the ones taken are let go).
  explicit OutputLocks(const std::vector<std::filesystem::path>& files);
  ~OutputLocks();
  OutputLocks(const OutputLocks&) = delete;
  OutputLocks& operator=(const OutputLocks&) = delete;

 private:
  struct Folder {
    std::filesystem::path lock_file;
    int fd = -1;
  };
  void release();
  std::vector<Folder> folders_;
};

}  // namespace wc
