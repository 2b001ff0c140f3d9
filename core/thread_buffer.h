// A per-thread buffer that survives between calls and stays correct under nested parallelism.
#pragma once
#include <memory>

namespace wc {

// A per-thread buffer (kept between calls, so a clip's frames allocate nothing after the
// first) that stays correct under nested parallelism: a thread that re-enters while its
// buffer is in use (TBB may run another task on a thread waiting in parallel_for) gets a
// fresh one for that call.
template <typename T>
class ScopedThreadBuffer {
 public:
  ScopedThreadBuffer() : slot_(slot()), took_(!slot_.busy) {
    if (took_)
      slot_.busy = true;
    else
      own_ = std::make_unique<T>();
  }
  ~ScopedThreadBuffer() {
    if (took_) slot_.busy = false;
  }
  ScopedThreadBuffer(const ScopedThreadBuffer&) = delete;
  ScopedThreadBuffer& operator=(const ScopedThreadBuffer&) = delete;
  T& get() { return took_ ? slot_.value : *own_; }

 private:
  struct Slot {
    T value;
    bool busy = false;
  };
  static Slot& slot() {
    thread_local Slot s;
    return s;
  }
  Slot& slot_;
  bool took_;
  std::unique_ptr<T> own_;
};

}  // namespace wc
