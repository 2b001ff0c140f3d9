// Binary little-endian PLY of the authored surface (see ply_writer.h).
#include "author/ply_writer.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

constexpr const char* kProps[12] = {"x", "y", "z",  "nx", "ny", "nz",
                                    "s", "t", "vx", "vy", "vz", "foam"};

std::string header(std::size_t nv, std::size_t nf) {
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\ncomment watercast authored water surface\n"
    << "element vertex " << nv << "\n";
  for (const char* p : kProps) h << "property float " << p << "\n";
  h << "element face " << nf << "\nproperty list uchar int vertex_indices\nend_header\n";
  return h.str();
}

template <typename T>
void put_le(unsigned char* dst, T value) {
  static_assert(sizeof(T) == 4);
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
  std::memcpy(dst, &bits, 4);
}

template <typename T>
T get_le(const unsigned char* src) {
  std::uint32_t bits;
  std::memcpy(&bits, src, 4);
  if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
  T value;
  std::memcpy(&value, &bits, 4);
  return value;
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

}  // namespace

void write_surface_ply(const std::filesystem::path& path, const Mesh& m) {
  const std::size_t nv = m.vertex_count(), nf = m.triangles.size();
  if (m.normal.size() != nv || m.st.size() != nv || m.velocity.size() != nv || m.foam.size() != nv)
    throw Error(path.string() + ": mesh attribute arrays differ in length");
  AtomicFile out(path);
  {
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(out.temp().c_str(), "wb"));
    if (!f) throw Error(path.string() + ": cannot write");
    const std::string h = header(nv, nf);
    bool ok = std::fwrite(h.data(), 1, h.size(), f.get()) == h.size();
    // Vertices and faces are packed into a buffer in blocks (in parallel) and written in
    // large pieces.
    constexpr std::size_t kBlock = 1 << 17;
    std::vector<unsigned char> buf(kBlock * 48);
    for (std::size_t b = 0; ok && b < nv; b += kBlock) {
      const std::size_t e = std::min(nv, b + kBlock);
      parallel_for(
          0, int(e - b),
          [&](int i0, int i1) {
            for (int k = i0; k < i1; ++k) {
              const std::size_t i = b + std::size_t(k);
              const float v[12] = {m.position[i].x, m.position[i].y, m.position[i].z, m.normal[i].x,
                                   m.normal[i].y,   m.normal[i].z,   m.st[i].x,       m.st[i].y,
                                   m.velocity[i].x, m.velocity[i].y, m.velocity[i].z, m.foam[i]};
              unsigned char* p = buf.data() + std::size_t(k) * 48;
              for (float x : v) put_le(p, x), p += 4;
            }
          },
          4096);
      const std::size_t bytes = (e - b) * 48;
      ok = std::fwrite(buf.data(), 1, bytes, f.get()) == bytes;
    }
    for (std::size_t b = 0; ok && b < nf; b += kBlock) {
      const std::size_t e = std::min(nf, b + kBlock);
      std::atomic<bool> in_range{true};
      parallel_for(
          0, int(e - b),
          [&](int i0, int i1) {
            for (int k = i0; k < i1; ++k) {
              const auto& tri = m.triangles[b + std::size_t(k)];
              unsigned char* p = buf.data() + std::size_t(k) * 13;
              *p++ = 3;
              for (int idx : tri) {
                if (idx < 0 || std::size_t(idx) >= nv) in_range = false;
                put_le(p, std::int32_t(idx)), p += 4;
              }
            }
          },
          4096);
      if (!in_range) throw Error(path.string() + ": a triangle has a vertex index out of range");
      const std::size_t bytes = (e - b) * 13;
      ok = std::fwrite(buf.data(), 1, bytes, f.get()) == bytes;
    }
    if (!ok || std::fflush(f.get()) != 0)
      throw Error(path.string() + ": cannot write (disk full?)");
  }
  out.commit();
}

Mesh read_surface_ply(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": no such file or cannot read");
  auto bad = [&](const std::string& what) -> Error {
    return Error(path.string() + ": not a watercast surface PLY (" + what + ")");
  };
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) {
    lines.push_back(line);
    if (line == "end_header") break;
    if (lines.size() > 64) throw bad("header too long");
  }
  if (lines.empty() || lines[0] != "ply") throw bad("no 'ply' magic");
  std::size_t nv = 0, nf = 0;
  std::vector<std::string> props;
  std::string face_prop;
  int element = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::istringstream s(lines[k]);
    std::string w;
    s >> w;
    if (w == "format") {
      std::string f, v;
      s >> f >> v;
      if (f != "binary_little_endian" || v != "1.0") throw bad("format " + f + " " + v);
    } else if (w == "element") {
      std::string name;
      std::size_t n = 0;
      s >> name >> n;
      if (name == "vertex" && element == 0)
        nv = n, element = 1;
      else if (name == "face" && element == 1)
        nf = n, element = 2;
      else
        throw bad("unexpected element " + name);
    } else if (w == "property") {
      if (element == 1) {
        std::string type, name;
        s >> type >> name;
        if (type != "float") throw bad("vertex property " + name + " is " + type);
        props.push_back(name);
      } else if (element == 2) {
        face_prop = lines[k];
      }
    }
  }
  if (lines.back() != "end_header") throw bad("no end_header");
  if (props.size() != 12) throw bad("expected 12 vertex properties");
  for (int k = 0; k < 12; ++k)
    if (props[k] != kProps[k])
      throw bad("vertex property " + std::to_string(k) + " is " + props[k]);
  if (face_prop != "property list uchar int vertex_indices") throw bad("face property");
  Mesh m;
  m.resize_vertices(nv);
  m.triangles.resize(nf);
  std::vector<unsigned char> buf(nv * 48);
  if (!in.read(reinterpret_cast<char*>(buf.data()), std::streamsize(buf.size())))
    throw bad("truncated vertex data");
  for (std::size_t i = 0; i < nv; ++i) {
    const unsigned char* p = buf.data() + i * 48;
    float v[12];
    for (int k = 0; k < 12; ++k) v[k] = get_le<float>(p + 4 * k);
    m.position[i] = {v[0], v[1], v[2]};
    m.normal[i] = {v[3], v[4], v[5]};
    m.st[i] = {v[6], v[7]};
    m.velocity[i] = {v[8], v[9], v[10]};
    m.foam[i] = v[11];
  }
  buf.resize(nf * 13);
  if (!in.read(reinterpret_cast<char*>(buf.data()), std::streamsize(buf.size())))
    throw bad("truncated face data");
  for (std::size_t i = 0; i < nf; ++i) {
    const unsigned char* p = buf.data() + i * 13;
    if (p[0] != 3) throw bad("face " + std::to_string(i) + " is not a triangle");
    for (int k = 0; k < 3; ++k) {
      const std::int32_t idx = get_le<std::int32_t>(p + 1 + 4 * k);
      if (idx < 0 || std::size_t(idx) >= nv) throw bad("face index out of range");
      m.triangles[i][k] = idx;
    }
  }
  return m;
}

}  // namespace wc
