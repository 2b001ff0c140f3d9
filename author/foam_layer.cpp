// Foam layers tiled and looped like their surface (see foam_layer.h).
#include "author/foam_layer.h"

#include <algorithm>

#include "author/crop.h"
#include "author/extend.h"
#include "author/loop.h"
#include "core/error.h"

namespace wc {

PatchSourcePtr tile_foam_layer(PatchSourcePtr layer, int width, int height, int frames,
                               std::uint64_t seed) {
  if (!layer) throw Error("foam layer: missing patch");
  const int w = layer->width(), h = layer->height(), T = layer->frames();
  bool looped = false;
  if (w < width || h < height) {
    if (T < 2) throw Error("a foam layer smaller than the surface needs at least 2 frames to tile");
    const int overlap = std::max(1, std::min(w, h) / 4);
    if (std::min(w, h) < 2)
      throw Error("a foam layer of " + size_text(w, h) + " px is too small to tile");
    layer = make_extend(layer, width, height, overlap, seed, -1);  // looped and tiled
    looped = true;
  } else if (w > width || h > height) {
    layer = make_crop(layer, 0, 0, width, height);
  }
  if (!looped && layer->frames() < frames) {
    if (layer->frames() < 2) throw Error("a foam layer shorter than the surface needs 2+ frames");
    layer = make_loop(layer, std::max(1, layer->frames() / 5));
  }
  return layer;
}

int foam_layer_frame(const PatchSource& layer, int t) {
  const int n = layer.frames();
  return ((t - 1) % n + n) % n + 1;
}

}  // namespace wc
