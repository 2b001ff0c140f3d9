// `--to pov` (docs/export.md "POV-Ray"): a POV-Ray 3.7 scene.
//   scene.pov            camera, lights, sky, ground, the water's material, objects; it
//                        includes the frame's files by frame_number
//   scene.ini            Input_File_Name, Initial_Frame/Final_Frame, Width/Height,
//                        Output_File_Name, Display=off (headless: `povray scene.ini`)
//   water.####.inc       the frame's surface: `#declare Water = mesh2 {...}` (vertex_vectors,
//                        normal_vectors, uv_vectors (s,t), face_indices), or with
//                        export.pov_surface "height_field" `#declare Water = height_field
//                        { png "water.####.png" smooth ... }` placed by a matrix
//   water.####.png       height_field only: 16-bit grey heights of the subdivided grid
//   pigment.####.png     RGBA: the water's pigment, foam colour (sRGB), alpha = the opacity
//                        of foam and the 1 - 1/n the water does not transmit, uv-mapped
//   objects.####.inc     per-frame transforms of the scene's objects (when there are any)
//   (a scene with several surfaces: water.NAME.####.inc and pigment.NAME.####.png for each,
//   every surface an object of scene.pov)
//   object.NAME.inc      each object's OBJ model as mesh2s (one a material), converted once
//   set.K.inc            each set item's model likewise; the set pieces from the run's set.obj
//                        (their MTL images uv-mapped: set_NAME.png)
// Axes: POV-Ray is left-handed with y up; a world point <x, y, z> (ours: right-handed, z up) is
// written <x, z, y>. The camera's vertical fov becomes POV-Ray's horizontal `angle` through
// the image's aspect ratio. Radiometry as watercast's renderer (docs/rendering.md): every
// opaque surface a Lambertian (finish diffuse 1, ambient 0: POV-Ray's diffuse term is
// colour x light x cos, so a light of colour E / pi gives albedo E cos / pi, the sun term's
// 1/pi), a point light of intensity I with fade_distance 1e-3, fade_power 2 (2 d0^2 / (d0^2 +
// d^2), i.e. I / d^2 beyond a millimetre); the sky or HDRI as the sky_sphere and, through
// radiosity, as light (POV-Ray's radiosity gathers the sky_sphere: a diffuse surface gets
// albedo x the mean cosine-weighted radiance). Water: an interior with the scene's IOR,
// Fresnel reflection (reflection { 0, 1 fresnel on } conserve_energy), and per-channel
// Beer-Lambert absorption as a media in the closed body under the surface (the mesh2's
// inside_vector y: every point below the surface inside its footprint is inside; water_media);
// it transmits 1/n (the foam image's alpha, write_foam) so that the bed seen through it,
// lit through it, gets watercast's (1 - F) / n^2 (POV-Ray's refraction does not scale radiance, and
// its shadow rays pass the water unbent, attenuated by the transmit and the media, as watercast's
// with caustics off). The foam image's alpha is its opacity (one texture: POV-Ray cannot layer over
// a uv-mapped one). Sun: a parallel light 1000 units away along -direction, an area light (5x5,
// circular, orient) of the sun's apparent diameter when its angle is not 0. What POV-Ray cannot
// express is listed in docs/export.md. Scene keys: export.pov_surface ("mesh2" | "height_field": a
// rectangle base rotated about z only).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "author/render_settings.h"
#include "author/scene_set.h"
#include "author/surface_files.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/obj_model.h"
#include "core/text_file.h"
#include "export/exporter.h"
#include "export/png_out.h"
#include "export/pov_text.h"
#include "export/render_conventions.h"

