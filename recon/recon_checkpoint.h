// The checkpoint of `watercast recon` (docs/reliability.md "Resume"): everything the write
// stage needs once the clip-wide stages are done (decode, SFS, the clip-wide normalisation,
// the velocities, --compare), saved in the partial patch folder before any frame is written.
// A resumed run that finds it skips those stages and writes only the frames still missing;
// the values are stored bit for bit, so the output is identical to an uninterrupted run's.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/field.h"
#include "core/json_io.h"

namespace wc {

struct ReconOptions;
struct ReconTimings;

struct ReconCheckpoint {
  int width = 0, height = 0;
  std::vector<Field> sfs;                        // normalised SFS heights (eqs. 3.8, 3.9)
  std::vector<Field> rebuilt, u, v;              // rebuilt heights, velocities
  std::vector<std::vector<std::uint8_t>> input;  // the processed input frames (8-bit)
  std::vector<double> ed;                        // eq. 3.46 per frame
  Json meta = Json::object();                    // frames, ranges, statistics, timings
  int frames() const { return int(sfs.size()); }
};

// Written atomically (AtomicFile). Throws Error on a write failure.
void write_recon_checkpoint(const std::filesystem::path& path, const ReconCheckpoint& c);
// False when the file is missing or not a complete checkpoint (then the stages are rerun).
bool read_recon_checkpoint(const std::filesystem::path& path, ReconCheckpoint& c);

// Everything the patch depends on, for the resume manifest (exact values, not the tidied ones
// of patch.json): the video's identity, every option, the program.
Json recon_resume_key(const ReconOptions& o);
// The interrupted run's stage times (meta["stage_seconds"]); false when the meta lacks
// anything the write stage needs.
bool restore_recon_timings(const Json& meta, ReconTimings& t);

}  // namespace wc
