// The `view` contact sheet: on a small patch written with PatchWriter, the sheet has the
// layout's size and each panel's pixels are what its channel says.
#include "recon/contact_sheet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "core/patch.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 8, kH = 6, kFrames = 3;

class ContactSheet : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("wc_sheet_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             std::to_string(std::random_device{}()));
    fs::create_directories(root_);
    dir_ = root_ / "patch";
    write_patch(Json::object());
  }
  void TearDown() override { fs::remove_all(root_); }

  // Frame t: sfs a ramp along x (0..0.7), height = sfs, foam 1 on column 2, 0.5 at (5,1);
  // velocity (2,0) at (0,0), (−1,0) at (1,0), zero elsewhere.
  static PatchFrame make_frame(int t) {
    PatchFrame f(kW, kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        f.sfs(x, y) = 0.1f * x;
        f.height(x, y) = 0.1f * x;
        f.foam(x, y) = x == 2 ? 1.0f : 0.0f;
      }
    f.foam(5, 1) = 0.5f;
    f.u(0, 0) = 2.0f;
    f.u(1, 0) = -1.0f;
    f.height(7, 5) = 50.0f + t;  // far above the SFS range: clamped white
    return f;
  }

  void write_patch(const Json& extra_metrics) {
    PatchWriter w(dir_, kW, kH);
    for (int t = 1; t <= kFrames; ++t) w.write(t, make_frame(t));
    PatchInfo info;
    info.frames = kFrames;
    info.method = "basic";
    info.ed_per_frame = {0.0, 0.02, 0.05};
    info.extra_metrics = extra_metrics;
    w.finish(info);
  }

  // An 8-bit grey input image for frame t: value 40 + 20·y.
  void write_input(int t, int w = kW, int h = kH) {
    RgbImage img(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) img.at(x, y)[c] = std::uint8_t(40 + 20 * y);
    write_rgb_image(patch_input_path(dir_, t), img);
  }

  static Rgb8 px(RgbImage& img, int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return {p[0], p[1], p[2]};
  }
  // The colour at the centre of patch pixel (x, y) of panel i.
  static Rgb8 panel_px(RgbImage& img, const SheetLayout& L, int i, int x, int y) {
    return px(img, L.panel_x(i) + x * L.scale + L.scale / 2,
              L.panel_y() + y * L.scale + L.scale / 2);
  }

  fs::path root_, dir_;
};

TEST_F(ContactSheet, LayoutScalesSmallPatchesUp) {
  const SheetLayout L = sheet_layout(kW, kH);
  EXPECT_EQ(L.scale, 25);  // 8 px → 200 px
  EXPECT_EQ(L.panel_w, 200);
  EXPECT_EQ(L.panel_h, 150);
  EXPECT_EQ(L.width, L.margin + 5 * (200 + L.margin));
  EXPECT_EQ(L.height, L.plot_y() + L.plot_h + L.margin);
  const SheetLayout big = sheet_layout(352, 288);
  EXPECT_EQ(big.scale, 1);
  EXPECT_EQ(big.panel_w, 352);
}

TEST_F(ContactSheet, PngHasLayoutSizeAndPanelsShowChannels) {
  const PatchReader patch(dir_);
  ContactSheetData d = load_contact_sheet_data(patch, 2);
  EXPECT_TRUE(d.input.empty());
  RgbImage img = draw_contact_sheet(d);
  const SheetLayout L = sheet_layout(kW, kH);
  ASSERT_EQ(img.width, L.width);
  ASSERT_EQ(img.height, L.height);
  const fs::path png = root_ / "sheet.png";
  write_rgb_image(png, img);
  const Field back = read_grey_image(png);
  EXPECT_EQ(back.width(), L.width);
  EXPECT_EQ(back.height(), L.height);

  const Rgb8 white{255, 255, 255}, black{0, 0, 0};
  // Foam (panel 4): white on column 2 at every magnified pixel, black elsewhere, mid-grey 0.5.
  for (int y = 0; y < kH * L.scale; ++y)
    for (int x = 2 * L.scale; x < 3 * L.scale; ++x)
      ASSERT_EQ(px(img, L.panel_x(4) + x, L.panel_y() + y), white) << x << "," << y;
  EXPECT_EQ(panel_px(img, L, 4, 0, 0), black);
  EXPECT_EQ(panel_px(img, L, 4, 5, 1), (Rgb8{128, 128, 128}));
  EXPECT_FLOAT_EQ(back(L.panel_x(4) + 2 * L.scale + 3, L.panel_y() + 7), 1.0f);  // in the PNG too
  // SFS (panel 1): a ramp over its own 1st–99th percentile range, so column 0 black, 7 white,
  // and grey increasing along x.
  EXPECT_EQ(panel_px(img, L, 1, 0, 3), black);
  EXPECT_EQ(panel_px(img, L, 1, 7, 3), white);
  for (int x = 1; x < kW; ++x)
    EXPECT_GT(panel_px(img, L, 1, x, 3).r, panel_px(img, L, 1, x - 1, 3).r);
  // Rebuilt heights (panel 2): the same range, so equal heights give equal pixels, and the
  // out-of-range pixel is clamped white.
  for (int x = 0; x < kW; ++x) EXPECT_EQ(panel_px(img, L, 2, x, 2), panel_px(img, L, 1, x, 2));
  EXPECT_EQ(panel_px(img, L, 2, 7, 5), white);
  // No input stored: panel 0 shows the SFS heights.
  for (int x = 0; x < kW; ++x) EXPECT_EQ(panel_px(img, L, 0, x, 4), panel_px(img, L, 1, x, 4));
  // Velocity (panel 3), normalised by the frame's largest speed 2: (2,0) full red, (−1,0)
  // half-saturated wheel colour 27 (0,209,255) → (127,232,255), zero flow white.
  EXPECT_EQ(panel_px(img, L, 3, 0, 0), (Rgb8{255, 0, 0}));
  EXPECT_EQ(panel_px(img, L, 3, 1, 0), flow_color(-0.5f, 0.0f));
  EXPECT_EQ(panel_px(img, L, 3, 4, 4), white);
  // Label bands above the panels hold some text pixels.
  int text = 0;
  for (int y = L.margin; y < L.panel_y(); ++y)
    for (int x = L.panel_x(4); x < L.panel_x(4) + L.panel_w; ++x)
      text += px(img, x, y) == Rgb8{235, 235, 235};
  EXPECT_GT(text, 20);
}

