// libFuzzer target: bytes of a frame.####.exr → read_patch_frame (OpenEXR underneath). Any
// input must give a frame or a wc::Error: no crash, no huge allocation, no sanitizer report.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "core/error.h"
#include "core/patch.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = wc::fuzz::scratch_file("frame.0001.exr");
  wc::fuzz::write_bytes(p, data, size);
  try {
    const wc::PatchFrame f = wc::read_patch_frame(p, 16, 12);
    if (f.width() != 16 || f.rows() != 12) __builtin_trap();
  } catch (const wc::Error&) {
  }
  return 0;
}
