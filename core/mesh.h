// The authored water surface of one frame (docs/authoring.md): a triangle mesh whose vertices
// carry position, normal, surface coordinates (s,t), velocity and foam opacity. World units,
// z up; velocity in world units per second. Written by `author`, read by render and export.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "core/vecmath.h"

namespace wc {

struct Mesh {
  std::vector<Vec3f> position;                // world units
  std::vector<Vec3f> normal;                  // unit length
  std::vector<Vec2f> st;                      // surface coordinates in [0,1] (docs/authoring.md)
  std::vector<Vec3f> velocity;                // world units per second
  std::vector<float> foam;                    // opacity 0..1
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from the normal side

  std::size_t vertex_count() const { return position.size(); }
  void resize_vertices(std::size_t n);
};

// Throws Error (naming `what`) when the arrays differ in length, an index is out of range or a
// value is not finite.
void check_mesh(const Mesh& m, const char* what);

}  // namespace wc
