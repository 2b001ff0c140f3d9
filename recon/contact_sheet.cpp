// The `watercast view` contact sheet (layout in contact_sheet.h and docs/recon_sfs.md):
// input, SFS heights, rebuilt heights (thesis eqs. 3.8/3.40), velocity in the Middlebury
// colour coding, foam (Section 4.5), and a plot of ED per frame (eq. 3.46).
#include "recon/contact_sheet.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "core/error.h"
#include "core/frame_range.h"
#include "recon/normalise_heights.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

// --- A 5×7 bitmap font: 7 rows a glyph, bit 4 the leftmost column. ---------------------------
struct Glyph {
  char c;
  std::uint8_t rows[7];
};
constexpr Glyph kFont[] = {
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {'/', {0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10}},
    {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
    {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}},
};

const Glyph& glyph(char c) {
  const char u = char(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& g : kFont)
    if (g.c == u) return g;
  return kFont[std::size(kFont) - 1];  // '?'
}

// --- Drawing primitives (all clip to the image). -----------------------------------------------
const Rgb8 kBackground{32, 32, 36}, kBand{52, 52, 58}, kText{235, 235, 235}, kAxis{170, 170, 170},
    kGrid{64, 64, 70}, kMarker{250, 210, 60};
const Rgb8 kCurveColours[] = {{235, 235, 235}, {255, 150, 40}, {70, 190, 255}, {120, 220, 90},
                              {235, 90, 200},  {240, 70, 70},  {240, 230, 80}, {160, 130, 255}};

void put(RgbImage& img, int x, int y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.at(x, y);
  p[0] = c.r, p[1] = c.g, p[2] = c.b;
}

void fill_rect(RgbImage& img, int x0, int y0, int w, int h, Rgb8 c) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) put(img, x, y, c);
}

