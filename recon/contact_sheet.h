// The contact sheet of `watercast view` (docs/recon_sfs.md): one frame of a water patch as
// five panels side by side, each under a label band —
//   0 input luminance (input.####.png in the patch folder; the SFS heights when absent),
//   1 SFS heights (grey, robust 1st–99th percentile range of this frame's SFS heights),
//   2 rebuilt heights (grey, the same range),
//   3 velocity (Middlebury colour wheel, normalised by this frame's largest speed),
//   4 foam opacity (grey, 0 black, 1 white) —
// and below them a plot of ED per frame (eq. 3.46) from patch.json's metrics, with any
// metrics.ed_per_frame_by_method curves in colour and a legend, and the shown frame marked.
// Small patches are scaled up (nearest neighbour) so a panel is at least 200 px wide.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/image_io.h"
#include "core/patch.h"
#include "core/flow_color.h"

namespace wc {

constexpr int kSheetPanels = 5;

// Where everything lies on the sheet, in pixels.
struct SheetLayout {
  int scale = 1;  // nearest-neighbour magnification of the patch
  int panel_w = 0, panel_h = 0;
  int margin = 8;    // around and between panels
  int label_h = 20;  // label band above each panel
  int plot_h = 240;  // the ED plot below the panels
  int width = 0, height = 0;
  int panel_x(int i) const { return margin + i * (panel_w + margin); }
  int panel_y() const { return margin + label_h; }
  int plot_y() const { return panel_y() + panel_h + margin; }
};
SheetLayout sheet_layout(int patch_w, int patch_h);

struct EdCurve {
  std::string name;
  std::vector<double> values;  // value i is frame i + 1
};

// Everything the sheet shows; fields are the patch's W×H.
struct ContactSheetData {
  int frame = 1, frames = 1;
  Field input;  // empty: none stored, the SFS heights are shown in its place
  Field sfs, height, u, v, foam;
  std::vector<EdCurve> ed;  // the first is metrics.ed_per_frame (may be empty)
};

RgbImage draw_contact_sheet(const ContactSheetData& data);

// Reads frame `frame` of the patch, its optional input.####.png and the ED metrics. Errors
// name the file or field at fault; a frame out of range is a UsageError naming --frame.
ContactSheetData load_contact_sheet_data(const PatchReader& patch, int frame);

// Path of the optional input luminance image of a frame: DIR/input.####.png.
std::filesystem::path patch_input_path(const std::filesystem::path& dir, int frame);

// read_grey_image (core/image_io.h) with stderr silenced meanwhile: libpng, through
// OpenImageIO 2.4, prints its own "libpng error: ..." line for a corrupt PNG before the read
// fails, and a failed command may print one line only. (Used by `sfs` too; core/image_io.cpp
// would be the better home.)
Field read_grey_image_quietly(const std::filesystem::path& path);

// Text in the sheet's built-in 5×7 bitmap font (upper case, digits, " .,-:()/=%_+?"; lower
// case drawn as upper case, anything else as '?'), each glyph 6·scale px wide.
void draw_text(RgbImage& img, int x, int y, const std::string& text, int scale, Rgb8 colour);
int text_width(const std::string& text, int scale);

}  // namespace wc
