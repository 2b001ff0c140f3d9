#include "core/output_lock.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <map>
#include <string>
#include <system_error>

#include "core/error.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLockName = ".watercast.lock";

// The byte of a file name: FNV-1a of the name, in [0, 2^62) (two names share a byte with
// probability 2^-62).
off_t lock_offset(const std::string& name) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return off_t(h >> 2);
}

// A non-blocking write lock on [start, start + len) (len 0: to the end); false when another
// open file description holds part of it. Errors other than that: no locks here (true).
bool try_lock(int fd, off_t start, off_t len, bool& supported) {
  struct flock fl {};
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  fl.l_start = start;
  fl.l_len = len;
  if (::fcntl(fd, F_OFD_SETLK, &fl) == 0) return true;
  if (errno == EAGAIN || errno == EACCES) return false;
  supported = false;  // ENOLCK, EINVAL: a file system without locks
  return true;
}

bool same_file(int fd, const fs::path& p) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(p.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

}  // namespace

OutputLocks::OutputLocks(const std::vector<fs::path>& files) {
  // The files by folder.
  std::map<fs::path, std::vector<fs::path>> by_folder;
  for (const fs::path& f : files) {
    fs::path parent = f.parent_path();
    if (parent.empty()) parent = ".";
    by_folder[parent].push_back(f);
  }
  try {
    for (const auto& [folder, names] : by_folder) {
      Folder lf;
      lf.lock_file = folder / kLockName;
      // The lock file may be removed by the last holder between our open and our lock: then
      // the lock is on a file no one else will open, and it is taken again on the new one.
      for (int attempt = 0;; ++attempt) {
        lf.fd = ::open(lf.lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (lf.fd < 0)
          throw Error(lf.lock_file.string() + ": cannot create the output lock (" +
                      std::error_code(errno, std::generic_category()).message() + ")");
        folders_.push_back(lf);
        bool supported = true;
        for (const fs::path& f : names)
          if (!try_lock(lf.fd, lock_offset(f.filename().string()), 1, supported))
            throw Error(f.string() + ": another watercast is writing it (" + lf.lock_file.string() +
                        ")");
        if (!supported || same_file(lf.fd, lf.lock_file) || attempt == 8) break;
        ::close(lf.fd);
        folders_.pop_back();
      }
    }
  } catch (...) {
    release();
    throw;
  }
}

void OutputLocks::release() {
  for (Folder& f : folders_) {
    if (f.fd < 0) continue;
    // The whole file: taken only when no other run holds a byte of it; then no one else
    // needs the file and it goes (a run that opened it meanwhile sees it gone and retries).
    bool supported = true;
    if (try_lock(f.fd, 0, 0, supported) && supported && same_file(f.fd, f.lock_file))
      ::unlink(f.lock_file.c_str());
    ::close(f.fd);
    f.fd = -1;
  }
  folders_.clear();
}

OutputLocks::~OutputLocks() {
  release();
}

}  // namespace wc
