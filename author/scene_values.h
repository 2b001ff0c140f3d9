// The scene file's small values, read the same way by every section (author/scene.cpp,
// author/light_settings.cpp): errors name the key (JsonView).
#pragma once
#include "core/json_io.h"
#include "core/vecmath.h"

namespace wc::scene_json {

// [x, y, z] of numbers.
Vec3d vec3(const JsonView& v);
// [r, g, b] of numbers in [0, 1e6] (linear RGB).
Vec3d color(const JsonView& v);

}  // namespace wc::scene_json
