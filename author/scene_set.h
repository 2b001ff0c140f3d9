// The scene's `set` (docs/rendering.md "Scene keys"): static OBJ models placed in the world,
// each with an optional material that replaces its MTL materials.
//   "set": [{"model": "models/rock.obj", "position": [1, 2, 0], "rotation": [0, 0, 30],
//            "scale": 0.5, "material": {"color": [0.5, 0.4, 0.3], "specular": [0.04, 0.04, 0.04],
//                                       "roughness": 0.3, "texture": "rock.png"}}]
// rotation: Blender's XYZ Euler degrees, p_world = position + R (scale p_model).
#pragma once
#include <filesystem>
#include <memory>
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
  // Set pieces (author/set_pieces.h): the folder the generated OBJ lies in, removed when the
  // last copy of the item goes.
  std::shared_ptr<const std::filesystem::path> generated;
};

// Reads scene.set's OBJ models (entries with a `model`; those with a `type` are set pieces);
// errors "<file>: set[i].<key>: <what>".
std::vector<SetItem> read_scene_set(const Scene& scene);

// read_scene_set's items and, when the scene has set pieces, one more: the pieces as `author`
// writes them (set.obj + set.mtl + textures, author/set_pieces.h), generated into a temporary
// folder and read back as a model with its MTL materials, at the identity placement.
std::vector<SetItem> scene_set_items(const Scene& scene);

}  // namespace wc
