// Memory limits: work whose size comes from the input (a frame size, a frame count, a
// subdivision level) is estimated before it starts and refused, with the amount it would
// need, when it would not fit. The limit is 3/4 of the physical memory, or the environment
// variable WATERCAST_MEMORY_LIMIT (bytes, or a number with K, M, G or T: "16G") if smaller.
#pragma once
#include <cstdint>
#include <string>

namespace wc {

// The limit in bytes (read once). A malformed WATERCAST_MEMORY_LIMIT is an Error naming it.
double memory_limit();
// "41.2 GiB", "512 MiB", "3 KiB", "12 bytes".
std::string format_bytes(double bytes);
// Empty when `bytes` fits the limit, else "needs 41.2 GiB (limit 16 GiB)".
std::string memory_shortfall(double bytes);
// Throws Error("<what> needs 41.2 GiB (limit 16 GiB)", exit_code) when `bytes` does not fit.
// Sizes are doubles so products of untrusted counts cannot overflow.
void check_memory(const std::string& what, double bytes, int exit_code = 1);

}  // namespace wc
