// Per-frame records on disk (frame_spool.h).
#include "recon/frame_spool.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <tbb/enumerable_thread_specific.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

std::string why() {
  return std::strerror(errno);
}

}  // namespace

int FrameSpool::complete_records(const std::filesystem::path& path, std::size_t record_bytes) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || record_bytes == 0) return 0;
  return int(size / record_bytes);
}

FrameSpool::FrameSpool(std::filesystem::path path, std::size_t record_bytes, int keep)
    : path_(std::move(path)), record_(record_bytes) {
  if (record_ == 0) throw Error("internal: " + path_.string() + ": empty spool records");
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path_.string() + ": cannot open (" + why() + ")");
  const int have = complete_records(path_, record_);
  frames_ = keep < have ? (keep > 0 ? keep : 0) : have;
  // Cut only a file of another size: ext4 marks a file truncated to 0 bytes (even an empty one)
  // for writing back when it is closed, which started writing every spool of a run to the disk
  // just before it was removed.
  const std::uintmax_t size = std::uintmax_t(frames_) * record_;
  struct stat st {};
  if ((::fstat(fd_, &st) != 0 || std::uintmax_t(st.st_size) != size) &&
      ::ftruncate(fd_, off_t(size)) != 0) {
    const std::string w = why();
    ::close(fd_);
    fd_ = -1;
    throw Error(path_.string() + ": cannot truncate (" + w + ")");
  }
}

FrameSpool::~FrameSpool() {
  if (fd_ >= 0) ::close(fd_);
}

FrameSpool::FrameSpool(FrameSpool&& o) noexcept
    : path_(std::move(o.path_)), record_(o.record_), fd_(o.fd_), frames_(o.frames_) {
  o.fd_ = -1;
}

FrameSpool& FrameSpool::operator=(FrameSpool&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(o.path_);
    record_ = o.record_;
    fd_ = o.fd_;
    frames_ = o.frames_;
    o.fd_ = -1;
  }
  return *this;
}

// Bytes a write call hands the kernel, each call ending at a multiple of it in the file:
// larger calls make the page cache take large folios, which on the 2-core box often cost its
// kernel several times the CPU (core/exr_write_plain.cpp, kChunk; docs/recon_pipeline.md
// "Speed").
constexpr std::uintmax_t kChunk = 16 * 1024;

void FrameSpool::write_record(int k, const void* data) const {
  const char* p = static_cast<const char*>(data);
  std::size_t left = record_;
  off_t at = off_t(std::uintmax_t(k) * record_);
  while (left > 0) {
    const std::size_t part = std::min<std::uintmax_t>(left, kChunk - std::uintmax_t(at) % kChunk);
    const ssize_t n = ::pwrite(fd_, p, part, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(path_.string() + ": cannot write (" + why() + "; disk full?)");
    p += n, left -= std::size_t(n), at += n;
  }
}

void FrameSpool::append(const void* data) {
  write_record(frames_, data);
  ++frames_;
}

void FrameSpool::append_parallel(int n, const std::function<void(int, char*)>& fill) {
  tbb::enumerable_thread_specific<std::vector<char>> buffers(
      [this] { return std::vector<char>(record_); });
  parallel_for(
      0, n,
      [&](int i0, int i1) {
        std::vector<char>& buf = buffers.local();
        for (int i = i0; i < i1; ++i) {
          fill(i, buf.data());
          write_record(frames_ + i, buf.data());
        }
      },
      1);
  frames_ += n;
}

void FrameSpool::read_part(int k, std::size_t offset, std::size_t bytes, void* data) const {
  if (k < 0 || k >= frames_ || offset + bytes > record_)
    throw Error("internal: " + path_.string() + ": record " + std::to_string(k) + " of " +
                std::to_string(frames_));
  char* p = static_cast<char*>(data);
  std::size_t left = bytes;
  off_t at = off_t(std::uintmax_t(k) * record_ + offset);
  while (left > 0) {
    const ssize_t n = ::pread(fd_, p, left, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(path_.string() + ": cannot read (" + why() + ")");
    p += n, left -= std::size_t(n), at += n;
  }
}

void FrameSpool::read(int k, void* data) const {
  read_part(k, 0, record_, data);
}

}  // namespace wc
