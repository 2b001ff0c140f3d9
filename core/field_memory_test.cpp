#include "core/field_memory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/field.h"

namespace wc {
namespace {

bool pool_on() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return false;
#else
  return true;
#endif
}

// A freed large buffer is handed to the next request of the same size; buffers are aligned,
// distinct while alive, and keep what is written to them.
TEST(FieldMemory, ReusesFreedBuffersOfTheSameSize) {
  if (!pool_on()) GTEST_SKIP() << "the pool is off under the sanitizers";
  release_field_memory();
  const std::size_t n = 352 * 288 * sizeof(float);
  void* a = allocate_field_memory(n);
  void* b = allocate_field_memory(n);
  ASSERT_NE(a, b);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a) % 64, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b) % 64, 0u);
  std::memset(a, 1, n);
  std::memset(b, 2, n);
  EXPECT_EQ(static_cast<unsigned char*>(a)[n - 1], 1);
  const FieldMemoryStats s0 = field_memory_stats();
  EXPECT_GE(s0.live, 2 * n);
  free_field_memory(a, n);
  EXPECT_GE(field_memory_stats().kept, n);
  void* c = allocate_field_memory(n);
  EXPECT_EQ(c, a);
  EXPECT_EQ(field_memory_stats().mapped, s0.mapped);  // nothing new was mapped
  free_field_memory(b, n);
  free_field_memory(c, n);
  release_field_memory();
  const FieldMemoryStats s1 = field_memory_stats();
  EXPECT_EQ(s1.kept, 0u);
  EXPECT_LT(s1.mapped, s0.mapped);  // the chunk had no live buffer left: unmapped
}

// Buffers past a quarter chunk have mappings of their own, returned when freed; small ones
// come from new. Fields built on the pool behave as before.
TEST(FieldMemory, LargeBuffersAreUnmappedAndFieldsWork) {
  if (!pool_on()) GTEST_SKIP() << "the pool is off under the sanitizers";
  release_field_memory();
  const std::size_t before = field_memory_stats().mapped;
  const std::size_t big = std::size_t(40) << 20;
  void* p = allocate_field_memory(big);
  std::memset(p, 3, big);
  EXPECT_GE(field_memory_stats().mapped, before + big);
  free_field_memory(p, big);
  EXPECT_EQ(field_memory_stats().mapped, before);
  void* s = allocate_field_memory(100);
  std::memset(s, 0, 100);
  free_field_memory(s, 100);
  std::vector<Field> frames;
  for (int t = 0; t < 8; ++t) frames.emplace_back(352, 288, float(t));
  frames.erase(frames.begin(), frames.begin() + 4);
  for (int t = 0; t < 4; ++t) frames.emplace_back(352, 288);  // reuse: zero-filled all the same
  for (int t = 0; t < 4; ++t) EXPECT_EQ(frames[std::size_t(t)](351, 287), float(t + 4));
  for (int t = 4; t < 8; ++t) EXPECT_EQ(frames[std::size_t(t)](351, 287), 0.0f);
  frames.clear();
  release_field_memory();
  EXPECT_EQ(field_memory_stats().live, 0u);
}

}  // namespace
}  // namespace wc
