// Synthetic water clips whose motion is known (issue 13), for measuring recon's velocities
// against an independent truth: a smooth random height field moved by a known divergence-free
// velocity (a uniform translation or a solid-body rotation), shaded with the Tsai–Shah
// reflectance map R(p, q) of ../shared/docs/method.md with the frontal light (so the brightness
// depends on the slope's magnitude only and moves exactly with the water), quantised to 8 bits
// and written losslessly (FFV1), so the clip goes through the real `recon` code path (decode,
// low-pass, SFS, normalisation, velocities) like any video.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/field.h"

namespace wc {

enum class SyntheticMotionKind { Translation, Rotation };

struct SyntheticClipParams {
  int width = 256, height = 256, frames = 48;
  SyntheticMotionKind motion = SyntheticMotionKind::Translation;
  double u = 0.6, v = 0.25;  // translation, pixels per frame
  double edge_speed = 0.8;   // rotation: speed at the middle of the frame's shorter edge
  // The height field: `waves` cosines, wavelengths in [min, max] pixels, RMS slope rms_slope
  // (the shading's contrast). The defaults are the clips of docs/recon.md section 7 (other
  // wavelengths and seeds: the table there).
  int waves = 24;
  double min_wavelength = 10, max_wavelength = 20;
  double rms_slope = 0.8;
  unsigned seed = 2;
};

// The moving surface: h(x, t) = h0(X(x, t)), X the point that the motion carries to x in t
// frames; h0 a sum of cosines with random directions, wavelengths and phases.
class SyntheticWater {
 public:
  explicit SyntheticWater(const SyntheticClipParams& p);  // Error on bad parameters
  const SyntheticClipParams& params() const { return p_; }

  // Height and its gradient (analytic) at (x, y) of frame t (0-based).
  double height(double x, double y, int t) const;
  void gradient(double x, double y, int t, double& hx, double& hy) const;
  // Brightness R(p, q) = 1 / sqrt(1 + hx² + hy²) (Tsai–Shah's map, light (0, 0, 1)).
  Field brightness(int t) const;
  // The same as 8-bit values (rounded), row-major.
  std::vector<std::uint8_t> frame_bytes(int t) const;
  // The water's true displacement from frame t to t+1 at pixel (x, y), pixels per frame (the
  // same for every t: both motions are steady).
  void true_velocity(double x, double y, double& u, double& v) const;

 private:
  // The point that the motion carries to (x, y) in t frames (its position at frame 0).
  void origin(double x, double y, int t, double& x0, double& y0) const;
  struct Wave {
    double kx, ky, amplitude, phase;
  };
  SyntheticClipParams p_;
  std::vector<Wave> waves_;
  double cx_ = 0, cy_ = 0, omega_ = 0;  // rotation centre and angular speed (rad/frame)
};

// Writes the clip as an FFV1 video (lossless) at `path` (.avi or .mkv); Error when OpenCV
// cannot write it.
void write_synthetic_video(const SyntheticWater& water, const std::filesystem::path& path);

// Velocities against the truth over frame pairs 0..T-2 (u[t], v[t]: the flow from t to t+1)
// and the pixels at least `margin` from the border.
struct VelocityAccuracy {
  double aepe = 0;         // mean |(u, v) - truth|, pixels per frame
  double mean_speed = 0;   // mean |(u, v)|
  double true_speed = 0;   // mean |truth|
  double speed_ratio = 0;  // mean_speed / true_speed
};
VelocityAccuracy velocity_accuracy(const SyntheticWater& water, const std::vector<Field>& u,
                                   const std::vector<Field>& v, int margin);

}  // namespace wc
