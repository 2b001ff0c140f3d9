// watercast sfs IMAGE -o OUT.exr [--iterations N] [--light Sx,Sy,Sz]: the raw Tsai–Shah depth
// Z of one image (thesis Appendix A; recon/sfs_tsai_shah.h), brightness = 8-bit value / 255,
// written exactly as the iteration leaves it (no normalisation, no filtering) as one float
// channel Y. Defaults: 2 iterations, light 0,0,1 (../shared/docs/interfaces.md, docs/recon_sfs.md).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/flag_parse.h"
#include "apps/verbs.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/progress.h"
#include "recon/contact_sheet.h"  // read_grey_image_quietly
#include "recon/sfs_tsai_shah.h"

namespace wc::app {

namespace {

constexpr int kMaxIterations = 100000;

struct SfsOptions {
  std::string image, output, iterations = "2", light = "0,0,1";
};

void run_sfs(const SfsOptions& o) {
  SfsParams params;
  params.iterations = parse_int("--iterations", o.iterations, 1, kMaxIterations);
  parse_light("--light", o.light, params);
  const std::filesystem::path out(o.output);
  if (out.extension() != ".exr" && out.extension() != ".EXR")
    throw UsageError("-o '" + o.output + "': expected an .exr file name");
  check_writable_parent(out);
  const Field e = read_grey_image_quietly(o.image);
  const Field z = sfs_tsai_shah(e, params);
  write_float_exr(out, z, "Y");
  if (!Progress::quiet()) {
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < z.size(); ++i)
      lo = std::min(lo, z.data()[i]), hi = std::max(hi, z.data()[i]);
    std::printf("%s: %dx%d, %d iterations, Z in [%g, %g]\n", o.output.c_str(), z.width(),
                z.height(), params.iterations, lo, hi);
  }
}

}  // namespace

void register_sfs(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sfs", "Tsai-Shah shape-from-shading depth of one image (raw Z, one float channel Y)");
  static SfsOptions o;
  cmd->add_option("IMAGE", o.image, "Input image (brightness = 8-bit value / 255)")->required();
  cmd->add_option("-o,--output", o.output, "Output EXR (channel Y)")->required();
  cmd->add_option("--iterations", o.iterations, "Tsai-Shah iterations (default 2)");
  cmd->add_option("--light", o.light,
                  "Light direction Sx,Sy,Sz: ps = Sx/Sz, qs = Sy/Sz (default 0,0,1; a frontal "
                  "light uses Sx = Sy = 0.01)");
  cmd->callback([] { run_sfs(o); });
}

}  // namespace wc::app
