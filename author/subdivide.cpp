// Catmull–Clark refinement of the shaped grid with OpenSubdiv (see subdivide.h).
#include "author/subdivide.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

// Primvar types for Far::PrimvarRefiner (Clear / AddWithWeight).
template <int N>
struct Primvar {
  float v[N];
  void Clear(void* = nullptr) {
    for (float& x : v) x = 0;
  }
  void AddWithWeight(const Primvar& src, float w) {
    for (int k = 0; k < N; ++k) v[k] += w * src.v[k];
  }
};
using Pv2 = Primvar<2>;  // s, t
using Pv3 = Primvar<3>;  // position
using Pv4 = Primvar<4>;  // velocity, foam

// The cage of a W×H grid: faces, vertex indices, face-varying (s,t) values.
struct Cage {
  int vertices = 0;
  std::vector<int> face_sizes, face_verts, fvar_index;
  std::vector<Pv2> fvar_values;
};

Cage build_cage(const BaseGrid& b) {
  const int W = b.width, H = b.height;
  Cage c;
  c.vertices = b.centre_row ? 1 + W * (H - 1) : W * H;
  auto vid = [&](int i, int j) {
    i %= W;
    return b.centre_row ? (j == 0 ? 0 : 1 + (j - 1) * W + i) : j * W + i;
  };
  // (s,t) per grid column and row: W+1 columns when the grid closes round (the seam has s = 0
  // on one side, 1 on the other); t = 1 at row 0. A disc's centre takes row 0's values, one
  // per fan triangle, at s = (i + 1/2)/W.
  const int Wc = b.wrap_x ? W + 1 : W;
  const double sden = b.wrap_x ? W : W - 1;
  c.fvar_values.resize(std::size_t(Wc) * H);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < Wc; ++i) {
      const bool centre = b.centre_row && j == 0;
      c.fvar_values[std::size_t(j) * Wc + i] =
          Pv2{{float(centre ? std::min(i + 0.5, double(W)) / sden : i / sden),
               float(1.0 - double(j) / (H - 1))}};
    }
  auto fvar = [&](int i, int j) { return j * Wc + i; };
  const int columns = b.wrap_x ? W : W - 1;
  const std::size_t faces = std::size_t(columns) * (H - 1);
  c.face_sizes.reserve(faces);
  c.face_verts.reserve(faces * 4);
  c.fvar_index.reserve(faces * 4);
  for (int j = 0; j + 1 < H; ++j)
    for (int i = 0; i < columns; ++i) {
      std::array<std::pair<int, int>, 4> corners;  // (vertex, fvar value), counter-clockwise
      int n = 4;
      if (b.centre_row && j == 0) {
        corners = {{{vid(i, 0), fvar(i, 0)},
                    {vid(i, 1), fvar(i, 1)},
                    {vid(i + 1, 1), fvar(i + 1, 1)},
                    {0, 0}}};
        n = 3;
      } else {
        corners = {{{vid(i, j), fvar(i, j)},
                    {vid(i, j + 1), fvar(i, j + 1)},
                    {vid(i + 1, j + 1), fvar(i + 1, j + 1)},
                    {vid(i + 1, j), fvar(i + 1, j)}}};
      }
      if (b.orientation < 0) std::reverse(corners.begin(), corners.begin() + n);
      c.face_sizes.push_back(n);
      for (int k = 0; k < n; ++k) {
        c.face_verts.push_back(corners[k].first);
        c.fvar_index.push_back(corners[k].second);
      }
    }
  return c;
}

}  // namespace

struct SurfaceSubdivider::Impl {
  int level = 1;
  int W = 0, H = 0;
  bool centre_row = false;
  std::unique_ptr<Far::TopologyRefiner> refiner;
  int cage_vertices = 0;
  std::vector<int> level_offset;  // first vertex of each level in the primvar buffers
  int refined_vertices = 0;
  // Output vertex o is refined vertex src[o] (the first refined_vertices are the identity).
  std::vector<int> src;
  std::vector<Vec2f> st;
  std::vector<std::array<int, 3>> tris;      // output indices
  std::vector<std::array<int, 3>> tris_ref;  // refined-vertex indices
  std::vector<int> vtri_offset, vtri;        // refined vertex -> incident triangles (CSR)
  std::vector<Pv3> pos;                      // all levels
  std::vector<Pv4> attr;                     // all levels
  std::vector<Vec3f> normal;                 // refined vertices
};

