// PNG through libpng (core/image_io_png.h) against OpenImageIO as the independent reader
// (through the media module, core/media.h): the samples our writer stores and those our
// reader returns are OpenImageIO's, for the footage and for PNG layouts made by ffmpeg.
#include "core/image_io_png.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "core/media.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

media::ImageRead oiio_read(const fs::path& p, bool keep_8bit) {
  media::ReadRequest r;
  r.keep_8bit = keep_8bit;
  return media::module("for the test").read_image(p.string(), r);
}

// OpenImageIO's grey brightness of a file, by read_grey_image's rule as it was when it read
// every format through OpenImageIO: 8-bit samples as byte / 255, then Rec. 601 luma.
Field oiio_grey(const fs::path& p) {
  const media::ImageRead r = oiio_read(p, true);
  EXPECT_EQ(r.status, media::ReadStatus::Ok) << p;
  const int nc = r.spec.channels;
  Field f(r.spec.width, r.spec.height);
  for (std::size_t k = 0; k < f.size(); ++k) {
    float s[3];
    for (int c = 0; c < std::min(nc, 3); ++c)
      s[c] = r.u8.empty() ? r.f32[k * nc + c] : float(r.u8[k * nc + c]) / 255.0f;
    f.data()[k] = nc >= 3 ? 0.299f * s[0] + 0.587f * s[1] + 0.114f * s[2] : s[0];
  }
  return f;
}

TEST(PngIo, WrittenSamplesAreWhatOpenImageIOReads) {
  test_support::TempDir tmp("png_write");
  for (bool paeth : {false, true})  // libpng's per-row filter choice, and recon's Paeth only
    for (int bits : {8, 16})
      for (int nc = 1; nc <= 4; ++nc) {
        const int w = 7, h = 5;
        const std::size_t n = std::size_t(w) * h * nc;
        std::vector<std::uint16_t> s16(n);
        std::vector<std::uint8_t> s8(n);
        // OpenImageIO associates alpha when it reads a PNG: the alpha samples are opaque so
        // that every sample compares as stored.
        const bool alpha = nc == 2 || nc == 4;
        for (std::size_t i = 0; i < n; ++i) {
          const bool is_alpha = alpha && int(i % nc) == nc - 1;
          s16[i] = is_alpha ? 65535 : std::uint16_t((i * 2654435761u) >> 7);
          s8[i] = is_alpha ? 255 : std::uint8_t(s16[i]);
        }
        const fs::path p = tmp.path / ("w" + std::to_string(bits) + "_" + std::to_string(nc) +
                                       (paeth ? "_paeth" : "") + ".png");
        write_png_file(p, w, h, nc, bits, bits == 8 ? (const void*)s8.data() : s16.data(),
                       PngWriteOptions{1, true, paeth});
        ASSERT_TRUE(has_png_signature(p));
        const media::ImageRead r = oiio_read(p, false);
        ASSERT_EQ(r.status, media::ReadStatus::Ok) << p;
        ASSERT_EQ(r.spec.width, w);
        ASSERT_EQ(r.spec.height, h);
        ASSERT_EQ(r.spec.channels, nc);
        EXPECT_EQ(r.spec.type, bits == 8 ? media::PixelType::UInt8 : media::PixelType::UInt16);
        const double full = bits == 8 ? 255.0 : 65535.0;
        for (std::size_t i = 0; i < n; ++i)
          EXPECT_NEAR(r.f32[i], (bits == 8 ? double(s8[i]) : double(s16[i])) / full, 1e-6)
              << p << " sample " << i;
        if (alpha) continue;
        const PngPixels back = read_png(p);
        EXPECT_EQ(back.channels, nc);
        EXPECT_EQ(back.bits, bits);
        for (std::size_t i = 0; i < n; ++i)
          ASSERT_EQ(bits == 8 ? back.bytes[i] : back.sample16(i), bits == 8 ? s8[i] : s16[i]) << p;
      }
}

TEST(PngIo, FootageBrightnessIsOpenImageIOs) {
  for (const char* name : {"Grove2/frame10.png", "Venus/frame11.png"}) {
    const fs::path p = fs::path(WATERCAST_SHARED_DATA) / "flow" / name;
    ASSERT_TRUE(fs::exists(p)) << p << " is missing (../shared/data)";
    const Field ours = read_grey_image(p), theirs = oiio_grey(p);
    ASSERT_TRUE(ours.same_size(theirs));
    for (std::size_t k = 0; k < ours.size(); ++k)
      ASSERT_EQ(ours.data()[k], theirs.data()[k]) << name << " pixel " << k;
  }
}

// PNG layouts the footage does not have, made by ffmpeg: palette, 16-bit grey, 16-bit RGB,
// grey + alpha, RGBA (ffmpeg's test pattern is opaque, so alpha changes nothing).
TEST(PngIo, OtherLayoutsReadAsOpenImageIOReadsThem) {
  test_support::TempDir tmp("png_layouts");
  for (const char* fmt : {"pal8", "gray16be", "rgb48be", "ya8", "rgba", "gray"}) {
    const fs::path p = tmp.path / (std::string(fmt) + ".png");
    const std::string cmd =
        "ffmpeg -v error -y -f lavfi -i testsrc2=size=48x32 -frames:v 1 "
        "-pix_fmt " +
        std::string(fmt) + " '" + p.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (ffmpeg is installed by scripts/setup)";
    const Field ours = read_grey_image(p), theirs = oiio_grey(p);
    ASSERT_TRUE(ours.same_size(theirs)) << fmt;
    for (std::size_t k = 0; k < ours.size(); ++k)
      ASSERT_NEAR(ours.data()[k], theirs.data()[k], 1e-6f) << fmt << " pixel " << k;
  }
}

TEST(PngIo, DamagedFilesAreOneErrorNamingTheFile) {
  test_support::TempDir tmp("png_bad");
  const fs::path good = fs::path(WATERCAST_SHARED_DATA) / "flow/Venus/frame10.png";
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 4000u);
  const fs::path cut = tmp.path / "cut.png", head = tmp.path / "head.png",
                 text = tmp.path / "text.png";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, 3000);
  std::ofstream(head, std::ios::binary) << bytes.substr(0, 20);
  std::ofstream(text) << "not an image\n";
  const auto message = [](const fs::path& p) {
    try {
      read_grey_image(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(cut), cut.string() + ": truncated or corrupt image");
  EXPECT_EQ(message(head), head.string() + ": not a readable image");
  EXPECT_EQ(message(text), text.string() + ": not a readable image");
  EXPECT_THROW(write_png_file(tmp.path / "no" / "dir.png", 2, 2, 1, 8, bytes.data()), Error);
}

}  // namespace
}  // namespace wc