// A line `thick` pixels wide (Bresenham, a square brush).
void draw_line(RgbImage& img, int x0, int y0, int x1, int y1, Rgb8 c, int thick = 1) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    fill_rect(img, x0 - thick / 2, y0 - thick / 2, thick, thick, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

// --- Panels. ------------------------------------------------------------------------------------
std::uint8_t to_byte(double v01) {
  return std::uint8_t(std::lround(std::clamp(v01, 0.0, 1.0) * 255));
}

// A field as grey over [lo, hi] (clamped), magnified by `scale`, at (x0, y0).
void blit_grey(RgbImage& img, const Field& f, float lo, float hi, int x0, int y0, int scale) {
  const double inv = hi > lo ? 1.0 / (double(hi) - lo) : 0.0;
  for (int y = 0; y < f.height() * scale; ++y)
    for (int x = 0; x < f.width() * scale; ++x) {
      const double v = hi > lo ? (double(f(x / scale, y / scale)) - lo) * inv : 0.5;
      const std::uint8_t g = to_byte(v);
      put(img, x0 + x, y0 + y, {g, g, g});
    }
}

void blit_rgb(RgbImage& img, const RgbImage& src, int x0, int y0, int scale) {
  for (int y = 0; y < src.height * scale; ++y)
    for (int x = 0; x < src.width * scale; ++x) {
      const std::uint8_t* p =
          src.pixels.data() + (std::size_t(y / scale) * src.width + x / scale) * 3;
      put(img, x0 + x, y0 + y, {p[0], p[1], p[2]});
    }
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The five labels, all in one text size: large when every one fits its band.
void draw_labels(RgbImage& img, const SheetLayout& L, const std::string (&text)[kSheetPanels]) {
  int scale = 2;
  for (const std::string& t : text)
    if (text_width(t, 2) + 8 > L.panel_w) scale = 1;
  for (int i = 0; i < kSheetPanels; ++i) {
    const int x0 = L.panel_x(i), y0 = L.panel_y() - L.label_h;
    fill_rect(img, x0, y0, L.panel_w, L.label_h, kBand);
    draw_text(img, x0 + 4, y0 + (L.label_h - 7 * scale) / 2, text[i], scale, kText);
  }
}

// --- The ED plot. -------------------------------------------------------------------------------
struct PlotBox {
  int x0, y0, w, h;  // the data area
  int n;             // frames along x
  double ymax;
  int px(double frame) const {
    return n <= 1 ? x0 + w / 2 : x0 + int(std::lround((frame - 1) / double(n - 1) * (w - 1)));
  }
  int py(double v) const { return y0 + h - 1 - int(std::lround(v / ymax * (h - 1))); }
};

void draw_axes(RgbImage& img, const PlotBox& b) {
  for (int i = 0; i <= 4; ++i) {  // horizontal grid and y ticks at 0, ¼ … 1 of ymax
    const double v = b.ymax * i / 4.0;
    const int y = b.py(v);
    if (i > 0) draw_line(img, b.x0 + 1, y, b.x0 + b.w - 1, y, kGrid);
    draw_line(img, b.x0 - 4, y, b.x0, y, kAxis);
    const std::string t = fmt("%.3g", v);
    draw_text(img, b.x0 - 8 - text_width(t, 1), y - 3, t, 1, kText);
  }
  const int step = std::max(1, int(std::ceil((b.n - 1) / 10.0)));  // at most ~10 x ticks
  for (int t = 1; t <= b.n; t += step) {
    const int x = b.px(t);
    draw_line(img, x, b.y0 + b.h, x, b.y0 + b.h + 4, kAxis);
    const std::string s = std::to_string(t);
    draw_text(img, x - text_width(s, 1) / 2, b.y0 + b.h + 7, s, 1, kText);
  }
  draw_line(img, b.x0, b.y0, b.x0, b.y0 + b.h, kAxis);
  draw_line(img, b.x0, b.y0 + b.h, b.x0 + b.w, b.y0 + b.h, kAxis);
  draw_text(img, b.x0 + b.w / 2 - text_width("FRAME", 1) / 2, b.y0 + b.h + 18, "FRAME", 1, kText);
}

void draw_ed_plot(RgbImage& img, const SheetLayout& L, const ContactSheetData& d) {
  const int top = L.plot_y();
  fill_rect(img, L.margin, top, L.width - 2 * L.margin, L.plot_h, kBand);
  draw_text(img, L.margin + 6, top + 6, "ED PER FRAME (EQ. 3.46, MEAN ABS SFS - REBUILT)", 1,
            kText);
  PlotBox b{L.margin + 64,      top + 36, L.width - 2 * L.margin - 64 - 16,
            L.plot_h - 36 - 34, d.frames, 0.0};
  double ymax = 0;
  for (const EdCurve& c : d.ed) {
    b.n = std::max(b.n, int(c.values.size()));
    for (double v : c.values) ymax = std::max(ymax, v);
  }
  b.ymax = ymax > 0 ? ymax * 1.05 : 1.0;
  draw_axes(img, b);
  const int mx = b.px(d.frame);  // the frame shown above
  for (int y = b.y0; y < b.y0 + b.h; y += 6) draw_line(img, mx, y, mx, y + 2, kMarker);
  int legend_x = L.margin + 6, drawn = 0;
  for (std::size_t k = 0; k < d.ed.size(); ++k) {
    const EdCurve& c = d.ed[k];
    if (c.values.empty()) continue;
    const Rgb8 col = kCurveColours[k % std::size(kCurveColours)];
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      const int x = b.px(double(i + 1)), y = b.py(std::max(0.0, c.values[i]));
      if (i > 0)
        draw_line(img, b.px(double(i)), b.py(std::max(0.0, c.values[i - 1])), x, y, col, 2);
      else
        fill_rect(img, x - 1, y - 1, 3, 3, col);
    }
    fill_rect(img, legend_x, top + 20, 10, 10, col);  // legend swatch and name
    draw_text(img, legend_x + 14, top + 22, c.name, 1, kText);
    legend_x += 14 + text_width(c.name, 1) + 16;
    ++drawn;
  }
  if (drawn == 0)
    draw_text(img, b.x0 + 10, b.y0 + b.h / 2, "NO ED METRICS IN PATCH.JSON", 1, kText);
}

}  // namespace

int text_width(const std::string& text, int scale) {
  return int(text.size()) * 6 * scale;
}

void draw_text(RgbImage& img, int x, int y, const std::string& text, int scale, Rgb8 colour) {
  for (char ch : text) {
    const Glyph& g = glyph(ch);
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c < 5; ++c)
        if (g.rows[r] & (0x10 >> c))
          fill_rect(img, x + c * scale, y + r * scale, scale, scale, colour);
    x += 6 * scale;
  }
}

SheetLayout sheet_layout(int patch_w, int patch_h) {
  SheetLayout L;
  L.scale = std::max(1, (200 + patch_w - 1) / std::max(1, patch_w));
  L.panel_w = patch_w * L.scale;
  L.panel_h = patch_h * L.scale;
  L.width = L.margin + kSheetPanels * (L.panel_w + L.margin);
  L.height = L.plot_y() + L.plot_h + L.margin;
  return L;
}

