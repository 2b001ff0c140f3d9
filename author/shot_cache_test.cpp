// The per-shot cache (author/shot_cache.h): a cached blend's weights and frames are bit-identical
// to the ones computed in the process, a second process-equivalent lookup loads instead of
// computing, and the key changes with the definition, a named input's definition and a patch
// file's content.
#include "author/shot_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <tuple>

#include "author/blend.h"
#include "author/composite.h"
#include "author/extend.h"
#include "author/test_water.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "wc_shot_cache.XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Restores "no cache" whatever a test did.
struct CacheDir {
  explicit CacheDir(const fs::path& d) { set_shot_cache_dir(d); }
  ~CacheDir() { set_shot_cache_dir(std::nullopt); }
};

bool same_bits(const Field& a, const Field& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool same_bits(const PatchFrame& a, const PatchFrame& b) {
  for (int c = 0; c < kPatchChannels; ++c)
    if (!same_bits(channel(a, c), channel(b, c))) return false;
  return true;
}

PatchSourcePtr water(int x) {
  return test::real_patch("video/flowing_water_100x100.mp4", x, 10, 40, 32, 1, 24, 10.0);
}

TEST(ShotCache, CachedWeightsAreBitIdenticalAndLoadedTheSecondTime) {
  const TempDir tmp;
  const CacheDir on(tmp.path);
  const PatchSourcePtr a = water(5), b = water(40);
  Field alpha(12, 32);
  for (int y = 0; y < 32; ++y)
    for (int i = 0; i < 12; ++i) alpha(i, y) = float(i / 12.0);
  auto compute = [&] {
    return corrected_blend_weights(*a, Region{28, 0, 12, 32}, *b, Region{0, 0, 12, 32}, alpha, 24,
                                   true);
  };
  const BlendWeights direct = compute();
  const ShotCacheCounts c0 = shot_cache_counts();
  const BlendWeights first = cached_blend_weights("k1", 12, 32, compute);
  const ShotCacheCounts c1 = shot_cache_counts();
  EXPECT_EQ(c1.computed, c0.computed + 1);
  EXPECT_TRUE(fs::is_regular_file(tmp.path / "blend-k1.exr"));
  int calls = 0;
  const BlendWeights second = cached_blend_weights("k1", 12, 32, [&] {
    ++calls;
    return compute();
  });
  EXPECT_EQ(calls, 0) << "the entry was recomputed, not loaded";
  EXPECT_EQ(shot_cache_counts().loaded, c1.loaded + 1);
  for (int c = 0; c < kPatchChannels; ++c) {
    EXPECT_TRUE(same_bits(direct.wa[c], first.wa[c]) && same_bits(direct.wa[c], second.wa[c]));
    EXPECT_TRUE(same_bits(direct.wb[c], second.wb[c]));
    EXPECT_TRUE(same_bits(direct.c[c], second.c[c]));
  }
  // An entry of another size (a foreign or stale file under the name) is recomputed.
  calls = 0;
  cached_blend_weights("k1", 11, 32, [&] {
    ++calls;
    Field a2(11, 32);
    return corrected_blend_weights(*a, Region{29, 0, 11, 32}, *b, Region{0, 0, 11, 32}, a2, 24,
                                   true);
  });
  EXPECT_EQ(calls, 1);
}

TEST(ShotCache, BlendAndCompositeFramesMatchTheUncachedOnes) {
  const PatchSourcePtr a = water(5), b = water(40);
  const auto plain_blend = make_blend(a, b, BlendAxis::X, 12, true);
  const auto plain_comp = make_composite(
      a, test::real_patch("video/flowing_water_100x100.mp4", 50, 50, 20, 16, 1, 24, 10.0), 10, 8,
      CompositeMode::Gradient);
  const PatchFrame ref_b = plain_blend->frame(7), ref_c = plain_comp->frame(7);
  const TempDir tmp;
  const CacheDir on(tmp.path);
  for (int process = 0; process < 2; ++process) {  // computes, then loads
    const ShotCacheCounts before = shot_cache_counts();
    const auto blend = make_blend(a, b, BlendAxis::X, 12, true, "b");
    const auto comp = make_composite(
        a, test::real_patch("video/flowing_water_100x100.mp4", 50, 50, 20, 16, 1, 24, 10.0), 10, 8,
        CompositeMode::Gradient, 0.5, 0.5, 1.0, 1.0, "c");
    EXPECT_TRUE(same_bits(blend->frame(7), ref_b));
    EXPECT_TRUE(same_bits(comp->frame(7), ref_c));
    const ShotCacheCounts after = shot_cache_counts();
    EXPECT_EQ(after.computed - before.computed, process == 0 ? 2 : 0);
    EXPECT_EQ(after.loaded - before.loaded, process == 0 ? 0 : 2);
  }
}

TEST(ShotCache, ExtendSeamsAreCachedAndFramesUnchanged) {
  const PatchSourcePtr a = water(5);  // 40x32, 24 frames
  // Tiled directly; the tree of blends (the overlaps of a copy meet).
  for (const auto& [overlap, w, h] : {std::tuple{8, 90, 60}, std::tuple{24, 56, 40}}) {
    const auto plain = make_extend(a, w, h, overlap, 3, -1);
    const PatchFrame ref = plain->frame(5);
    const TempDir tmp;
    const CacheDir on(tmp.path);
    for (int process = 0; process < 2; ++process) {
      const ShotCacheCounts before = shot_cache_counts();
      const auto e = make_extend(a, w, h, overlap, 3, -1, "e");
      EXPECT_TRUE(same_bits(e->frame(5), ref)) << "overlap " << overlap;
      const ShotCacheCounts after = shot_cache_counts();
      EXPECT_GT(process == 0 ? after.computed - before.computed : after.loaded - before.loaded,
                1);  // several seams
      EXPECT_EQ(process == 0 ? after.loaded - before.loaded : after.computed - before.computed, 0);
    }
  }
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(ShotCache, KeyFollowsDefinitionNamedInputsAndPatchFiles) {
  const TempDir tmp;
  fs::create_directories(tmp.path / "pa");
  fs::create_directories(tmp.path / "pb");
  write_file(tmp.path / "pa" / "patch.json", "{}");
  write_file(tmp.path / "pa" / "height.0001.exr", "abc");
  write_file(tmp.path / "pb" / "patch.json", "{}");
  const Json sources = Json::parse(R"({"a": "pa", "b": {"op": "patch", "path": "pb"},
                                       "c": {"op": "crop", "input": "a", "x": 1, "y": 1}})");
  const Json def = Json::parse(R"({"op": "blend", "inputs": ["c", "b"], "overlap": 4})");
  EXPECT_EQ(shot_cache_key(def, &sources, tmp.path), "") << "no cache folder: no key";
  const CacheDir on(tmp.path / "cache");
  const std::string k = shot_cache_key(def, &sources, tmp.path);
  EXPECT_EQ(k.size(), 16u);
  EXPECT_EQ(shot_cache_key(def, &sources, tmp.path), k) << "a key is a pure function";
  Json def2 = def;
  def2["overlap"] = 5;
  EXPECT_NE(shot_cache_key(def2, &sources, tmp.path), k) << "the definition";
  Json sources2 = sources;
  sources2["c"]["x"] = 2;
  EXPECT_NE(shot_cache_key(def, &sources2, tmp.path), k) << "a named input's definition";
  write_file(tmp.path / "pa" / "height.0001.exr", "abcd");  // a re-run recon: new content
  const std::string k2 = shot_cache_key(def, &sources, tmp.path);
  EXPECT_NE(k2, k) << "a patch file read through two names";
  write_file(tmp.path / "pb" / "height.0001.exr", "x");  // a frame added to b
  EXPECT_NE(shot_cache_key(def, &sources, tmp.path), k2);
  write_file(tmp.path / "pb" / ".height.0002.exr.tmp", "x");  // a temporary: not content
  const std::string k3 = shot_cache_key(def, &sources, tmp.path);
  fs::remove(tmp.path / "pb" / ".height.0002.exr.tmp");
  EXPECT_EQ(shot_cache_key(def, &sources, tmp.path), k3);
}

}  // namespace
}  // namespace wc
