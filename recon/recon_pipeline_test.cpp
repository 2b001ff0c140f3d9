// The whole reconstruction on every real clip of ../shared/data/video (short
// frame ranges): it finishes, every value is finite, the velocities are not
// trivially zero, and the error of eq. 3.46 orders as the thesis's Figure 3.11
// (multilayer < advection <= basic).
#include "recon/recon_pipeline.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>

#include "core/error.h"
#include "core/image_io.h"
#include "core/patch.h"
#include "tests/support/temp_dir.h"
#include "tests/support/tolerances.h"

namespace wc {
namespace {

using test_support::TempDir;

namespace fs = std::filesystem;

const fs::path kVideo = fs::path(WATERCAST_SHARED_DATA) / "video";

double mean_of(const std::vector<double>& v, std::size_t from = 1) {
  if (v.size() <= from) return 0;
  return std::accumulate(v.begin() + std::ptrdiff_t(from), v.end(), 0.0) / double(v.size() - from);
}

// One clip of the data set with the crop that keeps only water (frames looked
// at first).
struct Clip {
  const char* file;
  std::optional<Roi> roi;
  bool temporal_mean;
};

void PrintTo(const Clip& c, std::ostream* os) {
  *os << c.file;
}

const Clip kClips[] = {
    {"boiling_pot_352x288.avi", Roi{56, 72, 232, 140}, true},  // the pot's rim cropped away
    {"river_boats_320x240.mp4", Roi{0, 128, 320, 112}, true},  // the bank at the top cropped
    {"lake_ripples_100x100.mp4", std::nullopt, true},
    {"flowing_water_100x100.mp4", std::nullopt, true},
    {"waterfall_128x128.mp4", std::nullopt, false},  // eq. 3.9 off: the mean shape is real
};

ReconOptions options_for(const Clip& c, const fs::path& out) {
  ReconOptions o;
  o.video = kVideo / c.file;
  o.output = out;
  o.roi = c.roi;
  o.frames = FrameRange{1, 12};
  o.temporal_mean = c.temporal_mean;
  o.compare = true;
  return o;
}

class EveryClip : public ::testing::TestWithParam<Clip> {};

TEST_P(EveryClip, ReconstructsFiniteMovingWaterAndEdOrdersAsFigure311) {
  const Clip& c = GetParam();
  TempDir tmp("wc_recon_test");
  const fs::path out = tmp.path / "patch";
  const ReconReport rep = run_recon(options_for(c, out));

  PatchReader patch(out);
  const PatchInfo& info = patch.info();
  EXPECT_EQ(info.frames, 12);
  EXPECT_EQ(info.method, "multilayer");
  if (c.roi) {
    EXPECT_EQ(info.width, c.roi->w);
    EXPECT_EQ(info.height, c.roi->h);
  }
  ASSERT_EQ(info.ed_per_frame.size(), 12u);
  double speed = 0, sfs_spread = 0;
  for (int t = 1; t <= info.frames; ++t) {
    const PatchFrame f = patch.frame(t);  // checks channels, size and finiteness
    for (std::size_t i = 0; i < f.u.size(); ++i) {
      speed += (std::abs(f.u.data()[i]) + std::abs(f.v.data()[i])) / double(f.u.size());
      sfs_spread += std::abs(f.sfs.data()[i]) / double(f.u.size());
    }
    EXPECT_TRUE(fs::is_regular_file(out / expand_frame_pattern("input.####.png", t)));
  }
  speed /= info.frames;
  sfs_spread /= info.frames;
  EXPECT_GT(sfs_spread, 1e-3) << c.file << ": SFS heights are flat";
  EXPECT_GT(speed, 1e-3) << c.file << ": velocities are (almost) zero";
  for (double e : info.ed_per_frame) EXPECT_TRUE(std::isfinite(e));

  const Json& by = info.extra_metrics.at("ed_per_frame_by_method");
  const double basic = mean_of(by.at("basic").get<std::vector<double>>());
  const double advection = mean_of(by.at("advection").get<std::vector<double>>());
  const double multilayer = mean_of(by.at("multilayer").get<std::vector<double>>());
  std::printf(
      "[ ED      ] %s: basic %.4f advection %.4f multilayer %.4f (mean "
      "|u|+|v| %.3f)\n",
      c.file, basic, advection, multilayer, speed);
  EXPECT_LT(multilayer, advection) << c.file;
  EXPECT_LE(advection, basic * (1 + test_support::kAdvectionVsBasicSlack)) << c.file;
  EXPECT_NEAR(mean_of(info.ed_per_frame), multilayer, 1e-9);
  EXPECT_GT(rep.timings.total, 0);
}

INSTANTIATE_TEST_SUITE_P(RealClips, EveryClip, ::testing::ValuesIn(kClips), [](const auto& info) {
  std::string n = info.param.file;
  return n.substr(0, n.find('_'));
});

TEST(ReconPipeline, PatchJsonRecordsSourceParametersAndMetrics) {
  TempDir tmp("wc_recon_test");
  ReconOptions o;
  o.video = kVideo / "lake_ripples_100x100.mp4";
  o.output = tmp.path / "lake";
  o.frames = FrameRange{5, 10};
  o.method = ReconMethod::Basic;
  o.sigma = 1.5f;
  o.sfs.iterations = 3;
  o.foam.threshold = 0.6f;
  run_recon(o);
  const Json j = read_json_file(o.output / "patch.json");
  EXPECT_EQ(j.at("format"), "watercast-patch");
  EXPECT_EQ(j.at("width"), 100);
  EXPECT_EQ(j.at("frames"), 6);
  EXPECT_EQ(j.at("fps"), 10.0);
  EXPECT_EQ(j.at("method"), "basic");
  EXPECT_EQ(j.at("source").at("frames"), Json({5, 10}));
  EXPECT_EQ(j.at("source").at("video"), o.video.string());
  const Json& p = j.at("parameters");
  EXPECT_EQ(p.at("sigma"), 1.5);
  EXPECT_EQ(p.at("sfs_iterations"), 3);
  EXPECT_EQ(p.at("brightness_term"), true);
  EXPECT_EQ(p.at("advection"), false);
  for (const char* k : {"alpha", "beta", "epsilon", "base_depth", "light", "solver",
                        "foam_threshold", "temporal_mean", "raw_depth_range"})
    EXPECT_TRUE(p.contains(k)) << k;
  EXPECT_EQ(j.at("metrics").at("ed_per_frame").size(), 6u);
  EXPECT_EQ(j.at("metrics").at("ed_per_frame")[0],
            0.0);  // frame 1 is the SFS frame
  EXPECT_GT(j.at("metrics").at("seconds").get<double>(), 0.0);
  // The input frames are the processed luminance: frame 5 of the clip, 8-bit.
  const Field in = read_grey_image(o.output / "input.0001.png");
  EXPECT_EQ(in.width(), 100);
  // Foam is (E - T) / (1 - T) of that input where E > T.
  const PatchFrame f = PatchReader(o.output).frame(1);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const float e = in.data()[i];
    const float want = e > 0.6f ? (e - 0.6f) / 0.4f : 0.0f;
    ASSERT_NEAR(f.foam.data()[i], want, 2e-3) << i;
  }
}

TEST(ReconPipeline, RectifiedPatchHasTheGridSize) {
  TempDir tmp("wc_recon_test");
  ReconOptions o;
  o.video = kVideo / "river_boats_320x240.mp4";
  o.output = tmp.path / "river";
  o.frames = FrameRange{1, 4};
  o.method = ReconMethod::Basic;
  o.rectify =
      Rectification{{Point2{60, 130}, Point2{260, 130}, Point2{319, 239}, Point2{0, 239}}, 160, 96};
  run_recon(o);
  PatchReader r(o.output);
  EXPECT_EQ(r.info().width, 160);
  EXPECT_EQ(r.info().height, 96);
  EXPECT_EQ(r.info().source.at("rectify").at("size"), Json({160, 96}));
}

TEST(ReconPipeline, FailuresLeaveNothingBehind) {
  TempDir tmp("wc_recon_test");
  // A truncated copy: decoding stops part-way, after frames were already
  // processed.
  const fs::path src = kVideo / "boiling_pot_352x288.avi", cut = tmp.path / "cut.avi";
  {
    std::ifstream in(src, std::ios::binary);
    std::vector<char> buf(fs::file_size(src) / 4);
    in.read(buf.data(), std::streamsize(buf.size()));
    std::ofstream(cut, std::ios::binary).write(buf.data(), std::streamsize(buf.size()));
  }
  ReconOptions o;
  o.video = cut;
  o.output = tmp.path / "patch";
  o.roi = Roi{56, 72, 64, 64};
  o.method = ReconMethod::Basic;
  try {
    run_recon(o);
    ADD_FAILURE() << "a truncated video was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_EQ(int(tmp.count()), 1) << "only the cut video may remain";

  const auto usage = [&](ReconOptions bad, const char* flag) {
    try {
      run_recon(bad);
      ADD_FAILURE() << flag << " accepted";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(flag), std::string::npos) << e.what();
    }
    EXPECT_EQ(int(tmp.count()), 1);
  };
  ReconOptions ok;
  ok.video = kVideo / "lake_ripples_100x100.mp4";
  ok.output = tmp.path / "patch";
  ReconOptions b = ok;
  b.frames = FrameRange{3, 3};
  usage(b, "--frames");
  b = ok;
  b.frames = FrameRange{60, 80};
  usage(b, "--frames");
  b = ok;
  b.roi = Roi{50, 50, 60, 20};
  usage(b, "--roi");
  b = ok;
  b.rectify = Rectification{{Point2{0, 0}, Point2{0, 99}, Point2{99, 99}, Point2{99, 0}}, 32, 32};
  usage(b, "--rectify");
  b.roi = Roi{0, 0, 50, 50};
  usage(b, "--rectify");
  b = ok;
  b.foam_mask = tmp.path / "cut.avi";
  try {
    run_recon(b);
    ADD_FAILURE() << "a video as foam mask was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.avi"), std::string::npos) << e.what();
  }
  EXPECT_EQ(int(tmp.count()), 1);
}

}  // namespace
}  // namespace wc
