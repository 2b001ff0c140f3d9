// The frame's Embree geometry (see geometry.h).
#include "render/geometry.h"

#include <algorithm>
#include <cmath>

#include "author/render_settings.h"
#include "author/scene_set.h"
#include "core/error.h"
#include "core/progress.h"
#include "render/bsdf.h"
#include "render/shadow_filter.h"
#include "render/texture.h"
#include "render/vertex_buffers.h"
#include "render/water_grid.h"

namespace wc {

namespace {

RTCGeometry new_triangles(const EmbreeGeometry& g, std::vector<float>& vertices,
                          std::vector<unsigned>& indices, std::size_t nv, int steps) {
  RTCGeometry geom = g.get();
  share_vertex_steps(geom, vertices, nv, steps);
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices.data(), 0,
                             3 * sizeof(unsigned), indices.size() / 3);
  return geom;
}

// The map_Kd textures of m's materials, read from beside the OBJ file (null where none).
std::vector<std::shared_ptr<const Texture>> obj_textures(const ObjModel& m,
                                                         const std::filesystem::path& file) {
  std::vector<std::shared_ptr<const Texture>> out;
  for (const ObjMaterial& mt : m.materials)
    out.push_back(mt.map_kd.empty()
                      ? nullptr
                      : std::make_shared<const Texture>(file.parent_path() / mt.map_kd));
  return out;
}

Quat nlerp_extrapolated(const Quat& prev, const Quat& cur, double k) {
  Quat p = prev;
  if (p.w * cur.w + p.x * cur.x + p.y * cur.y + p.z * cur.z < 0) p = {-p.w, -p.x, -p.y, -p.z};
  Quat q{cur.w + (cur.w - p.w) * k, cur.x + (cur.x - p.x) * k, cur.y + (cur.y - p.y) * k,
         cur.z + (cur.z - p.z) * k};
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return n > 0 ? Quat{q.w / n, q.x / n, q.y / n, q.z / n} : cur;
}

}  // namespace

struct World::Model {
  ObjModel obj;
  std::vector<const Bsdf*> material;  // per triangle
  std::unique_ptr<EmbreeScene> scene;
  std::unique_ptr<EmbreeGeometry> geom;
  std::vector<float> vertices;
  std::vector<unsigned> indices;
};

struct World::Instance {
  const Model* model = nullptr;
  std::unique_ptr<EmbreeGeometry> geom;
  Affine now, before;  // this frame's and the previous frame's transform
  Affine open, close;  // at the shutter's ends
  int steps = 1;
  double scale = 1;
};

World::World(const EmbreeDevice& device, const Scene& scene, const RenderSettings& settings,
             double rest_min_z, WorldOptions options)
    : device_(device), scene_(device, true), options_(options) {
  fps_ = scene.fps;
  shutter_ = settings.shutter;
  const EnvironmentSettings& e = scene.environment;
  water_ = make_dielectric(float(e.water_ior));
  foam_ = make_lambert(Rgb(e.foam_color));
  ground_ = e.ground;
  ground_z_ = float(rest_min_z - e.ground_depth);
  rest_z_ = float(rest_min_z);
  if (ground_) add_ground(scene);
  add_set(scene);
  add_objects(scene);
}

World::~World() = default;

const Bsdf* World::own_material(std::unique_ptr<Bsdf> b) {
  bsdfs_.push_back(std::move(b));
  return bsdfs_.back().get();
}

std::vector<const Bsdf*> World::obj_materials(
    const ObjModel& m, const std::vector<std::shared_ptr<const Texture>>& textures) {
  std::vector<const Bsdf*> out;
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const ObjMaterial& om = m.materials[i];
    out.push_back(own_material(make_material({Rgb(om.kd), Rgb(om.ks), om.roughness, textures[i]})));
  }
  return out;
}

unsigned World::attach(RTCGeometry g, Rec kind, int index) {
  const unsigned id = scene_.attach(g);
  records_.resize(std::max<std::size_t>(records_.size(), id + 1));
  records_[id] = {kind, index};
  return id;
}

