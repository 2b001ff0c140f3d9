// OpenVDB grids of the water body (see vdb_water.h).
#include "export/vdb_module/vdb_water.h"

#include <openvdb/math/Proximity.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tree/LeafManager.h>

#include <mutex>

namespace wc {

namespace {

// The water body read in index space, without copying its points.
struct BodyAdapter {
  const WaterBody& body;
  double inv_voxel;
  std::size_t polygonCount() const { return body.triangles.size(); }
  std::size_t pointCount() const { return body.position.size(); }
  std::size_t vertexCount(std::size_t) const { return 3; }
  void getIndexSpacePoint(std::size_t n, std::size_t v, openvdb::Vec3d& pos) const {
    const Vec3f& p = body.position[std::size_t(body.triangles[n][int(v)])];
    pos = openvdb::Vec3d(p.x * inv_voxel, p.y * inv_voxel, p.z * inv_voxel);
  }
};

openvdb::Vec3d vd(const Vec3f& p) {
  return {p.x, p.y, p.z};
}

}  // namespace

openvdb::GridPtrVec make_water_grids(const WaterBody& body, const Mesh& m, double voxel) {
  static std::once_flag init;
  std::call_once(init, [] { openvdb::initialize(); });
  const auto xform = openvdb::math::Transform::createLinearTransform(voxel);
  openvdb::Int32Grid index;
  const BodyAdapter adapter{body, 1.0 / voxel};
  openvdb::FloatGrid::Ptr surface =
      openvdb::tools::meshToVolume<openvdb::FloatGrid>(adapter, *xform, 3.0f, 3.0f, 0, &index);
  surface->setTransform(xform);
  surface->setName("surface");
  surface->setGridClass(openvdb::GRID_LEVEL_SET);

  auto vel = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
  vel->setTree(std::make_shared<openvdb::Vec3STree>(surface->tree(), openvdb::Vec3s(0.0f),
                                                    openvdb::TopologyCopy()));
  auto foam = openvdb::FloatGrid::create(0.0f);
  foam->setTree(
      std::make_shared<openvdb::FloatTree>(surface->tree(), 0.0f, openvdb::TopologyCopy()));
  const auto fill = [&](auto& leaf, std::size_t) {
    openvdb::Int32Grid::ConstAccessor ia = index.getConstAccessor();
    openvdb::FloatTree::LeafNodeType* fl = foam->tree().probeLeaf(leaf.origin());
    for (auto it = leaf.beginValueOn(); it; ++it) {
      const openvdb::Coord c = it.getCoord();
      const int poly = ia.getValue(c);
      if (poly < 0 || std::size_t(poly) >= body.triangles.size()) continue;
      const auto& t = body.triangles[std::size_t(poly)];
      const openvdb::Vec3d p = xform->indexToWorld(c);
      openvdb::Vec3d uvw;
      openvdb::math::closestPointOnTriangleToPoint(vd(body.position[std::size_t(t[0])]),
                                                   vd(body.position[std::size_t(t[1])]),
                                                   vd(body.position[std::size_t(t[2])]), p, uvw);
      Vec3f v{0, 0, 0};
      float f = 0;
      for (int k = 0; k < 3; ++k) {
        const std::size_t src = std::size_t(body.source[std::size_t(t[k])]);
        v += m.velocity[src] * float(uvw[k]);
        f += m.foam[src] * float(uvw[k]);
      }
      it.setValue(openvdb::Vec3s(v.x, v.y, v.z));
      if (fl && std::size_t(poly) < body.top_triangles) fl->setValueOnly(c, f);
    }
  };
  openvdb::tree::LeafManager<openvdb::Vec3STree> leaves(vel->tree());
  leaves.foreach (fill);
  vel->setTransform(xform);
  vel->setName("vel");
  vel->setGridClass(openvdb::GRID_UNKNOWN);
  vel->setVectorType(openvdb::VEC_CONTRAVARIANT_RELATIVE);
  foam->setTransform(xform);
  foam->setName("foam");
  foam->setGridClass(openvdb::GRID_FOG_VOLUME);
  return {surface, vel, foam};
}

}  // namespace wc
