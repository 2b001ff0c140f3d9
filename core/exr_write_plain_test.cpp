// core/exr_write_plain.cpp against OpenEXR itself: every uncompressed file write_exr now writes
// without OpenEXR is the same bytes as Imf::OutputFile's with NO_COMPRESSION (a patch frame's
// five channels at the pot's size, odd sizes, one pixel, strided half channels, names in and
// out of order, 31-character names); what the writer does not take (strided floats, long or
// repeated names) is left to OpenEXR, nothing written.
#include "core/exr_write_plain.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <half.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/exr_io.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

// What write_exr wrote through OpenEXR before (the reference).
void openexr_write(const fs::path& path, int w, int h, const std::vector<ExrStridedChannel>& ch) {
  Imf::Header header(w, h);
  header.compression() = Imf::NO_COMPRESSION;
  Imf::FrameBuffer fb;
  std::vector<std::vector<half>> halves;
  halves.reserve(ch.size());
  const std::size_t n = std::size_t(w) * std::size_t(h);
  for (const ExrStridedChannel& c : ch) {
    if (c.type == ChannelType::Float) {
      header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
      const std::size_t xs = sizeof(float) * c.stride;
      fb.insert(c.name, Imf::Slice(Imf::FLOAT, (char*)c.base, xs, xs * std::size_t(w)));
    } else {
      header.channels().insert(c.name, Imf::Channel(Imf::HALF));
      auto& hv = halves.emplace_back(n);
      for (std::size_t i = 0; i < n; ++i) hv[i] = half(c.base[i * c.stride]);
      fb.insert(c.name, Imf::Slice(Imf::HALF, (char*)hv.data(), sizeof(half),
                                   sizeof(half) * std::size_t(w)));
    }
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(fb);
  file.writePixels(h);
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Values of every kind a channel meets: signs, zero and minus zero, tiny (half denormals and
// below), large (beyond half's range), fractions.
std::vector<float> values(std::size_t n, int seed) {
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float x = float((i * 2654435761u + std::size_t(seed) * 40503u) % 100003u) / 100003.f;
    switch ((i + std::size_t(seed)) % 7) {
      case 0:
        v[i] = x - 0.5f;
        break;
      case 1:
        v[i] = -0.0f;
        break;
      case 2:
        v[i] = x * 1e-6f;
        break;
      case 3:
        v[i] = x * 1e5f;
        break;
      case 4:
        v[i] = -x * 3.0f;
        break;
      case 5:
        v[i] = std::numeric_limits<float>::denorm_min() * float(i % 5);
        break;
      default:
        v[i] = x;
        break;
    }
  }
  return v;
}

void expect_same_as_openexr(const fs::path& dir, const std::string& tag, int w, int h,
                            const std::vector<ExrStridedChannel>& ch) {
  const fs::path ours = dir / (tag + ".ours.exr"), ref = dir / (tag + ".openexr.exr");
  write_exr(ours, w, h, ch, {}, ExrCompression::None);
  openexr_write(ref, w, h, ch);
  const std::string a = bytes(ours), b = bytes(ref);
  ASSERT_FALSE(b.empty());
  ASSERT_EQ(a.size(), b.size()) << tag;
  EXPECT_TRUE(a == b) << tag << ": first difference at byte "
                      << std::mismatch(a.begin(), a.end(), b.begin()).first - a.begin();
  // And our own reader reads it back.
  const ExrImage img = read_exr(ours);
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.channels.size(), ch.size());
}

TEST(ExrWritePlain, PatchFrameIsOpenExrsBytes) {
  test_support::TempDir tmp("exr_plain");
  for (const auto& [w, h] : {std::pair{352, 288}, std::pair{17, 5}, std::pair{1, 1},
                             std::pair{1, 9}, std::pair{40, 1}}) {
    const std::size_t n = std::size_t(w) * std::size_t(h);
    const std::vector<float> height = values(n, 1), sfs = values(n, 2), u = values(n, 3),
                             v = values(n, 4), foam = values(n, 5);
    // core/patch.cpp's channels, in its order (not the file's).
    expect_same_as_openexr(tmp.path, "patch" + std::to_string(w) + "x" + std::to_string(h), w, h,
                           {{"height", height.data(), 1, ChannelType::Float},
                            {"sfs", sfs.data(), 1, ChannelType::Float},
                            {"vel.u", u.data(), 1, ChannelType::Float},
                            {"vel.v", v.data(), 1, ChannelType::Float},
                            {"foam", foam.data(), 1, ChannelType::Half}});
  }
}

TEST(ExrWritePlain, OrderStridedHalvesAndLongestShortNames) {
  test_support::TempDir tmp("exr_plain");
  const int W = 23, H = 11;
  const std::vector<float> rgb = values(std::size_t(W) * H * 3, 7),
                           a = values(std::size_t(W) * H, 8);
  const std::string n31(31, 'z'), m31 = std::string(30, 'z') + "a";
  expect_same_as_openexr(tmp.path, "mixed", W, H,
                         {{"b", a.data(), 1, ChannelType::Float},
                          {"R", rgb.data(), 3, ChannelType::Half},
                          {"G", rgb.data() + 1, 3, ChannelType::Half},
                          {n31, a.data(), 1, ChannelType::Float},
                          {m31, rgb.data() + 2, 3, ChannelType::Half},
                          {"A", a.data(), 1, ChannelType::Half}});
  expect_same_as_openexr(tmp.path, "one", 1, 1, {{"Y", a.data(), 1, ChannelType::Float}});
}

// A half channel of floats of every kind: every 65,537th bit pattern of the 2^32 (signs,
// zeros, half denormals and below, values that round to half's largest or overflow, infinities,
// quiet and signalling NaNs), converted as OpenEXR is given them (Imath's half(float)).
TEST(ExrWritePlain, HalvesOfEveryKindOfFloat) {
  test_support::TempDir tmp("exr_plain");
  const int W = 256, H = 256;
  std::vector<float> v(std::size_t(W) * H + 1);  // "s" starts one float in
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::uint32_t bits = std::uint32_t(i * 65537u + 12345u);
    std::memcpy(&v[i], &bits, sizeof bits);
  }
  v[0] = 65504.0f, v[1] = 65519.99f, v[2] = 65520.0f, v[3] = -65520.0f;  // half's largest, edges
  v[4] = std::numeric_limits<float>::infinity(), v[5] = -v[4];
  v[6] = std::numeric_limits<float>::quiet_NaN(),
  v[7] = std::numeric_limits<float>::signaling_NaN();
  v[9] = 5.9604645e-8f, v[10] = 2.9802322e-8f, v[11] = 2.9802326e-8f;  // half's smallest, halfway
  expect_same_as_openexr(
      tmp.path, "kinds", W, H,
      {{"h", v.data(), 1, ChannelType::Half}, {"s", v.data() + 1, 1, ChannelType::Half}});
  // Strided (every third float), a tail shorter than 8.
  expect_same_as_openexr(tmp.path, "kinds3", 7, 3, {{"h", v.data(), 3, ChannelType::Half}});
}

