#include "core/patch_source.h"

#include <cmath>

#include "core/error.h"

namespace wc {

const PatchStats& PatchSource::stats() const {
  std::call_once(stats_once_, [this] {
    const int w = width(), h = height(), n = frames();
    auto s = std::make_unique<PatchStats>();
    s->mean = PatchFrame(w, h);
    PatchFrame m2(w, h);
    for (int t = 1; t <= n; ++t) {
      const PatchFrame f = frame(t);
      const Field* in[5] = {&f.height, &f.sfs, &f.u, &f.v, &f.foam};
      Field* mean[5] = {&s->mean.height, &s->mean.sfs, &s->mean.u, &s->mean.v, &s->mean.foam};
      Field* acc[5] = {&m2.height, &m2.sfs, &m2.u, &m2.v, &m2.foam};
      for (int c = 0; c < 5; ++c)
        for (std::size_t i = 0; i < in[c]->size(); ++i) {
          const double x = in[c]->data()[i];
          const double mu = mean[c]->data()[i];
          const double d = x - mu;
          const double mu2 = mu + d / t;
          mean[c]->data()[i] = float(mu2);
          acc[c]->data()[i] += float(d * (x - mu2));
        }
    }
    s->stddev = PatchFrame(w, h);
    Field* acc[5] = {&m2.height, &m2.sfs, &m2.u, &m2.v, &m2.foam};
    Field* sd[5] = {&s->stddev.height, &s->stddev.sfs, &s->stddev.u, &s->stddev.v,
                    &s->stddev.foam};
    for (int c = 0; c < 5; ++c)
      for (std::size_t i = 0; i < acc[c]->size(); ++i)
        sd[c]->data()[i] = std::sqrt(std::max(0.0f, acc[c]->data()[i]) / float(std::max(n, 1)));
    stats_ = std::move(s);
  });
  return *stats_;
}

MemoryPatchSource::MemoryPatchSource(std::vector<PatchFrame> frames, double fps)
    : frames_(std::move(frames)), fps_(fps) {
  for (const auto& f : frames_)
    if (f.width() != frames_[0].width() || f.rows() != frames_[0].rows())
      throw Error("memory patch: frames differ in size");
}

PatchFrame MemoryPatchSource::frame(int t) const {
  if (t < 1 || t > frames()) throw Error("frame " + std::to_string(t) + " out of range");
  return frames_[std::size_t(t - 1)];
}

}  // namespace wc
