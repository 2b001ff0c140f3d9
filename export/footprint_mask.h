// The footprint of a surface as a mask image (docs/export.md "Blender"): where, seen from
// above, the surface's water column is. Cycles' Volume Absorption of the open water sheet
// holds for a path until it crosses the sheet again, so a path in the water that leaves the
// footprint sideways stayed absorbing for ever (its shadow ray to the sun too: the dark bands
// along the footprint's far edges); the exported volume's density is the scene's inside the
// footprint and 0 outside (watercast_look.py reads this mask by object position).
#pragma once
#include <cstddef>
#include <vector>

#include "author/scene.h"

namespace wc {

struct FootprintMask {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;      // rows from the top (y = y1), 255 inside, 0 outside
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // world bounds of the image
};

// Surface k's base at rest, placed (render_conventions.h placed_base), its grid's quads
// rasterised in world x-y at pixel centres into at most `max_side` pixels along the longer
// side, dilated by one pixel (the waves' sideways motion on a tilted base), with two pixels
// of margin round the base's bounding box.
FootprintMask footprint_mask(const Scene& scene, std::size_t k, int max_side = 512);

// footprint_mask's width, height and world bounds without rasterising (pixels empty).
FootprintMask footprint_bounds(const Scene& scene, std::size_t k, int max_side = 512);

}  // namespace wc
