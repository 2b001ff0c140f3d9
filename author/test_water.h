// Real water patches for the authoring tests, made from footage without recon (which is not
// needed to test authoring): the luminance of each frame of a clip, Gaussian-smoothed, with
// the per-pixel temporal mean removed, is the height; the smoothed luminance is sfs; shifted
// copies of the height are u and v; the bright part of the luminance is foam. Those fields
// have the real temporal and spatial statistics of water. Header-only, for *_test.cpp files.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/patch_source.h"

namespace wc::test {

inline std::string shared_data(const std::string& rel) {
  return std::string(WATERCAST_SHARED_DATA) + "/" + rel;
}

// The first `frames` frames of a clip as smoothed luminance in [0,1], decoded once per process.
inline const std::vector<cv::Mat>& smoothed_clip(const std::string& rel, int frames) {
  static std::mutex m;
  static std::map<std::string, std::vector<cv::Mat>> cache;
  std::lock_guard<std::mutex> lock(m);
  auto& clip = cache[rel];
  if (int(clip.size()) >= frames) return clip;
  clip.clear();
  cv::VideoCapture cap(shared_data(rel));
  if (!cap.isOpened()) throw Error("cannot open " + shared_data(rel));
  cv::Mat bgr, grey, f;
  while (int(clip.size()) < frames && cap.read(bgr)) {
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(f, CV_32F, 1.0 / 255.0);
    cv::Mat s;
    cv::GaussianBlur(f, s, cv::Size(0, 0), 1.5);
    clip.push_back(s);
  }
  if (int(clip.size()) < frames)
    throw Error(rel + " has " + std::to_string(clip.size()) + " frames, not " +
                std::to_string(frames));
  return clip;
}

// Frames first..first+frames-1 (1-based) of the region x,y,w,h of a clip as a patch.
inline PatchSourcePtr real_patch(const std::string& rel, int x, int y, int w, int h, int first,
                                 int frames, double fps) {
  const auto& clip = smoothed_clip(rel, first + frames - 1);
  std::vector<double> mean(std::size_t(w) * h, 0.0);
  for (int t = 0; t < frames; ++t)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        mean[std::size_t(j) * w + i] += clip[std::size_t(first - 1 + t)].at<float>(y + j, x + i);
  for (double& v : mean) v /= frames;
  std::vector<PatchFrame> out;
  for (int t = 0; t < frames; ++t) {
    const cv::Mat& L = clip[std::size_t(first - 1 + t)];
    PatchFrame f(w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const float l = L.at<float>(y + j, x + i);
        f.height(i, j) = float(l - mean[std::size_t(j) * w + i]);
        f.sfs(i, j) = l;
        f.foam(i, j) = std::clamp((l - 0.6f) / 0.4f, 0.0f, 1.0f);
      }
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        f.u(i, j) = 4.0f * f.height.clamped(i + 3, j);
        f.v(i, j) = 4.0f * f.height.clamped(i, j + 3);
      }
    out.push_back(std::move(f));
  }
  return std::make_shared<MemoryPatchSource>(std::move(out), fps);
}

// The boiling pot (352x288, 25 fps): the water lies roughly in x 60..300, y 80..210.
inline PatchSourcePtr pot_patch(int x, int y, int w, int h, int first = 1, int frames = 60) {
  return real_patch("video/boiling_pot_352x288.avi", x, y, w, h, first, frames, 25.0);
}

// The lake (100x100, 10 fps, 70 frames).
inline PatchSourcePtr lake_patch(int frames = 60) {
  return real_patch("video/lake_ripples_100x100.mp4", 0, 0, 100, 100, 1, frames, 10.0);
}

// A synthetic patch: channel c of frame t at (x, y) is f(c, x, y, t).
template <typename F>
PatchSourcePtr synthetic_patch(int w, int h, int frames, double fps, F f) {
  std::vector<PatchFrame> out;
  for (int t = 1; t <= frames; ++t) {
    PatchFrame p(w, h);
    for (int c = 0; c < kPatchChannels; ++c)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) channel(p, c)(x, y) = float(f(c, x, y, t));
    out.push_back(std::move(p));
  }
  return std::make_shared<MemoryPatchSource>(std::move(out), fps);
}

// The mean absolute difference of two equal-size fields.
inline double mean_abs_diff(const Field& a, const Field& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(a.data()[i] - b.data()[i]);
  return s / a.size();
}

inline bool same_bits(const PatchFrame& a, const PatchFrame& b) {
  if (a.width() != b.width() || a.rows() != b.rows()) return false;
  for (int c = 0; c < kPatchChannels; ++c)
    if (std::memcmp(channel(a, c).data(), channel(b, c).data(),
                    channel(a, c).size() * sizeof(float)) != 0)
      return false;
  return true;
}

// Normalised cross-correlation of two equal-size regions of two fields.
inline double ncc(const Field& a, int ax, int ay, const Field& b, int bx, int by, int w, int h) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  const double n = double(w) * h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double va = a(ax + x, ay + y), vb = b(bx + x, by + y);
      sa += va;
      sb += vb;
      saa += va * va;
      sbb += vb * vb;
      sab += va * vb;
    }
  const double cov = sab / n - sa / n * sb / n;
  const double va = saa / n - sa / n * sa / n, vb = sbb / n - sb / n * sb / n;
  return cov / std::sqrt(std::max(va * vb, 1e-30));
}

// Messages of wc::Error thrown by f ("" when none).
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace wc::test
