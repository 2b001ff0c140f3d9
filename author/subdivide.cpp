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

#include "author/cage_limit.h"
#include "author/disc_cage.h"
#include "author/subdivide_prefilter.h"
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

// The cage of a W×H grid: faces, vertex indices, face-varying (s,t) values. Row j keeps
// row_count[j] vertices: the grid's W columns, but on a disc the centre (one vertex) and the
// rings near it (fewer, disc_cage.h), whose vertex i lies at column x = i W / row_count[j].
struct Cage {
  int vertices = 0;
  std::vector<int> row_count, row_start;  // per grid row
  std::vector<int> face_sizes, face_verts, fvar_index;
  std::vector<Pv2> fvar_values;
};

// Vertex i of a reduced ring of n on a row of W points lies at column x = i W / n, between
// points k0 and k1 = k0 + 1 (round), a = x - k0 of the way. Position and velocity take the
// circle's weights (slerp: exact on the base's circle, whose points turn with θ), foam the
// linear ones (1 - a, a).
struct RingWeights {
  int k0 = 0, k1 = 0;
  double a = 0, w0 = 1, w1 = 0;
};

RingWeights ring_weights(int i, int n, int W) {
  RingWeights r;
  const double x = double(i) * W / n;
  r.k0 = std::min(int(std::floor(x)), W - 1);
  r.k1 = (r.k0 + 1) % W;
  r.a = x - r.k0;
  const double d = 2 * M_PI / W;
  r.w0 = std::sin((1 - r.a) * d) / std::sin(d);
  r.w1 = std::sin(r.a * d) / std::sin(d);
  return r;
}

Cage build_cage(const BaseGrid& b) {
  const int W = b.width, H = b.height;
  Cage c;
  c.row_count = b.centre_row ? disc_ring_counts(W, H) : std::vector<int>(std::size_t(H), W);
  c.row_start.assign(std::size_t(H), 0);
  int next = 0;
  for (int j = 0; j < H; ++j) {
    c.row_start[std::size_t(j)] = next;
    next += c.row_count[std::size_t(j)];
  }
  c.vertices = next;
  auto count = [&](int j) { return c.row_count[std::size_t(j)]; };
  auto vid = [&](int i, int j) { return c.row_start[std::size_t(j)] + i % count(j); };
  // (s,t) per row: count + 1 values when the grid closes round (the seam has s = 0 on one side,
  // 1 on the other), s = i / count (i / (W-1) on an open grid); t = 1 at row 0. A disc's centre
  // takes one value per fan triangle, at the middle of its segment.
  const int extra = b.wrap_x ? 1 : 0;
  std::vector<int> fv_start(std::size_t(H) + 1, 0);
  for (int j = 0; j < H; ++j) {
    const bool centre = b.centre_row && j == 0;
    const int n = centre ? count(1) : count(j);
    const double sden = b.wrap_x ? n : W - 1;
    const float t = float(1.0 - double(j) / (H - 1));
    for (int i = 0; i < n + (centre ? 0 : extra); ++i)
      c.fvar_values.push_back(Pv2{{float(((centre ? 0.5 : 0.0) + i) / sden), t}});
    fv_start[std::size_t(j) + 1] = int(c.fvar_values.size());
  }
  auto fvar = [&](int i, int j) { return fv_start[std::size_t(j)] + i; };
  std::vector<std::pair<int, int>> corners;  // (vertex, fvar value), counter-clockwise
  auto add_face = [&] {
    if (b.orientation < 0) std::reverse(corners.begin(), corners.end());
    c.face_sizes.push_back(int(corners.size()));
    for (const auto& [v, fv] : corners) {
      c.face_verts.push_back(v);
      c.fvar_index.push_back(fv);
    }
  };
  for (int j = 0; j + 1 < H; ++j) {
    const int na = count(j), nb = count(j + 1);
    if (b.centre_row && j == 0) {
      for (int i = 0; i < nb; ++i) {
        corners = {{0, fvar(i, 0)}, {vid(i, 1), fvar(i, 1)}, {vid(i + 1, 1), fvar(i + 1, 1)}};
        add_face();
      }
    } else if (na == nb) {
      const int columns = b.wrap_x ? W : W - 1;
      for (int i = 0; i < columns; ++i) {
        corners = {{vid(i, j), fvar(i, j)},
                   {vid(i, j + 1), fvar(i, j + 1)},
                   {vid(i + 1, j + 1), fvar(i + 1, j + 1)},
                   {vid(i + 1, j), fvar(i + 1, j)}};
        add_face();
      }
    } else {
      // A disc's rings with different counts (disc_cage.h), radius in rows.
      const double r = b.radius0_rows + j;
      for (const auto& f : zip_rings(na, r, nb, r + 1)) {
        corners.clear();
        for (const RingCorner& k : f) {
          const int row = k.outer ? j + 1 : j;
          corners.push_back({vid(k.index, row), fvar(k.index, row)});
        }
        // Corner 0 stays first through add_face's reversal (a quad's split is 0-2).
        if (b.orientation < 0) std::rotate(corners.begin(), corners.begin() + 1, corners.end());
        add_face();
      }
    }
  }
  return c;
}