namespace wc {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

// A Lambertian finish (watercast's opaque surfaces): POV-Ray's diffuse term with nothing else.
constexpr const char* kLambert = "ambient 0 emission 0 diffuse 1";

// POV-Ray's image type keyword for a file (exr, hdr, png, jpeg, tiff).
std::string image_type(const fs::path& f) {
  std::string e = f.extension().string();
  for (char& ch : e) ch = char(std::tolower((unsigned char)ch));
  if (e == ".exr") return "exr";
  if (e == ".hdr") return "hdr";
  if (e == ".jpg" || e == ".jpeg") return "jpeg";
  if (e == ".tif" || e == ".tiff") return "tiff";
  return "png";
}

std::string rgb(const Vec3d& c) {
  return "rgb <" + pov_num(c.x) + ", " + pov_num(c.y) + ", " + pov_num(c.z) + ">";
}

// A POV-Ray `matrix <...>` for world = t + M (local), both in our axes: POV-Ray's rows are
// the images of its x, y, z axes, with y and z swapped on both sides.
std::string pov_matrix(const double M[3][3], const Vec3d& t) {
  const int s[3] = {0, 2, 1};  // POV axis -> our axis
  std::string out = "matrix <";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out += pov_num(M[s[c]][s[r]]) + ", ";
  return out + pov_num(t.x) + ", " + pov_num(t.z) + ", " + pov_num(t.y) + ">";
}

class PovExporter : public Exporter {
 public:
  std::string name() const override { return "pov"; }
  void check(const ExportContext& ctx) const override {
    const Scene& sc = ctx.scene;
    if (sc.export_settings.pov_surface != "height_field") return;
    const SurfaceSettings& surface = sc.surface_at(ctx.surface);
    const Vec3d r = surface.shape.placement.rotation_deg;
    if (surface.base.kind != BaseKind::Rectangle || r.x != 0 || r.y != 0)
      throw Error(sc.file.string() +
                  ": export.pov_surface: \"height_field\" needs a rectangle base rotated about z "
                  "only (use \"mesh2\")");
  }
  void configure(const ExportContext& ctx) override {
    hf_ = ctx.scene.export_settings.pov_surface == "height_field";
    deep_ = deep_emission(ctx.scene, ctx.scene.set.is_null() || ctx.scene.set.empty());
    // The exporter of the first surface writes the scene-wide files (objects, scene.pov).
    first_ = ctx.surface == 0;
    objects_ = first_ && !ctx.scene.objects.empty();
    for (const char* p : {"water.####.inc", "pigment.####.png", "water.####.png"})
      pattern_[p] = surface_file_pattern(ctx.scene, ctx.surface, p);
    const int k = 1 << ctx.sub.level();
    hf_w_ = k * (ctx.base.width - 1) + 1, hf_h_ = k * (ctx.base.height - 1) + 1;
  }
  void begin(const ExportContext& ctx) override {
    if (!first_) return;
    for (std::size_t i = 0; i < ctx.scene.objects.size(); ++i) {
      const ObjectSpec& o = ctx.scene.objects[i];
      write_model(ctx.dir, "object." + o.name + ".inc", "Object_" + std::to_string(i), o.model);
    }
    set_ = read_scene_set(ctx.scene);
    if (!ctx.set_obj.empty()) {  // the set pieces, as the run wrote them (the same set.obj)
      SetItem pieces;
      pieces.model = ctx.dir / ctx.set_obj;
      set_.push_back(std::move(pieces));
    }
    for (std::size_t i = 0; i < set_.size(); ++i)
      write_model(ctx.dir, "set." + std::to_string(i) + ".inc", "Set_" + std::to_string(i),
                  set_[i].model);
  }
  std::vector<std::string> frame_files(int t) const override {
    std::vector<std::string> f = {expand_frame_pattern(pattern_.at("water.####.inc"), t),
                                  expand_frame_pattern(pattern_.at("pigment.####.png"), t)};
    if (hf_) f.push_back(expand_frame_pattern(pattern_.at("water.####.png"), t));
    if (objects_) f.push_back(expand_frame_pattern("objects.####.inc", t));
    return f;
  }
  void write_frame(const ExportContext& ctx, const FrameData& f) override {
    if (hf_)
      write_height_field(ctx, f);
    else
      write_mesh(ctx, f);
    write_foam(ctx, f);
    if (objects_) write_objects(ctx, f);
  }
  void finish(const ExportContext& ctx) override {
    if (!first_) return;
    write_text_file(ctx.dir / "scene.pov", scene_text(ctx));
    write_text_file(ctx.dir / "scene.ini", ini_text(ctx));
  }
  std::string readme(const ExportContext& ctx) const override {
    return first_ ? readme_text(ctx) : std::string();
  }

