// write_pc2_from_frames: the PC2 layout Blender's Mesh Cache modifier reads (its
// MOD_meshcache_pc2.c: a 32-byte header, then float32 xyz per point per sample), read back
// byte by byte here; a short frame file is an error that leaves no cache.
#include "export/point_cache_pc2.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

void write_floats(const std::filesystem::path& p, const std::vector<float>& v) {
  std::ofstream f(p, std::ios::binary);
  f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * 4));
}

template <class T>
T at(const std::vector<char>& b, std::size_t offset) {
  T v;
  std::memcpy(&v, b.data() + offset, sizeof v);
  return v;
}

TEST(PointCachePc2, HeaderThenEachFramesPositions) {
  test_support::TempDir tmp("pc2");
  // Two points; each frame file holds positions then (ignored) velocities.
  write_floats(tmp.path / "a.bin", {1, 2, 3, 4, 5, 6, 90, 91, 92, 93, 94, 95});
  write_floats(tmp.path / "b.bin", {7, 8, 9, 10, 11, 12, 96, 97, 98, 99, 100, 101});
  write_pc2_from_frames(tmp.path / "w.pc2", {tmp.path / "a.bin", tmp.path / "b.bin"}, 2, 5.0f);
  std::ifstream f(tmp.path / "w.pc2", std::ios::binary);
  const std::vector<char> b{std::istreambuf_iterator<char>(f), {}};
  ASSERT_EQ(b.size(), 32u + 2 * 2 * 12);
  EXPECT_EQ(std::memcmp(b.data(), "POINTCACHE2\0", 12), 0);
  EXPECT_EQ(at<std::int32_t>(b, 12), 1);  // version
  EXPECT_EQ(at<std::int32_t>(b, 16), 2);  // points
  EXPECT_EQ(at<float>(b, 20), 5.0f);      // start frame
  EXPECT_EQ(at<float>(b, 24), 1.0f);      // sampling
  EXPECT_EQ(at<std::int32_t>(b, 28), 2);  // samples
  for (int k = 0; k < 12; ++k) EXPECT_EQ(at<float>(b, 32 + 4 * k), float(k + 1)) << k;
}

TEST(PointCachePc2, ShortFrameFileIsAnErrorAndLeavesNothing) {
  test_support::TempDir tmp("pc2");
  write_floats(tmp.path / "a.bin", {1, 2, 3, 4, 5, 6});
  write_floats(tmp.path / "b.bin", {7, 8, 9});  // one point, not two
  EXPECT_THROW(
      write_pc2_from_frames(tmp.path / "w.pc2", {tmp.path / "a.bin", tmp.path / "b.bin"}, 2, 1.0f),
      Error);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(tmp.path), {}), 2);
}

}  // namespace
}  // namespace wc
