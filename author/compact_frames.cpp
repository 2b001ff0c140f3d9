// The compact per-frame surface form (see compact_frames.h, docs/formats.md).
#include "author/compact_frames.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "author/ply_writer.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/frame_range.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[4] = {'W', 'C', 'C', 'M'};
constexpr std::uint32_t kVersion = 1, kTopology = 1, kFrame = 2;
constexpr std::size_t kHeader = 40, kChannel = 16, kName = 12;
static_assert(sizeof(Vec3f) == 12 && sizeof(Vec2f) == 8 && sizeof(std::array<int, 3>) == 12);

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

struct Channel {
  std::string name;
  std::uint32_t components = 0;
};

template <typename T>
void put(std::vector<unsigned char>& b, std::size_t at, T v) {
  if constexpr (std::endian::native == std::endian::big) {
    unsigned char tmp[sizeof(T)];
    std::memcpy(tmp, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T); ++i) b[at + i] = tmp[sizeof(T) - 1 - i];
  } else {
    std::memcpy(b.data() + at, &v, sizeof(T));
  }
}
template <typename T>
T get(const unsigned char* p) {
  T v;
  if constexpr (std::endian::native == std::endian::big) {
    unsigned char tmp[sizeof(T)];
    for (std::size_t i = 0; i < sizeof(T); ++i) tmp[i] = p[sizeof(T) - 1 - i];
    std::memcpy(&v, tmp, sizeof(T));
  } else {
    std::memcpy(&v, p, sizeof(T));
  }
  return v;
}

std::vector<unsigned char> header(std::uint32_t kind, const std::vector<Channel>& ch,
                                  std::uint64_t n, std::uint64_t f, std::uint64_t id) {
  std::vector<unsigned char> b(kHeader + kChannel * ch.size(), 0);
  std::memcpy(b.data(), kMagic, 4);
  put(b, 4, kVersion), put(b, 8, kind), put(b, 12, std::uint32_t(ch.size()));
  put(b, 16, n), put(b, 24, f), put(b, 32, id);
  for (std::size_t c = 0; c < ch.size(); ++c) {
    std::memcpy(b.data() + kHeader + kChannel * c, ch[c].name.data(), ch[c].name.size());
    put(b, kHeader + kChannel * c + kName, ch[c].components);
  }
  return b;
}

// 4-byte words, little-endian on disk (copied as they are on a little-endian host).
bool write_words(std::FILE* f, const void* data, std::size_t words) {
  if constexpr (std::endian::native == std::endian::little) {
    return std::fwrite(data, 4, words, f) == words;
  } else {
    const auto* p = static_cast<const std::uint32_t*>(data);
    std::vector<std::uint32_t> buf;
    for (std::size_t b = 0; b < words; b += 1 << 16) {
      const std::size_t e = std::min(words, b + (1 << 16));
      buf.assign(p + b, p + e);
      for (auto& w : buf) w = __builtin_bswap32(w);
      if (std::fwrite(buf.data(), 4, buf.size(), f) != buf.size()) return false;
    }
    return true;
  }
}
bool read_words(std::FILE* f, void* data, std::size_t words) {
  if (std::fread(data, 4, words, f) != words) return false;
  if constexpr (std::endian::native == std::endian::big) {
    auto* p = static_cast<std::uint32_t*>(data);
    for (std::size_t i = 0; i < words; ++i) p[i] = __builtin_bswap32(p[i]);
  }
  return true;
}

struct Array {
  const void* data;
  std::size_t words;
};

void write_file(const fs::path& path, std::uint32_t kind, const std::vector<Channel>& ch,
                const std::vector<Array>& arrays, std::uint64_t n, std::uint64_t f,
                std::uint64_t id) {
  AtomicFile out(path);
  {
    File file(std::fopen(out.temp().c_str(), "wb"));
    if (!file) throw Error(path.string() + ": cannot write");
    const std::vector<unsigned char> h = header(kind, ch, n, f, id);
    bool ok = std::fwrite(h.data(), 1, h.size(), file.get()) == h.size();
    for (const Array& a : arrays) ok = ok && write_words(file.get(), a.data, a.words);
    if (!ok || std::fflush(file.get()) != 0)
      throw Error(path.string() + ": cannot write (disk full?)");
  }
  out.commit();
}

struct Parsed {
  std::uint32_t kind = 0;
  std::uint64_t n = 0, f = 0, id = 0;
  std::vector<Channel> channels;
};