 private:
  // An OBJ model as one mesh2 a material (NAME_0, NAME_1, ...: its axes converted like every
  // world vector), each part a Lambertian of its material's Kd or, with a map_Kd, of that
  // image over the model's uv (named relative to the export folder when the model is in it,
  // as the set pieces' set.obj, else by its absolute path).
  void write_model(const fs::path& dir, const std::string& file, const std::string& name,
                   const fs::path& model) {
    const ObjModel m = read_obj_model(model);
    std::map<int, std::vector<std::size_t>> groups;  // material -> its triangles
    for (std::size_t k = 0; k < m.triangles(); ++k) groups[m.material[k]].push_back(k);
    std::vector<ModelPart>& parts = parts_[name];
    AtomicFile out(dir / file);
    {
      std::unique_ptr<std::FILE, FileCloser> f(std::fopen(out.temp().c_str(), "wb"));
      bool ok = bool(f);
      for (const auto& [mat, tris] : groups) {
        ModelPart part{name + "_" + std::to_string(parts.size()), {0.8, 0.8, 0.8}, {}};
        if (mat >= 0) {
          const ObjMaterial& om = m.materials[std::size_t(mat)];
          part.color = Vec3d(om.kd);
          if (!om.map_kd.empty()) {
            const fs::path img = model.parent_path() / om.map_kd;
            part.image = model.parent_path() == dir ? om.map_kd : img.string();
          }
        }
        std::vector<Vec3f> pos, nrm;
        std::vector<Vec2f> uv;
        std::vector<std::array<int, 3>> tri;
        for (std::size_t k : tris) {
          const int b = int(pos.size());
          for (std::size_t c = 0; c < 3; ++c) {
            pos.push_back(m.position[3 * k + c]), nrm.push_back(m.normal[3 * k + c]);
            if (!part.image.empty()) uv.push_back(m.uv[3 * k + c]);
          }
          tri.push_back({b, b + 1, b + 2});
        }
        ok = ok && write_pov_mesh2(f.get(), part.decl.c_str(), pos, nrm, uv, tri);
        parts.push_back(std::move(part));
      }
      if (!ok) throw Error((dir / file).string() + ": cannot write");
    }
    out.commit();
  }

  // A model drawn: the union of its parts, each with its Lambertian texture (or `override`, a
  // set item's own colour), then `placement` (a matrix or a transform).
  std::string draw_model(const std::string& name, const std::optional<Vec3d>& override,
                         const std::string& placement) const {
    const std::vector<ModelPart>& parts = parts_.at(name);
    std::string s = parts.size() > 1 ? "union {\n" : "object {\n";
    for (const ModelPart& p : parts) {
      std::string pigment = "pigment { color " + rgb(override.value_or(p.color)) + " }";
      if (!override && !p.image.empty())
        pigment = "uv_mapping pigment { image_map { " + image_type(p.image) + " \"" + p.image +
                  "\" interpolate 2 } }";
      s += " object { " + p.decl + " texture { " + pigment + " finish { " + kLambert + " } } }\n";
    }
    return s + " " + placement + "\n}\n";
  }

  void write_mesh(const ExportContext& ctx, const FrameData& f) {
    AtomicFile out(ctx.dir / expand_frame_pattern(pattern_.at("water.####.inc"), f.t));
    {
      std::unique_ptr<std::FILE, FileCloser> file(std::fopen(out.temp().c_str(), "wb"));
      std::vector<char> buf(1 << 20);
      if (file) std::setvbuf(file.get(), buf.data(), _IOFBF, buf.size());
      if (!file ||
          !write_pov_mesh2(file.get(), "Water", f.mesh.position, f.mesh.normal, f.mesh.st,
                           f.mesh.triangles, " inside_vector y\n") ||
          (deep_ && std::fputs(deep_declaration(f.mesh).c_str(), file.get()) < 0) ||
          std::fflush(file.get()) != 0)
        throw Error(out.target().string() + ": cannot write");
    }
    out.commit();
  }

