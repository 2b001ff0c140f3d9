// The compact per-frame form of an authored surface (docs/formats.md "Compact surface"): the
// unchanging topology (triangles and s,t) written once, `surface.topology.bin`, and per frame
// only what moves, `surface.####.bin` (positions, normals, velocities, foam), little-endian
// float32 arrays after a small header (magic, version, kind, channel list, vertex count and
// the topology's id). `watercast author --format compact` writes it; render --from reads it
// (AuthoredSurfaceReader, which reads the PLY form as well). An optional flag beside those
// ../shared/docs/interfaces.md fixes; the PLY form stays the default.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/mesh.h"

namespace wc {

enum class SurfaceFormat { Ply, Compact };

// "ply" or "compact"; throws UsageError naming `what` otherwise.
SurfaceFormat parse_surface_format(const std::string& text, const std::string& what);
const char* surface_format_name(SurfaceFormat f);

// A surface's files in an authored folder; stem "surface" (or "surface.NAME").
std::string surface_frame_file(SurfaceFormat f, int t, const std::string& stem = "surface");
std::string surface_frame_pattern(SurfaceFormat f, const std::string& stem = "surface");
std::string topology_file(const std::string& stem = "surface");

// The topology's id: FNV-1a (64-bit) of its triangle indices and s,t as written.
std::uint64_t topology_id(const Mesh& m);

// Writes m's triangles and s,t (atomically) and returns their id.
std::uint64_t write_compact_topology(const std::filesystem::path& path, const Mesh& m);
// Writes m's positions, normals, velocities and foam (atomically), tagged with the id.
void write_compact_frame(const std::filesystem::path& path, const Mesh& m, std::uint64_t topo);

// The topology's triangles and s,t (the other arrays empty), and its id.
Mesh read_compact_topology(const std::filesystem::path& path, std::uint64_t* id = nullptr);
// One frame onto a topology read before: out gets topo's triangles and s,t and the frame's
// moving channels. Throws Error naming the file on a bad magic, version, size, a topology of
// another id, a missing channel or a non-finite value.
void read_compact_frame(const std::filesystem::path& path, const Mesh& topo, std::uint64_t id,
                        Mesh& out);

// Writes one surface's frames in the chosen form (the compact topology at construction, from
// a mesh prepared for the surface: its triangles and s,t).
class SurfaceFileWriter {
 public:
  SurfaceFileWriter(std::filesystem::path dir, SurfaceFormat f, const Mesh& prepared,
                    std::string stem = "surface");
  void write(int t, const Mesh& m) const;

 private:
  std::filesystem::path dir_;
  SurfaceFormat format_;
  std::string stem_;
  std::uint64_t id_ = 0;
};

// Reads one surface's frames from an authored folder, compact when its topology file is
// there, PLY otherwise.
class AuthoredSurfaceReader {
 public:
  explicit AuthoredSurfaceReader(std::filesystem::path dir, std::string stem = "surface");
  SurfaceFormat format() const { return format_; }
  void read(int t, Mesh& out) const;

 private:
  std::filesystem::path dir_;
  std::string stem_;
  SurfaceFormat format_ = SurfaceFormat::Ply;
  Mesh topo_;
  std::uint64_t id_ = 0;
};

}  // namespace wc
