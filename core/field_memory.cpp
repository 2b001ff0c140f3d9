// The pool of core/field_memory.h: exact-size reuse of freed buffers, fresh buffers bump-
// allocated in 2 MiB-aligned chunks advised for transparent huge pages.
#include "core/field_memory.h"

#include <sys/mman.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <new>
#include <vector>

// AddressSanitizer: the pool stays on (so sanitized tests run the allocator the release build
// runs) and tells ASan what is in use: chunks start poisoned, a buffer is unpoisoned for its
// requested bytes only (the rest of its pages, and a guard of at least kAsanGuard bytes, stay
// poisoned, so an overrun is reported), a freed or kept buffer is poisoned again (use after
// free), and a mapping is unpoisoned before it is unmapped (the address may be reused by
// others).
#if defined(__SANITIZE_ADDRESS__)
#define WATERCAST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WATERCAST_ASAN 1
#endif
#endif
#ifdef WATERCAST_ASAN
#include <sanitizer/asan_interface.h>
#define WC_POISON(p, n) ASAN_POISON_MEMORY_REGION(p, n)
#define WC_UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION(p, n)
#else
#define WC_POISON(p, n) ((void)(p), (void)(n))
#define WC_UNPOISON(p, n) ((void)(p), (void)(n))
#endif

namespace wc {

namespace {

constexpr std::size_t kAlign = 64;

void* plain_new(std::size_t bytes) {
  return ::operator new(bytes, std::align_val_t(kAlign));
}
void plain_delete(void* p) noexcept {
  ::operator delete(p, std::align_val_t(kAlign));
}

constexpr std::size_t kPage = std::size_t(4) << 10;
constexpr std::size_t kHuge = std::size_t(2) << 20;
constexpr std::size_t kChunk = std::size_t(32) << 20;
constexpr std::size_t kOwnMin = kChunk / 4;  // buffers this large get a mapping of their own
#ifdef WATERCAST_ASAN
constexpr std::size_t kAsanGuard = 64;
#else
constexpr std::size_t kAsanGuard = 0;
#endif

std::size_t round_up(std::size_t n, std::size_t a) {
  return (n + a - 1) / a * a;
}

// The pages a request of `bytes` occupies (with the sanitizer's guard).
std::size_t pages_for(std::size_t bytes) {
  return round_up(bytes + kAsanGuard, kPage);
}

// A private anonymous mapping of `bytes` starting on a 2 MiB boundary, advised for huge pages
// (a hint: where THP is off the pages are simply 4 KiB). nullptr when the system refuses.
char* map_aligned(std::size_t bytes) {
  const std::size_t span = bytes + kHuge;
  void* p = ::mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) return nullptr;
  const auto base = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t start = round_up(base, kHuge), end = start + bytes;
  if (start > base) ::munmap(p, start - base);
  if (base + span > end) ::munmap(reinterpret_cast<void*>(end), base + span - end);
  char* a = reinterpret_cast<char*>(start);
  ::madvise(a, bytes, MADV_HUGEPAGE);
  WC_POISON(a, bytes);
  return a;
}

void unmap(char* p, std::size_t bytes) {
  WC_UNPOISON(p, bytes);
  ::munmap(p, bytes);
}

struct Chunk {
  std::size_t size = 0;  // bytes mapped
  std::size_t used = 0;  // bytes handed out by the bump pointer
  std::size_t live = 0;  // buffers in use
  bool own = false;      // a single buffer's own mapping
};

class Pool {
 public:
  void* allocate(std::size_t bytes) {
    const std::size_t n = pages_for(bytes);
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<char*>& kept = kept_[n];
    char* p = nullptr;
    if (!kept.empty()) {
      p = kept.back();
      kept.pop_back();
      stats_.kept -= n;
      ++chunk_of(p).live;
    } else {
      p = n >= kOwnMin ? fresh_own(n) : fresh_in_chunk(n);
      if (!p) throw std::bad_alloc();
    }
    stats_.live += n;
    WC_UNPOISON(p, bytes);
    return p;
  }

  void free(void* q, std::size_t bytes) noexcept {
    char* p = static_cast<char*>(q);
    const std::size_t n = pages_for(bytes);
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = chunk_at(p);
    Chunk& c = it->second;
    stats_.live -= n;
    --c.live;
    if (c.own) {
      unmap(p, c.size);
      stats_.mapped -= c.size;
      chunks_.erase(it);
      return;
    }
    WC_POISON(p, n);
    try {
      kept_[n].push_back(p);
      stats_.kept += n;
    } catch (const std::bad_alloc&) {
      ::madvise(p, n, MADV_DONTNEED);  // not kept: its pages go back; the chunk still counts it
    }
  }

  void release() noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    // Chunks with no live buffer are unmapped (their kept buffers with them); the kept buffers
    // of the others give their pages back and stay reusable (as zero pages).
    for (auto it = chunks_.begin(); it != chunks_.end();) {
      if (it->second.live == 0 && !it->second.own) {
        unmap(it->first, it->second.size);
        stats_.mapped -= it->second.size;
        if (current_ == it->first) current_ = nullptr;
        it = chunks_.erase(it);
      } else {
        ++it;
      }
    }
    stats_.kept = 0;
    for (auto& [n, kept] : kept_) {
      std::vector<char*> alive;
      for (char* p : kept) {
        const auto it = chunks_.upper_bound(p);
        if (it == chunks_.begin()) continue;
        const auto c = std::prev(it);
        if (p >= c->first + c->second.size) continue;  // in an unmapped chunk
        ::madvise(p, n, MADV_DONTNEED);
        alive.push_back(p);
      }
      kept.swap(alive);
      stats_.kept += n * kept.size();
    }
  }

  FieldMemoryStats stats() noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }

 private:
  std::map<char*, Chunk>::iterator chunk_at(char* p) {
    auto it = chunks_.upper_bound(p);
    return std::prev(it);  // p was handed out by this pool, so a chunk starts at or below it
  }
  Chunk& chunk_of(char* p) { return chunk_at(p)->second; }

  char* fresh_own(std::size_t n) {
    const std::size_t size = round_up(n, kHuge);
    char* p = map_aligned(size);
    if (!p) return nullptr;
    chunks_[p] = Chunk{size, size, 1, true};
    stats_.mapped += size;
    return p;
  }

  char* fresh_in_chunk(std::size_t n) {
    if (current_) {
      Chunk& c = chunks_[current_];
      if (c.size - c.used >= n) {
        char* p = current_ + c.used;
        c.used += n;
        ++c.live;
        return p;
      }
    }
    char* base = map_aligned(kChunk);
    if (!base) return nullptr;
    chunks_[base] = Chunk{kChunk, n, 1, false};
    stats_.mapped += kChunk;
    current_ = base;
    return base;
  }

  std::mutex mutex_;
  std::map<char*, Chunk> chunks_;  // by start address
  std::map<std::size_t, std::vector<char*>> kept_;
  char* current_ = nullptr;  // the chunk the bump pointer carves
  FieldMemoryStats stats_;
};

// Never destroyed: fields may be freed by static destructors after main returns.
Pool& pool() {
  static Pool* p = new Pool;
  return *p;
}

}  // namespace

void* allocate_field_memory(std::size_t bytes) {
  if (bytes >= kFieldPoolMinBytes) return pool().allocate(bytes);
  return plain_new(bytes);
}

void free_field_memory(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes >= kFieldPoolMinBytes) return pool().free(p, bytes);
  plain_delete(p);
}

void release_field_memory() noexcept {
  pool().release();
}

FieldMemoryStats field_memory_stats() noexcept {
  return pool().stats();
}

}  // namespace wc
