// Circular water surfaces (thesis Section 4.6, eqs. 4.21–4.26, Figure 4.12): a disc of a
// rectangular patch resampled on an (r, θ) grid. Eq. 4.21: h_circle(r, θ) = h_rect(r cos θ + xc,
// r sin θ + yc) (bilinear). Eqs. 4.22–4.26 come out garbled in the thesis; per
// ../shared/docs/method.md the velocity a = (u_rect, v_rect) at the same point is resampled as
// its components along the radial and tangential directions: radial = a·(cos θ, sin θ),
// tangential = a·(-sin θ, cos θ), in pixels per frame.
// Layout (so a ring patch wrapped round it blends along r, each ring a row): column i is
// θ_i = 2π i/S (image coordinates: x right, y down), row j is r_j = j R/(N-1), where
// N = round(R) + 1 puts as many points along the radius as the rectangle has along the same
// length. Output u = tangential, v = radial; height, sfs and foam resampled as eq. 4.21.
#pragma once
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

struct CircularSpec {
  double cx = 0, cy = 0;  // centre in pixels of the source (x column, y row)
  double radius = 1;      // pixels, >= 1
  int segments = 0;       // S, the columns around; 0 picks max(8, round(2π R))
};

int circular_rows(const CircularSpec& s);
int circular_segments(const CircularSpec& s);
// True when the disc lies inside a w×h patch (pixel centres 0..w-1, 0..h-1).
bool circle_fits(const CircularSpec& s, int w, int h);

// One frame resampled. Throws Error when the disc does not fit the frame.
PatchFrame circular_resample(const PatchFrame& src, const CircularSpec& s);
// The same into `out`, reusing its storage when it has the size.
void circular_resample_into(const PatchFrame& src, const CircularSpec& s, PatchFrame& out);

// The lazy source: frame t is circular_resample(src frame t).
PatchSourcePtr make_circular(PatchSourcePtr src, const CircularSpec& s);

// A scene's circular definition (docs/scenes.md), its keys checked field by field: {"op":
// "circular", "input", "centre", "radius", "segments"}.
PatchSourcePtr make_circular_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
