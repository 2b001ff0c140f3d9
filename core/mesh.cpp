#include "core/mesh.h"

#include <string>

#include "core/error.h"

namespace wc {

void Mesh::resize_vertices(std::size_t n) {
  position.resize(n);
  normal.resize(n);
  st.resize(n);
  velocity.resize(n);
  foam.resize(n);
}

namespace {
bool finite3(const Vec3f& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

void check_mesh(const Mesh& m, const char* what) {
  const std::size_t n = m.position.size();
  if (m.normal.size() != n || m.st.size() != n || m.velocity.size() != n || m.foam.size() != n)
    throw Error(std::string(what) + ": vertex attribute arrays differ in length");
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite3(m.position[i]) || !finite3(m.normal[i]) || !finite3(m.velocity[i]) ||
        !std::isfinite(m.st[i].x) || !std::isfinite(m.st[i].y) || !std::isfinite(m.foam[i]))
      throw Error(std::string(what) + ": vertex " + std::to_string(i) + " is not finite");
  }
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (int k : m.triangles[f])
      if (k < 0 || std::size_t(k) >= n)
        throw Error(std::string(what) + ": triangle " + std::to_string(f) + " has vertex index " +
                    std::to_string(k) + " out of range");
}

}  // namespace wc
