// Fixed-size per-frame records in one file, appended in frame order and read back by frame
// number: the clip's per-frame data (raw SFS depths, input bytes, the multi-layer pyramid's
// layers) kept on disk between recon's passes instead of in memory (docs/recon_pipeline.md,
// "Memory"). Plain read/write calls, no mapping, so the data sits in the page cache and not
// in the program's resident memory. A file cut short by a killed run keeps its complete
// records (the incomplete tail is dropped when it is opened again).
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>

namespace wc {

class FrameSpool {
 public:
  FrameSpool() = default;
  // Opens (creates) `path` for records of `record_bytes` bytes, keeping at most `keep`
  // complete records of what is there (0: an empty file). Throws Error on failure.
  FrameSpool(std::filesystem::path path, std::size_t record_bytes, int keep = 0);
  ~FrameSpool();
  FrameSpool(FrameSpool&& o) noexcept;
  FrameSpool& operator=(FrameSpool&& o) noexcept;
  FrameSpool(const FrameSpool&) = delete;
  FrameSpool& operator=(const FrameSpool&) = delete;

  int frames() const { return frames_; }
  std::size_t record_bytes() const { return record_; }
  bool is_open() const { return fd_ >= 0; }
  // Appends one record (record_bytes() bytes). Throws Error naming the file (disk full...).
  void append(const void* data);
  // Appends records frames() .. frames() + n - 1: fill(i, record) writes record frames() + i
  // into a buffer of record_bytes() bytes; the records are filled and written in parallel.
  // A run killed inside may leave a later record written before an earlier one: a file is
  // reopened keeping only the records its caller's checkpoint counts (recon's flow
  // checkpoint for the layers), never those of an unfinished call.
  void append_parallel(int n, const std::function<void(int, char*)>& fill);
  // Reads record k (0-based, < frames()) into data; safe from several threads at once.
  void read(int k, void* data) const;
  // Reads `bytes` bytes at `offset` inside record k.
  void read_part(int k, std::size_t offset, std::size_t bytes, void* data) const;

  // The complete records a file of this record size holds (0 when it is missing).
  static int complete_records(const std::filesystem::path& path, std::size_t record_bytes);

 private:
  std::filesystem::path path_;
  std::size_t record_ = 0;
  int fd_ = -1;
  int frames_ = 0;

  void write_record(int k, const void* data) const;
};

}  // namespace wc
