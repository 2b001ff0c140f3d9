// The scene's `lights` (docs/scenes.md), read once for the renderer (render/light_set.cpp) and
// the exporters (export_pov.cpp, export_blender.cpp). THE table of light types' keys is in
// light_settings.cpp: one line per type, {name, its keys, the function reading them}. Adding a
// light: a line there (and its read function beside the others), its render/light_NAME.cpp and
// its line in render/light_set.cpp.
#pragma once
#include <string>

#include "core/json_io.h"
#include "core/vecmath.h"

namespace wc {

// One light: every type's fields (each type reads and uses its own).
struct LightSettings {
  std::string type = "sun";         // sun | point
  Vec3d direction{-0.3, -0.5, -1};  // sun: the direction light travels
  Vec3d position{0, 0, 10};         // point
  Vec3d color{1, 1, 1};
  double intensity = 1.0;
  double angle_deg = 0.5;  // sun: apparent diameter (soft shadows)
};

// lights[i]: its `type` (default "sun") looked up in the table, then only that type's keys
// (with `type`) allowed and read. Throws Error naming the key.
LightSettings parse_light(const JsonView& v);

}  // namespace wc
