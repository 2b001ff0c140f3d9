// OBJ/MTL through tinyobjloader (see obj_model.h).
#include "core/obj_model.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "core/obj_text_check.h"

namespace wc {

namespace {

std::string first_line(const std::string& s) {
  std::string line;
  std::istringstream in(s);
  while (std::getline(in, line))
    if (!line.empty()) return line;
  return "cannot be parsed";
}

Vec3f vertex(const std::vector<tinyobj::real_t>& a, int i, std::size_t n3, const std::string& name,
             const char* what) {
  if (i < 0 || std::size_t(i) * 3 + 2 >= n3)
    throw Error(name + ": " + what + " index " + std::to_string(i + 1) + " out of range");
  const Vec3f v{a[3 * i], a[3 * i + 1], a[3 * i + 2]};
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw Error(name + ": " + what + " " + std::to_string(i + 1) + " is not finite");
  return v;
}

ObjModel convert(const tinyobj::ObjReader& reader, const std::string& name) {
  const tinyobj::attrib_t& at = reader.GetAttrib();
  ObjModel m;
  for (const tinyobj::material_t& mt : reader.GetMaterials()) {
    ObjMaterial o;
    o.name = mt.name;
    auto unit = [](float c) { return std::isfinite(c) ? std::clamp(c, 0.f, 1.f) : 0.f; };
    o.kd = {unit(mt.diffuse[0]), unit(mt.diffuse[1]), unit(mt.diffuse[2])};
    o.ks = {unit(mt.specular[0]), unit(mt.specular[1]), unit(mt.specular[2])};
    const float ns = std::isfinite(mt.shininess) ? std::max(0.f, float(mt.shininess)) : 0.f;
    o.roughness = std::clamp(std::sqrt(2.f / (ns + 2.f)), 0.02f, 1.f);
    o.map_kd = mt.diffuse_texname;
    m.materials.push_back(std::move(o));
  }
  const int nmat = int(m.materials.size());
  for (const tinyobj::shape_t& sh : reader.GetShapes()) {
    const auto& idx = sh.mesh.indices;
    const auto& fv = sh.mesh.num_face_vertices;
    std::size_t k = 0;
    for (std::size_t f = 0; f < fv.size(); ++f) {
      const int n = fv[f];
      if (k + n > idx.size()) throw Error(name + ": a face runs past the index list");
      if (n == 3) {
        Vec3f p[3], nn[3];
        Vec2f t[3];
        bool have_n = true;
        for (int c = 0; c < 3; ++c) {
          const tinyobj::index_t& ix = idx[k + c];
          p[c] = vertex(at.vertices, ix.vertex_index, at.vertices.size(), name, "vertex");
          if (ix.normal_index >= 0)
            nn[c] =
                normalize(vertex(at.normals, ix.normal_index, at.normals.size(), name, "normal"));
          else
            have_n = false;
          if (ix.texcoord_index >= 0) {
            const std::size_t j = std::size_t(ix.texcoord_index) * 2;
            if (j + 1 >= at.texcoords.size())
              throw Error(name + ": texture coordinate index " +
                          std::to_string(ix.texcoord_index + 1) + " out of range");
            t[c] = {at.texcoords[j], at.texcoords[j + 1]};
            if (!std::isfinite(t[c].x) || !std::isfinite(t[c].y)) t[c] = {};
          }
        }
        const Vec3f fn = cross(p[1] - p[0], p[2] - p[0]);
        if (length(fn) > 0 && std::isfinite(length(fn))) {  // degenerate triangles are dropped
          for (int c = 0; c < 3; ++c) {
            m.position.push_back(p[c]);
            m.normal.push_back(have_n ? nn[c] : normalize(fn));
            m.uv.push_back(t[c]);
          }
          const int mi = f < sh.mesh.material_ids.size() ? sh.mesh.material_ids[f] : -1;
          m.material.push_back(mi >= 0 && mi < nmat ? mi : -1);
        }
      }
      k += std::size_t(n);
    }
  }
  if (m.triangles() == 0) throw Error(name + ": no triangles");
  return m;
}

tinyobj::ObjReaderConfig config() {
  tinyobj::ObjReaderConfig c;
  c.triangulate = true;
  c.vertex_color = false;
  return c;
}

}  // namespace

ObjModel parse_obj_model(const std::string& obj_text, const std::string& mtl_text,
                         const std::string& name) {
  check_obj_text(obj_text, name);
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(obj_text, mtl_text, config()))
    throw Error(name + ": " + first_line(reader.Error()));
  return convert(reader, name);
}

ObjModel read_obj_model(const std::filesystem::path& file) {
  // A regular file under 1 GiB (not a device or a pipe), its text checked (obj_text_check.h),
  // and every mtllib it names read here: a missing or unreadable one, or one with no
  // material, is refused (docs/reliability.md "OBJ models").
  const std::string text = read_input_file(file, std::uint64_t(1) << 30, "an OBJ file");
  check_obj_text(text, file.string());
  std::string mtl;
  for (const std::string& lib : obj_mtllibs(text)) {
    const std::filesystem::path p = file.parent_path() / lib;
    std::string one;
    try {
      one = read_input_file(p, 64u << 20, "an MTL file");
      check_mtl_text(one, p.string());
    } catch (const Error& e) {
      throw Error(file.string() + ": mtllib " + e.what());
    }
    mtl += one + "\n";
  }
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, mtl, config()))
    throw Error(file.string() + ": " + first_line(reader.Error()));
  return convert(reader, file.string());
}

}  // namespace wc