// evaluate() at level 0 without a centre row: the cage is the grid (cage vertex j W + i is
// grid point (i, j)), and the written vertices are its values as evaluate() leaves them in
// the cage buffers (0 + x: a -0 becomes +0, as the cage's accumulation makes it), read
// straight from the shaped grid; the normals go straight into the mesh (a seam copy takes its
// vertex's). vtri_offset, vtri, tris: the refined vertex -> triangles lists and triangles;
// src: output vertex -> refined vertex.
void evaluate_grid(const ShapedGrid& g, const std::vector<int>& vtri_offset,
                   const std::vector<int>& vtri, const std::vector<std::array<int, 3>>& tris,
                   const std::vector<int>& src, int refined_vertices, Mesh& out) {
  auto p3 = [&](int v) {
    const Vec3f& p = g.position[std::size_t(v)];
    return Vec3f{0.f + p.x, 0.f + p.y, 0.f + p.z};
  };
  const int nv = refined_vertices;
  parallel_for(
      0, nv,
      [&](int v0, int v1) {
        for (int v = v0; v < v1; ++v) {
          Vec3f n{0, 0, 0};
          for (int k = vtri_offset[std::size_t(v)]; k < vtri_offset[std::size_t(v) + 1]; ++k) {
            const auto& t = tris[std::size_t(vtri[std::size_t(k)])];
            const Vec3f a = p3(t[0]);
            n += cross(p3(t[1]) - a, p3(t[2]) - a);
          }
          out.normal[std::size_t(v)] = normalize(n, Vec3f(g.up));
        }
      },
      4096);
  const int no = int(src.size());
  parallel_for(
      0, no,
      [&](int o0, int o1) {
        for (int o = o0; o < o1; ++o) {
          const std::size_t v = std::size_t(src[std::size_t(o)]);
          const Vec3f& u = g.velocity[v];
          out.position[std::size_t(o)] = p3(int(v));
          if (o >= nv) out.normal[std::size_t(o)] = out.normal[v];
          out.velocity[std::size_t(o)] = {0.f + u.x, 0.f + u.y, 0.f + u.z};
          out.foam[std::size_t(o)] = std::clamp(0.f + g.foam[v], 0.0f, 1.0f);
        }
      },
      4096);
}

}  // namespace

// The last level's faces and face-varying values: OpenSubdiv's refined level, or (level 0 on a
// grid, no refiner) the cage's own faces.
class LastLevel {
 public:
  LastLevel(const Far::TopologyLevel* level, const Cage& cage) : level_(level), cage_(cage) {
    if (level_) return;
    face_start_.resize(cage.face_sizes.size() + 1, 0);
    for (std::size_t f = 0; f < cage.face_sizes.size(); ++f)
      face_start_[f + 1] = face_start_[f] + cage.face_sizes[f];
  }
  int GetNumVertices() const { return level_ ? level_->GetNumVertices() : cage_.vertices; }
  int GetNumFaces() const { return level_ ? level_->GetNumFaces() : int(cage_.face_sizes.size()); }
  Far::ConstIndexArray GetFaceVertices(int f) const {
    return level_ ? level_->GetFaceVertices(f) : cage_array(cage_.face_verts, f);
  }
  Far::ConstIndexArray GetFaceFVarValues(int f, int channel) const {
    return level_ ? level_->GetFaceFVarValues(f, channel) : cage_array(cage_.fvar_index, f);
  }