Parsed read_header(std::FILE* file, const fs::path& path) {
  unsigned char h[kHeader];
  if (std::fread(h, 1, kHeader, file) != kHeader) throw Error(path.string() + ": truncated header");
  if (std::memcmp(h, kMagic, 4) != 0)
    throw Error(path.string() + ": not a watercast compact surface (bad magic)");
  if (get<std::uint32_t>(h + 4) != kVersion)
    throw Error(path.string() + ": version " + std::to_string(get<std::uint32_t>(h + 4)) +
                ", expected 1");
  Parsed p;
  p.kind = get<std::uint32_t>(h + 8);
  const std::uint32_t nc = get<std::uint32_t>(h + 12);
  p.n = get<std::uint64_t>(h + 16), p.f = get<std::uint64_t>(h + 24);
  p.id = get<std::uint64_t>(h + 32);
  if (nc > 64 || p.n > (std::uint64_t(1) << 31) || p.f > (std::uint64_t(1) << 32))
    throw Error(path.string() + ": implausible header (channels, vertex or triangle count)");
  for (std::uint32_t c = 0; c < nc; ++c) {
    unsigned char e[kChannel];
    if (std::fread(e, 1, kChannel, file) != kChannel)
      throw Error(path.string() + ": truncated channel list");
    Channel ch;
    ch.name.assign(reinterpret_cast<const char*>(e),
                   strnlen(reinterpret_cast<const char*>(e), kName));
    ch.components = get<std::uint32_t>(e + kName);
    if (ch.components < 1 || ch.components > 4)
      throw Error(path.string() + ": channel " + ch.name + " has " + std::to_string(ch.components) +
                  " components");
    p.channels.push_back(ch);
  }
  return p;
}

// Reads the header's channels into the arrays named (components must match); a channel not
// named is skipped; one named but absent is an error.
struct Target {
  const char* name;
  std::uint32_t components;
  void* data;
};
void read_channels(std::FILE* file, const fs::path& path, const Parsed& p,
                   const std::vector<Target>& targets) {
  std::vector<bool> seen(targets.size(), false);
  std::vector<float> skip;
  for (const Channel& ch : p.channels) {
    const std::size_t words = std::size_t(p.n) * ch.components;
    std::size_t k = 0;
    while (k < targets.size() && ch.name != targets[k].name) ++k;
    if (k == targets.size()) {
      skip.resize(words);
      if (!read_words(file, skip.data(), words))
        throw Error(path.string() + ": truncated (channel " + ch.name + ")");
      continue;
    }
    if (ch.components != targets[k].components)
      throw Error(path.string() + ": channel " + ch.name + " has " + std::to_string(ch.components) +
                  " components, expected " + std::to_string(targets[k].components));
    if (!read_words(file, targets[k].data, words))
      throw Error(path.string() + ": truncated (channel " + ch.name + ")");
    seen[k] = true;
  }
  for (std::size_t k = 0; k < targets.size(); ++k)
    if (!seen[k]) throw Error(path.string() + ": no channel " + targets[k].name);
}

File open_for_reading(const fs::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(path.string() + ": cannot read");
  return file;
}

void expect_end(std::FILE* file, const fs::path& path) {
  if (std::fgetc(file) != EOF) throw Error(path.string() + ": trailing bytes after the arrays");
}

}  // namespace

SurfaceFormat parse_surface_format(const std::string& text, const std::string& what) {
  if (text == "ply") return SurfaceFormat::Ply;
  if (text == "compact") return SurfaceFormat::Compact;
  throw UsageError(what + ": '" + text + "' is not a surface format (ply, compact)");
}

const char* surface_format_name(SurfaceFormat f) {
  return f == SurfaceFormat::Compact ? "compact" : "ply";
}

std::string surface_frame_pattern(SurfaceFormat f, const std::string& stem) {
  return stem + (f == SurfaceFormat::Compact ? ".####.bin" : ".####.ply");
}
std::string surface_frame_file(SurfaceFormat f, int t, const std::string& stem) {
  return expand_frame_pattern(surface_frame_pattern(f, stem), t);
}
std::string topology_file(const std::string& stem) {
  return stem + ".topology.bin";
}

std::uint64_t topology_id(const Mesh& m) {
  std::uint64_t h = 14695981039346656037ull;
  const auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  mix(m.triangles.data(), m.triangles.size() * sizeof(m.triangles[0]));
  mix(m.st.data(), m.st.size() * sizeof(Vec2f));
  return h;
}

