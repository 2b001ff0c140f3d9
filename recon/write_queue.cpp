// The writer thread of recon (write_queue.h).
#include "recon/write_queue.h"

#include <chrono>
#include <utility>

namespace wc {

WriteQueue::WriteQueue(int max_in_flight)
    : max_in_flight_(max_in_flight < 1 ? 1 : max_in_flight), thread_([this] { run(); }) {}

WriteQueue::~WriteQueue() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    jobs_.clear();
  }
  changed_.notify_all();
  thread_.join();
}

void WriteQueue::rethrow_locked() {
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void WriteQueue::submit(std::function<void()> job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock,
                [&] { return error_ || int(jobs_.size()) + (running_ ? 1 : 0) < max_in_flight_; });
  rethrow_locked();
  jobs_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void WriteQueue::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || (jobs_.empty() && !running_); });
  rethrow_locked();
}

double WriteQueue::busy_seconds() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return busy_;
}

void WriteQueue::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
    if (stop_) return;
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    running_ = true;
    lock.unlock();
    const auto t0 = std::chrono::steady_clock::now();
    std::exception_ptr failed;
    try {
      job();
    } catch (...) {
      failed = std::current_exception();
    }
    job = nullptr;  // its captures (the frames) freed outside the lock
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - t0;
    lock.lock();
    running_ = false;
    busy_ += took.count();
    if (failed) {
      if (!error_) error_ = failed;
      jobs_.clear();  // nothing after a failed write: the run stops with its error
    }
    changed_.notify_all();
  }
}

}  // namespace wc
