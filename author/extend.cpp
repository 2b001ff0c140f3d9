// Extending a patch (thesis Section 4.3, Figure 4.8): loop it, tile copies in x with the
// damping-corrected blend (eqs. 4.1-4.5) until the width is reached, tile those rows in y the
// same way, crop to the size asked for. Every copy plays the loop from its own random start
// frame, so no frame shows the same motion at two places; a cyclic start is seamless because
// the loop is. The start frames are random but drawn apart from those of the neighbouring
// copies (best of several candidates), so two neighbours cannot start at nearly the same frame.
#include "author/extend.h"

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include "author/blend.h"
#include "author/crop.h"
#include "author/cyclic_shift.h"
#include "author/extend_tiles.h"
#include "author/loop.h"
#include "core/error.h"

namespace wc {
namespace {

// splitmix64: a fixed, portable sequence for the start frames (same seed, same frames).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
};

// Distance between two start frames on a loop of `period` frames.
int cyclic_distance(int a, int b, int period) {
  const int d = std::abs(a - b) % period;
  return std::min(d, period - d);
}

// Random start frames (1-based) for nx x ny copies, row by row. Each is the best of a few
// random candidates: the one farthest, in loop frames, from the starts of the nearest copies
// already placed (as many as a quarter of the loop's frames, so the distance can stay several
// frames), so copies near each other do not show nearly the same moment by chance.
// Deterministic for a seed.
std::vector<int> start_frames(int nx, int ny, int period, std::uint64_t seed) {
  constexpr int kCandidates = 8;
  const std::size_t keep = std::size_t(std::max(1, period / 4));
  SplitMix64 rng{seed};
  std::vector<int> s(std::size_t(nx) * ny, 0);
  for (int r = 0; r < ny; ++r)
    for (int i = 0; i < nx; ++i) {
      std::vector<std::pair<int, int>> placed;  // (squared distance in copies, start - 1)
      for (int k = 0; k < r * nx + i; ++k) {
        const int dr = k / nx - r, di = k % nx - i;
        placed.emplace_back(dr * dr + di * di, s[std::size_t(k)] - 1);
      }
      const std::size_t m = std::min(keep, placed.size());
      std::partial_sort(placed.begin(), placed.begin() + std::ptrdiff_t(m), placed.end());
      int best = 0, best_d = -1;
      for (int k = 0; k < (m == 0 ? 1 : kCandidates); ++k) {
        const int c = int(rng.next() % std::uint64_t(period));
        int d = period;
        for (std::size_t j = 0; j < m; ++j)
          d = std::min(d, cyclic_distance(c, placed[j].second, period));
        if (d > best_d) best = c, best_d = d;
      }
      s[std::size_t(r) * nx + i] = best + 1;
    }
  return s;
}

// Copies of extent `patch` overlapping by `overlap` needed to cover `target`.
int copies_needed(int target, int patch, int overlap) {
  if (target <= patch) return 1;
  const int step = patch - overlap;
  return 1 + (target - patch + step - 1) / step;
}

}  // namespace

PatchSourcePtr make_extend(PatchSourcePtr src, int width, int height, int overlap,
                           std::uint64_t seed, int loop_frames, const std::string& cache_key) {
  if (!src) throw Error("extend: missing patch");
  const int w = src->width(), h = src->height(), t = src->frames();
  if (width < 1 || height < 1)
    throw Error("extend size " + size_text(width, height) + " must be at least 1x1");
  if (width > 32768 || height > 32768)
    throw Error("extend size " + size_text(width, height) + " is larger than 32768 px");
  if (overlap < 1) throw Error("overlap " + std::to_string(overlap) + " must be at least 1 px");
  if (width > w && overlap >= w)
    throw Error("overlap " + std::to_string(overlap) + " is not narrower than the patch (" +
                std::to_string(w) + " px)");
  if (height > h && overlap >= h)
    throw Error("overlap " + std::to_string(overlap) + " is not shorter than the patch (" +
                std::to_string(h) + " px)");
  if (loop_frames < -1)
    throw Error("extend loop frames " + std::to_string(loop_frames) + " must be -1, 0 or more");
  const int k = loop_frames == -1 ? std::max(1, t / 5) : loop_frames;
  const PatchSourcePtr looped = k == 0 ? src : make_loop(src, k);
  const int nx = copies_needed(width, w, overlap), ny = copies_needed(height, h, overlap);
  std::vector<int> start = start_frames(nx, ny, looped->frames(), seed);
  // The copies' overlaps do not meet (the usual case): evaluated directly, in time linear in
  // the output (extend_tiles.h); otherwise the tree of blends, which reads blended columns.
  if ((nx == 1 || w >= 2 * overlap) && (ny == 1 || h >= 2 * overlap))
    return make_tiled_extension(looped, width, height, overlap, nx, ny, std::move(start),
                                cache_key);
  return make_extend_blend_tree(looped, width, height, overlap, nx, ny, start, cache_key);
}

PatchSourcePtr make_extend_blend_tree(PatchSourcePtr looped, int width, int height, int overlap,
                                      int nx, int ny, const std::vector<int>& start,
                                      const std::string& cache_key) {
  // One shot-cache entry per blend of the tree (author/shot_cache.h).
  auto key = [&](const std::string& part) { return cache_key.empty() ? "" : cache_key + part; };
  PatchSourcePtr all;
  for (int r = 0; r < ny; ++r) {
    PatchSourcePtr row = make_cyclic_shift(looped, start[std::size_t(r) * nx]);
    for (int i = 1; i < nx; ++i)
      row = make_blend(row, make_cyclic_shift(looped, start[std::size_t(r) * nx + i]), BlendAxis::X,
                       overlap, true, key("-x-" + std::to_string(r) + "-" + std::to_string(i)));
    all = r == 0
              ? row
              : make_blend(all, row, BlendAxis::Y, overlap, true, key("-y-" + std::to_string(r)));
  }
  if (all->width() == width && all->height() == height) return all;
  return make_crop(all, 0, 0, width, height);
}

PatchSourcePtr make_extend_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "width", "height", "overlap", "seed", "loop_frames"});
  PatchSourcePtr in = ref(def.at("input"));
  const int w = def.at("width").integer(1, 1 << 15);
  const int h = def.at("height").integer(1, 1 << 15);
  check_frame_memory(def, w, h);
  const int limit = std::min(in->width(), in->height()) - 1;
  if (limit < 1) def.at("input").fail("too small to tile");
  const int ov = def.at("overlap").integer(1, limit);
  const int seed = def.integer_or("seed", 1);
  const int lf = def.has("loop_frames") ? def.at("loop_frames").integer(-1, in->frames() / 2) : -1;
  const std::string key = ref.cache_key(def);  // author/shot_cache.h
  return guarded(def, [&] { return make_extend(in, w, h, ov, std::uint64_t(seed), lf, key); });
}

}  // namespace wc