  // The subdivided rectangle's vertices form a regular grid in (s,t): pixel (round(s(w-1)),
  // round((1-t)(h-1))) holds the vertex's height, scaled to 0..65535 over [zmin, zmax].
  void write_height_field(const ExportContext& ctx, const FrameData& f) {
    const Mesh& m = f.mesh;
    float zmin = 1e30f, zmax = -1e30f;
    for (const Vec3f& p : m.position) zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
    const float range = std::max(zmax - zmin, 1e-6f);
    std::vector<std::uint16_t> px(std::size_t(hf_w_) * hf_h_, 0);
    Vec3d c00, c10, c01;  // world (x, y) at (s,t) = (0,0), (1,0), (0,1)
    for (std::size_t k = 0; k < m.vertex_count(); ++k) {
      const Vec2f st = m.st[k];
      const int i = int(std::lround(st.x * (hf_w_ - 1))),
                j = int(std::lround((1 - st.y) * (hf_h_ - 1)));
      if (i < 0 || j < 0 || i >= hf_w_ || j >= hf_h_) continue;
      px[std::size_t(j) * hf_w_ + i] =
          std::uint16_t(std::lround((m.position[k].z - zmin) / range * 65535.0f));
      const Vec3d p{m.position[k].x, m.position[k].y, 0};
      if (i == 0 && j == hf_h_ - 1) c00 = p;
      if (i == hf_w_ - 1 && j == hf_h_ - 1) c10 = p;
      if (i == 0 && j == 0) c01 = p;
    }
    const std::string png = expand_frame_pattern(pattern_.at("water.####.png"), f.t);
    write_png(ctx.dir / png, hf_w_, hf_h_, 1, 16, px.data());
    // POV-Ray's height field fills the unit square in its x-z plane with the image's columns
    // along x and its top row at z = 1, heights along y.
    const Vec3d ex = c10 - c00, ez = c01 - c00;
    // In our axes: POV-Ray's x -> ex, its z (our y) -> ez, its y (our z) -> up · range.
    const double M[3][3] = {{ex.x, ez.x, 0}, {ex.y, ez.y, 0}, {0, 0, double(range)}};
    std::ostringstream s;
    s << "#declare Water = height_field {\n png \"" << png << "\" smooth\n "
      << pov_matrix(M, {c00.x, c00.y, double(zmin)}) << "\n}\n";
    if (deep_) s << deep_declaration(m);
    write_text_file(ctx.dir / expand_frame_pattern(pattern_.at("water.####.inc"), f.t), s.str());
  }

  // The water's pigment: where the foam opacity is f the water transmits T = (1 - f) / n (the
  // PNG's alpha is 1 - T: POV-Ray's image_map transmit) and the rest shows foam_color x f / (1
  // - T), so that the opaque part is f of foam_color, and none where there is no foam.
  void write_foam(const ExportContext& ctx, const FrameData& f) {
    const Field& foam = f.foam_map;
    const Vec3d c = ctx.scene.environment.foam_color;
    const double n = ctx.scene.environment.water_ior;
    std::vector<unsigned char> px(foam.size() * 4);
    auto byte = [](double v) { return (unsigned char)std::lround(std::clamp(v, 0.0, 1.0) * 255); };
    // POV-Ray decodes a PNG's colour as sRGB (measured: byte 128 reads 0.2158), its alpha as is.
    auto srgb = [](double v) {
      v = std::clamp(v, 0.0, 1.0);
      return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    };
    for (std::size_t k = 0; k < foam.size(); ++k) {
      const double fo = std::clamp(double(foam.data()[k]), 0.0, 1.0);
      const double opaque = 1 - (1 - fo) / n;
      px[k * 4 + 0] = byte(srgb(c.x * fo / opaque));
      px[k * 4 + 1] = byte(srgb(c.y * fo / opaque));
      px[k * 4 + 2] = byte(srgb(c.z * fo / opaque));
      px[k * 4 + 3] = byte(opaque);
    }
    write_png(ctx.dir / expand_frame_pattern(pattern_.at("pigment.####.png"), f.t), foam.width(),
              foam.height(), 4, 8, px.data());
  }

