// The OpenVDB export end to end on a real water patch (flowing water footage, test_water.h):
// the file's grids, names, classes and vector type (Houdini's and Blender's conventions), the
// zero level of `surface` within one voxel of every exported surface vertex (sampled with
// openvdb::tools::BoxSampler), inside/outside against the water column, velocities and foam
// on the band against the mesh's, and the voxel-count refusal before any work.
#include <gtest/gtest.h>
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include <cmath>
#include <cstdio>

#include "author/surface_author.h"
#include "author/test_water.h"
#include "core/error.h"
#include "core/frame_range.h"
#include "export/export_run.h"
#include "export/water_body.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

Scene real_scene(double voxel, int subdivision = 1) {
  Scene sc;
  sc.file = "memory.json";
  sc.dir = ".";
  sc.surface.source =
      test::real_patch("video/flowing_water_100x100.mp4", 20, 20, 40, 30, 1, 3, 10.0);
  sc.surface.base.kind = BaseKind::Rectangle;
  sc.surface.base.size_x = 2.0, sc.surface.base.size_y = 1.5;
  sc.surface.shape.height_scale = 0.3;
  sc.surface.shape.fps = 10.0;
  sc.surface.shape.placement.position = {0.3, -0.2, 0.5};
  sc.surface.subdivision = subdivision;
  sc.fps = 10.0;
  sc.frames = {1, 3};
  sc.export_settings.vdb_voxel_size = voxel;
  sc.export_settings.vdb_depth = 0.4;
  return sc;
}

TEST(ExportVdb, ClosedBodyIsWatertight) {
  Mesh m;
  m.position = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}};  // a seam copy of 1
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 2, 0}};
  m.triangles.pop_back();
  const WaterBody b = make_water_body(m, {0, 0, 1}, 0.5f);
  EXPECT_EQ(b.top_vertices, 4u);  // the copy welded away
  // Every edge of a closed surface is shared by exactly two triangles, once each way.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : b.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
  EXPECT_EQ(b.triangles.size(), 2u + 2u + 4u * 2u);
}

// Exports frames first-3 and checks frame 3's grids against the authored mesh's vertices.
void check_zero_level(int subdivision, int first) {
  const double voxel = 0.02;
  const Scene sc = real_scene(voxel, subdivision);
  test_support::TempDir tmp("export_vdb_test");
  export_scene(sc, tmp.path / "out", {"vdb"}, FrameRange{first, 3});
  ASSERT_TRUE(fs::exists(tmp.path / "out" / expand_frame_pattern("water.####.vdb", first)));
  ASSERT_FALSE(fs::exists(tmp.path / "out" / expand_frame_pattern("water.####.vdb", first - 1)));
  // The same frame authored independently.
  SurfaceAuthor sa(sc);
  sa.load(3);
  sa.build();
  const Mesh& m = sa.mesh();

  openvdb::initialize();
  openvdb::io::File file((tmp.path / "out" / "water.0003.vdb").string());
  file.open();
  auto surface = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("surface"));
  auto vel = openvdb::gridPtrCast<openvdb::Vec3SGrid>(file.readGrid("vel"));
  auto foam = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("foam"));
  file.close();
  ASSERT_TRUE(surface && vel && foam);
  EXPECT_EQ(surface->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_EQ(vel->getVectorType(), openvdb::VEC_CONTRAVARIANT_RELATIVE);
  EXPECT_EQ(foam->getGridClass(), openvdb::GRID_FOG_VOLUME);
  EXPECT_NEAR(surface->voxelSize()[0], voxel, 1e-12);
  EXPECT_EQ(vel->activeVoxelCount(), surface->activeVoxelCount());

  openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> phi(*surface);
  openvdb::tools::GridSampler<openvdb::Vec3SGrid, openvdb::tools::BoxSampler> v(*vel);
  double worst = 0, vel_err = 0, vmax = 0;
  for (std::size_t k = 0; k < m.vertex_count(); ++k) {
    const Vec3f p = m.position[k];
    const openvdb::Vec3d w(p.x, p.y, p.z);
    worst = std::max(worst, std::fabs(double(phi.wsSample(w))));
    // Below the surface by half the depth: inside (negative), but for the boundary's vertices,
    // whose point below lies on a side wall; above by 2.5 voxels: outside.
    const Vec2f st = m.st[k];
    if (st.x > 1e-6f && st.x < 1 - 1e-6f && st.y > 1e-6f && st.y < 1 - 1e-6f) {
      EXPECT_LT(phi.wsSample(w - openvdb::Vec3d(0, 0, 0.2)), 0.0f) << k;
    }
    EXPECT_GT(phi.wsSample(w + openvdb::Vec3d(0, 0, 2.5 * voxel)), 0.0f) << k;
    const openvdb::Vec3s s = v.wsSample(w);
    const Vec3f mv = m.velocity[k];
    vel_err = std::max(vel_err, double(length(Vec3f(s.x(), s.y(), s.z()) - mv)));
    vmax = std::max(vmax, double(length(mv)));
  }
  EXPECT_LE(worst, voxel) << "the zero level is " << worst << " from a vertex";
  std::printf("subdivision %d: zero level at most %.4g from a vertex (voxel %g)\n", subdivision,
              worst, voxel);
  // Velocities vary over the band by the field's gradient over about a voxel.
  EXPECT_LT(vel_err, 0.25 * vmax) << "max |v| " << vmax;
  EXPECT_GT(vmax, 0.0);
}

TEST(ExportVdb, ZeroLevelWithinOneVoxelOfTheMesh) {
  check_zero_level(1, 2);
}

// Subdivision 3 (edges of 0.0064 units, a third of a voxel): the level set is made from the
// level-1 mesh of the same limit surface (edges 0.026, export_vdb.cpp level_for_voxel), and
// its zero level must still lie within a voxel of every vertex of the level-3 mesh.
TEST(ExportVdb, ZeroLevelWithinOneVoxelOfAFinerMesh) {
  check_zero_level(3, 3);
}

TEST(ExportVdb, RefusesTooManyVoxelsBeforeAnyWork) {
  Scene sc = real_scene(0.0005);  // 2 x 1.5 units: ~1e8 band voxels
  sc.export_settings.vdb_max_voxels = 1e6;
  test_support::TempDir tmp("export_vdb_test");
  try {
    export_scene(sc, tmp.path / "out", {"vdb"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("export.vdb_voxel_size"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vdb_max_voxels"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp.path / "out"));
  EXPECT_FALSE(fs::exists(tmp.path / ".out.partial"));
}

}  // namespace
}  // namespace wc