TEST(ExrWritePlain, LeavesToOpenExrWhatItDoesNotTake) {
  test_support::TempDir tmp("exr_plain");
  const std::vector<float> px = values(4 * 3 * 3, 9);
  const fs::path p = tmp.path / "none.exr";
  // Strided float, a 32-character name (OpenEXR's long-names flag), a repeated name.
  EXPECT_FALSE(write_exr_plain(p, 4, 3, {{"R", px.data(), 3, ChannelType::Float}}));
  EXPECT_FALSE(write_exr_plain(p, 4, 3, {{std::string(32, 'n'), px.data(), 1}}));
  EXPECT_FALSE(write_exr_plain(p, 4, 3, {{"Y", px.data(), 1}, {"Y", px.data(), 1}}));
  EXPECT_FALSE(fs::exists(p));
  // write_exr still writes them, through OpenEXR: the same bytes as OpenEXR's.
  expect_same_as_openexr(tmp.path, "strided", 4, 3,
                         {{"R", px.data(), 3, ChannelType::Float},
                          {"G", px.data() + 1, 3, ChannelType::Float},
                          {std::string(32, 'n'), px.data() + 2, 3, ChannelType::Half}});
}

TEST(ExrWritePlain, UnwritablePathIsAnErrorNamingIt) {
  test_support::TempDir tmp("exr_plain");
  const std::vector<float> px(4, 0.5f);
  const fs::path p = tmp.path / "no_such_folder" / "x.exr";
  try {
    write_exr_plain(p, 2, 2, {{"Y", px.data(), 1}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wc
