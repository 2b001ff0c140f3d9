#include "core/thread_buffer.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace wc {
namespace {

TEST(ScopedThreadBuffer, ReusesTheThreadsBufferBetweenScopes) {
  std::vector<int>* first = nullptr;
  {
    ScopedThreadBuffer<std::vector<int>> b;
    b.get().assign(100, 7);
    first = &b.get();
  }
  ScopedThreadBuffer<std::vector<int>> again;
  EXPECT_EQ(&again.get(), first);
  EXPECT_EQ(again.get().size(), 100u);  // kept: a clip's later frames allocate nothing
}

TEST(ScopedThreadBuffer, ANestedScopeOnTheSameThreadGetsAFreshBuffer) {
  ScopedThreadBuffer<std::vector<int>> outer;
  outer.get().assign(3, 1);
  {
    ScopedThreadBuffer<std::vector<int>> inner;
    EXPECT_NE(&inner.get(), &outer.get());
    EXPECT_TRUE(inner.get().empty());
    inner.get().assign(5, 2);
  }
  EXPECT_EQ(outer.get(), std::vector<int>(3, 1));  // the nested call did not touch it
  ScopedThreadBuffer<std::vector<int>> after;      // still nested under outer: fresh again
  EXPECT_NE(&after.get(), &outer.get());
}

TEST(ScopedThreadBuffer, EachThreadHasItsOwnBuffer) {
  ScopedThreadBuffer<std::vector<int>> here;
  const std::vector<int>* mine = &here.get();
  bool shared = true;
  std::thread t([&] {
    ScopedThreadBuffer<std::vector<int>> b;  // this thread's slot is free: it takes it
    shared = &b.get() == mine;
  });
  t.join();
  EXPECT_FALSE(shared);
}

}  // namespace
}  // namespace wc
