// The water's edge (docs/rendering.md "The water's edge"): a water body continues at its rest
// level beyond its surface's footprint until set geometry closes it. Each body (one water
// surface) has a rest level, the lowest point of its placed base at rest; beyond the footprint
// its water is the half-space below that level. A path inside the body that leaves the footprint
// sideways stays in the water and leaves it only through that flat continuation (normal +z),
// where it reflects or refracts as at the surface. Seen from the air the continuation is not
// there: the set (a bank, a wall rising above the rest level before the footprint ends) is
// what closes the body, and a path from the air never reaches the continuation through it.
// The integrator (camera and BSDF paths) and next-event estimation's shadow rays
// (direct_light.cpp) both end their in-water segments with water_edge_exit().
#pragma once
#include "render/hit.h"

namespace wc {

// What ends a straight segment from inside the water, as the tracer found it.
enum class SegmentEnd {
  LeavesWater,  // a water surface hit from inside (the segment stays within the footprint)
  EntersWater,  // a water surface hit from outside: the path left the water before it
  Opaque,       // a bed, set or object surface
  Nothing,      // no hit (escaped), or the light reached
};

enum class EdgeExit {
  None,          // the segment stays in the water up to its end
  Continuation,  // it leaves through the flat continuation at distance t
  Air,           // it left sideways above the rest level (under a crest at the footprint's
                 // edge): in the air from its start
};

struct EdgeCrossing {
  EdgeExit kind = EdgeExit::None;
  float t = 0.f;
};

// A segment from o along unit d inside a body of rest level `rest` (not finite: no
// continuation), ending at distance `end` with `what`.
//  - downward or level segments, and those ending at the surface from inside: None;
//  - from below the rest level: Continuation where the segment crosses it before its end;
//  - from above it (under a crest) with no surface from inside and no opaque hit ahead: Air.
EdgeCrossing water_edge_exit(const Vec3f& o, const Vec3f& d, float rest, float end,
                             SegmentEnd what);

// The hit on the continuation of body `body` at distance t along r (rest level `rest`): water,
// flat (n = ng = +z), no foam; `rest_z` is World::rest_z (the hit's height is above it).
SurfaceHit continuation_hit(const Ray& r, float t, float rest, int body, float rest_z);

}  // namespace wc
