// The exact limit operator at a cage's vertices and its inverse by defect correction (see
// cage_limit.h).
#include "author/cage_limit.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

// A primvar that is a weighted sum of cage vertices (a stencil), for Far::PrimvarRefiner.
struct Stencil {
  std::vector<std::pair<int, double>> w;
  void Clear(void* = nullptr) { w.clear(); }
  void AddWithWeight(const Stencil& s, float x) {
    for (const auto& [i, v] : s.w) add(i, v * x);
  }
  void add(int i, double v) {
    for (auto& e : w)
      if (e.first == i) {
        e.second += v;
        return;
      }
    w.push_back({i, v});
  }
};

}  // namespace

CageLimit::CageLimit(int vertices, const std::vector<int>& face_sizes,
                     const std::vector<int>& face_verts)
    : vertices_(vertices) {
  Far::TopologyDescriptor desc;
  desc.numVertices = vertices;
  desc.numFaces = int(face_sizes.size());
  desc.numVertsPerFace = face_sizes.data();
  desc.vertIndicesPerFace = face_verts.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
  if (!refiner) throw Error("subdivision: OpenSubdiv rejected the surface's cage");
  Far::TopologyRefiner::UniformOptions uniform(1);
  uniform.fullTopologyInLastLevel = true;  // Limit needs it
  refiner->RefineUniform(uniform);
  // Level 1's first vertices are the children of the cage's (OpenSubdiv's default order), on
  // the limit surface where their parents' limit is.
  const int n1 = refiner->GetLevel(1).GetNumVertices();
  std::vector<Stencil> level0(static_cast<std::size_t>(vertices));
  std::vector<Stencil> level1(static_cast<std::size_t>(n1)), limit(static_cast<std::size_t>(n1));
  for (int v = 0; v < vertices; ++v) level0[std::size_t(v)].w = {{v, 1.0}};
  Far::PrimvarRefiner pr(*refiner);
  Stencil* d1 = level1.data();
  Stencil* dl = limit.data();
  pr.Interpolate(1, level0.data(), d1);
  pr.Limit(level1.data(), dl);
  start_.assign(std::size_t(vertices) + 1, 0);
  for (int v = 0; v < vertices; ++v) {
    const auto& w = limit[std::size_t(v)].w;
    // The child's own parent carries the largest weight of its limit mask.
    const auto top = std::max_element(
        w.begin(), w.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    if (top == w.end() || top->first != v)
      throw Error("subdivision: unexpected vertex order in OpenSubdiv's refinement");
    for (const auto& [i, x] : w) {
      index_.push_back(i);
      weight_.push_back(float(x));
    }
    start_[std::size_t(v) + 1] = int(index_.size());
  }
}

void CageLimit::apply(const float* c, int components, float* out) const {
  parallel_for(
      0, vertices_,
      [&](int v0, int v1) {
        for (int v = v0; v < v1; ++v) {
          float* o = out + std::size_t(v) * components;
          std::fill(o, o + components, 0.0f);
          for (int k = start_[std::size_t(v)]; k < start_[std::size_t(v) + 1]; ++k) {
            const float* s = c + std::size_t(index_[std::size_t(k)]) * components;
            for (int d = 0; d < components; ++d) o[d] += weight_[std::size_t(k)] * s[d];
          }
        }
      },
      2048);
}

int CageLimit::solve(float* values, int components,
                     const std::function<void(float*, int)>& prefilter, double tolerance,
                     int max_iterations) const {
  const std::size_t n = std::size_t(vertices_) * components;
  const std::vector<float> x(values, values + n);
  std::vector<double> scale(std::size_t(components), 0.0);
  for (std::size_t k = 0; k < n; ++k)
    scale[k % components] = std::max(scale[k % components], double(std::abs(x[k])));
  prefilter(values, components);
  std::vector<float> r(n);
  int it = 0;
  for (;; ++it) {
    apply(values, components, r.data());
    bool done = true;
    for (std::size_t k = 0; k < n; ++k) {
      r[k] = x[k] - r[k];
      if (std::abs(r[k]) > tolerance * scale[k % components]) done = false;
    }
    if (done || it == max_iterations) break;
    prefilter(r.data(), components);
    for (std::size_t k = 0; k < n; ++k) values[k] += r[k];
  }
  return it;
}

}  // namespace wc
