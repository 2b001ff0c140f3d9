// The `recon` source of a scene (docs/scenes.md "Sources"): a patch reconstructed from a video
// by recon's pipeline (recon/recon_pipeline.h, thesis Chapter 3), with `watercast recon`'s flags
// as keys, and kept in a cache so that the first use reconstructs and every later one (author,
// render, export, farm's tasks) loads:
//   {"op": "recon", "video": "footage/river_boats_320x240.mp4", "roi": [0, 128, 320, 112],
//    "frames": "1-120", "method": "multilayer"}
// The cache entry is a patch folder `<video stem>-<key>.patch` in the cache folder, key = FNV-1a
// over the video file's bytes, the definition (every key but `video` and `cache`, as written)
// and the program's identity (core/resume_dir.h); beside it `<...>.source.json` says which
// scene source it is (the video's path and the definition), so a later run can tell an entry
// that is out of date (the video or the program changed: "stale"). The folder: the definition's
// `cache` key (relative to the scene file), else $WATERCAST_RECON_CACHE, else
// $XDG_CACHE_HOME/watercast/recon, else ~/.cache/watercast/recon.
// Concurrency: the entry is written by run_recon through a ResumableDir (a hidden partial folder
// renamed into place when complete); a process that reconstructs holds an flock on
// `.<entry>.lock` and looks for the entry again once it has the lock, so two processes asking
// for one key at once reconstruct it once and the other loads it.
#pragma once
#include <filesystem>
#include <string>

#include "core/json_io.h"
#include "core/patch_source.h"
#include "recon/recon_pipeline.h"

namespace wc {

// The cache folder when a definition names none (the environment's; see above). Throws Error
// when neither WATERCAST_RECON_CACHE, XDG_CACHE_HOME nor HOME is set.
std::filesystem::path default_recon_cache_dir();

// Everything about one recon definition that needs no reconstruction.
struct ReconSourcePlan {
  ReconOptions options;  // checked as `watercast recon` checks its flags; output = entry
  std::filesystem::path cache_dir, entry;
  std::string key;  // 16 hex digits
  Json identity;    // the video's absolute path and the definition (the stale check)
};

// Parses and checks def (errors name the field: "scenes/a.json: sources.river.sigma: 60 is not
// in 0..50"); paths are relative to scene_dir. Hashes the video (memoised per file identity).
ReconSourcePlan plan_recon_source(const JsonView& def, const std::filesystem::path& scene_dir);

enum class ReconCacheState { Cached, NotYet, Stale };
// Cached: the entry exists; Stale: it does not, but an entry of the same source (video path and
// definition) made from other video content or by another program does; NotYet: neither.
ReconCacheState recon_cache_state(const ReconSourcePlan& plan);
const char* recon_cache_state_name(ReconCacheState s);  // "cached", "not yet", "stale"

// The patch: the entry loaded, or reconstructed first (progress bar on stderr, one line saying
// so unless --quiet; stale entries of the same source removed once the new one is in place).
PatchSourcePtr open_recon_source(const JsonView& def, const ReconSourcePlan& plan);

// The key of a recon definition (for the per-shot cache's keys, author/shot_cache.h).
std::string recon_source_key(const Json& def, const std::filesystem::path& scene_dir);

// How many entries this process loaded and reconstructed (tests, logs).
struct ReconCacheCounts {
  int loaded = 0, reconstructed = 0;
};
ReconCacheCounts recon_cache_counts();

}  // namespace wc
