// The compact surface form (author/compact_frames.h): what is written is read back bit for
// bit and equals the PLY form's mesh; the files have the documented sizes (header 40 bytes +
// 16 a channel, then the arrays); damaged files are refused naming the file.
#include "author/compact_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>

#include "author/ply_writer.h"
#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

using test_support::TempDir;
namespace fs = std::filesystem;

// A W x H grid of vertices with two triangles a cell and values that differ everywhere.
Mesh grid_mesh(int W, int H, float phase) {
  Mesh m;
  m.resize_vertices(std::size_t(W) * H);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const std::size_t k = std::size_t(j) * W + i;
      const float z = 0.1f * std::sin(0.7f * i + 0.3f * j + phase);
      m.position[k] = {float(i), float(j), z};
      m.normal[k] = normalize(Vec3f{-0.07f * std::cos(0.7f * i + phase), -0.03f, 1.0f});
      m.st[k] = {float(i) / (W - 1), float(j) / (H - 1)};
      m.velocity[k] = {0.5f + z, -0.25f * z, 3 * z};
      m.foam[k] = 0.5f + 0.5f * std::sin(1.3f * i - phase);
    }
  for (int j = 0; j + 1 < H; ++j)
    for (int i = 0; i + 1 < W; ++i) {
      const int a = j * W + i;
      m.triangles.push_back({a, a + 1, a + W + 1});
      m.triangles.push_back({a, a + W + 1, a + W});
    }
  return m;
}

bool same_bits(const void* a, const void* b, std::size_t n) {
  return std::memcmp(a, b, n) == 0;
}
void expect_same(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  const std::size_t n = a.vertex_count();
  EXPECT_TRUE(same_bits(a.position.data(), b.position.data(), n * 12));
  EXPECT_TRUE(same_bits(a.normal.data(), b.normal.data(), n * 12));
  EXPECT_TRUE(same_bits(a.st.data(), b.st.data(), n * 8));
  EXPECT_TRUE(same_bits(a.velocity.data(), b.velocity.data(), n * 12));
  EXPECT_TRUE(same_bits(a.foam.data(), b.foam.data(), n * 4));
  EXPECT_TRUE(same_bits(a.triangles.data(), b.triangles.data(), a.triangles.size() * 12));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CompactFrames, RoundTripsBitForBitAndMatchesThePlyForm) {
  TempDir d("wc_compact");
  const Mesh m1 = grid_mesh(13, 9, 0.0f), m2 = grid_mesh(13, 9, 1.0f);
  const SurfaceFileWriter compact(d.path, SurfaceFormat::Compact, m1);
  compact.write(1, m1);
  compact.write(2, m2);
  ASSERT_TRUE(fs::exists(d.path / "surface.topology.bin"));
  ASSERT_TRUE(fs::exists(d.path / "surface.0002.bin"));
  const AuthoredSurfaceReader reader(d.path);
  EXPECT_EQ(reader.format(), SurfaceFormat::Compact);
  Mesh out;
  reader.read(1, out);
  expect_same(out, m1);
  reader.read(2, out);
  expect_same(out, m2);
  // The PLY form of the same mesh reads back as the same mesh.
  TempDir p("wc_compact");
  const SurfaceFileWriter ply(p.path, SurfaceFormat::Ply, m1);
  ply.write(2, m2);
  const AuthoredSurfaceReader ply_reader(p.path);
  EXPECT_EQ(ply_reader.format(), SurfaceFormat::Ply);
  Mesh from_ply;
  ply_reader.read(2, from_ply);
  expect_same(from_ply, out);
}

TEST(CompactFrames, FilesHaveTheDocumentedSizes) {
  TempDir d("wc_compact");
  const Mesh m = grid_mesh(21, 11, 0.5f);
  const std::size_t n = m.vertex_count(), f = m.triangles.size();
  const SurfaceFileWriter w(d.path, SurfaceFormat::Compact, m);
  w.write(7, m);
  // docs/formats.md: 40-byte header, 16 bytes a channel; st (2 floats) and triangles (3 int32)
  // once; position, normal, velocity (3 floats each) and foam (1) a frame.
  EXPECT_EQ(fs::file_size(d.path / "surface.topology.bin"), 40 + 16 * 1 + n * 8 + f * 12);
  EXPECT_EQ(fs::file_size(d.path / "surface.0007.bin"), 40 + 16 * 4 + n * 40);
  write_surface_ply(d.path / "surface.0007.ply", m);
  EXPECT_LT(double(fs::file_size(d.path / "surface.0007.bin")),
            0.6 * double(fs::file_size(d.path / "surface.0007.ply")));
  std::ifstream in(d.path / "surface.0007.bin", std::ios::binary);
  char magic[4];
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "WCCM");
}

void truncate_to(const fs::path& p, std::uintmax_t size) {
  fs::resize_file(p, size);
}

TEST(CompactFrames, DamagedFilesAreRefusedNamingTheFile) {
  TempDir d("wc_compact");
  const Mesh m = grid_mesh(6, 5, 0.0f);
  const SurfaceFileWriter w(d.path, SurfaceFormat::Compact, m);
  w.write(1, m);
  w.write(2, m);
  w.write(3, m);
  const fs::path f1 = d.path / "surface.0001.bin", f2 = d.path / "surface.0002.bin";
  truncate_to(f1, fs::file_size(f1) - 4);
  const AuthoredSurfaceReader r(d.path);
  Mesh out;
  EXPECT_EQ(error_of([&] { r.read(1, out); }), f1.string() + ": truncated (channel foam)");
  {
    std::fstream io(f2, std::ios::in | std::ios::out | std::ios::binary);
    io.write("XXXX", 4);
  }
  EXPECT_EQ(error_of([&] { r.read(2, out); }),
            f2.string() + ": not a watercast compact surface (bad magic)");
  EXPECT_EQ(error_of([&] { r.read(4, out); }),
            (d.path / "surface.0004.bin").string() + ": cannot read");
  // A frame of another topology (another grid) is refused.
  TempDir o("wc_compact");
  const Mesh other = grid_mesh(7, 5, 0.0f);
  const SurfaceFileWriter wo(o.path, SurfaceFormat::Compact, other);
  wo.write(1, other);
  fs::copy_file(o.path / "surface.0001.bin", d.path / "surface.0005.bin");
  EXPECT_EQ(error_of([&] { r.read(5, out); }),
            (d.path / "surface.0005.bin").string() +
                ": written for another topology (35 vertices, the topology has 30)");
  // A non-finite value is refused.
  Mesh bad = m;
  bad.position[3].z = std::nanf("");
  w.write(6, bad);
  EXPECT_NE(error_of([&] { r.read(6, out); }).find("surface.0006.bin"), std::string::npos);
  // A damaged topology: its id no longer matches.
  const fs::path topo = d.path / "surface.topology.bin";
  {
    std::fstream io(topo, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(40 + 16 + 4);
    const float x = 0.123f;
    io.write(reinterpret_cast<const char*>(&x), 4);
  }
  EXPECT_EQ(error_of([&] { AuthoredSurfaceReader again(d.path); }),
            topo.string() + ": corrupt (its id does not match)");
  EXPECT_THROW(parse_surface_format("obj", "--format"), UsageError);
}

}  // namespace
}  // namespace wc
