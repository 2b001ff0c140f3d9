// One surface, frame by frame, in memory (see surface_author.h).
#include "author/surface_author.h"

#include <algorithm>
#include <utility>

#include "author/foam_layer.h"
#include "core/error.h"
#include "core/parallel.h"

namespace wc {

SurfaceAuthor::SurfaceAuthor(const Scene& scene, const SurfaceSettings& surface)
    : surface_(surface) {
  const PatchSource& src = *surface.source;
  base_ = make_base_grid(surface.base, src.width(), src.height(),
                         scene.file.string() + ": " + surface.field + ".base");
  sub_ = std::make_unique<SurfaceSubdivider>(base_, surface.subdivision);
  sub_->prepare(mesh_);
}

const PatchFrame& SurfaceAuthor::load(int t) {
  frame_ = &surface_.source->frame_view(t, scratch_);
  t_ = t;
  return *frame_;
}

namespace {

// Section 4.5: foam layers over the patch's own foam, "over" compositing: f += o·l·(1 - f),
// each layer tiled and looped to the grid's size and frames (author/foam_layer.h; a layer of
// another size, from a scene built in code, is sampled at the same relative position).
void composite_foam(const SurfaceSettings& s, int t, const PatchFrame& frame, PatchFrame& scratch,
                    Field& out) {
  const int W = frame.width(), H = frame.rows();
  if (out.width() != W || out.height() != H) out = Field(W, H);
  if (s.patch_foam)
    std::copy(frame.foam.data(), frame.foam.data() + frame.foam.size(), out.data());
  else
    out.fill(0.0f);
  for (const FoamLayer& layer : s.foam_layers) {
    const Field& lf = layer.source->frame_view(foam_layer_frame(*layer.source, t), scratch).foam;
    const float o = float(layer.opacity);
    const float kx = W > 1 ? float(lf.width() - 1) / (W - 1) : 0.0f;
    const float ky = H > 1 ? float(lf.height() - 1) / (H - 1) : 0.0f;
    const bool same = lf.same_size(out);
    parallel_for(0, H, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < W; ++x) {
          const float l = same ? lf(x, y) : lf.sample(x * kx, y * ky);
          float& f = out(x, y);
          f = std::clamp(f + o * std::clamp(l, 0.0f, 1.0f) * (1 - f), 0.0f, 1.0f);
        }
    });
  }
}

}  // namespace

void SurfaceAuthor::build(bool subdivide) {
  if (!frame_) throw Error("internal: SurfaceAuthor::build before load");
  composite_foam(surface_, t_, *frame_, layer_scratch_, foam_);
  shape_frame(base_, frame_->height, frame_->u, frame_->v, foam_, surface_.shape, shaped_);
  if (subdivide) sub_->evaluate(shaped_, mesh_);
}

void SurfaceAuthor::swap_mesh(Mesh& other) {
  if (other.vertex_count() != sub_->vertex_count() ||
      other.triangles.size() != sub_->triangle_count())
    throw Error("internal: SurfaceAuthor::swap_mesh with a mesh not prepared for this surface");
  std::swap(mesh_, other);
}

Field SurfaceAuthor::foam_map() const {
  Field out;
  const Field& f = foam_map(out);
  return &f == &out ? out : foam_;
}

const Field& SurfaceAuthor::foam_map(Field& storage) const {
  const int fw = surface_.foam_width, fh = surface_.foam_height;
  if (fw == 0 || (fw == foam_.width() && fh == foam_.height())) return foam_;
  const int W = foam_.width(), H = foam_.height();
  if (storage.width() != fw || storage.height() != fh) storage = Field(fw, fh);
  Field& out = storage;
  const bool wrap = base_.wrap_x;
  parallel_for(0, fh, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      const float y = fh > 1 ? float(j) * (H - 1) / (fh - 1) : 0.0f;
      for (int i = 0; i < fw; ++i) {
        if (!wrap) {
          out(i, j) = foam_.sample(fw > 1 ? float(i) * (W - 1) / (fw - 1) : 0.0f, y);
          continue;
        }
        // Closed surface: s = i/fw -> column s·W, wrapping round.
        const float x = float(i) * W / fw;
        const int x0 = std::min(int(x), W - 1), x1 = (x0 + 1) % W;
        const float a = x - x0;
        out(i, j) = (1 - a) * foam_.sample(float(x0), y) + a * foam_.sample(float(x1), y);
      }
    }
  });
  return out;
}

}  // namespace wc
