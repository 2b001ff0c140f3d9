// Patch files: EXR frame round trip (channel names, types, values bit-exact) and patch.json
// round trip and rejection.
#include "core/patch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include <half.h>
#include "core/error.h"
#include "core/exr_io.h"
#include "core/field_memory.h"
#include "tests/support/errors.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

using test_support::error_of;
using test_support::TempDir;

PatchFrame random_frame(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(-3.0f, 3.0f), d01(0.0f, 1.0f);
  PatchFrame f(w, h);
  for (Field* c : {&f.height, &f.sfs, &f.u, &f.v})
    for (std::size_t i = 0; i < c->size(); ++i) c->data()[i] = d(rng);
  for (std::size_t i = 0; i < f.foam.size(); ++i) f.foam.data()[i] = d01(rng);
  return f;
}

bool bit_equal(const Field& a, const Field& b) {
  return a.same_size(b) && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(PatchFrame, ExrRoundTripIsBitExactWithTheRightChannels) {
  TempDir d("wc_patch");
  const PatchFrame f = random_frame(37, 23, 1);
  const fs::path p = d.path / "frame.0001.exr";
  write_patch_frame(p, f);

  const ExrImage img = read_exr(p);
  ASSERT_EQ(img.channels.size(), 5u);
  EXPECT_EQ(img.types.at("height"), ChannelType::Float);
  EXPECT_EQ(img.types.at("sfs"), ChannelType::Float);
  EXPECT_EQ(img.types.at("vel.u"), ChannelType::Float);
  EXPECT_EQ(img.types.at("vel.v"), ChannelType::Float);
  EXPECT_EQ(img.types.at("foam"), ChannelType::Half);

  const PatchFrame g = read_patch_frame(p, 37, 23);
  EXPECT_TRUE(bit_equal(f.height, g.height));
  EXPECT_TRUE(bit_equal(f.sfs, g.sfs));
  EXPECT_TRUE(bit_equal(f.u, g.u));
  EXPECT_TRUE(bit_equal(f.v, g.v));
  // Foam is half: equal to the value rounded to half.
  for (std::size_t i = 0; i < f.foam.size(); ++i)
    EXPECT_EQ(g.foam.data()[i], float(half(f.foam.data()[i])));
  EXPECT_NEAR(g.foam.data()[5], f.foam.data()[5], 1e-3);
}

TEST(PatchFrame, RejectsWrongSizeAndNonFiniteValues) {
  TempDir d("wc_patch");
  PatchFrame f = random_frame(8, 6, 2);
  write_patch_frame(d.path / "a.exr", f);
  EXPECT_THROW(read_patch_frame(d.path / "a.exr", 8, 7), Error);
  f.u(3, 2) = NAN;
  write_patch_frame(d.path / "b.exr", f);
  try {
    read_patch_frame(d.path / "b.exr", 8, 6);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("vel.u"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(3,2)"), std::string::npos) << e.what();
  }
  std::ofstream(d.path / "c.exr") << "not an exr";
  EXPECT_THROW(read_patch_frame(d.path / "c.exr", 8, 6), Error);
  EXPECT_THROW(read_patch_frame(d.path / "missing.exr", 8, 6), Error);
}

// A frame of the wrong size is refused from its header, before its pixels take memory; a header
// whose attribute claims more bytes than the file holds is refused before OpenEXR reads it.
TEST(PatchFrame, RefusesWrongSizesAndDamagedHeadersBeforeTakingMemory) {
  TempDir d("wc_patch");
  const PatchFrame big(1024, 1024);  // 5 channels of 4 MiB: the pool would map a chunk
  write_patch_frame(d.path / "big.exr", big);
  release_field_memory();
  const FieldMemoryStats before = field_memory_stats();
  const std::string wrong = error_of([&] { read_patch_frame(d.path / "big.exr", 16, 12); });
  EXPECT_NE(wrong.find("frame is 1024x1024, patch.json says 16x12"), std::string::npos) << wrong;
  EXPECT_EQ(field_memory_stats().mapped, before.mapped);
  EXPECT_EQ(field_memory_stats().live, before.live);

  // Magic, version 2, then an attribute "junk" of type "blob" claiming 2^31 - 1 bytes.
  const unsigned char head[] = {0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0};
  std::ofstream out(d.path / "damaged.exr", std::ios::binary);
  out.write(reinterpret_cast<const char*>(head), sizeof head);
  out << "junk" << '\0' << "blob" << '\0';
  const unsigned char size[] = {0xff, 0xff, 0xff, 0x7f};
  out.write(reinterpret_cast<const char*>(size), sizeof size);
  out << "0123456789";
  out.close();
  const std::string damaged = error_of([&] { read_patch_frame(d.path / "damaged.exr", 16, 12); });
  EXPECT_NE(damaged.find("damaged EXR header (attribute junk claims 2147483647"), std::string::npos)
      << damaged;
}

TEST(PatchInfo, JsonRoundTrip) {
  PatchInfo a;
  a.width = 352;
  a.height = 288;
  a.frames = 3;
  a.fps = 25;
  a.source = {{"video", "pot.avi"}, {"roi", {1, 2, 3, 4}}};
  a.method = "multilayer";
  a.parameters = {{"alpha", 1.0}, {"epsilon", 0.001}};
  a.ed_per_frame = {0.0, 0.25, 0.125};
  a.seconds = 1.5;
  a.extra_metrics = {{"layers", 3}};
  const Json j = patch_info_to_json(a);
  EXPECT_EQ(j["format"], "watercast-patch");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["metrics"]["ed_per_frame"].size(), 3u);
  const PatchInfo b = patch_info_from_json(Json::parse(j.dump()), "p.json");
  EXPECT_EQ(b.width, 352);
  EXPECT_EQ(b.height, 288);
  EXPECT_EQ(b.frames, 3);
  EXPECT_EQ(b.fps, 25);
  EXPECT_EQ(b.source, a.source);
  EXPECT_EQ(b.method, "multilayer");
  EXPECT_EQ(b.parameters, a.parameters);
  EXPECT_EQ(b.ed_per_frame, a.ed_per_frame);
  EXPECT_EQ(b.seconds, 1.5);
  EXPECT_EQ(b.extra_metrics, a.extra_metrics);
}

void expect_rejected(const std::string& text, const std::string& field) {
  try {
    patch_info_from_json(Json::parse(text), "p/patch.json");
    ADD_FAILURE() << "accepted " << text;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("p/patch.json: ", 0), 0u) << m;
    EXPECT_NE(m.find(field), std::string::npos) << m << " should name " << field;
  }
}

