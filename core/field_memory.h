// Storage of large fields (Field, and the aligned buffers of the solvers).
//
// On the machines this runs on (paravirtualised guests), touching a fresh page costs ~6-10 µs:
// a new 352x288 float field (99 pages) ~1 ms, more than most passes over it. Per-frame fields
// are created by the hundred (decode, low-pass, solver results, foam, upsampling), so fresh
// pages were a tenth of a reconstruction's CPU (docs/recon.md, speed). Buffers of at least
// kFieldPoolMinBytes therefore come from a process-wide pool:
//   - a freed buffer is kept and handed to the next request of the same page-rounded size
//     (a frame's temporaries reuse the previous frame's pages);
//   - new buffers are carved from 32 MiB chunks aligned to 2 MiB and advised for transparent
//     huge pages (one fault per 2 MiB; ~35 % less time per byte first touched, measured);
//     a buffer larger than a quarter chunk gets a mapping of its own, unmapped when freed.
// release_field_memory() gives the kept buffers back (chunks with no live buffer are unmapped,
// kept buffers in the others are returned with MADV_DONTNEED): the stages call it where
// malloc_trim was called, so the pool never raises the peak by more than one stage's
// temporaries. Under AddressSanitizer the pool stays on and poisons what is not in use (the
// pages past a buffer's requested bytes, a guard after it, freed and kept buffers), so
// overruns and uses after free are still reported, in the allocator the release build runs.
#pragma once
#include <cstddef>

namespace wc {

inline constexpr std::size_t kFieldPoolMinBytes = std::size_t(64) << 10;

// 64-byte aligned storage of `bytes` (> 0); throws std::bad_alloc when memory is exhausted.
void* allocate_field_memory(std::size_t bytes);
// Frees what allocate_field_memory(bytes) returned (the same `bytes`).
void free_field_memory(void* p, std::size_t bytes) noexcept;
// Returns the kept buffers to the system.
void release_field_memory() noexcept;

struct FieldMemoryStats {
  std::size_t mapped = 0;  // bytes of chunks and own mappings
  std::size_t live = 0;    // bytes of buffers in use (page-rounded)
  std::size_t kept = 0;    // bytes of freed buffers kept for reuse
};
FieldMemoryStats field_memory_stats() noexcept;

}  // namespace wc
