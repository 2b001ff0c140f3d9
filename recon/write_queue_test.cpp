#include "recon/write_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "core/error.h"

namespace wc {
namespace {

TEST(WriteQueue, RunsJobsInOrderOffTheCallingThread) {
  std::vector<int> order;
  std::thread::id caller = std::this_thread::get_id(), ran;
  {
    WriteQueue q(1);
    for (int i = 0; i < 20; ++i)
      q.submit([&, i] {
        order.push_back(i);
        ran = std::this_thread::get_id();
      });
    q.finish();
  }
  ASSERT_EQ(order.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(order[std::size_t(i)], i);
  EXPECT_NE(ran, caller);
}

TEST(WriteQueue, HoldsAtMostItsBoundInFlight) {
  std::atomic<int> in_flight{0}, most{0};
  WriteQueue q(1);
  for (int i = 0; i < 10; ++i) {
    ++in_flight;  // counted from submission to the end of the job
    most = std::max(most.load(), in_flight.load());
    q.submit([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      --in_flight;
    });
  }
  q.finish();
  // The caller submits the next job only once the previous one has finished: at most the
  // running job and the one being submitted.
  EXPECT_LE(most.load(), 2);
  EXPECT_EQ(in_flight.load(), 0);
}

TEST(WriteQueue, AFailedJobStopsTheQueueAndItsErrorReachesTheCaller) {
  std::atomic<int> after{0};
  WriteQueue q(1);
  q.submit([] { throw Error("frame.0003.exr: disk full"); });
  // The failure surfaces at the next submit or at finish, whichever comes first; jobs
  // submitted after it do not run.
  bool thrown = false;
  try {
    for (int i = 0; i < 5; ++i) q.submit([&] { ++after; });
    q.finish();
  } catch (const Error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "frame.0003.exr: disk full");
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(after.load(), 0);
}

TEST(WriteQueue, DestroyedWithJobsQueuedDropsThemWithoutRunning) {
  std::atomic<int> ran{0};
  std::atomic<bool> started{false}, release{false};
  std::thread releaser;
  {
    WriteQueue q(3);
    q.submit([&] {
      started = true;
      while (!release) std::this_thread::yield();
      ++ran;
    });
    q.submit([&] { ++ran; });
    q.submit([&] { ++ran; });
    while (!started) std::this_thread::yield();
    releaser = std::thread([&] {  // lets the running job end once the destructor has begun
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      release = true;
    });
  }  // the running job finishes, the two queued are dropped
  releaser.join();
  EXPECT_EQ(ran.load(), 1);
}

}  // namespace
}  // namespace wc