TEST(PatchInfo, RejectsEachBadField) {
  const auto base = [] {
    return Json{{"format", "watercast-patch"},
                {"version", 1},
                {"width", 4},
                {"height", 3},
                {"frames", 2},
                {"fps", 25.0}};
  };
  Json j = base();
  j["width"] = "wide";
  expect_rejected(j.dump(), "width: expected an integer");
  j = base();
  j.erase("height");
  expect_rejected(j.dump(), "height: missing");
  j = base();
  j["frames"] = 0;
  expect_rejected(j.dump(), "frames: expected an integer in");
  j = base();
  j["fps"] = -1;
  expect_rejected(j.dump(), "fps");
  j = base();
  j["format"] = "something";
  expect_rejected(j.dump(), "format");
  j = base();
  j["version"] = 7;
  expect_rejected(j.dump(), "version");
  j = base();
  j["colour"] = "blue";
  expect_rejected(j.dump(), "colour: unknown key");
  j = base();
  j["metrics"] = {{"ed_per_frame", {0.1}}};
  expect_rejected(j.dump(), "metrics.ed_per_frame");
  j = base();
  j["metrics"] = {{"ed_per_frame", {0.1, "x"}}};
  expect_rejected(j.dump(), "metrics.ed_per_frame[1]: expected a number");
  j = base();
  j["width"] = 1e300;
  expect_rejected(j.dump(), "width");
  expect_rejected("[1,2]", "expected an object");
}

TEST(Patch, WriterIsAtomicAndReaderReadsFramesLazily) {
  TempDir d("wc_patch");
  const fs::path dir = d.path / "pot";
  {
    PatchWriter w(dir, 9, 5);
    w.write(1, random_frame(9, 5, 1));
    w.write(2, random_frame(9, 5, 2));
    EXPECT_FALSE(fs::exists(dir));  // nothing visible until finish()
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_TRUE(fs::is_empty(d.path));
  {
    PatchWriter w(dir, 9, 5);
    w.write(1, random_frame(9, 5, 1));
    w.write(2, random_frame(9, 5, 2));
    PatchInfo info;
    info.frames = 2;
    info.ed_per_frame = {0, 0.5};
    w.finish(info);
  }
  PatchReader r(dir);
  EXPECT_EQ(r.info().width, 9);
  EXPECT_EQ(r.info().frames, 2);
  EXPECT_TRUE(bit_equal(r.frame(2).height, random_frame(9, 5, 2).height));
  EXPECT_THROW(r.frame(3), Error);
}

TEST(Patch, WriterRefusesNonFiniteFrames) {
  TempDir d("wc_patch");
  PatchWriter w(d.path / "p", 4, 4);
  PatchFrame f = random_frame(4, 4, 3);
  f.height(1, 2) = INFINITY;
  try {
    w.write(1, f);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("(1,2)"), std::string::npos);
  }
}

}  // namespace
}  // namespace wc