 private:
  Far::ConstIndexArray cage_array(const std::vector<int>& v, int f) const {
    const int n = cage_.face_sizes[std::size_t(f)];
    return Far::ConstIndexArray(v.data() + face_start_[std::size_t(f)], n);
  }
  const Far::TopologyLevel* level_;
  const Cage& cage_;
  std::vector<int> face_start_;
};

struct SurfaceSubdivider::Impl {
  int level = 1;
  int W = 0, H = 0;
  bool centre_row = false, wrap_x = false;
  std::unique_ptr<Far::TopologyRefiner> refiner;
  int cage_vertices = 0;
  std::vector<int> row_count, row_start;  // the cage's rows (build_cage)
  std::vector<int> level_offset;          // first vertex of each level in the primvar buffers
  int refined_vertices = 0;
  // Output vertex o is refined vertex src[o] (the first refined_vertices are the identity).
  std::vector<int> src;
  std::vector<Vec2f> st;
  std::vector<std::array<int, 3>> tris;      // output indices
  std::vector<std::array<int, 3>> tris_ref;  // refined-vertex indices
  std::vector<int> vtri_offset, vtri;        // refined vertex -> incident triangles (CSR)
  std::vector<Pv3> pos;                      // all levels
  std::vector<Pv4> attr;                     // all levels
  std::vector<Pv3> pos_limit;                // the last level's vertices on the limit surface
  std::vector<Pv4> attr_limit;
  std::vector<Vec3f> normal;  // refined vertices
  // A disc's cage at level >= 1: its exact limit operator, inverted per frame (cage_limit.h).
  std::unique_ptr<CageLimit> cage_limit;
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
  m.wrap_x = base.wrap_x;
  const Cage cage = build_cage(base);
  m.cage_vertices = cage.vertices;
  m.row_count = cage.row_count;
  m.row_start = cage.row_start;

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
  if (level > 0 && base.centre_row)
    m.cage_limit = std::make_unique<CageLimit>(cage.vertices, cage.face_sizes, cage.face_verts);
  // Level 0 on a grid without a centre row writes the shaped grid's own values (evaluate()):
  // no cage buffers, and no OpenSubdiv refiner (its topology tables for a million-vertex cage
  // were the largest allocation of the whole set-up, ~150 MB, only to be dropped): the faces,
  // vertices and (s, t) are the cage's own.
  const bool direct = level == 0 && !base.centre_row;
  if (!direct) {
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    m.refiner.reset(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
    if (!m.refiner) throw Error("subdivision: OpenSubdiv rejected the surface's cage");
    if (level > 0) {
      Far::TopologyRefiner::UniformOptions uniform(level);
      uniform.fullTopologyInLastLevel = true;  // PrimvarRefiner::Limit needs it
      m.refiner->RefineUniform(uniform);
    }
  }

  // Primvar buffers for every level, and (s,t) refined once (face-varying, bilinear).
  int total = 0;
  for (int l = 0; l <= level; ++l) {
    m.level_offset.push_back(total);
    total += direct ? cage.vertices : m.refiner->GetLevel(l).GetNumVertices();
  }
  if (!direct) {
    m.pos.resize(total);
    m.attr.resize(total);
  }
  int fv_total = 0;
  std::vector<int> fv_offset;
  for (int l = 0; l <= level; ++l) {
    fv_offset.push_back(fv_total);
    fv_total += direct ? int(cage.fvar_values.size()) : m.refiner->GetLevel(l).GetNumFVarValues(0);
  }
  std::vector<Pv2> fv(fv_total);
  std::copy(cage.fvar_values.begin(), cage.fvar_values.end(), fv.begin());
  if (!direct) {
    Far::PrimvarRefiner pr(*m.refiner);
    for (int l = 1; l <= level; ++l) {
      Pv2* s = fv.data() + fv_offset[l - 1];
      Pv2* d = fv.data() + fv_offset[l];
      pr.InterpolateFaceVarying(l, s, d, 0);
    }
  }
  const Pv2* st_last = fv.data() + fv_offset[level];

  // Output vertices: one per refined vertex, plus a copy wherever a vertex has a second (s,t)
  // (the seam of a closed surface, a disc's centre); quads split into two triangles.
  const LastLevel last(direct ? nullptr : &m.refiner->GetLevel(level), cage);
  const int nv = last.GetNumVertices();
  m.refined_vertices = nv;
  if (level > 0) {
    m.pos_limit.resize(nv);
    m.attr_limit.resize(nv);
  }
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
  // Triangles per face: quads split (0,1,2), (0,2,3) (a disc's zipped quads start at the
  // corner of their shorter diagonal, disc_cage.h); the faces are read in parallel, the
  // output indices assigned in order.
  const int nf = last.GetNumFaces();
  std::vector<std::size_t> first_tri(std::size_t(nf) + 1, 0);
  for (int f = 0; f < nf; ++f) {
    const int n = last.GetFaceVertices(f).size();
    if (n < 3 || n > 4)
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
          std::size_t t = first_tri[f];
          const int n = fvs.size();
          auto tri = [&](int a, int b, int c) {
            m.tris_ref[t] = {fvs[a], fvs[b], fvs[c]};
            tri_val[t++] = {fvals[a], fvals[b], fvals[c]};
          };
          for (int k = 1; k + 1 < n; ++k) tri(0, k, k + 1);
        }
      },
      4096);
  m.tris.resize(m.tris_ref.size());
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) m.tris[t][k] = out_index(m.tris_ref[t][k], tri_val[t][k]);
  // Without seam copies the output triangles are the refined ones: one array for both.
  if (m.src.size() == std::size_t(nv)) std::vector<std::array<int, 3>>().swap(m.tris);
  // Vertex -> triangles, for the normals.
  m.vtri_offset.assign(nv + 1, 0);
  for (const auto& t : m.tris_ref)
    for (int v : t) ++m.vtri_offset[v + 1];
  for (int v = 0; v < nv; ++v) m.vtri_offset[v + 1] += m.vtri_offset[v];
  m.vtri.resize(m.vtri_offset[nv]);
  std::vector<int> fill(m.vtri_offset.begin(), m.vtri_offset.end() - 1);
  for (int t = 0; t < int(m.tris_ref.size()); ++t)
    for (int v : m.tris_ref[t]) m.vtri[fill[v]++] = t;
  if (!direct) m.normal.resize(nv);
  // Level 0 evaluates the cage itself (evaluate()): the refiner's topology is no longer needed.
  if (level == 0) m.refiner.reset();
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
  return impl_->tris_ref.size();
}