std::uint64_t write_compact_topology(const fs::path& path, const Mesh& m) {
  const std::size_t nv = m.st.size();
  for (const auto& tri : m.triangles)
    for (int i : tri)
      if (i < 0 || std::size_t(i) >= nv)
        throw Error(path.string() + ": a triangle has a vertex index out of range");
  const std::uint64_t id = topology_id(m);
  write_file(path, kTopology, {{"st", 2}},
             {{m.st.data(), nv * 2}, {m.triangles.data(), m.triangles.size() * 3}}, nv,
             m.triangles.size(), id);
  return id;
}

void write_compact_frame(const fs::path& path, const Mesh& m, std::uint64_t topo) {
  const std::size_t nv = m.vertex_count();
  if (m.normal.size() != nv || m.velocity.size() != nv || m.foam.size() != nv)
    throw Error(path.string() + ": mesh attribute arrays differ in length");
  write_file(path, kFrame, {{"position", 3}, {"normal", 3}, {"velocity", 3}, {"foam", 1}},
             {{m.position.data(), nv * 3},
              {m.normal.data(), nv * 3},
              {m.velocity.data(), nv * 3},
              {m.foam.data(), nv}},
             nv, 0, topo);
}

Mesh read_compact_topology(const fs::path& path, std::uint64_t* id) {
  File file = open_for_reading(path);
  const Parsed p = read_header(file.get(), path);
  if (p.kind != kTopology) throw Error(path.string() + ": not a topology file");
  Mesh m;
  m.st.resize(p.n);
  read_channels(file.get(), path, p, {{"st", 2, m.st.data()}});
  m.triangles.resize(p.f);
  if (!read_words(file.get(), m.triangles.data(), std::size_t(p.f) * 3))
    throw Error(path.string() + ": truncated (triangles)");
  expect_end(file.get(), path);
  for (const auto& tri : m.triangles)
    for (int i : tri)
      if (i < 0 || std::uint64_t(i) >= p.n)
        throw Error(path.string() + ": a triangle has a vertex index out of range");
  for (const Vec2f& st : m.st)
    if (!std::isfinite(st.x) || !std::isfinite(st.y))
      throw Error(path.string() + ": a non-finite s,t");
  if (topology_id(m) != p.id) throw Error(path.string() + ": corrupt (its id does not match)");
  if (id) *id = p.id;
  return m;
}

void read_compact_frame(const fs::path& path, const Mesh& topo, std::uint64_t id, Mesh& out) {
  File file = open_for_reading(path);
  const Parsed p = read_header(file.get(), path);
  if (p.kind != kFrame) throw Error(path.string() + ": not a frame file");
  if (p.id != id || p.n != topo.st.size())
    throw Error(path.string() + ": written for another topology (" + std::to_string(p.n) +
                " vertices, the topology has " + std::to_string(topo.st.size()) + ")");
  out.resize_vertices(std::size_t(p.n));
  read_channels(file.get(), path, p,
                {{"position", 3, out.position.data()},
                 {"normal", 3, out.normal.data()},
                 {"velocity", 3, out.velocity.data()},
                 {"foam", 1, out.foam.data()}});
  expect_end(file.get(), path);
  out.st = topo.st;
  out.triangles = topo.triangles;
  check_mesh(out, path.c_str());
}

SurfaceFileWriter::SurfaceFileWriter(fs::path dir, SurfaceFormat f, const Mesh& prepared,
                                     std::string stem)
    : dir_(std::move(dir)), format_(f), stem_(std::move(stem)) {
  if (format_ == SurfaceFormat::Compact)
    id_ = write_compact_topology(dir_ / topology_file(stem_), prepared);
}

void SurfaceFileWriter::write(int t, const Mesh& m) const {
  const fs::path p = dir_ / surface_frame_file(format_, t, stem_);
  if (format_ == SurfaceFormat::Ply)
    write_surface_ply(p, m);
  else
    write_compact_frame(p, m, id_);
}

AuthoredSurfaceReader::AuthoredSurfaceReader(fs::path dir, std::string stem)
    : dir_(std::move(dir)), stem_(std::move(stem)) {
  std::error_code ec;
  const fs::path topo = dir_ / topology_file(stem_);
  if (!fs::is_regular_file(topo, ec)) return;
  format_ = SurfaceFormat::Compact;
  topo_ = read_compact_topology(topo, &id_);
}

void AuthoredSurfaceReader::read(int t, Mesh& out) const {
  const fs::path p = dir_ / surface_frame_file(format_, t, stem_);
  if (format_ == SurfaceFormat::Ply)
    out = read_surface_ply(p);
  else
    read_compact_frame(p, topo_, id_, out);
}

}  // namespace wc
