// libFuzzer target: patch.json text → read_json_file + patch_info_from_json. Any input must
// give a PatchInfo or a wc::Error, never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/patch.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = wc::fuzz::scratch_file("patch.json");
  wc::fuzz::write_bytes(p, data, size);
  try {
    const wc::PatchInfo info =
        wc::patch_info_from_json(wc::read_json_file(p), p.string());
    // A valid header must survive a round trip.
    const wc::Json j = wc::patch_info_to_json(info);
    (void)wc::patch_info_from_json(j, "roundtrip");
  } catch (const wc::Error&) {
  }
  return 0;
}
