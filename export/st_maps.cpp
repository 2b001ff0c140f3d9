// Data maps in (s,t) space (see st_maps.h).
#include "export/st_maps.h"

#include <algorithm>

#include "core/parallel.h"

namespace wc {

StMaps make_st_maps(const FrameData& f, const SurfaceSettings& surface, bool wrap_x, int w, int h) {
  const ShapedGrid& g = f.shaped;
  const int W = g.width, H = g.height;
  StMaps m{Field(w, h), Field(w, h), Field(w, h), Field(w, h), Field(w, h)};
  const float k = float(surface.shape.height_scale * surface.shape.placement.scale);
  parallel_for(0, h, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      const float y = h > 1 ? float(j) * (H - 1) / (h - 1) : 0.0f;
      const int y0 = std::min(int(y), H - 1), y1 = std::min(y0 + 1, H - 1);
      const float b = y - y0;
      for (int i = 0; i < w; ++i) {
        int x0, x1;
        float a;
        if (wrap_x) {
          const float x = float(i) * W / w;
          x0 = std::min(int(x), W - 1), x1 = (x0 + 1) % W, a = x - x0;
        } else {
          const float x = w > 1 ? float(i) * (W - 1) / (w - 1) : 0.0f;
          x0 = std::min(int(x), W - 1), x1 = std::min(x0 + 1, W - 1), a = x - x0;
        }
        const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
        auto mix = [&](auto get) {
          return w00 * get(x0, y0) + w10 * get(x1, y0) + w01 * get(x0, y1) + w11 * get(x1, y1);
        };
        m.height(i, j) = k * mix([&](int x, int yy) { return f.height(x, yy); });
        m.foam(i, j) = std::clamp(mix([&](int x, int yy) { return f.foam(x, yy); }), 0.0f, 1.0f);
        const auto vel = [&](int x, int yy) { return g.velocity[std::size_t(yy) * W + x]; };
        m.vel_x(i, j) = mix([&](int x, int yy) { return vel(x, yy).x; });
        m.vel_y(i, j) = mix([&](int x, int yy) { return vel(x, yy).y; });
        m.vel_z(i, j) = mix([&](int x, int yy) { return vel(x, yy).z; });
      }
    }
  });
  return m;
}

}  // namespace wc
