// Per-frame records on disk (recon/frame_spool.h): appended one at a time or many in
// parallel, read back by number, and a reopened file keeps the records asked for.
#include "recon/frame_spool.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tests/support/temp_dir.h"

namespace wc {
namespace {

// Record k of the test: bytes (k * 7 + i) % 251.
std::vector<char> record(int k, std::size_t bytes) {
  std::vector<char> r(bytes);
  for (std::size_t i = 0; i < bytes; ++i) r[i] = char((std::size_t(k) * 7 + i) % 251);
  return r;
}

TEST(FrameSpool, ParallelAppendsLandInOrderAfterSingleOnes) {
  test_support::TempDir dir;
  const std::size_t bytes = 100003;  // odd, so records straddle pages
  const auto path = dir.path / "spool";
  {
    FrameSpool s(path, bytes);
    for (int k = 0; k < 3; ++k) s.append(record(k, bytes).data());
    s.append_parallel(21, [&](int i, char* r) {
      const std::vector<char> want = record(3 + i, bytes);
      std::memcpy(r, want.data(), bytes);
    });
    s.append(record(24, bytes).data());
    EXPECT_EQ(s.frames(), 25);
    std::vector<char> got(bytes);
    for (int k = 0; k < 25; ++k) {
      s.read(k, got.data());
      EXPECT_EQ(got, record(k, bytes)) << "record " << k;
    }
  }
  EXPECT_EQ(FrameSpool::complete_records(path, bytes), 25);
  // Reopened keeping 10 (what a checkpoint counted): the rest is dropped and appended anew.
  FrameSpool s(path, bytes, 10);
  EXPECT_EQ(s.frames(), 10);
  EXPECT_EQ(FrameSpool::complete_records(path, bytes), 10);  // the file cut to them
  s.append_parallel(2, [&](int i, char* r) {
    const std::vector<char> want = record(100 + i, bytes);
    std::memcpy(r, want.data(), bytes);
  });
  std::vector<char> got(bytes);
  s.read(9, got.data());
  EXPECT_EQ(got, record(9, bytes));
  s.read(11, got.data());
  EXPECT_EQ(got, record(101, bytes));
  EXPECT_EQ(s.frames(), 12);
}

// Records larger than the 16 KiB a write call takes (written in parts ending on its multiples):
// every byte back, a reopened file keeping them all as they are.
TEST(FrameSpool, LargeRecordsWrittenInPartsReadBackWhole) {
  test_support::TempDir dir;
  const std::size_t bytes = 3 * 16 * 1024 + 12345;
  const auto path = dir.path / "spool";
  {
    FrameSpool s(path, bytes);
    for (int k = 0; k < 2; ++k) s.append(record(k, bytes).data());
    s.append_parallel(3, [&](int i, char* r) {
      const std::vector<char> want = record(2 + i, bytes);
      std::memcpy(r, want.data(), bytes);
    });
  }
  FrameSpool s(path, bytes, 5);
  EXPECT_EQ(s.frames(), 5);
  std::vector<char> got(bytes);
  for (int k = 0; k < 5; ++k) {
    s.read(k, got.data());
    EXPECT_EQ(got, record(k, bytes)) << "record " << k;
  }
}

}  // namespace
}  // namespace wc