SurfaceSubdivider::SurfaceSubdivider(const BaseGrid& base, int level) : impl_(new Impl) {
  if (level < 0 || level > kMaxLevel)
    throw Error("subdivision level " + std::to_string(level) + " out of range 0.." +
                std::to_string(kMaxLevel));
  Impl& m = *impl_;
  m.level = level;
  m.W = base.width;
  m.H = base.height;
  m.centre_row = base.centre_row;
  const Cage cage = build_cage(base);
  m.cage_vertices = cage.vertices;

  Far::TopologyDescriptor desc;
  desc.numVertices = cage.vertices;
  desc.numFaces = int(cage.face_sizes.size());
  desc.numVertsPerFace = cage.face_sizes.data();
  desc.vertIndicesPerFace = cage.face_verts.data();
  Far::TopologyDescriptor::FVarChannel channel;
  channel.numValues = int(cage.fvar_values.size());
  channel.valueIndices = cage.fvar_index.data();
  desc.numFVarChannels = 1;
  desc.fvarChannels = &channel;
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  sdc.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_ALL);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  m.refiner.reset(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
  if (!m.refiner) throw Error("subdivision: OpenSubdiv rejected the surface's cage");
  if (level > 0) m.refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(level));

  // Primvar buffers for every level, and (s,t) refined once (face-varying, bilinear).
  int total = 0;
  for (int l = 0; l <= level; ++l) {
    m.level_offset.push_back(total);
    total += m.refiner->GetLevel(l).GetNumVertices();
  }
  m.pos.resize(total);
  m.attr.resize(total);
  int fv_total = 0;
  std::vector<int> fv_offset;
  for (int l = 0; l <= level; ++l) {
    fv_offset.push_back(fv_total);
    fv_total += m.refiner->GetLevel(l).GetNumFVarValues(0);
  }
  std::vector<Pv2> fv(fv_total);
  std::copy(cage.fvar_values.begin(), cage.fvar_values.end(), fv.begin());
  Far::PrimvarRefiner pr(*m.refiner);
  for (int l = 1; l <= level; ++l) {
    Pv2* s = fv.data() + fv_offset[l - 1];
    Pv2* d = fv.data() + fv_offset[l];
    pr.InterpolateFaceVarying(l, s, d, 0);
  }
  const Pv2* st_last = fv.data() + fv_offset[level];

  // Output vertices: one per refined vertex, plus a copy wherever a vertex has a second (s,t)
  // (the seam of a closed surface, a disc's centre); quads split into two triangles.
  const Far::TopologyLevel& last = m.refiner->GetLevel(level);
  const int nv = last.GetNumVertices();
  m.refined_vertices = nv;
  m.src.resize(nv);
  m.st.resize(nv);
  std::vector<int> owner(nv, -1);
  std::map<std::pair<int, int>, int> extra;
  for (int v = 0; v < nv; ++v) m.src[v] = v;
  auto out_index = [&](int v, int val) {
    if (owner[v] < 0) {
      owner[v] = val;
      m.st[v] = {st_last[val].v[0], st_last[val].v[1]};
      return v;
    }
    if (owner[v] == val) return v;
    auto [it, fresh] = extra.emplace(std::make_pair(v, val), int(m.src.size()));
    if (fresh) {
      m.src.push_back(v);
      m.st.push_back({st_last[val].v[0], st_last[val].v[1]});
    }
    return it->second;
  };
  // Triangles per face (quads split (0,1,2), (0,2,3)); the faces are read in parallel, the
  // output indices assigned in order.
  const int nf = last.GetNumFaces();
  std::vector<std::size_t> first_tri(std::size_t(nf) + 1, 0);
  for (int f = 0; f < nf; ++f) {
    const int n = last.GetFaceVertices(f).size();
    if (n != 3 && n != 4)
      throw Error("subdivision: unexpected face of " + std::to_string(n) + " vertices");
    first_tri[f + 1] = first_tri[f] + std::size_t(n - 2);
  }
  m.tris_ref.resize(first_tri[nf]);
  std::vector<std::array<int, 3>> tri_val(first_tri[nf]);
  parallel_for(
      0, nf,
      [&](int f0, int f1) {
        for (int f = f0; f < f1; ++f) {
          const auto fvs = last.GetFaceVertices(f);
          const auto fvals = last.GetFaceFVarValues(f, 0);
          const std::size_t t = first_tri[f];
          m.tris_ref[t] = {fvs[0], fvs[1], fvs[2]};
          tri_val[t] = {fvals[0], fvals[1], fvals[2]};
          if (fvs.size() == 4) {
            m.tris_ref[t + 1] = {fvs[0], fvs[2], fvs[3]};
            tri_val[t + 1] = {fvals[0], fvals[2], fvals[3]};
          }
        }
      },
      4096);
  m.tris.resize(m.tris_ref.size());
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) m.tris[t][k] = out_index(m.tris_ref[t][k], tri_val[t][k]);
  // Vertex -> triangles, for the normals.
  m.vtri_offset.assign(nv + 1, 0);
  for (const auto& t : m.tris_ref)
    for (int v : t) ++m.vtri_offset[v + 1];
  for (int v = 0; v < nv; ++v) m.vtri_offset[v + 1] += m.vtri_offset[v];
  m.vtri.resize(m.vtri_offset[nv]);
  std::vector<int> fill(m.vtri_offset.begin(), m.vtri_offset.end() - 1);
  for (int t = 0; t < int(m.tris_ref.size()); ++t)
    for (int v : m.tris_ref[t]) m.vtri[fill[v]++] = t;
  m.normal.resize(nv);
}