void SurfaceSubdivider::prepare(Mesh& out) const {
  out.resize_vertices(impl_->src.size());
  out.st = impl_->st;
  out.triangles = impl_->tris.empty() ? impl_->tris_ref : impl_->tris;
}

namespace {

// The cage's grid lines (subdivide_prefilter.h), the inverse of the limit where the cage is a
// regular grid (see SurfaceSubdivider::prefilter_cage).
struct CageRows {
  int W = 0, H = 0;
  bool wrap_x = false, centre_row = false;
  const std::vector<int>& row_count;
  const std::vector<int>& row_start;
};

void prefilter_lines(const CageRows& m, float* values, int components) {
  // Rows round (closed on a disc or ring), then columns; on a disc the columns from the first
  // row that keeps every column out (that row kept as it is).
  const int W = m.W, H = m.H, first = m.centre_row ? 1 : 0;
  const bool wrap = m.wrap_x;
  auto row = [&](int j) { return values + std::size_t(m.row_start[std::size_t(j)]) * components; };
  parallel_for(first, H, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      bspline_prefilter_line(row(j), components, m.row_count[std::size_t(j)], components, wrap);
  });
  int full = first;
  while (full < H && m.row_count[std::size_t(full)] != W) ++full;
  if (full >= H) return;
  parallel_for(0, W, [&](int i0, int i1) {
    for (int i = i0; i < i1; ++i)
      bspline_prefilter_line(row(full) + std::size_t(i) * components, std::size_t(components) * W,
                             H - full, components, false);
  });
}

}  // namespace

void SurfaceSubdivider::prefilter_cage(float* values, int components) {
  // A disc's centre and the zipped rings round it are no regular grid: there the lines are the
  // approximate inverse of the exact one (cage_limit.h).
  const Impl& m = *impl_;
  const CageRows rows{m.W, m.H, m.wrap_x, m.centre_row, m.row_count, m.row_start};
  if (m.cage_limit)
    m.cage_limit->solve(values, components, [&](float* v, int c) { prefilter_lines(rows, v, c); });
  else
    prefilter_lines(rows, values, components);
}

