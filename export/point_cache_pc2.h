// The water's vertex positions of every exported frame in one PC2 point cache (the format
// Blender's Mesh Cache modifier reads; docs/export.md "Blender"): a 32-byte header
//   char[12] "POINTCACHE2\0", int32 version 1, int32 points, float32 start frame,
//   float32 sampling (1: one sample a frame), int32 samples
// then float32 x y z per point per sample, little endian.
#pragma once
#include <filesystem>
#include <vector>

namespace wc {

// Writes `target` (atomically) from the frames' files `frames` (in order), each of which
// begins with `points` float32 x y z positions (water.####.bin); the rest of each file is
// not read. Throws wc::Error naming the file that is short or unreadable.
void write_pc2_from_frames(const std::filesystem::path& target,
                           const std::vector<std::filesystem::path>& frames, int points,
                           float start_frame);

}  // namespace wc
