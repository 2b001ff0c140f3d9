// OBJ models (the `set` and the advected objects) read with tinyobjloader (Debian
// libtinyobjloader-dev), with their MTL materials: Kd, map_Kd (the file named; the renderer
// loads it, render/geometry.cpp), Ks and Ns (a GGX lobe of roughness sqrt(2 / (Ns + 2)) when Ks
// is not black). Triangulated and de-indexed: three corners a triangle. Plain data: the
// renderer and the exporters read models through it.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace wc {

struct ObjMaterial {
  std::string name;
  Vec3f kd{0.8f, 0.8f, 0.8f};  // linear RGB
  Vec3f ks;                    // black: Lambertian
  float roughness = 0.5f;
  std::string map_kd;  // as written in the MTL (relative to the OBJ file's folder)
};

struct ObjModel {
  std::vector<Vec3f> position;  // 3 a triangle
  std::vector<Vec3f> normal;    // 3 a triangle (the face normal where the file gives none)
  std::vector<Vec2f> uv;        // 3 a triangle ({0, 0} where the file gives none)
  std::vector<int> material;    // a triangle: index in materials, -1 for the default
  std::vector<ObjMaterial> materials;
  std::size_t triangles() const { return material.size(); }
};

// Reads an OBJ file and its MTL files (beside it); map_Kd is only named. Throws
// wc::Error "<file>: <what>" when it cannot be parsed, has no triangle, an index out of range
// or a coordinate that is not finite.
ObjModel read_obj_model(const std::filesystem::path& file);
// The same from text (the fuzz target; no MTL, no textures). `name` names it in errors.
ObjModel parse_obj_model(const std::string& obj_text, const std::string& mtl_text,
                         const std::string& name);

}  // namespace wc
