// For the author tests: one shaped frame subdivided into the mesh `author` writes (a
// SurfaceSubdivider made for the base, prepared and evaluated once).
#pragma once
#include "author/shape.h"
#include "author/subdivide.h"
#include "core/mesh.h"

namespace wc::test {

inline Mesh subdivided(const BaseGrid& base, const ShapedGrid& g, int level) {
  SurfaceSubdivider sub(base, level);
  Mesh m;
  sub.prepare(m);
  sub.evaluate(g, m);
  return m;
}

}  // namespace wc::test
