// The per-shot cache (docs/farm.md, "Work done once per shot"): work that every frame of a
// shot needs once — the damping-correction weights of `blend`, `composite` and `extend`'s seams
// (a streaming pass over every frame of both inputs), the automatic loop points of `loop` (a
// frame-distance matrix over every frame) — stored in a folder so that the processes rendering the
// shot in pieces (`watercast farm`'s array tasks) load it instead of recomputing it.
//
// The folder: set_shot_cache_dir(), else the environment variable WATERCAST_SHOT_CACHE (which
// the scripts of `watercast farm` export for every task); neither: no cache, everything is
// computed in the process as before. An entry's key is FNV-1a over the source's definition with
// every source it names resolved to its own definition, every patch folder it reads replaced by
// the file_identity (path, size, mtime) of each file in it, every recon source replaced by its
// cache key (author/source_recon.h: the video's content, its options), and the program's identity
// (core/resume_dir.h): changing a definition, re-running `recon` into a patch folder or
// rebuilding watercast gives a new key (the old entry is simply no longer read). Values are
// written atomically (a temporary name, then a rename), so concurrent writers of one entry
// (their content is identical) and a killed writer leave only complete files.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "author/blend_weights.h"
#include "author/loop_points.h"
#include "core/json_io.h"

namespace wc {

// Overrides the environment (an empty path: no cache, whatever the environment says). With
// the folder from the environment every entry loaded or computed is reported on stderr
// ("watercast: shot cache: loaded DIR/blend-KEY.exr"); with an override, nothing is.
void set_shot_cache_dir(std::optional<std::filesystem::path> dir);
// The folder in use, if any.
std::optional<std::filesystem::path> shot_cache_dir();

// The key of a source definition `def` of a scene whose `sources` object (may be null) and
// folder `dir` (patch paths are relative to it) are given; "" when no cache folder is set.
// Callers append a suffix to tell apart several entries of one definition (a blend's joins).
std::string shot_cache_key(const Json& def, const Json* sources, const std::filesystem::path& dir);

// With a key and a cache folder: the entry `blend-<key>.exr` (channels wa.<c>, wb.<c>, c.<c>
// for the five patch channels, 32-bit float) when it exists and has the expected size;
// otherwise compute() and the entry written. Without: compute().
BlendWeights cached_blend_weights(const std::string& key, int width, int height,
                                  const std::function<BlendWeights()>& compute);
// The same for a loop choice (`loop-<key>.json`).
LoopChoice cached_loop_choice(const std::string& key, const std::function<LoopChoice()>& compute);

// How many entries this process loaded and computed (for logs and tests).
struct ShotCacheCounts {
  int loaded = 0, computed = 0;
};
ShotCacheCounts shot_cache_counts();

}  // namespace wc
