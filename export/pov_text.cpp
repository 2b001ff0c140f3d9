// POV-Ray text (see pov_text.h).
#include "export/pov_text.h"

#include <charconv>
#include <cstring>

#include "core/parallel.h"

namespace wc {

namespace {

// Appends to a growing char buffer without reallocation checks in the inner loop.
struct Buf {
  std::string s;
  std::size_t n = 0;
  void reserve(std::size_t k) { s.resize(k); }
  char* p() { return s.data() + n; }
  char* end() { return s.data() + s.size(); }
  void put(char c) { s[n++] = c; }
  void put(const char* t) {
    const std::size_t k = std::strlen(t);
    std::memcpy(p(), t, k);
    n += k;
  }
  void num(float v) { n = std::size_t(std::to_chars(p(), end(), v).ptr - s.data()); }
  void num(int v) { n = std::size_t(std::to_chars(p(), end(), v).ptr - s.data()); }
};

constexpr int kBlock = 1 << 15;

// Formats items [0, count) with `one` (at most max_chars each) in parallel blocks and writes
// them in order, separated by ",\n".
template <typename One>
bool write_blocks(std::FILE* f, std::size_t count, std::size_t max_chars, const One& one) {
  const int blocks = int((count + kBlock - 1) / kBlock);
  bool ok = true;
  // A bounded number of blocks in memory at once.
  constexpr int kBatch = 16;
  std::vector<Buf> bufs(kBatch);
  for (int b0 = 0; ok && b0 < blocks; b0 += kBatch) {
    const int b1 = std::min(blocks, b0 + kBatch);
    parallel_for(
        b0, b1,
        [&](int x0, int x1) {
          for (int b = x0; b < x1; ++b) {
            Buf& buf = bufs[std::size_t(b - b0)];
            buf.n = 0;
            const std::size_t i0 = std::size_t(b) * kBlock,
                              i1 = std::min(count, i0 + std::size_t(kBlock));
            buf.reserve((i1 - i0) * (max_chars + 2));
            for (std::size_t i = i0; i < i1; ++i) {
              one(buf, i);
              if (i + 1 < count) buf.put(",\n");
            }
          }
        },
        1);
    for (int b = b0; ok && b < b1; ++b) {
      const Buf& buf = bufs[std::size_t(b - b0)];
      ok = std::fwrite(buf.s.data(), 1, buf.n, f) == buf.n;
    }
  }
  return ok;
}

void vec_swapped(Buf& b, const Vec3f& v) {
  b.put('<');
  b.num(v.x);
  b.put(',');
  b.num(v.z);
  b.put(',');
  b.num(v.y);
  b.put('>');
}

}  // namespace

std::string pov_num(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string pov_vec(const Vec3d& v) {
  // Appended piece by piece (GCC 12 -Wrestrict false positive on "<" + std::string&&).
  std::string s = "<";
  s += pov_num(v.x);
  s += ", ";
  s += pov_num(v.z);
  s += ", ";
  s += pov_num(v.y);
  s += ">";
  return s;
}

bool write_pov_mesh2(std::FILE* f, const char* name, const std::vector<Vec3f>& position,
                     const std::vector<Vec3f>& normal, const std::vector<Vec2f>& st,
                     const std::vector<std::array<int, 3>>& tri, const char* extra) {
  const std::size_t nv = position.size();
  bool ok = std::fprintf(f, "#declare %s = mesh2 {\n vertex_vectors { %zu,\n", name, nv) > 0;
  ok = ok && write_blocks(f, nv, 48, [&](Buf& b, std::size_t i) { vec_swapped(b, position[i]); });
  if (normal.size() == nv) {
    ok = ok && std::fprintf(f, "\n }\n normal_vectors { %zu,\n", nv) > 0;
    ok = ok && write_blocks(f, nv, 48, [&](Buf& b, std::size_t i) { vec_swapped(b, normal[i]); });
  }
  if (st.size() == nv) {
    ok = ok && std::fprintf(f, "\n }\n uv_vectors { %zu,\n", nv) > 0;
    ok = ok && write_blocks(f, nv, 32, [&](Buf& b, std::size_t i) {
           b.put('<');
           b.num(st[i].x);
           b.put(',');
           b.num(st[i].y);
           b.put('>');
         });
  }
  ok = ok && std::fprintf(f, "\n }\n face_indices { %zu,\n", tri.size()) > 0;
  // The swap of y and z mirrors the mesh, so the winding is reversed to keep the normals'
  // side (POV-Ray's mesh2 is two-sided; this keeps inside/outside consistent).
  ok = ok && write_blocks(f, tri.size(), 40, [&](Buf& b, std::size_t i) {
         b.put('<');
         b.num(tri[i][0]);
         b.put(',');
         b.num(tri[i][2]);
         b.put(',');
         b.num(tri[i][1]);
         b.put('>');
       });
  ok = ok && std::fprintf(f, "\n }\n%s}\n", extra) > 0;
  return ok;
}

}  // namespace wc
