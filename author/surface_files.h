// The per-frame file names of a scene's surfaces (../shared/docs/interfaces.md "Authored
// output"): a scene with one surface keeps the plain names (surface.####.ply, foam.####.exr),
// a scene with several inserts each surface's name before the frame number
// (surface.NAME.####.ply, foam.NAME.####.exr). `export` names its per-surface files the same
// way (docs/export.md).
#pragma once
#include <cstddef>
#include <string>

#include "author/scene.h"
#include "core/error.h"

namespace wc {

// `pattern` (e.g. "surface.####.ply") for surface k: "NAME." inserted before "####" when the
// scene has several surfaces.
inline std::string surface_file_pattern(const Scene& scene, std::size_t k,
                                        const std::string& pattern) {
  if (scene.surface_count() == 1) return pattern;
  const std::size_t at = pattern.find("####");
  if (at == std::string::npos) throw Error("internal: surface_file_pattern needs ####");
  return pattern.substr(0, at) + scene.surface_at(k).name + "." + pattern.substr(at);
}

// The stem of surface k's files: `base` ("surface"), or "base.NAME" when the scene has several
// (the same rule as surface_file_pattern, for names built from a stem: compact_frames.h).
inline std::string surface_file_stem(const Scene& scene, std::size_t k, const std::string& base) {
  return scene.surface_count() == 1 ? base : base + "." + scene.surface_at(k).name;
}

}  // namespace wc