  void write_objects(const ExportContext& ctx, const FrameData& f) {
    std::ostringstream s;
    for (std::size_t i = 0; i < f.poses.size(); ++i) {
      const ObjectPose& p = f.poses[i];
      const double sc = ctx.scene.objects[i].scale;
      double M[3][3];
      for (int c = 0; c < 3; ++c) {
        const Vec3d e{c == 0 ? 1.0 : 0.0, c == 1 ? 1.0 : 0.0, c == 2 ? 1.0 : 0.0};
        const Vec3d r = quat_rotate(p.rotation, e) * sc;
        M[0][c] = r.x, M[1][c] = r.y, M[2][c] = r.z;
      }
      s << "#declare Object_" << i << "_T = transform { " << pov_matrix(M, p.position) << " }\n";
    }
    write_text_file(ctx.dir / expand_frame_pattern("objects.####.inc", f.t), s.str());
  }

  std::string scene_text(const ExportContext& ctx) const {
    const Scene& sc = ctx.scene;
    const CameraSettings& cam = sc.camera;
    const EnvironmentSettings& env = sc.environment;
    const RenderSettings rs = read_render_settings(sc);
    const double aspect = double(rs.width) / rs.height;
    const double pi = 3.14159265358979323846;
    const double hfov = 2 * std::atan(std::tan(cam.fov_deg * pi / 360) * aspect) * 180 / pi;
    std::ostringstream s;
    s << "// " << sc.name << ": exported by watercast (docs/export.md). Render: povray scene.ini\n"
      << "#version 3.7;\n"
      << "global_settings {\n assumed_gamma 1.0\n max_trace_level " << rs.max_depth
      << "\n ambient_light 0\n"
      // The sky as light: radiosity gathers the sky_sphere (and the surfaces' diffuse light).
      << " radiosity {\n  pretrace_start 0.08 pretrace_end 0.01 count 400 nearest_count 10\n"
      << "  error_bound 0.5 recursion_limit 2 low_error_factor 0.5 gray_threshold 0\n"
      << "  minimum_reuse 0.005 brightness 1 adc_bailout 0.005 normal on media on\n }\n}\n"
      << "#declare Frame = concat(str(frame_number, -4, 0));\n"
      << "camera {\n perspective\n location " << pov_vec(cam.position) << "\n sky "
      << pov_vec(cam.up) << "\n up y\n right x*" << pov_num(aspect) << "\n angle " << pov_num(hfov)
      << "\n look_at " << pov_vec(cam.look_at) << "\n}\n";
    const Vec3d centre = sc.surface.shape.placement.position;
    for (const LightSettings& l : sc.lights) {
      const Vec3d c = l.color * (l.intensity / pi);  // POV-Ray's diffuse has no 1/pi
      if (l.type == "sun") {
        const double D = 1000;
        const Vec3d p = centre - normalize(l.direction) * D;
        s << "light_source {\n " << pov_vec(p) << " color " << rgb(c) << "\n parallel point_at "
          << pov_vec(centre) << "\n";
        if (l.angle_deg > 0) {
          const double d = 2 * D * std::tan(l.angle_deg * pi / 360);
          s << " area_light <" << pov_num(d) << ", 0, 0>, <0, 0, " << pov_num(d)
            << ">, 5, 5 circular orient adaptive 1 jitter\n";
        }
        s << "}\n";
      } else {  // a point light, I / d^2: fade 2 d0^2 / (d0^2 + d^2) with d0 = 1e-3
        s << "light_source {\n " << pov_vec(l.position) << " color " << rgb(c * 0.5e6)
          << "\n fade_distance 0.001 fade_power 2\n}\n";
      }
    }
    // Declare=Mask=1 on POV-Ray's command line renders a matte of the water (with +UA: alpha
    // 1 on the water, 0 elsewhere): no sky, no ground, no objects, the water plain white.
    s << "#ifndef (Mask) #declare Mask = 0; #end\n#if (!Mask)\n";
    // Each sun of a size as its disc, of watercast's radiance E / (pi sin^2(angle/2)), seen by
    // camera and mirror rays (the glint on the water: a POV-Ray light is not seen in
    // reflections), casting no shadow and unseen by radiosity (the light source lights).
    for (const LightSettings& l : sc.lights) {
      if (l.type != "sun" || !(l.angle_deg > 0)) continue;
      const double half = l.angle_deg * pi / 360, D = 2000, sh = std::sin(half);
      const Vec3d to_sun = normalize(-l.direction);
      s << "disc { " << pov_vec(centre + to_sun * D) << ", " << pov_vec(-to_sun) << ", "
        << pov_num(D * std::tan(half)) << "\n texture { pigment { color "
        << rgb(l.color * (l.intensity / (pi * sh * sh)))
        << " } finish { ambient 0 diffuse 0 emission 1 } }\n no_shadow no_radiosity\n}\n";
    }
    // The HDRI in watercast's (Blender's) lat-long mapping: POV-Ray's map_type 1 puts the
    // centre column along its -x with u growing the other way round, hence the turn and the
    // mirror; then hdri_rotation counter-clockwise seen from above (POV-Ray's rotate y*-r).
    if (!env.hdri.empty())
      s << "sky_sphere {\n pigment { image_map { " << image_type(env.hdri) << " \""
        << env.hdri.string()
        << "\" map_type 1 interpolate 2 }\n  rotate y*180 scale <1, 1, -1> rotate y*"
        << pov_num(-env.hdri_rotation_deg) << " }\n emission rgb " << pov_num(env.hdri_strength)
        << "\n}\n";
    else  // horizon + (zenith - horizon) max(0, z), the horizon colour below
      s << "sky_sphere { pigment { function { max(0, min(1, y)) } color_map { [0 color "
        << rgb(env.sky_horizon) << "] [1 color " << rgb(env.sky_zenith) << "] } } }\n";
    if (env.ground)
      s << "plane { y, " << pov_num(ground_height(sc)) << "\n pigment { color "
        << rgb(env.ground_color) << " }\n finish { " << kLambert << " }\n}\n";
    s << "#end\n";
    const std::string media = water_media(sc);
    // Every surface: its frame's Water (each include declares it anew) and its foam.
    for (std::size_t k = 0; k < sc.surface_count(); ++k) {
      s << "#include " << pov_frame_file(surface_file_pattern(sc, k, "water.####.inc")) << "\n"
        << "#if (Mask)\nobject { Water pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n"
        << "#else\nobject {\n Water\n"
        << " texture {\n  " << (hf_ ? "" : "uv_mapping ") << "pigment { image_map { png "
        << pov_frame_file(surface_file_pattern(sc, k, "pigment.####.png")) << " interpolate 2 }"
        << (hf_ ? " rotate x*90" : "") << " }\n"
        << "  finish { ambient 0 emission 0 diffuse 1\n"
        << "   reflection { 0, 1 fresnel on } conserve_energy }\n }\n"
        << " hollow\n interior { ior " << pov_num(env.water_ior) << media << " }\n"
        << "}\n";
      if (deep_)  // the half-space's depths (deep_emission)
        s << "object { Deep\n texture { pigment { color rgb 1 } finish { ambient 0 diffuse 0 "
          << "emission " << rgb(*deep_) << " } }\n no_shadow\n}\n";
      // The last surface's #if (Mask) closes at the end of the scene (objects, set inside).
      if (k + 1 < sc.surface_count()) s << "#end\n";
    }
    if (!sc.objects.empty() || !set_.empty()) s << "#if (!Mask)\n";
    if (!sc.objects.empty()) {
      s << "#include concat(\"objects.\", Frame, \".inc\")\n";
      for (std::size_t i = 0; i < sc.objects.size(); ++i) {
        const std::string n = "Object_" + std::to_string(i);
        s << "#include \"object." << sc.objects[i].name << ".inc\"\n"
          << draw_model(n, std::nullopt, "transform { " + n + "_T }");
      }
    }
    for (std::size_t i = 0; i < set_.size(); ++i) {
      const SetItem& it = set_[i];
      const std::string n = "Set_" + std::to_string(i);
      std::optional<Vec3d> c;
      if (it.material) c = Vec3d(it.material->color);
      const Mat3 R = euler_xyz_degrees(it.rotation_deg);
      double M[3][3];
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) M[r][k] = R.m[r][k] * it.scale;
      s << "#include \"set." << i << ".inc\"\n" << draw_model(n, c, pov_matrix(M, it.position));
    }
    if (!sc.objects.empty() || !set_.empty()) s << "#end\n";
    s << "#end\n";
    return s.str();
  }

