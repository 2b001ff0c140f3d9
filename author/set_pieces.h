// Procedural set pieces (docs/scenes.md "Set pieces"): a scene's surroundings made from the
// scene file, with no external asset. Entries of the scene's `set` with a `type` are set pieces
// built round a water surface's footprint (`"surface": NAME`): a `basin` (walls and a floor
// round a rectangle or disc footprint, a closed solid) and a `terrain` (a height field whose
// channel, banks and hills follow the footprint: a strip's river bed, a lake's sloping shore).
// Each rises above the surface's rest level before its footprint ends (render/water_edge.h:
// the water body continues at its rest level beyond the footprint until the set closes it).
// `author` writes them once as set.obj + set.mtl + one texture PNG a piece (write_set_obj), the
// renderer reads that OBJ; entries with a `model` are OBJ files (author/scene_set.h).
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace wc {

struct Scene;

// A texture image, linear RGB, rows from the top (the OBJ's v = 1).
struct SetTexture {
  int width = 0, height = 0;
  std::vector<Vec3f> texels;
};

// One piece: an indexed triangle mesh (counter-clockwise seen from outside), per-vertex
// normals and texture coordinates, and its material (Lambertian colour from the texture,
// an optional GGX specular lobe).
struct SetPieceMesh {
  std::string name;                     // "basin1", "terrain2": the OBJ's object
  std::vector<Vec3f> position, normal;  // world units
  std::vector<Vec2f> uv;                // into `texture`
  std::vector<std::array<int, 3>> triangles;
  bool closed = false;      // claimed watertight (a basin)
  SetTexture texture;       // the procedural colour (map_Kd)
  Vec3f specular{0, 0, 0};  // Ks (black: Lambertian)
  float roughness = 0.8f;
};

// The scene's set pieces, in `set` order (entries with a `model` skipped). Throws wc::Error
// "<scene>: set[i].<key>: <what>" for a bad entry.
std::vector<SetPieceMesh> make_set_pieces(const Scene& scene);
// Whether the scene's `set` has a set piece (an entry with a `type`).
bool has_set_pieces(const Scene& scene);

// Writes set.obj, set.mtl and set_<name>.png into `dir` (each atomically).
void write_set_obj(const std::vector<SetPieceMesh>& pieces, const std::filesystem::path& dir);

}  // namespace wc
