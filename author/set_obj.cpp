// The set pieces as OBJ (see set_pieces.h): set.obj (one `o` a piece, `usemtl` its material,
// v / vt / vn and f a/a/a, 1-based), set.mtl (Kd 1 1 1 times map_Kd set_<name>.png; Ks and Ns
// where the piece is specular, Ns from the roughness as render's OBJ reader reads it back:
// roughness = sqrt(2 / (Ns + 2))), and each texture as an 8-bit sRGB PNG. Each file atomic.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>

#include "author/set_pieces.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io_png.h"
#include "core/text_file.h"

namespace wc {

namespace {

std::uint8_t srgb8(float linear) {
  const float c = std::fmin(1.f, std::fmax(0.f, linear));
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
  return std::uint8_t(std::lround(s * 255));
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

void write_set_obj(const std::vector<SetPieceMesh>& pieces, const fs::path& dir) {
  std::string obj = "# watercast set pieces (docs/scenes.md \"Set pieces\")\nmtllib set.mtl\n";
  std::string mtl = "# watercast set pieces\n";
  std::size_t base = 1;
  for (const SetPieceMesh& m : pieces) {
    const std::string png = "set_" + m.name + ".png";
    mtl += "newmtl " + m.name + "\nKd 1 1 1\n";
    if (m.specular.x > 0 || m.specular.y > 0 || m.specular.z > 0) {
      const double r = m.roughness;
      mtl += "Ks " + num(m.specular.x) + " " + num(m.specular.y) + " " + num(m.specular.z) +
             "\nNs " + num(2 / (r * r) - 2) + "\n";
    }
    mtl += "map_Kd " + png + "\n\n";
    obj += "o " + m.name + "\nusemtl " + m.name + "\n";
    for (const Vec3f& p : m.position)
      obj += "v " + num(p.x) + " " + num(p.y) + " " + num(p.z) + "\n";
    for (const Vec2f& t : m.uv) obj += "vt " + num(t.x) + " " + num(t.y) + "\n";
    for (const Vec3f& n : m.normal)
      obj += "vn " + num(n.x) + " " + num(n.y) + " " + num(n.z) + "\n";
    for (const auto& t : m.triangles) {
      obj += "f";
      for (int k : t) {
        const std::string i = std::to_string(base + std::size_t(k));
        obj += " " + i + "/" + i + "/" + i;
      }
      obj += "\n";
    }
    base += m.position.size();
    const SetTexture& tx = m.texture;
    std::vector<std::uint8_t> px(std::size_t(tx.width) * tx.height * 3);
    for (std::size_t i = 0; i < tx.texels.size(); ++i) {
      px[3 * i] = srgb8(tx.texels[i].x), px[3 * i + 1] = srgb8(tx.texels[i].y);
      px[3 * i + 2] = srgb8(tx.texels[i].z);
    }
    AtomicFile f(dir / png);
    write_png_file(f.temp(), tx.width, tx.height, 3, 8, px.data(), {}, dir / png);
    f.commit();
  }
  write_text_file(dir / "set.mtl", mtl);
  write_text_file(dir / "set.obj", obj);
}

}  // namespace wc
