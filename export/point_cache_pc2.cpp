// PC2 point cache (point_cache_pc2.h). The layout is that of Blender's reader
// (source/blender/modifiers/intern/MOD_meshcache_pc2.c: struct PC2Head, then the samples).
#include "export/point_cache_pc2.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wc {

namespace {

static_assert(std::endian::native == std::endian::little, "PC2 files are little endian");

struct Pc2Header {
  char magic[12];
  std::int32_t version;
  std::int32_t points;
  float start;
  float sampling;
  std::int32_t samples;
};
static_assert(sizeof(Pc2Header) == 32);

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void write_pc2_from_frames(const std::filesystem::path& target,
                           const std::vector<std::filesystem::path>& frames, int points,
                           float start_frame) {
  Pc2Header h{};
  std::memcpy(h.magic, "POINTCACHE2", 12);  // with its terminating zero
  h.version = 1;
  h.points = points;
  h.start = start_frame;
  h.sampling = 1.0f;
  h.samples = static_cast<std::int32_t>(frames.size());
  AtomicFile out(target);
  {
    File f(std::fopen(out.temp().c_str(), "wb"));
    if (!f || std::fwrite(&h, sizeof h, 1, f.get()) != 1)
      throw Error(target.string() + ": cannot write");
    std::vector<char> buf(std::size_t(points) * 12);
    for (const auto& p : frames) {
      File in(std::fopen(p.c_str(), "rb"));
      if (!in || std::fread(buf.data(), 1, buf.size(), in.get()) != buf.size())
        throw Error(p.string() + ": cannot read " + std::to_string(points) + " positions");
      if (std::fwrite(buf.data(), 1, buf.size(), f.get()) != buf.size())
        throw Error(target.string() + ": cannot write");
    }
    if (std::fflush(f.get()) != 0) throw Error(target.string() + ": cannot write");
  }
  out.commit();
}

}  // namespace wc
