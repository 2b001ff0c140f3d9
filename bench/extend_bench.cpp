// A large extended lake, end to end (issue 12, "Scale"): the lake footage's 100×100 patch
// (written as a patch folder and read back, as `watercast author` reads out/demo/lake.patch)
// extended to SIDE×SIDE (scene op `extend`, overlap 25, seed 2: scenes/lake_reeds.json's
// settings), rectangle, subdivision 0, frames 1..FRAMES authored to PLY + foam EXR by the real
// scene parser and frame loop (statistics pass, extension, shaping, writing). Prints the wall
// time; run it under /usr/bin/time -v for the peak memory. FORMAT compact writes the compact
// surface form (author/compact_frames.h) instead of PLY. Then frame 1's surface is written
// again in both forms, 3 times each: the file sizes and the median write time a frame.
// Usage: extend_bench [SIDE=1024] [FRAMES=10] [SUBDIVISION=0] [FORMAT=ply] [COMPARE=1]
// (COMPARE=0 skips the comparison, so that /usr/bin/time -v measures the authoring alone).
// The patch: the footage's Gaussian-smoothed luminance minus its temporal mean as height (as
// author/test_water.h makes real patches without recon), 40 frames at 10 fps.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "author/author_run.h"
#include "author/compact_frames.h"
#include "author/ply_writer.h"
#include "author/scene.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/patch.h"
#include "core/progress.h"

namespace fs = std::filesystem;

namespace {

void write_lake_patch(const fs::path& dir, int frames) {
  const std::string clip = std::string(WATERCAST_SHARED_DATA) + "/video/lake_ripples_100x100.mp4";
  cv::VideoCapture cap(clip);
  if (!cap.isOpened()) throw wc::Error("cannot open " + clip);
  std::vector<cv::Mat> lum;
  cv::Mat bgr, grey, f;
  while (int(lum.size()) < frames && cap.read(bgr)) {
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(f, CV_32F, 1.0 / 255.0);
    cv::Mat s;
    cv::GaussianBlur(f, s, cv::Size(0, 0), 1.5);
    lum.push_back(s);
  }
  if (int(lum.size()) < frames) throw wc::Error(clip + ": too few frames");
  const int w = lum[0].cols, h = lum[0].rows;
  cv::Mat mean = cv::Mat::zeros(h, w, CV_32F);
  for (const cv::Mat& m : lum) mean += m / double(frames);
  wc::PatchWriter pw(dir, w, h);
  for (int t = 1; t <= frames; ++t) {
    const cv::Mat& L = lum[std::size_t(t - 1)];
    wc::PatchFrame p(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float l = L.at<float>(y, x);
        p.height(x, y) = l - mean.at<float>(y, x);
        p.sfs(x, y) = l;
        p.foam(x, y) = std::clamp((l - 0.6f) / 0.4f, 0.0f, 1.0f);
      }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        p.u(x, y) = 4.0f * p.height.clamped(x + 3, y);
        p.v(x, y) = 4.0f * p.height.clamped(x, y + 3);
      }
    pw.write(t, p);
  }
  wc::PatchInfo info;
  info.fps = 10;
  info.frames = frames;
  info.ed_per_frame.assign(std::size_t(frames), 0.0);
  info.method = "luminance";
  pw.finish(info);
}

// Median of 3 timed writes of m in each form; prints sizes and times.
void compare_forms(const fs::path& dir, const wc::Mesh& m) {
  const auto median3 = [](auto&& write) {
    double t[3];
    for (double& x : t) {
      const wc::Stopwatch sw;
      write();
      x = sw.seconds();
    }
    std::sort(t, t + 3);
    return t[1];
  };
  const fs::path ply = dir / "cmp.0001.ply", bin = dir / "cmp.0001.bin";
  const double t_ply = median3([&] { wc::write_surface_ply(ply, m); });
  std::uint64_t id = 0;
  const double t_topo =
      median3([&] { id = wc::write_compact_topology(dir / "cmp.topology.bin", m); });
  const double t_bin = median3([&] { wc::write_compact_frame(bin, m, id); });
  const double mb = 1e6;
  std::printf(
      "extend_bench: frame 1 as PLY %.1f MB, written in %.3f s; compact %.1f MB a frame "
      "(%.0f%% of the PLY), written in %.3f s, plus the topology once, %.1f MB in %.3f s\n",
      double(fs::file_size(ply)) / mb, t_ply, double(fs::file_size(bin)) / mb,
      100.0 * double(fs::file_size(bin)) / double(fs::file_size(ply)), t_bin,
      double(fs::file_size(dir / "cmp.topology.bin")) / mb, t_topo);
}

}  // namespace

int main(int argc, char** argv) {
  const int side = argc > 1 ? std::atoi(argv[1]) : 1024;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 10;
  const int level = argc > 3 ? std::atoi(argv[3]) : 0;
  const std::string form = argc > 4 ? argv[4] : "ply";
  const bool compare = argc > 5 ? std::atoi(argv[5]) != 0 : true;
  const fs::path dir = fs::temp_directory_path() / ("extend_bench_" + std::to_string(::getpid()));
  try {
    fs::create_directories(dir);
    write_lake_patch(dir / "lake.patch", 40);
    const wc::Json scene_json = {{"format", "watercast-scene"},
                                 {"version", 1},
                                 {"sources",
                                  {{"lake", "lake.patch"},
                                   {"wide",
                                    {{"op", "extend"},
                                     {"input", "lake"},
                                     {"width", side},
                                     {"height", side},
                                     {"overlap", 25},
                                     {"seed", 2}}}}},
                                 {"frames", "1-" + std::to_string(frames)},
                                 {"surface",
                                  {{"source", "wide"},
                                   {"base", {{"type", "rectangle"}, {"pixel_size", 0.02}}},
                                   {"height_scale", 0.1},
                                   {"subdivision", level}}}};
    wc::write_json_file(dir / "scene.json", scene_json);
    const wc::Stopwatch clock;
    const wc::Scene scene = wc::load_scene(dir / "scene.json");
    const wc::SurfaceFormat format = wc::parse_surface_format(form, "FORMAT");
    const wc::AuthorResult r =
        wc::author_scene(scene, dir / "out", wc::FrameRange{1, frames}, false, format);
    const double s = clock.seconds();
    std::printf(
        "extend_bench: %dx%d extended lake, subdivision %d, frames 1-%d, %s: %.2f s end to end "
        "(%.3f s a frame), %zu vertices, %zu triangles a frame\n",
        side, side, level, frames, form.c_str(), s, s / frames, r.vertices, r.triangles);
    if (compare) {
      wc::Mesh m;
      wc::AuthoredSurfaceReader(dir / "out").read(1, m);
      compare_forms(dir, m);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "extend_bench: %s\n", e.what());
    fs::remove_all(dir);
    return 1;
  }
  fs::remove_all(dir);
  return 0;
}