void World::add_ground(const Scene& scene) {
  ground_bsdf_ = own_material(make_lambert(Rgb(scene.environment.ground_color)));
  const float L = 1e4f, z = ground_z_;
  auto g = std::make_unique<EmbreeGeometry>(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g->get(), RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
  auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g->get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 2));
  device_.check("ground buffers");
  const float q[12] = {-L, -L, z, L, -L, z, L, L, z, -L, L, z};
  std::copy(q, q + 12, v);
  const unsigned t[6] = {0, 1, 2, 0, 2, 3};
  std::copy(t, t + 6, ix);
  rtcCommitGeometry(g->get());
  attach(g->get(), Rec::Ground, 0);
  static_geoms_.push_back(std::move(g));
}

void World::add_set(const Scene& scene) {
  const std::vector<SetItem> items = scene_set_items(scene);  // OBJ models and set pieces
  for (std::size_t k = 0; k < items.size(); ++k) {
    const SetItem& it = items[k];
    ObjModel m;
    std::vector<std::shared_ptr<const Texture>> textures;
    try {
      m = read_obj_model(it.model);
      textures = obj_textures(m, it.model);
    } catch (const Error& err) {
      throw Error(scene.file.string() + ": set[" + std::to_string(k) + "].model: " + err.what());
    }
    std::vector<const Bsdf*> mats;
    if (const std::optional<SetMaterial>& sm = it.material) {
      std::shared_ptr<const Texture> tex;
      if (!sm->texture.empty()) tex = std::make_shared<Texture>(sm->texture);
      mats.push_back(
          own_material(make_material({Rgb(sm->color), Rgb(sm->specular), sm->roughness, tex})));
    } else {
      mats = obj_materials(m, textures);
    }
    const Bsdf* fallback = own_material(make_lambert({0.8f, 0.8f, 0.8f}));
    const Affine a = Affine::from_euler(it.position, it.rotation_deg, it.scale);
    for (std::size_t i = 0; i < m.position.size(); ++i) {
      set_mesh_.position.push_back(a.point(m.position[i]));
      set_mesh_.normal.push_back(normalize(a.vector(m.normal[i])));
      set_mesh_.uv.push_back(m.uv[i]);
    }
    for (std::size_t t = 0; t < m.triangles(); ++t) {
      const int mi = m.material[t];
      set_mesh_.material.push_back(int(k));
      set_materials_.push_back(it.material ? mats[0] : mi >= 0 ? mats[std::size_t(mi)] : fallback);
    }
  }
  if (set_mesh_.position.empty()) return;
  const std::size_t nv = set_mesh_.position.size();
  auto g = std::make_unique<EmbreeGeometry>(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g->get(), RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
  auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g->get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nv / 3));
  device_.check("set buffers");
  rtcSetGeometryBuildQuality(g->get(), RTC_BUILD_QUALITY_HIGH);  // static: built once
  for (std::size_t i = 0; i < nv; ++i) {
    v[3 * i] = set_mesh_.position[i].x, v[3 * i + 1] = set_mesh_.position[i].y;
    v[3 * i + 2] = set_mesh_.position[i].z;
    ix[i] = unsigned(i);
  }
  rtcCommitGeometry(g->get());
  attach(g->get(), Rec::Set, 0);
  static_geoms_.push_back(std::move(g));
}

void World::add_objects(const Scene& scene) {
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const std::string key = scene.objects[k].model.string();
    auto it = models_.find(key);
    if (it == models_.end()) {
      auto md = std::make_unique<Model>();
      std::vector<std::shared_ptr<const Texture>> textures;
      try {
        md->obj = read_obj_model(scene.objects[k].model);
        textures = obj_textures(md->obj, scene.objects[k].model);
      } catch (const Error& err) {
        throw Error(scene.file.string() + ": objects[" + std::to_string(k) +
                    "].model: " + err.what());
      }
      const std::vector<const Bsdf*> mats = obj_materials(md->obj, textures);
      const Bsdf* fallback = own_material(make_lambert({0.8f, 0.8f, 0.8f}));
      for (int mi : md->obj.material)
        md->material.push_back(mi >= 0 ? mats[std::size_t(mi)] : fallback);
      const std::size_t nv = md->obj.position.size();
      md->vertices = padded_vertices(nv);
      md->indices.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) {
        md->vertices[3 * i] = md->obj.position[i].x;
        md->vertices[3 * i + 1] = md->obj.position[i].y;
        md->vertices[3 * i + 2] = md->obj.position[i].z;
        md->indices[i] = unsigned(i);
      }
      md->scene = std::make_unique<EmbreeScene>(device_);
      md->geom = std::make_unique<EmbreeGeometry>(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      new_triangles(*md->geom, md->vertices, md->indices, nv, 1);
      rtcCommitGeometry(md->geom->get());
      md->scene->attach(md->geom->get());
      md->scene->commit();
      it = models_.emplace(key, std::move(md)).first;
    }
    auto inst = std::make_unique<Instance>();
    inst->model = it->second.get();
    inst->geom = std::make_unique<EmbreeGeometry>(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst->geom->get(), inst->model->scene->get());
    inst->steps = shutter_ > 0 ? 2 : 1;
    rtcSetGeometryTimeStepCount(inst->geom->get(), unsigned(inst->steps));
    inst->scale = scene.objects[k].scale;
    device_.check("instance");
    attach(inst->geom->get(), Rec::Instance, int(k));
    instances_.push_back(std::move(inst));
  }
}

