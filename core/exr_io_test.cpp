// core/exr_io.cpp's strided write (channels read from interleaved float arrays, float or half,
// string attributes) against its own reader: every value back (half ones as Imath rounds
// them), the header's strings returned, a file cut short refused.
#include "core/exr_io.h"

#include <gtest/gtest.h>
#include <half.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

TEST(ExrStrided, ChannelsAndStringsRoundTrip) {
  test_support::TempDir tmp("exr_io");
  const int W = 19, H = 37;  // several 16-line ZIP blocks, an odd width
  std::vector<float> rgb(std::size_t(W) * H * 3), a(std::size_t(W) * H);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int c = 0; c < 3; ++c) rgb[i * 3 + std::size_t(c)] = 0.001f * float(i) + 0.3f * float(c);
    a[i] = 1.f / (1.f + float(i));
  }
  const std::vector<ExrStridedChannel> ch = {{"R", rgb.data(), 3, ChannelType::Float},
                                             {"G", rgb.data() + 1, 3, ChannelType::Float},
                                             {"B", rgb.data() + 2, 3, ChannelType::Half},
                                             {"A", a.data(), 1, ChannelType::Half}};
  const auto path = tmp.path / "s.exr";
  write_exr(path, W, H, ch, {{"watercast:settings", "0123abcd"}, {"comments", "a note"}},
            ExrCompression::Zip);
  const ExrImage img = read_exr(path);
  ASSERT_EQ(img.width, W);
  ASSERT_EQ(img.height, H);
  EXPECT_EQ(img.types.at("R"), ChannelType::Float);
  EXPECT_EQ(img.types.at("B"), ChannelType::Half);
  EXPECT_EQ(img.strings.at("watercast:settings"), "0123abcd");
  EXPECT_EQ(img.strings.at("comments"), "a note");
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + std::size_t(x);
      ASSERT_EQ(img.channels.at("R")(x, y), rgb[i * 3]) << x << "," << y;
      ASSERT_EQ(img.channels.at("G")(x, y), rgb[i * 3 + 1]);
      ASSERT_EQ(img.channels.at("B")(x, y), float(half(rgb[i * 3 + 2])));
      ASSERT_EQ(img.channels.at("A")(x, y), float(half(a[i])));
    }
  // Cut short: the reader refuses it (render's --resume then renders the frame again).
  std::ifstream in(path, std::ios::binary);
  const std::string all{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::ofstream(tmp.path / "cut.exr", std::ios::binary)
      .write(all.data(), std::streamsize(all.size() - 40));
  EXPECT_THROW(read_exr(tmp.path / "cut.exr"), Error);
}

TEST(ExrStrided, RefusesNothingToWrite) {
  test_support::TempDir tmp("exr_io");
  float v = 0;
  EXPECT_THROW(write_exr(tmp.path / "a.exr", 1, 1, {}, {}, ExrCompression::Zip), Error);
  EXPECT_THROW(write_exr(tmp.path / "b.exr", 0, 1, {{"Y", &v, 1, ChannelType::Float}}, {},
                         ExrCompression::Zip),
               Error);
}

}  // namespace
}  // namespace wc
