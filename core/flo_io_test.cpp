// Middlebury .flo reading and writing: a round trip, the real ground truth of
// ../shared/data/flow, and malformed files.
#include "core/flo_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/error.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wc_flo_io_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

TEST(FloIo, RoundTripIsExact) {
  FlowField f{Field(5, 3), Field(5, 3)};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) f.u(x, y) = 0.25f * x - y, f.v(x, y) = -1.5f * x * y + 0.125f;
  f.u(4, 2) = 1.5e9f;  // an unknown vector survives too
  const fs::path p = scratch("round.flo");
  write_flo(p, f);
  EXPECT_EQ(fs::file_size(p), 12u + 5u * 3u * 8u);
  const FlowField g = read_flo(p);
  ASSERT_EQ(g.u.width(), 5);
  ASSERT_EQ(g.u.height(), 3);
  for (std::size_t i = 0; i < f.u.size(); ++i) {
    EXPECT_EQ(g.u.data()[i], f.u.data()[i]);
    EXPECT_EQ(g.v.data()[i], f.v.data()[i]);
  }
  // Layout: tag "PIEH", width, height, then u, v interleaved by row.
  std::ifstream in(p, std::ios::binary);
  char tag[4];
  std::int32_t wh[2];
  float first[2];
  in.read(tag, 4);
  in.read(reinterpret_cast<char*>(wh), 8);
  in.read(reinterpret_cast<char*>(first), 8);
  EXPECT_EQ(std::string(tag, 4), "PIEH");
  EXPECT_EQ(wh[0], 5);
  EXPECT_EQ(wh[1], 3);
  EXPECT_EQ(first[0], f.u(0, 0));
  EXPECT_EQ(first[1], f.v(0, 0));
  fs::remove_all(p.parent_path());
}

struct Truth {
  const char* pair;
  int w, h;
  double max_motion;  // the largest known |w| lies below this (pixels)
};

TEST(FloIo, ReadsMiddleburyGroundTruth) {
  for (const Truth& t : {Truth{"RubberWhale", 584, 388, 5}, Truth{"Dimetrodon", 584, 388, 5},
                         Truth{"Grove2", 640, 480, 6}, Truth{"Venus", 420, 380, 10}}) {
    const FlowField f =
        read_flo(std::string(WATERCAST_SHARED_DATA) + "/flow/" + t.pair + "/flow10.flo");
    ASSERT_EQ(f.u.width(), t.w) << t.pair;
    ASSERT_EQ(f.u.height(), t.h) << t.pair;
    long known = 0;
    double max_mag = 0, sum = 0;
    for (std::size_t i = 0; i < f.u.size(); ++i) {
      const float u = f.u.data()[i], v = f.v.data()[i];
      if (std::fabs(u) > 1e9f || std::fabs(v) > 1e9f) continue;
      ASSERT_TRUE(std::isfinite(u) && std::isfinite(v)) << t.pair;
      ++known;
      max_mag = std::max(max_mag, std::hypot(double(u), double(v)));
      sum += std::hypot(double(u), double(v));
    }
    // Most vectors are known (RubberWhale and Dimetrodon mark a few percent unknown), the
    // motions are the benchmark's small ones (under 10 px), and not all zero.
    EXPECT_GT(known, long(0.9 * double(f.u.size()))) << t.pair;
    EXPECT_LT(max_mag, t.max_motion) << t.pair;
    EXPECT_GT(sum / double(known), 1.0) << t.pair;
  }
}

TEST(FloIo, RejectsMalformedFiles) {
  EXPECT_THROW(read_flo(scratch("missing.flo")), Error);
  const fs::path bad = scratch("bad.flo");
  { std::ofstream(bad, std::ios::binary) << "not a flow file at all"; }
  try {
    read_flo(bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.flo"), std::string::npos) << e.what();
  }
  // A valid header promising more data than the file holds.
  const fs::path cut = scratch("cut.flo");
  {
    std::ofstream o(cut, std::ios::binary);
    const float tag = 202021.25f;
    const std::int32_t w = 10, h = 10;
    o.write(reinterpret_cast<const char*>(&tag), 4);
    o.write(reinterpret_cast<const char*>(&w), 4);
    o.write(reinterpret_cast<const char*>(&h), 4);
    const float some[6] = {0, 0, 0, 0, 0, 0};
    o.write(reinterpret_cast<const char*>(some), sizeof some);
  }
  EXPECT_THROW(read_flo(cut), Error);
  fs::remove_all(bad.parent_path());
}

TEST(FloIo, FailedWriteLeavesNothing) {
  const FlowField f{Field(2, 2), Field(2, 2)};
  EXPECT_THROW(write_flo("/nonexistent-dir-for-wc-test/out.flo", f), Error);
  EXPECT_THROW(write_flo(scratch("mismatch.flo"), FlowField{Field(2, 2), Field(3, 2)}), Error);
  EXPECT_FALSE(fs::exists(scratch("mismatch.flo")));
  fs::remove_all(scratch("x").parent_path());
}

}  // namespace
}  // namespace wc
