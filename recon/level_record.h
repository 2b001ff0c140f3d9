// The multi-layer levels of one frame as one record of recon's levels spool
// (recon/frame_spool.h, docs/recon_pipeline.md "Memory"): per level, finest first, the rebuilt
// heights, u and v as raw floats.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "core/field.h"
#include "recon/velocity_stream.h"

namespace wc {

// Bytes of one frame's record for levels of these sizes.
std::size_t level_record_bytes(const std::vector<std::pair<int, int>>& sizes);

// f's levels into `record` (level_record_bytes(sizes) bytes).
void pack_levels(const VelocityFrame& f, char* record);

// The fields of one spooled frame (one per level and kind) and a VelocityFrame over them.
struct LevelFields {
  std::vector<Field> rebuilt, u, v;
  VelocityFrame frame;
};
// A record back into l (its fields reused when their sizes match).
void unpack_levels(const std::vector<char>& buf, const std::vector<std::pair<int, int>>& sizes,
                   LevelFields& l);

}  // namespace wc