  // Its section of README.md: its files and the commands that render them.
  std::string readme_text(const ExportContext& ctx) const {
    const FrameRange span = ctx.span();
    std::ostringstream s;
    s << "## POV-Ray 3.7 (`--to pov`)\n\n"
      << "Render headless (`-D`: Debian's povray.ini opens a display):\n\n"
      << "    povray scene.ini -D                       # render_<frame>.png, the scene's size\n"
      << "    povray scene.ini -D +FE +W480 +H270       # linear OpenEXR, another size\n"
      << "    povray scene.ini -D +SF" << span.first << " +EF" << span.first
      << "              # one frame\n"
      << "    povray scene.ini -D +UA Declare=Mask=1    # a matte of the water\n\n"
      << "Files: `scene.pov` (camera, lights, sky, ground, the water's material, objects and set), "
         "`scene.ini` (frames, size, antialiasing), per frame and surface `"
      << pattern_.at("water.####.inc") << "` (the water)" << (hf_ ? " with its height PNG" : "")
      << " and `" << pattern_.at("pigment.####.png")
      << "` (its pigment: foam and transmission, sRGB colour, alpha the opacity)"
      << (objects_ ? ", `objects.####.inc` (the objects' transforms)" : "")
      << "; `object.NAME.inc` and `set.K.inc` the models as mesh2, one a material"
      << (ctx.set_obj.empty() ? ""
                              : " (the set pieces' from `set.obj`, textured by `set_NAME.png`)")
      << ".\n\n"
      << "The lights, sky, materials and absorption follow watercast's renderer; what POV-Ray "
         "cannot express (motion blur, caustics, a bottomless water under a sky) is listed in "
         "watercast's docs/export.md (\"POV-Ray\").\n";
    return s.str();
  }

