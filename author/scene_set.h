// The scene's `set` (docs/rendering.md "Scene keys"): static OBJ models placed in the world,
// each with an optional material that replaces its MTL materials.
//   "set": [{"model": "models/rock.obj", "position": [1, 2, 0], "rotation": [0, 0, 30],
//            "scale": 0.5, "material": {"color": [0.5, 0.4, 0.3], "specular": [0.04, 0.04, 0.04],
//                                       "roughness": 0.3, "texture": "rock.png"}}]
// rotation: Blender's XYZ Euler degrees, p_world = position + R (scale p_model).
#pragma once
#include <filesystem>
#include <optional>
#include <vector>

#include "core/mesh.h"

namespace wc {

struct Scene;

struct SetMaterial {
  Vec3f color{0.8f, 0.8f, 0.8f};  // linear RGB
  Vec3f specular;                 // black: Lambertian
  float roughness = 0.5f;
  std::filesystem::path texture;  // optional, absolute
};

struct SetItem {
  std::filesystem::path model;  // absolute
  std::optional<SetMaterial> material;
  Vec3d position{0, 0, 0};
  Vec3d rotation_deg{0, 0, 0};
  double scale = 1.0;
};

// Reads scene.set; errors "<file>: set[i].<key>: <what>".
std::vector<SetItem> read_scene_set(const Scene& scene);

}  // namespace wc
