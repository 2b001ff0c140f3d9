#include "core/flo_io.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wc {

namespace {
constexpr float kTag = 202021.25f;
}

FlowField read_flo(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(path.string() + ": no such file");
  std::ifstream in(path, std::ios::binary);
  float tag = 0;
  std::int32_t w = 0, h = 0;
  in.read(reinterpret_cast<char*>(&tag), 4);
  in.read(reinterpret_cast<char*>(&w), 4);
  in.read(reinterpret_cast<char*>(&h), 4);
  if (!in || tag != kTag) throw Error(path.string() + ": not a Middlebury .flo file");
  if (w <= 0 || h <= 0 || (long long)w * h > (1ll << 28))
    throw Error(path.string() + ": bad .flo size");
  const auto expected = std::uintmax_t(12) + std::uintmax_t(w) * h * 8;
  if (std::filesystem::file_size(path, ec) < expected)
    throw Error(path.string() + ": truncated .flo file");
  FlowField f{Field(w, h), Field(w, h)};
  std::vector<float> row(std::size_t(w) * 2);
  for (int y = 0; y < h; ++y) {
    in.read(reinterpret_cast<char*>(row.data()), std::streamsize(row.size() * 4));
    for (int x = 0; x < w; ++x) {
      f.u(x, y) = row[2 * x];
      f.v(x, y) = row[2 * x + 1];
    }
  }
  if (!in) throw Error(path.string() + ": truncated .flo file");
  return f;
}

void write_flo(const std::filesystem::path& path, const FlowField& flow) {
  if (!flow.u.same_size(flow.v) || flow.u.empty())
    throw Error(path.string() + ": flow components differ in size");
  AtomicFile out(path);
  {
    std::ofstream o(out.temp(), std::ios::binary);
    const std::int32_t w = flow.u.width(), h = flow.u.height();
    o.write(reinterpret_cast<const char*>(&kTag), 4);
    o.write(reinterpret_cast<const char*>(&w), 4);
    o.write(reinterpret_cast<const char*>(&h), 4);
    std::vector<float> row(std::size_t(w) * 2);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        row[2 * x] = flow.u(x, y);
        row[2 * x + 1] = flow.v(x, y);
      }
      o.write(reinterpret_cast<const char*>(row.data()), std::streamsize(row.size() * 4));
    }
    if (!o) throw Error(path.string() + ": cannot write");
  }
  out.commit();
}

}  // namespace wc
