// Middlebury .flo optical-flow files: float 202021.25 tag ("PIEH"), int32 width, int32 height,
// then float32 (u, v) interleaved by row. |u| or |v| > 1e9 means unknown.
#pragma once
#include <filesystem>

#include "core/field.h"

namespace wc {

struct FlowField {
  Field u, v;
};

FlowField read_flo(const std::filesystem::path& path);
// Atomic write.
void write_flo(const std::filesystem::path& path, const FlowField& flow);

}  // namespace wc
