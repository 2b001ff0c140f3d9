// author/render_settings.cpp: the render section's keys, checked with errors naming the file
// and field (the style's name is the renderer's to check: render/styles_test.cpp).
#include <gtest/gtest.h>

#include "author/render_settings.h"
#include "core/error.h"

namespace wc {
namespace {

std::string error_of(const Json& j) {
  try {
    read_render_settings(j, "s.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RenderSettings, DefaultsWhenAbsent) {
  const RenderSettings r = read_render_settings(Json(), "s.json");
  EXPECT_EQ(r.width, 960);
  EXPECT_EQ(r.height, 540);
  EXPECT_EQ(r.spp, 16);
  EXPECT_EQ(r.style, "photoreal");
  EXPECT_DOUBLE_EQ(r.shutter, 0.5);
  EXPECT_EQ(r.caustics, Caustics::Manifold);  // the photoreal default since 25 Dec
  EXPECT_EQ(r.view_transform, ViewTransform::Standard);
  EXPECT_EQ(r.sampler, SamplerChoice::Style);
  EXPECT_DOUBLE_EQ(r.clamp, 0.0);
}

TEST(RenderSettings, ReadsEveryKey) {
  const Json j = Json::parse(R"({"resolution": [64, 36], "spp": 4, "style": "clay",
    "max_depth": 3, "seed": 9, "exposure": -1.5, "shutter": 0.25, "caustics": "path",
    "exr_half": true, "view_transform": "filmic", "filter": "gaussian", "filter_radius": 2,
    "sampler": "independent", "clamp": 10})");
  const RenderSettings r = read_render_settings(j, "s.json");
  EXPECT_EQ(r.width, 64);
  EXPECT_EQ(r.height, 36);
  EXPECT_EQ(r.spp, 4);
  EXPECT_EQ(r.style, "clay");
  EXPECT_EQ(r.max_depth, 3);
  EXPECT_EQ(r.seed, 9u);
  EXPECT_DOUBLE_EQ(r.exposure, -1.5);
  EXPECT_DOUBLE_EQ(r.shutter, 0.25);
  EXPECT_EQ(r.caustics, Caustics::Path);
  EXPECT_TRUE(r.exr_half);
  EXPECT_EQ(r.view_transform, ViewTransform::Filmic);
  EXPECT_EQ(r.filter, PixelFilter::Gaussian);
  EXPECT_DOUBLE_EQ(r.filter_radius, 2.0);
  EXPECT_EQ(r.sampler, SamplerChoice::Independent);
  EXPECT_DOUBLE_EQ(r.clamp, 10.0);
  EXPECT_EQ(read_render_settings(Json::parse(R"({"sampler": "sobol"})"), "s.json").sampler,
            SamplerChoice::Sobol);
  EXPECT_EQ(read_render_settings(Json::parse(R"({"caustics": "manifold"})"), "s.json").caustics,
            Caustics::Manifold);
}

TEST(RenderSettings, ErrorsNameFileAndField) {
  EXPECT_NE(error_of(Json::parse(R"({"style": 3})")).find("render.style"), std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"caustics": "some"})"))
                .find("render.caustics: unknown value 'some' (off, path, manifold)"),
            std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"resolution": [0, 10]})")).find("render.resolution[0]"),
            std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"resolution": [320]})"))
                .find("render.resolution: expected [width, height]"),
            std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"spp": 0})")).find("render.spp"), std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"shutter": 2})")).find("render.shutter"), std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"sharpness": 2})")).find("render.sharpness: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"view_transform": "agx"})")).find("render.view_transform"),
            std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"sampler": "halton"})"))
                .find("render.sampler: unknown value 'halton' (style, independent, sobol)"),
            std::string::npos);
  EXPECT_NE(error_of(Json::parse(R"({"clamp": -1})")).find("render.clamp"), std::string::npos);
}

TEST(RenderSettings, ResolutionLimits) {
  EXPECT_NO_THROW(check_resolution(64, 36, "--resolution", true));
  EXPECT_THROW(check_resolution(0, 36, "--resolution", true), UsageError);
  EXPECT_THROW(check_resolution(20000, 36, "--resolution", true), UsageError);
  EXPECT_THROW(check_resolution(16000, 16000, "x", false), Error);
}

}  // namespace
}  // namespace wc