void World::update(const std::vector<SurfaceFrame>& surfaces, const std::vector<ObjectPose>& poses,
                   const std::vector<ObjectPose>& previous) {
  const Stopwatch sw;
  const float dt = float(shutter_ / fps_);
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    if (k == water_geoms_.size()) {  // the geometry, once
      auto w = std::make_unique<WaterGeometry>(device_, *surfaces[k].mesh, options_.grid,
                                               shutter_ > 0 ? 2 : 1, options_.refit);
      attach(w->get(), Rec::Water, int(k));
      water_geoms_.push_back(std::move(w));
    }
    water_geoms_[k]->update(surfaces[k], dt);
  }
  for (std::size_t k = 0; k < instances_.size(); ++k) {
    Instance& in = *instances_[k];
    if (k >= poses.size()) throw Error("internal: fewer poses than objects");
    const ObjectPose& now = poses[k];
    const ObjectPose& before = k < previous.size() ? previous[k] : poses[k];
    const double s = in.scale;
    in.now = Affine::from_pose(now.position, now.rotation, s);
    in.before = Affine::from_pose(before.position, before.rotation, s);
    for (int st = 0; st < in.steps; ++st) {
      const double kk = in.steps == 1 ? 0.0 : (st - 0.5) * shutter_;  // frames from now
      const Vec3d p = now.position + (now.position - before.position) * kk;
      const Affine a =
          Affine::from_pose(p, nlerp_extrapolated(before.rotation, now.rotation, kk), s);
      (st == 0 ? in.open : in.close) = a;
      rtcSetGeometryTransform(in.geom->get(), unsigned(st), RTC_FORMAT_FLOAT3X4_ROW_MAJOR,
                              &a.m[0][0]);
    }
    if (in.steps == 1) in.close = in.open;
    rtcCommitGeometry(in.geom->get());
  }
  device_.check("frame geometry");
  scene_.commit();
  commit_seconds_ = sw.seconds();
}

void to_embree(const Ray& r, RTCRay& e) {
  e.org_x = r.o.x, e.org_y = r.o.y, e.org_z = r.o.z;
  e.dir_x = r.d.x, e.dir_y = r.d.y, e.dir_z = r.d.z;
  e.tnear = 0.f;
  e.tfar = r.tmax;
  e.time = r.time;
  e.mask = ~0u;
  e.id = 0;
  e.flags = 0;
}

SurfaceHit World::intersect(const Ray& ray) const {
  return intersect(ray, HitDetail::Full);
}

SurfaceHit World::intersect_shape(const Ray& ray) const {
  return intersect(ray, HitDetail::Shape);
}

SurfaceHit World::intersect_shading(const Ray& ray) const {
  return intersect(ray, HitDetail::Shading);
}

SurfaceHit World::intersect(const Ray& ray, HitDetail detail) const {
  if (log_) log_->push_back({ray, false});
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  to_embree(ray, rh.ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_.get(), &ctx, &rh);
  return finish_hit(ray, rh, detail);
}

