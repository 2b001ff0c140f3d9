// libFuzzer target: OBJ text (the set's and the objects' models) → parse_obj_model
// (tinyobjloader, triangulation, index and finiteness checks, core/obj_model.cpp). The input
// is split at the first NUL byte into the OBJ and an MTL text (so materials are fuzzed too).
// Any input must give a model or a wc::Error, never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/obj_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string obj = all.substr(0, nul);
  const std::string mtl = nul == std::string::npos ? std::string() : all.substr(nul + 1);
  try {
    const wc::ObjModel m = wc::parse_obj_model(obj, mtl, "fuzz.obj");
    (void)m;
  } catch (const wc::Error&) {
  }
  return 0;
}
