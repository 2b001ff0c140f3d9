// watercast view PATCH -o SHEET.png [--frame N]: a contact sheet of one frame of a water patch
// (recon/contact_sheet.h, layout in docs/recon_sfs.md): input, SFS heights, rebuilt heights,
// velocity in the Middlebury colour coding, foam, and the ED-per-frame plot. Default frame 1.
#include <charconv>
#include <cstdio>
#include <string>

#include "apps/verbs.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/patch.h"
#include "core/progress.h"
#include "recon/contact_sheet.h"

namespace wc::app {

namespace {

struct ViewOptions {
  std::string patch, output, frame = "1";
};

int parse_frame(const std::string& text) {
  int n = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, n);
  if (text.empty() || ec != std::errc() || ptr != end || n < 1)
    throw UsageError("--frame '" + text + "': expected a frame number (frames start at 1)");
  return n;
}

void run_view(const ViewOptions& o) {
  const int frame = parse_frame(o.frame);
  const std::filesystem::path out(o.output);
  const std::string ext = out.extension().string();
  if (ext != ".png" && ext != ".PNG")
    throw UsageError("-o '" + o.output + "': expected a .png file name");
  check_writable_parent(out);
  const PatchReader patch(o.patch);
  const ContactSheetData data = load_contact_sheet_data(patch, frame);  // checks --frame
  const RgbImage sheet = draw_contact_sheet(data);
  write_rgb_image(out, sheet);
  if (!Progress::quiet())
    std::printf("%s: frame %d of %d, %dx%d sheet%s\n", o.output.c_str(), frame, data.frames,
                sheet.width, sheet.height, data.input.empty() ? " (no input stored)" : "");
}

}  // namespace

void register_view(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "Contact sheet of one patch frame: input, SFS, rebuilt heights, velocity, foam, ED");
  static ViewOptions o;
  cmd->add_option("PATCH", o.patch, "Patch folder (output of recon)")->required();
  cmd->add_option("-o,--output", o.output, "Output PNG")->required();
  cmd->add_option("--frame", o.frame, "Frame to show, 1-based (default 1)");
  cmd->callback([] { run_view(o); });
}

}  // namespace wc::app