  std::string ini_text(const ExportContext& ctx) const {
    const Scene& sc = ctx.scene;
    const RenderSettings rs = read_render_settings(sc);
    const FrameRange span = ctx.span();  // with the frames kept from an existing export
    std::ostringstream s;
    s << "; " << sc.name << ": povray scene.ini renders frames " << span.first << "-" << span.last
      << " headless to render_<frame>.png\n"
      << "Input_File_Name=scene.pov\nOutput_File_Name=render_\nOutput_File_Type=N\n"
      << "Width=" << rs.width << "\nHeight=" << rs.height << "\n"
      << "Initial_Frame=" << span.first << "\nFinal_Frame=" << span.last << "\n"
      << "Initial_Clock=" << span.first << "\nFinal_Clock=" << span.last << "\n"
      << "Antialias=On\nSampling_Method=2\nAntialias_Threshold=0.05\nAntialias_Depth=3\n"
      << "Display=Off\nPause_When_Done=Off\nVerbose=Off\n";
    return s.str();
  }

  // The water body's media (docs/export.md "POV-Ray"): per-channel Beer-Lambert absorption a
  // per unit length, exp(-a d) along every ray inside the body (camera, shadow and radiosity
  // rays alike: POV-Ray integrates a container's media over each segment inside it, up to
  // whatever the segment meets, where an interior's fade only counts segments that leave
  // through the object itself), and water_color's in-scatter (1 - exp(-a d)) water_color A as
  // an emission of a water_color A per unit length under it (the integral of e exp(-a s) ds),
  // divided by n: the surface transmits 1/n where watercast's refraction carries 1/n^2.
  static std::string water_media(const Scene& sc) {
    const EnvironmentSettings& env = sc.environment;
    const Vec3d a = env.water_absorption;
    if (std::max({a.x, a.y, a.z}) <= 0) return "";
    std::string s = "\n  media { method 3 absorption " + rgb(a);
    const Vec3d A = water_ambient(sc), c = env.water_color;
    const Vec3d e = Vec3d{a.x * c.x * A.x, a.y * c.y * A.y, a.z * c.z * A.z} / env.water_ior;
    if (std::max({e.x, e.y, e.z}) > 0) s += " emission " + rgb(e);
    return s + " }";
  }

