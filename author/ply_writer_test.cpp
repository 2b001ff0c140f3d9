// The surface PLY (../shared/docs/interfaces.md): the header is parsed here by hand and the
// binary body decoded independently of the writer's own reader; the reader round-trips.
#include "author/ply_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

using test_support::TempDir;

namespace fs = std::filesystem;

Mesh small_mesh() {
  Mesh m;
  m.resize_vertices(4);
  for (int i = 0; i < 4; ++i) {
    m.position[i] = {float(i), float(i % 2), 0.5f * i};
    m.normal[i] = {0, 0, 1};
    m.st[i] = {float(i % 2), float(i / 2)};
    m.velocity[i] = {0.1f * i, -0.2f * i, 0.0f};
    m.foam[i] = 0.25f * i;
  }
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(Ply, HeaderAndBinaryBodyAreExactlyTheFixedFormat) {
  TempDir d("ply_test");
  const Mesh m = small_mesh();
  const fs::path file = d.path / "surface.0001.ply";
  write_surface_ply(file, m);
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> header;
  std::string line;
  while (std::getline(in, line)) {
    header.push_back(line);
    if (line == "end_header") break;
  }
  std::vector<std::string> want = {"ply", "format binary_little_endian 1.0"};
  std::vector<std::string> got;
  for (const std::string& h : header)
    if (h.rfind("comment", 0) != 0) got.push_back(h);
  want.push_back("element vertex 4");
  for (const char* p : {"x", "y", "z", "nx", "ny", "nz", "s", "t", "vx", "vy", "vz", "foam"})
    want.push_back(std::string("property float ") + p);
  want.push_back("element face 2");
  want.push_back("property list uchar int vertex_indices");
  want.push_back("end_header");
  EXPECT_EQ(got, want);
  // Body: 4 × 12 little-endian floats, then 2 × (uchar 3, 3 int32).
  std::vector<unsigned char> body((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(body.size(), 4u * 48 + 2u * 13);
  auto f32 = [&](std::size_t off) {
    std::uint32_t b =
        body[off] | body[off + 1] << 8 | body[off + 2] << 16 | std::uint32_t(body[off + 3]) << 24;
    float f;
    std::memcpy(&f, &b, 4);
    return f;
  };
  for (int i = 0; i < 4; ++i) {
    const std::size_t o = std::size_t(i) * 48;
    EXPECT_EQ(f32(o + 0), m.position[i].x);
    EXPECT_EQ(f32(o + 8), m.position[i].z);
    EXPECT_EQ(f32(o + 20), m.normal[i].z);
    EXPECT_EQ(f32(o + 24), m.st[i].x);
    EXPECT_EQ(f32(o + 28), m.st[i].y);
    EXPECT_EQ(f32(o + 36), m.velocity[i].y);
    EXPECT_EQ(f32(o + 44), m.foam[i]);
  }
  const std::size_t f0 = 4 * 48;
  EXPECT_EQ(body[f0], 3);
  EXPECT_EQ(body[f0 + 13], 3);
  std::int32_t idx;
  std::memcpy(&idx, &body[f0 + 13 + 1 + 8], 4);  // second face, third index
  EXPECT_EQ(idx, 3);
}

TEST(Ply, ReaderRoundTripsAndRejectsOtherFiles) {
  TempDir d("ply_test");
  const Mesh m = small_mesh();
  write_surface_ply(d.path / "a.ply", m);
  const Mesh r = read_surface_ply(d.path / "a.ply");
  ASSERT_EQ(r.vertex_count(), 4u);
  EXPECT_EQ(r.triangles, m.triangles);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(r.position[i].y, m.position[i].y);
    EXPECT_EQ(r.velocity[i].x, m.velocity[i].x);
    EXPECT_EQ(r.foam[i], m.foam[i]);
  }
  std::ofstream(d.path / "ascii.ply") << "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n";
  EXPECT_THROW(read_surface_ply(d.path / "ascii.ply"), Error);
  EXPECT_THROW(read_surface_ply(d.path / "none.ply"), Error);
}

TEST(Ply, FailedWriteLeavesNothing) {
  TempDir d("ply_test");
  Mesh m = small_mesh();
  m.triangles.push_back({0, 1, 7});  // index out of range
  EXPECT_THROW(write_surface_ply(d.path / "bad.ply", m), Error);
  EXPECT_TRUE(fs::is_empty(d.path));
  EXPECT_THROW(write_surface_ply(d.path / "no" / "such" / "x.ply", small_mesh()), Error);
}

}  // namespace
}  // namespace wc