TEST_F(ContactSheet, StoredInputIsShownAndChecked) {
  write_input(3);
  const PatchReader patch(dir_);
  ContactSheetData d = load_contact_sheet_data(patch, 3);
  ASSERT_FALSE(d.input.empty());
  RgbImage img = draw_contact_sheet(d);
  const SheetLayout L = sheet_layout(kW, kH);
  for (int y = 0; y < kH; ++y) {
    const auto v = std::uint8_t(40 + 20 * y);
    EXPECT_EQ(panel_px(img, L, 0, 3, y), (Rgb8{v, v, v})) << y;
  }
  // Frame 1 has none: SFS shown instead.
  EXPECT_TRUE(load_contact_sheet_data(patch, 1).input.empty());
  // A stored input of the wrong size is an error naming the file.
  write_input(1, kW + 1, kH);
  try {
    load_contact_sheet_data(patch, 1);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("input.0001.png"), std::string::npos) << e.what();
  }
}

TEST_F(ContactSheet, EdPlotDrawsEveryMethodWithLegend) {
  fs::remove_all(dir_);
  write_patch(Json{{"ed_per_frame_by_method",
                    {{"horn-schunck", {0.0, 0.04, 0.09}}, {"nakajima", {0.0, 0.03, 0.06}}}}});
  const PatchReader patch(dir_);
  ContactSheetData d = load_contact_sheet_data(patch, 1);
  ASSERT_EQ(d.ed.size(), 3u);
  EXPECT_EQ(d.ed[1].name, "horn-schunck");
  EXPECT_EQ(d.ed[2].values[2], 0.06);
  RgbImage img = draw_contact_sheet(d);
  const SheetLayout L = sheet_layout(kW, kH);
  // Count the curve colours in the plot area (first: ed_per_frame, then one per method).
  const Rgb8 colours[] = {{235, 235, 235}, {255, 150, 40}, {70, 190, 255}};
  for (const Rgb8& c : colours) {
    int n = 0;
    for (int y = L.plot_y() + 30; y < L.plot_y() + L.plot_h; ++y)
      for (int x = L.margin + 64; x < L.width - L.margin; ++x) n += px(img, x, y) == c;
    EXPECT_GT(n, 50) << int(c.r) << "," << int(c.g) << "," << int(c.b);
  }
  // The first legend swatch.
  EXPECT_EQ(px(img, L.margin + 11, L.plot_y() + 25), colours[0]);
}

TEST_F(ContactSheet, BadFrameAndBadMetricsAreErrors) {
  const PatchReader patch(dir_);
  for (int bad : {0, -1, kFrames + 1}) {
    try {
      load_contact_sheet_data(patch, bad);
      FAIL() << "expected a usage error for frame " << bad;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--frame"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir_);
  write_patch(Json{{"ed_per_frame_by_method", {{"basic", {0.1, "x", 0.2}}}}});
  const PatchReader bad_metrics(dir_);
  try {
    load_contact_sheet_data(bad_metrics, 1);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.ed_per_frame_by_method.basic[1]"),
              std::string::npos)
        << e.what();
  }
}

TEST(SheetFont, TextIsDrawnInTheGlyphCells) {
  RgbImage img(40, 10);
  draw_text(img, 1, 1, "I", 1, {255, 255, 255});
  // 'I': a bar of three on rows 0 and 6, the middle column in between.
  EXPECT_EQ(img.at(2, 1)[0], 255);
  EXPECT_EQ(img.at(3, 4)[0], 255);
  EXPECT_EQ(img.at(1, 4)[0], 0);
  EXPECT_EQ(text_width("ABC", 2), 36);
  draw_text(img, 10, 1, "a", 1, {255, 0, 0});  // lower case drawn as upper case 'A'
  EXPECT_EQ(img.at(10, 4)[0], 255);            // the bar of 'A'
}

}  // namespace
}  // namespace wc