  // `ground: false` with nothing under the water (no set): watercast's water is a half-space, a
  // ray going down in it is absorbed on its infinite way, gathering the in-scatter, or, where
  // a channel does not absorb, sees the sky below the horizon x n^2 (docs/rendering.md). POV-Ray's
  // body is the open column under the footprint, which such a ray leaves unabsorbed for the
  // sky_sphere. So the export closes it: the surface's footprint flattened just under its
  // lowest point (`Deep`, each frame's include), emitting what the rest of the infinite path
  // would give: per channel, where a > 0, the media's in-scatter integral beyond it, water_color
  // A / n (water_media's emission / a: POV-Ray attenuates it by the media over the gap), and
  // where a = 0 the horizon colour x n (POV-Ray's water transmits 1/n, write_foam), so that clear
  // water under a white sky is F + (1 - F) = 1 as in watercast. None with an HDRI and a clear
  // channel (a surface cannot look the HDRI up by the ray's direction): as before, listed in
  // docs/export.md.
  static std::optional<Vec3d> deep_emission(const Scene& sc, bool no_set) {
    const EnvironmentSettings& env = sc.environment;
    if (env.ground || !no_set) return std::nullopt;
    const Vec3d a = env.water_absorption;
    const double n = env.water_ior;
    if (!env.hdri.empty() && std::min({a.x, a.y, a.z}) <= 0) return std::nullopt;
    const bool absorbs = std::max({a.x, a.y, a.z}) > 0;
    const Vec3d A = absorbs ? water_ambient(sc) : Vec3d{}, c = env.water_color, h = env.sky_horizon;
    auto channel = [&](double ac, double cc, double Ac, double hc) {
      return ac > 0 ? cc * Ac / n : hc * n;
    };
    return Vec3d{channel(a.x, c.x, A.x, h.x), channel(a.y, c.y, A.y, h.y),
                 channel(a.z, c.z, A.z, h.z)};
  }
  // The frame's Deep: its Water flattened to a millionth of its relief, 1e-3 units under its
  // lowest point (inside the media's column, so the gap is absorbed as watercast's water).
  static std::string deep_declaration(const Mesh& m) {
    float zmin = 1e30f;
    for (const Vec3f& p : m.position) zmin = std::min(zmin, p.z);
    return "#declare Deep = object { Water translate <0, " + pov_num(-double(zmin)) +
           ", 0> scale <1, 1e-6, 1> translate <0, " + pov_num(double(zmin) - 1e-3) + ", 0> }\n";
  }

  // A frame's file name in POV-Ray: concat("water.", Frame, ".inc") for "water.####.inc".
  static std::string pov_frame_file(const std::string& pattern) {
    const std::size_t at = pattern.find("####");
    return "concat(\"" + pattern.substr(0, at) + "\", Frame, \"" + pattern.substr(at + 4) + "\")";
  }

  std::vector<SetItem> set_;
  std::map<std::string, std::string> pattern_;  // this surface's per-frame file names
  bool first_ = true;
  // One material's triangles of a model: its mesh2's name and its Lambertian colour or image.
  struct ModelPart {
    std::string decl;
    Vec3d color;
    std::string image;  // map_Kd as POV-Ray opens it (empty: the colour)
  };
  std::map<std::string, std::vector<ModelPart>> parts_;  // each model's parts
  bool hf_ = false, objects_ = false;
  std::optional<Vec3d> deep_;  // the half-space's depths drawn, of this emission (deep_emission)
  int hf_w_ = 0, hf_h_ = 0;
};

}  // namespace

ExporterPtr make_pov_exporter() {
  return std::make_unique<PovExporter>();
}

}  // namespace wc
