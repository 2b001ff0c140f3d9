// What the parsers of a scene's source definitions share (docs/scenes.md "sources"). Each
// operation parses its own keys beside its code (make_crop_source in crop.cpp, ...), checking
// them field by field so an error names the field at fault, and resolves its inputs through a
// SourceRef; author/scene_sources.cpp keeps only the table from op name to parser.
#pragma once
#include <functional>
#include <string>

#include "author/advect.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/patch_source.h"

namespace wc {

// Resolves a reference to a source: a name in the scene's sources or an inline definition;
// and names a definition's entry in the per-shot cache (author/shot_cache.h; "" without one).
struct SourceRef {
  std::function<PatchSourcePtr(const JsonView&)> resolve;
  std::function<std::string(const JsonView&)> shot_key;
  PatchSourcePtr operator()(const JsonView& v) const { return resolve(v); }
  std::string cache_key(const JsonView& def) const { return shot_key ? shot_key(def) : ""; }
};
// An operation's parser: the definition {"op": ..., keys...} and how to resolve its inputs.
using SourceParser = PatchSourcePtr (*)(const JsonView& def, const SourceRef& ref);

// [x, y]: "expected [x, y]" otherwise.
Vec2d json_vec2(const JsonView& v);

// Fails at `at` unless s runs at first's frame rate (first_name names first in the message).
void same_fps(const JsonView& at, const PatchSource& s, const PatchSource& first,
              const std::string& first_name);

// Memory estimate of a source's frame (core/limits.h), checked when a scene loads: five float
// channels for the frame, a scratch copy, the cached mean and standard deviation, and the
// double sums of the statistics pass (24 floats a pixel).
inline constexpr double kSourceBytesPerPixel = 24 * sizeof(float);

// A frame of every source may be computed and cached with its statistics: refused at def,
// before any is (and before an operation that makes large frames is built), when a w x h
// frame would not fit in memory (an extend to 32768x32768...).
void check_frame_memory(const JsonView& def, double w, double h);

// Calls make() and names the definition in any wc::Error it throws that does not already
// name a field.
template <typename F>
PatchSourcePtr guarded(const JsonView& def, F make) {
  try {
    return make();
  } catch (const Error& e) {
    const std::string prefix = def.file() + ": ";
    const std::string m = e.what();
    if (m.rfind(prefix, 0) == 0) throw;  // already names the field
    def.fail(m);
  }
}

}  // namespace wc
