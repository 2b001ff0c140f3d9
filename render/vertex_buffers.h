// Vertex buffers shared with Embree (no copy): `steps` time steps of n float3 vertices, each
// padded with one float (Embree reads vertices with 16-byte loads), back to back in one vector.
#pragma once
#include <embree3/rtcore.h>

#include <cstddef>
#include <vector>

namespace wc {

// The zeroed storage of `steps` padded steps of n vertices.
inline std::vector<float> padded_vertices(std::size_t n, int steps = 1) {
  return std::vector<float>(std::size_t(steps) * (3 * n + 1), 0.f);
}

// Sets g's time step count and shares step s of `vertices` as its vertex buffer s.
inline void share_vertex_steps(RTCGeometry g, std::vector<float>& vertices, std::size_t n,
                               int steps) {
  rtcSetGeometryTimeStepCount(g, unsigned(steps));
  for (int s = 0; s < steps; ++s)
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, unsigned(s), RTC_FORMAT_FLOAT3,
                               vertices.data() + std::size_t(s) * (3 * n + 1), 0, 3 * sizeof(float),
                               n);
}

}  // namespace wc
