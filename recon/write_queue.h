// Recon's patch writing off the compute path (docs/recon_pipeline.md, "Speed"): jobs (a
// window's frames, then its checkpoint) run in order on one writer thread while the velocity
// stage computes the next window. The queue is bounded: submit waits while `max_in_flight` jobs
// are queued or running, so the frames held for writing stay a window whatever the clip's
// length.
// A job that throws stops the queue: later jobs are dropped and the error is rethrown by the
// next submit or by finish (the same wc::Error the write would have thrown in line).
#pragma once
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace wc {

class WriteQueue {
 public:
  explicit WriteQueue(int max_in_flight = 1);
  ~WriteQueue();  // drops what is queued (after an error elsewhere), waits for the running job
  WriteQueue(const WriteQueue&) = delete;
  WriteQueue& operator=(const WriteQueue&) = delete;

  void submit(std::function<void()> job);
  // Waits until every job submitted has run; rethrows the first job's exception.
  void finish();
  // Seconds the writer thread spent running jobs.
  double busy_seconds() const;

 private:
  void run();
  void rethrow_locked();

  const int max_in_flight_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  bool running_ = false, stop_ = false;
  std::exception_ptr error_;
  double busy_ = 0;
  std::thread thread_;
};

}  // namespace wc