RgbImage draw_contact_sheet(const ContactSheetData& d) {
  const int w = d.sfs.width(), h = d.sfs.height();
  for (const Field* f : {&d.height, &d.u, &d.v, &d.foam})
    if (!f->same_size(d.sfs)) throw Error("contact sheet: the frame's channels differ in size");
  if (!d.input.empty() && !d.input.same_size(d.sfs))
    throw Error("contact sheet: the input image is not the patch's size");
  const SheetLayout L = sheet_layout(w, h);
  RgbImage img(L.width, L.height);
  fill_rect(img, 0, 0, L.width, L.height, kBackground);
  const HeightRange r = robust_range({d.sfs}, 1.0, 99.0);
  const int y0 = L.panel_y();
  if (!d.input.empty())
    blit_grey(img, d.input, 0.0f, 1.0f, L.panel_x(0), y0, L.scale);
  else
    blit_grey(img, d.sfs, r.lo, r.hi, L.panel_x(0), y0, L.scale);
  blit_grey(img, d.sfs, r.lo, r.hi, L.panel_x(1), y0, L.scale);
  blit_grey(img, d.height, r.lo, r.hi, L.panel_x(2), y0, L.scale);
  const float vmax = max_flow_radius(d.u, d.v);
  blit_rgb(img, flow_to_color(d.u, d.v, vmax), L.panel_x(3), y0, L.scale);
  blit_grey(img, d.foam, 0.0f, 1.0f, L.panel_x(4), y0, L.scale);
  const std::string frame = std::to_string(d.frame) + "/" + std::to_string(d.frames);
  const std::string labels[kSheetPanels] = {
      d.input.empty() ? "NO INPUT STORED: SFS " + frame : "INPUT " + frame,
      "SFS " + fmt("%.3g", r.lo) + " TO " + fmt("%.3g", r.hi), "REBUILT HEIGHT (SAME RANGE)",
      "VELOCITY MAX " + fmt("%.3g", vmax) + " PX/FR", "FOAM"};
  draw_labels(img, L, labels);
  draw_ed_plot(img, L, d);
  return img;
}

namespace {

// Points file descriptor 2 at /dev/null for its lifetime (restored even when a read throws).
class SilencedStderr {
 public:
  SilencedStderr() {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~SilencedStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  SilencedStderr(const SilencedStderr&) = delete;
  SilencedStderr& operator=(const SilencedStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

Field read_grey_image_quietly(const fs::path& path) {
  SilencedStderr quiet;
  return read_grey_image(path);
}

fs::path patch_input_path(const fs::path& dir, int frame) {
  return dir / expand_frame_pattern("input.####.png", frame);
}

namespace {

std::vector<EdCurve> load_ed_curves(const PatchReader& patch) {
  const PatchInfo& info = patch.info();
  std::vector<EdCurve> out;
  out.push_back({info.method.empty() ? "ED" : "ED " + info.method, info.ed_per_frame});
  if (!info.extra_metrics.contains("ed_per_frame_by_method")) return out;
  const JsonView m(info.extra_metrics, (patch.dir() / "patch.json").string(), "metrics");
  const JsonView by = m.at("ed_per_frame_by_method");
  by.expect_object();
  for (const auto& [name, values] : by.raw().items()) {
    const JsonView vals = by.at(name);
    EdCurve c{name, {}};
    for (std::size_t i = 0; i < vals.size(); ++i) c.values.push_back(vals.at(i).number());
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

ContactSheetData load_contact_sheet_data(const PatchReader& patch, int frame) {
  const PatchInfo& info = patch.info();
  if (frame < 1 || frame > info.frames)
    throw UsageError("--frame " + std::to_string(frame) + ": out of range, " +
                     patch.dir().string() + " has frames 1-" + std::to_string(info.frames));
  ContactSheetData d;
  d.frame = frame;
  d.frames = info.frames;
  PatchFrame f = patch.frame(frame);
  d.sfs = std::move(f.sfs);
  d.height = std::move(f.height);
  d.u = std::move(f.u);
  d.v = std::move(f.v);
  d.foam = std::move(f.foam);
  const fs::path in = patch_input_path(patch.dir(), frame);
  std::error_code ec;
  if (fs::exists(in, ec)) {
    d.input = read_grey_image_quietly(in);
    if (!d.input.same_size(d.sfs))
      throw Error(in.string() + ": is " + size_text(d.input) + ", the patch is " +
                  size_text(info.width, info.height));
  }
  d.ed = load_ed_curves(patch);
  return d;
}

}  // namespace wc
