#include "core/field_memory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/field.h"

namespace wc {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif

// A freed large buffer is handed to the next request of the same size; buffers are aligned,
// distinct while alive, and keep what is written to them.
TEST(FieldMemory, ReusesFreedBuffersOfTheSameSize) {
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

// Under AddressSanitizer, writing one float past a pooled field, or into a freed one, is
// reported (the pool poisons the slack, the guard and freed buffers).
TEST(FieldMemory, AsanSeesOverrunsAndUseAfterFree) {
  if (!kAsan) GTEST_SKIP() << "needs the AddressSanitizer build";
  const std::size_t n = 352 * 288 * sizeof(float);  // exactly 99 pages: no slack, only the guard
  EXPECT_DEATH(
      {
        float* p = static_cast<float*>(allocate_field_memory(n));
        volatile float* q = p;
        q[352 * 288] = 1.0f;
      },
      "AddressSanitizer");
  EXPECT_DEATH(
      {
        float* p = static_cast<float*>(allocate_field_memory(n));
        free_field_memory(p, n);
        volatile float* q = p;
        q[0] = 1.0f;
      },
      "AddressSanitizer");
}

}  // namespace
}  // namespace wc