SurfaceSubdivider::~SurfaceSubdivider() = default;

int SurfaceSubdivider::level() const {
  return impl_->level;
}
std::size_t SurfaceSubdivider::cage_vertex_count() const {
  return impl_->cage_vertices;
}
std::size_t SurfaceSubdivider::vertex_count() const {
  return impl_->src.size();
}
std::size_t SurfaceSubdivider::triangle_count() const {
  return impl_->tris.size();
}

void SurfaceSubdivider::prepare(Mesh& out) const {
  out.resize_vertices(impl_->src.size());
  out.st = impl_->st;
  out.triangles = impl_->tris;
}

void SurfaceSubdivider::evaluate(const ShapedGrid& g, Mesh& out) {
  Impl& m = *impl_;
  if (g.width != m.W || g.height != m.H)
    throw Error("subdivision: the shaped grid is " + std::to_string(g.width) + "×" +
                std::to_string(g.height) + ", the cage was built for " + std::to_string(m.W) + "×" +
                std::to_string(m.H));
  if (out.vertex_count() != m.src.size() || out.triangles.size() != m.tris.size())
    throw Error("subdivision: the mesh was not prepared for this surface");
  // The cage: one vertex per grid point; a disc's centre row is averaged into one vertex.
  const int W = m.W, H = m.H;
  auto load = [&](int cage, std::size_t k, double w) {
    const Vec3f& p = g.position[k];
    const Vec3f& v = g.velocity[k];
    Pv3& P = m.pos[cage];
    Pv4& A = m.attr[cage];
    P.v[0] += float(w * p.x), P.v[1] += float(w * p.y), P.v[2] += float(w * p.z);
    A.v[0] += float(w * v.x), A.v[1] += float(w * v.y), A.v[2] += float(w * v.z);
    A.v[3] += float(w * g.foam[k]);
  };
  const int first_row = m.centre_row ? 1 : 0;
  parallel_for(first_row, H, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < W; ++i) {
        const int c = m.centre_row ? 1 + (j - 1) * W + i : j * W + i;
        m.pos[c].Clear();
        m.attr[c].Clear();
        load(c, std::size_t(j) * W + i, 1.0);
      }
  });
  if (m.centre_row) {
    m.pos[0].Clear();
    m.attr[0].Clear();
    for (int i = 0; i < W; ++i) load(0, std::size_t(i), 1.0 / W);
  }
  // Refine level by level; positions and the other primvars in parallel.
  Far::PrimvarRefiner pr(*m.refiner);
  parallel_invoke(
      [&] {
        for (int l = 1; l <= m.level; ++l) {
          Pv3* d = m.pos.data() + m.level_offset[l];
          pr.Interpolate(l, m.pos.data() + m.level_offset[l - 1], d);
        }
      },
      [&] {
        for (int l = 1; l <= m.level; ++l) {
          Pv4* d = m.attr.data() + m.level_offset[l];
          pr.Interpolate(l, m.attr.data() + m.level_offset[l - 1], d);
        }
      });
  const Pv3* P = m.pos.data() + m.level_offset[m.level];
  const Pv4* A = m.attr.data() + m.level_offset[m.level];
  auto p3 = [&](int v) { return Vec3f{P[v].v[0], P[v].v[1], P[v].v[2]}; };
  // Area-weighted vertex normals of the refined triangles.
  const int nv = m.refined_vertices;
  parallel_for(
      0, nv,
      [&](int v0, int v1) {
        for (int v = v0; v < v1; ++v) {
          Vec3f n{0, 0, 0};
          for (int k = m.vtri_offset[v]; k < m.vtri_offset[v + 1]; ++k) {
            const auto& t = m.tris_ref[m.vtri[k]];
            const Vec3f a = p3(t[0]);
            n += cross(p3(t[1]) - a, p3(t[2]) - a);
          }
          m.normal[v] = normalize(n, Vec3f(g.up));
        }
      },
      4096);
  const int no = int(m.src.size());
  parallel_for(
      0, no,
      [&](int o0, int o1) {
        for (int o = o0; o < o1; ++o) {
          const int v = m.src[o];
          out.position[o] = p3(v);
          out.normal[o] = m.normal[v];
          out.velocity[o] = {A[v].v[0], A[v].v[1], A[v].v[2]};
          out.foam[o] = std::clamp(A[v].v[3], 0.0f, 1.0f);
        }
      },
      4096);
}

}  // namespace wc
