// core/obj_model.cpp: OBJ/MTL through tinyobjloader, triangulation, materials, errors.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/obj_model.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

TEST(ObjModel, QuadIsTwoTrianglesWithFaceNormals) {
  const ObjModel m = parse_obj_model("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "", "q");
  ASSERT_EQ(m.triangles(), 2u);
  ASSERT_EQ(m.position.size(), 6u);
  for (const Vec3f& n : m.normal) EXPECT_NEAR(n.z, 1.f, 1e-6);
  EXPECT_EQ(m.material[0], -1);
}

TEST(ObjModel, NormalsUvsAndMaterials) {
  test_support::TempDir tmp("obj");
  tmp.write("m.mtl", "newmtl red\nKd 0.8 0.1 0.1\nKs 0.5 0.5 0.5\nNs 98\n");
  const auto f = tmp.write("a.obj",
                           "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0.5 0.25\n"
                           "usemtl red\nf 1/1/1 2/1/1 3/1/1\n");
  const ObjModel m = read_obj_model(f);
  ASSERT_EQ(m.triangles(), 1u);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.material[0], 0);
  EXPECT_FLOAT_EQ(m.materials[0].kd.x, 0.8f);
  EXPECT_FLOAT_EQ(m.materials[0].ks.y, 0.5f);
  EXPECT_NEAR(m.materials[0].roughness, std::sqrt(2.f / 100.f), 1e-6);
  EXPECT_FLOAT_EQ(m.uv[1].x, 0.5f);
  EXPECT_FLOAT_EQ(m.uv[1].y, 0.25f);
}

TEST(ObjModel, TheBundledModelsRead) {
  const ObjModel duck =
      read_obj_model(std::string(WATERCAST_SOURCE_DIR) + "/scenes/models/duck.obj");
  EXPECT_GT(duck.triangles(), 50u);
  const ObjModel reed =
      read_obj_model(std::string(WATERCAST_SOURCE_DIR) + "/scenes/models/reed.obj");
  EXPECT_GT(reed.triangles(), 4u);
  // Their MTL colours (scenes/models/*.mtl): a yellow body and an orange beak on the beak's
  // triangles (at the head's front, x > 0.115); a green stalk and a brown head.
  ASSERT_EQ(duck.materials.size(), 2u);
  ASSERT_EQ(reed.materials.size(), 2u);
  std::size_t beak = 0;
  for (std::size_t t = 0; t < duck.triangles(); ++t) {
    const ObjMaterial& m = duck.materials[std::size_t(duck.material[t])];
    const float x =
        (duck.position[3 * t].x + duck.position[3 * t + 1].x + duck.position[3 * t + 2].x) / 3;
    if (m.name == "beak") {
      ++beak;
      EXPECT_GT(x, 0.115f) << "beak triangle " << t;
    }
    EXPECT_GT(m.kd.x, 5 * m.kd.z) << m.name << ": yellow or orange";
  }
  EXPECT_GT(beak, 20u);
  for (const ObjMaterial& m : reed.materials)
    EXPECT_TRUE(m.name == "stalk" ? m.kd.y > m.kd.x : m.kd.x > m.kd.y) << m.name;
}

TEST(ObjModel, ErrorsNameTheFile) {
  auto error = [](const std::string& text) {
    try {
      parse_obj_model(text, "", "bad.obj");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").rfind("bad.obj: ", 0), 0u);
  EXPECT_EQ(error("v 0 0 0\nv 1 0 0\n"), "bad.obj: no triangles");
  EXPECT_EQ(error("this is not an OBJ file\n"), "bad.obj: no triangles");
  EXPECT_EQ(error("").rfind("bad.obj: ", 0), 0u);
  EXPECT_THROW(read_obj_model("/nonexistent/x.obj"), Error);
}

// What tinyobjloader lets through (core/obj_text_check.h): a word for a coordinate (read as
// 0 by it), a float overflow, a relative index before the first vertex (reported by it after
// conversion: "f 1 2 -7" on three vertices as "index -3"), a missing or empty mtllib.
TEST(ObjModel, RefusesWhatTheParserReadsSilently) {
  auto error = [](const std::string& text) {
    try {
      parse_obj_model(text, "", "bad.obj");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string tri = "v 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(error("v nan 0 0\n" + tri), "bad.obj: line 1: coordinate 'nan' is not a finite number");
  EXPECT_EQ(error("v 0 0 -inf\n" + tri),
            "bad.obj: line 1: coordinate '-inf' is not a finite number");
  EXPECT_EQ(error("v 0 0 1e39\n" + tri),
            "bad.obj: line 1: coordinate '1e39' is not a finite number");
  EXPECT_EQ(error("v 0 0\n" + tri), "bad.obj: line 1: 'v' needs 3 coordinate(s)");
  EXPECT_EQ(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n"),
            "bad.obj: line 4: vertex index -7 out of range (3 vertex(s) before it)");
  EXPECT_EQ(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/-1 2 3\n"),
            "bad.obj: line 4: texture coordinate index -1 out of range (0 texture coordinate(s) "
            "before it)");
  EXPECT_EQ(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
            "bad.obj: line 4: vertex index 0 (OBJ indices start at 1)");
  // Valid relative indices, a colour after the position and an exponent still read.
  EXPECT_EQ(parse_obj_model("v 0 0 0 1 0 0\nv 2.5e1 0 0\nv 0 1 0\nf -3 -2 -1\n", "", "ok.obj")
                .triangles(),
            1u);

  test_support::TempDir tmp("wc_obj");
  const auto path = tmp.write("m.obj", "mtllib none.mtl\n" + std::string("v 0 0 0\n") + tri);
  try {
    read_obj_model(path);
    FAIL() << "a missing mtllib was taken";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": mtllib " + (tmp.path / "none.mtl").string() + ": no such file");
  }
  tmp.write("junk.mtl", "\x01\x02 garbage\n");
  const auto junk = tmp.write("j.obj", "mtllib junk.mtl\n" + std::string("v 0 0 0\n") + tri);
  EXPECT_THROW(read_obj_model(junk), Error);
}

}  // namespace
}  // namespace wc