void SurfaceSubdivider::evaluate(const ShapedGrid& g, Mesh& out) {
  Impl& m = *impl_;
  if (g.width != m.W || g.height != m.H)
    throw Error("subdivision: the shaped grid is " + size_text(g.width, g.height) +
                ", the cage was built for " + size_text(m.W, m.H));
  if (out.vertex_count() != m.src.size() || out.triangles.size() != m.tris_ref.size())
    throw Error("subdivision: the mesh was not prepared for this surface");
  if (m.level == 0 && !m.centre_row)
    return evaluate_grid(g, m.vtri_offset, m.vtri, m.tris_ref, m.src, m.refined_vertices, out);
  // The cage: one vertex per grid point; a disc's centre row is averaged into one vertex and
  // the vertices of its reduced rings are interpolated along their row (ring_vertex).
  const int W = m.W, H = m.H;
  // Grid point k into cage vertex c: position and velocity with weight w, foam with wf.
  auto load = [&](int c, std::size_t k, double w, double wf) {
    const Vec3f& p = g.position[k];
    const Vec3f& v = g.velocity[k];
    Pv3& P = m.pos[c];
    Pv4& A = m.attr[c];
    P.v[0] += float(w * p.x), P.v[1] += float(w * p.y), P.v[2] += float(w * p.z);
    A.v[0] += float(w * v.x), A.v[1] += float(w * v.y), A.v[2] += float(w * v.z);
    A.v[3] += float(wf * g.foam[k]);
  };
  const int first_row = m.centre_row ? 1 : 0;
  parallel_for(first_row, H, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      const int n = m.row_count[std::size_t(j)];
      const std::size_t row = std::size_t(j) * W;
      // A reduced ring's vertices between two of its row's points (ring_weights): the part of
      // the circle the two weights miss goes to the ring's centre, the mean of its W points.
      Vec3d centre{0, 0, 0};
      if (n != W) {
        for (int k = 0; k < W; ++k) centre += Vec3d(g.position[row + k]);
        centre = centre / double(W);
      }
      for (int i = 0; i < n; ++i) {
        const int c = m.row_start[std::size_t(j)] + i;
        m.pos[c].Clear();
        m.attr[c].Clear();
        if (n == W) {
          load(c, row + i, 1.0, 1.0);
          continue;
        }
        const RingWeights rw = ring_weights(i, n, W);
        load(c, row + rw.k0, rw.w0, 1 - rw.a);
        load(c, row + rw.k1, rw.w1, rw.a);
        const double rest = 1.0 - rw.w0 - rw.w1;
        m.pos[c].v[0] += float(rest * centre.x);
        m.pos[c].v[1] += float(rest * centre.y);
        m.pos[c].v[2] += float(rest * centre.z);
      }
    }
  });
  if (m.centre_row) {
    m.pos[0].Clear();
    m.attr[0].Clear();
    for (int i = 0; i < W; ++i) load(0, std::size_t(i), 1.0 / W, 1.0 / W);
  }
  // Level 0 writes the cage itself: it is the authored grid, on the limit surface of its
  // prefiltered self by construction, so neither step is needed.
  const bool limit = m.level > 0;
  if (limit) {
    prefilter_cage(m.pos.data()->v, 3);
    prefilter_cage(m.attr.data()->v, 4);
  }
  // Refine level by level, then evaluate the last level's vertices on the limit surface;
  // positions and the other primvars in parallel.
  // (Level 0 has nothing to refine, and no refiner: see the constructor.)
  if (limit) {
    Far::PrimvarRefiner pr(*m.refiner);
    auto refine = [&](auto& levels, auto& on_limit) {  // positions, or the other primvars
      for (int l = 1; l <= m.level; ++l) {
        auto* d = levels.data() + m.level_offset[l];
        pr.Interpolate(l, levels.data() + m.level_offset[l - 1], d);
      }
      auto* lim = on_limit.data();
      pr.Limit(levels.data() + m.level_offset[m.level], lim);
    };
    parallel_invoke([&] { refine(m.pos, m.pos_limit); }, [&] { refine(m.attr, m.attr_limit); });
  }
  const Pv3* P = limit ? m.pos_limit.data() : m.pos.data();
  const Pv4* A = limit ? m.attr_limit.data() : m.attr.data();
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