SurfaceHit World::finish_hit(const Ray& ray, const RTCRayHit& rh, HitDetail detail) const {
  SurfaceHit h;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.valid = true;
  h.distance = rh.ray.tfar;
  h.prim_id = rh.hit.primID;
  h.geom_id = rh.hit.geomID;
  h.inst_id = rh.hit.instID[0];
  h.bary = {rh.hit.u, rh.hit.v};
  h.sp.p = ray.o + ray.d * rh.ray.tfar;
  const float u = rh.hit.u, v = rh.hit.v;
  const unsigned top = h.inst_id != RTC_INVALID_GEOMETRY_ID ? h.inst_id : h.geom_id;
  const Record rec = records_[top];
  if (detail == HitDetail::Shape &&
      rec.kind != Rec::Water) {  // opaque: all a shadow ray needs to know
    h.kind = rec.kind == Rec::Ground ? SurfaceKind::Ground
             : rec.kind == Rec::Set  ? SurfaceKind::Set
                                     : SurfaceKind::Object;
    return h;
  }
  bool two_sided = true;
  switch (rec.kind) {
    case Rec::Water: {
      h.kind = SurfaceKind::Water;
      h.surface = rec.index;
      water_geoms_[std::size_t(rec.index)]->fill_hit(
          h.prim_id, u, v, {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}, rest_z_, detail, h);
      two_sided = false;
      break;
    }
    case Rec::Ground:
      h.kind = SurfaceKind::Ground;
      h.sp.ng = h.sp.n = {0, 0, 1};
      h.sp.uv = {h.sp.p.x, h.sp.p.y};
      h.material = ground_bsdf_;
      break;
    case Rec::Set: {
      h.kind = SurfaceKind::Set;
      const std::size_t i = 3 * std::size_t(h.prim_id);
      const auto& P = set_mesh_.position;
      h.sp.ng = normalize(cross(P[i + 1] - P[i], P[i + 2] - P[i]));
      h.sp.n = normalize(
          bary(set_mesh_.normal[i], set_mesh_.normal[i + 1], set_mesh_.normal[i + 2], u, v),
          h.sp.ng);
      h.sp.uv = bary(set_mesh_.uv[i], set_mesh_.uv[i + 1], set_mesh_.uv[i + 2], u, v);
      h.surface = set_mesh_.material[h.prim_id];
      h.material = set_materials_[h.prim_id];
      break;
    }
    case Rec::Instance: {
      h.kind = SurfaceKind::Object;
      h.surface = rec.index;
      const Instance& in = *instances_[std::size_t(rec.index)];
      const ObjModel& o = in.model->obj;
      const std::size_t i = 3 * std::size_t(h.prim_id);
      Affine x = in.open;  // the transform at the ray's time (Embree interpolates linearly)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
          x.m[r][c] = in.open.m[r][c] * (1 - ray.time) + in.close.m[r][c] * ray.time;
      const Vec3f pm = bary(o.position[i], o.position[i + 1], o.position[i + 2], u, v);
      const Vec3f a = x.point(o.position[i]), b = x.point(o.position[i + 1]),
                  c = x.point(o.position[i + 2]);
      h.sp.ng = normalize(cross(b - a, c - a));
      h.sp.n =
          normalize(x.vector(bary(o.normal[i], o.normal[i + 1], o.normal[i + 2], u, v)), h.sp.ng);
      h.sp.uv = bary(o.uv[i], o.uv[i + 1], o.uv[i + 2], u, v);
      h.velocity = (in.now.point(pm) - in.before.point(pm)) * float(fps_);
      h.material = in.model->material[h.prim_id];
      break;
    }
  }
  if (two_sided) {  // opaque surfaces face the ray
    if (dot(h.sp.ng, ray.d) > 0) h.sp.ng = -h.sp.ng;
    if (dot(h.sp.n, h.sp.ng) < 0) h.sp.n = -h.sp.n;
  }
  return h;
}

bool World::water_crossings(const Ray& ray, WaterCrossings& out) const {
  if (log_) log_->push_back({ray, true, true});
  RTCRay r;
  to_embree(ray, r);
  return trace_water_crossings(scene_.get(), r, out);
}

bool World::occluded(const Ray& ray) const {
  if (log_) log_->push_back({ray, true});
  ShadowContext sc;  // no record: the water's occlusion filter lets its hits stand
  init_shadow_context(sc, nullptr);
  RTCRay r;
  to_embree(ray, r);
  rtcOccluded1(scene_.get(), &sc.ctx, &r);
  return r.tfar < 0.f;
}

int World::grid_surfaces() const {
  int n = 0;
  for (const auto& w : water_geoms_) n += w->is_grid() ? 1 : 0;
  return n;
}

std::size_t World::triangle_count() const {
  std::size_t n = set_mesh_.triangles() + (ground_ ? 2 : 0);
  for (const auto& w : water_geoms_) n += w->triangles();
  for (const auto& in : instances_) n += in->model->obj.triangles();
  return n;
}

}  // namespace wc
