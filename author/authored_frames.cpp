// The per-frame authoring loop (see authored_frames.h).
#include "author/authored_frames.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace wc {

AuthoredFrames::AuthoredFrames(const Scene& scene) : scene_(scene), next_(scene.frames.first) {
  surfaces_.resize(scene.surface_count());
  for (std::size_t k = 0; k < surfaces_.size(); ++k)
    surfaces_[k].author = std::make_unique<SurfaceAuthor>(scene, scene.surface_at(k));
  // Each object on the surface it names (ObjectSpec::surface).
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const std::size_t k = scene.objects[i].surface;
    if (k >= surfaces_.size()) throw Error("internal: an object on a surface the scene lacks");
    surfaces_[k].objects.push_back(i);
  }
  for (std::size_t k = 0; k < surfaces_.size(); ++k) {
    Surface& s = surfaces_[k];
    std::vector<ObjectSpec> specs;
    for (std::size_t i : s.objects) specs.push_back(scene.objects[i]);
    s.sim = std::make_unique<ObjectSimulator>(std::move(specs), s.author->base(),
                                              scene.surface_at(k).shape,
                                              scene.file.string() + ": objects", s.objects);
    object_count_ += s.objects.size();
  }
}

AuthoredFrames::~AuthoredFrames() = default;

void AuthoredFrames::pass_through(int t) {
  for (Surface& s : surfaces_) {
    if (s.objects.empty()) continue;
    const PatchFrame& f = s.author->load(t);
    s.sim->update_bend(f.u, f.v);
    s.sim->advance(f.u, f.v);
  }
}

void AuthoredFrames::warm_springs() {
  warmed_ = true;
  if (!scene_.loops) return;
  for (Surface& s : surfaces_) {
    if (!s.sim->has_anchored()) continue;
    for (int pass = 0; pass < 3; ++pass) {
      const std::vector<Vec3d> before = s.sim->spring_state();
      for (int k = scene_.frames.first; k <= scene_.frames.last; ++k) {
        const PatchFrame& f = s.author->load(k);
        s.sim->update_springs(f.u, f.v);
      }
      double change = 0;
      for (std::size_t i = 0; i < before.size(); ++i)
        change = std::max(change, length(s.sim->spring_state()[i] - before[i]));
      if (pass > 0 && change < 1e-5) break;
    }
  }
}

void AuthoredFrames::visit(int t, FrameUse use) {
  visit(t, std::vector<FrameUse>(surfaces_.size(), use));
}

void AuthoredFrames::visit(int t, const std::vector<FrameUse>& uses) {
  if (uses.size() != surfaces_.size())
    throw Error("internal: AuthoredFrames::visit needs one use per surface");
  if (t < next_ || !scene_.frames.contains(t))
    throw Error("internal: AuthoredFrames visits frames in increasing order, in the scene's");
  if (!warmed_) warm_springs();
  // Objects start at the scene's first frame: the frames before t still move them.
  if (has_objects())
    for (int k = next_; k < t; ++k) pass_through(k);
  poses_.assign(object_count_, ObjectPose{});
  for (std::size_t k = 0; k < surfaces_.size(); ++k) {
    Surface& s = surfaces_[k];
    const bool whole = uses[k] == FrameUse::Surface;
    if (!whole && s.objects.empty()) continue;
    const PatchFrame& f = s.author->load(t);
    s.sim->update_bend(f.u, f.v);
    // Floating objects sit on the written (subdivided) mesh, so a frame that only places
    // them is subdivided too when it has floating objects (but not written).
    const bool on_mesh = s.sim->has_floating();
    s.author->build(whole || on_mesh);
    if (!s.objects.empty()) {
      const std::vector<ObjectPose> p = on_mesh ? s.sim->poses(s.author->shaped(), s.author->mesh())
                                                : s.sim->poses(s.author->shaped());
      for (std::size_t i = 0; i < s.objects.size(); ++i) poses_[s.objects[i]] = p[i];
    }
    s.sim->advance(f.u, f.v);
  }
  next_ = t + 1;
  visited_ = t;
}

}  // namespace wc
