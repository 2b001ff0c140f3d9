// Optical flow on the Middlebury pairs (../shared/data/flow) with 2 threads: our Horn–Schunck
// (default coarse-to-fine, and single-scale), Nakajima et al. (coarse-to-fine), and OpenCV's
// Farneback and DIS (medium preset) on the same 8-bit grey frames. Each benchmark reports its
// AEPE and AAE (degrees) against the ground truth as counters. Run:
//   <build>/bin/flow_bench --benchmark_min_time=2x
#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "core/parallel.h"
#include "recon/flow_metrics.h"
#include "recon/horn_schunck.h"
#include "recon/nakajima.h"

namespace {

using wc::Field;
using wc::FlowField;

struct Pair {
  std::string name;
  Field f1, f2;
  cv::Mat g1, g2;  // 8-bit grey
  FlowField truth;
};

cv::Mat to_u8(const Field& f) {
  cv::Mat m(f.height(), f.width(), CV_8U);
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      m.at<unsigned char>(y, x) =
          static_cast<unsigned char>(std::lround(std::clamp(f(x, y), 0.0f, 1.0f) * 255.0f));
  return m;
}

FlowField from_cv(const cv::Mat& flow) {
  FlowField f{Field(flow.cols, flow.rows), Field(flow.cols, flow.rows)};
  for (int y = 0; y < flow.rows; ++y)
    for (int x = 0; x < flow.cols; ++x) {
      const cv::Vec2f w = flow.at<cv::Vec2f>(y, x);
      f.u(x, y) = w[0], f.v(x, y) = w[1];
    }
  return f;
}

using Method = std::function<FlowField(const Pair&)>;

FlowField farneback(const Pair& p) {
  cv::Mat flow;
  // The parameters of OpenCV's own sample (samples/cpp/fback.cpp).
  cv::calcOpticalFlowFarneback(p.g1, p.g2, flow, 0.5, 3, 15, 3, 5, 1.2, 0);
  return from_cv(flow);
}

FlowField dis_medium(const Pair& p) {
  cv::Mat flow;
  cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM)->calc(p.g1, p.g2, flow);
  return from_cv(flow);
}

void run(benchmark::State& state, const Pair& p, const Method& m) {
  FlowField flow;
  for (auto _ : state) {
    flow = m(p);
    benchmark::DoNotOptimize(flow.u.data());
  }
  const wc::FlowErrors e = wc::flow_errors(flow, p.truth);
  state.counters["AEPE"] = e.aepe;
  state.counters["AAE_deg"] = e.aae_deg;
}

}  // namespace

int main(int argc, char** argv) {
  wc::set_thread_count(2);
  cv::setNumThreads(2);
  const std::string dir = std::string(WATERCAST_SHARED_DATA) + "/flow/";
  static std::vector<Pair> pairs;
  for (const char* name : {"RubberWhale", "Dimetrodon", "Grove2", "Venus"}) {
    Pair p;
    p.name = name;
    p.f1 = wc::read_grey_image(dir + name + "/frame10.png");
    p.f2 = wc::read_grey_image(dir + name + "/frame11.png");
    p.g1 = to_u8(p.f1), p.g2 = to_u8(p.f2);
    p.truth = wc::read_flo(dir + name + "/flow10.flo");
    pairs.push_back(std::move(p));
  }
  wc::HornSchunckParams single;
  single.scales = 1;
  const std::vector<std::pair<std::string, Method>> methods = {
      {"HornSchunck_multiscale",
       [](const Pair& p) { return wc::horn_schunck(p.f1, p.f2, wc::HornSchunckParams{}); }},
      {"HornSchunck_singlescale",
       [single](const Pair& p) { return wc::horn_schunck(p.f1, p.f2, single); }},
      {"Nakajima_multiscale",
       [](const Pair& p) {
         return wc::horn_schunck_with_divergence(p.f1, p.f2, wc::HornSchunckParams{},
                                                 wc::NakajimaParams{}.gamma);
       }},
      {"OpenCV_Farneback", farneback},
      {"OpenCV_DIS_medium", dis_medium},
  };
  for (const auto& [mname, m] : methods)
    for (const Pair& p : pairs)
      benchmark::RegisterBenchmark((mname + "/" + p.name).c_str(),
                                   [&p, m = m](benchmark::State& s) { run(s, p, m); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
