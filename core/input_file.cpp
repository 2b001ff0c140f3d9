#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "core/error.h"
#include "core/limits.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

// The reason stat() or open() failed, in words.
std::string why(int err) {
  switch (err) {
    case ENOENT:
      return "no such file";
    case ELOOP:
      return "a loop of symbolic links";
    case ENOTDIR:
      return "a part of the path is not a folder";
    case EACCES:
      return "permission denied";
    case ENAMETOOLONG:
      return "the name is too long";
    default:
      return std::error_code(err, std::generic_category()).message();
  }
}

// stat() of path, following links; throws naming the path on failure.
struct stat stat_of(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    // A dangling link: say where it points.
    struct stat lst {};
    if (err == ENOENT && ::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
      throw Error(path.string() + ": a symbolic link to a missing file");
    throw Error(path.string() + ": " + why(err));
  }
  return st;
}

}  // namespace

void check_input_file(const fs::path& path, const std::string& what) {
  if (path.empty()) throw Error("empty path, expected " + what);
  const struct stat st = stat_of(path);
  if (S_ISDIR(st.st_mode)) throw Error(path.string() + ": is a folder, expected " + what);
  if (!S_ISREG(st.st_mode))
    throw Error(path.string() +
                ": is not a regular file (a device, a pipe or a socket), expected " + what);
  if (::access(path.c_str(), R_OK) != 0) throw Error(path.string() + ": " + why(errno));
}

void check_input_dir(const fs::path& path, const std::string& what) {
  if (path.empty()) throw Error("empty path, expected " + what);
  const struct stat st = stat_of(path);
  if (!S_ISDIR(st.st_mode)) throw Error(path.string() + ": is not a folder, expected " + what);
}

std::string read_input_file(const fs::path& path, std::uint64_t cap, const std::string& what) {
  check_input_file(path, what);
  // O_NONBLOCK: a file swapped for a pipe between the check and the open does not block.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw Error(path.string() + ": " + why(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(path.string() + ": is not a regular file, expected " + what);
  }
  if (std::uint64_t(st.st_size) > cap) {
    ::close(fd);
    throw Error(path.string() + ": larger than " + format_bytes(double(cap)));
  }
  std::string text;
  text.reserve(std::size_t(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw Error(path.string() + ": cannot read (" + why(err) + ")");
    }
    if (n == 0) break;
    text.append(buf, std::size_t(n));
    if (text.size() > cap) {
      ::close(fd);
      throw Error(path.string() + ": larger than " + format_bytes(double(cap)));
    }
  }
  ::close(fd);
  return text;
}

}  // namespace wc
