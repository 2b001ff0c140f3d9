// Uncompressed scanline EXR, OpenEXR's bytes, few system calls (exr_write_plain.h). The layout
// (OpenEXR's file-layout document; what Imf::OutputFile writes): magic 20000630, version 2
// (flags 0: single part, scanlines, short names), the header's attributes in name order (name
// NUL, type NUL, int32 size, value; a default Header(width, height) holds eight), a NUL, the
// line offset table (uint64 file offset of each scanline's chunk), then per scanline in
// increasing y: int32 y, int32 byte count, each channel's row in channel-name order (float
// channels 4 bytes a pixel, half 2), every value little-endian.
#include "core/exr_write_plain.h"

#include <fcntl.h>
#include <half.h>
#include <immintrin.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/error.h"

namespace wc {

namespace {

// Little-endian appends (the host is little-endian: checked by the caller).
struct Bytes {
  std::vector<char> b;
  void raw(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    b.insert(b.end(), c, c + n);
  }
  void i32(std::int32_t v) { raw(&v, sizeof v); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f32(float v) { raw(&v, sizeof v); }
  void u8(std::uint8_t v) { b.push_back(char(v)); }
  void name(const std::string& s) { raw(s.c_str(), s.size() + 1); }  // with its NUL
  void attribute(const char* n, const char* type, std::int32_t size) {
    name(n);
    name(type);
    i32(size);
  }
};

constexpr std::int32_t kMagic = 20000630;
constexpr std::int32_t kVersion = 2;
constexpr std::int32_t kHalf = 1, kFloat = 2;  // Imf::PixelType
constexpr std::size_t kShortName = 31;         // longer names set OpenEXR's long-names flag
// Bytes a write call hands the kernel. The page cache takes folios of about a call's size, and
// on the 2-core box (a virtual machine whose host takes back free memory, every page zeroed on
// allocation) large folios often come from memory the host has taken back: 457 MB (250 patch
// frames) written in calls of 16 KiB cost 0.15-0.32 s of kernel CPU whether or not 386 MB of
// spool were written just before; 256 KiB calls 0.11-0.14 s alone but 0.92 s after the spool;
// whole-file (1.8 MB) calls 0.57-0.79 s; OpenEXR's one scanline a call (6,344 bytes)
// 0.35-0.57 s (a C program timing each way 3-4 times, 3 s apart; docs/recon_pipeline.md
// "Speed").
constexpr std::uint64_t kChunk = 16 * 1024;

// The header of a default Imf::Header(width, height) with NO_COMPRESSION and these channels
// (sorted by name), up to and including its closing NUL.
void header(Bytes& h, int width, int height, const std::vector<const ExrStridedChannel*>& ch) {
  h.i32(kMagic);
  h.i32(kVersion);
  std::int32_t list = 1;  // the list's closing NUL
  for (const ExrStridedChannel* c : ch) list += std::int32_t(c->name.size() + 1 + 16);
  h.attribute("channels", "chlist", list);
  for (const ExrStridedChannel* c : ch) {
    h.name(c->name);
    h.i32(c->type == ChannelType::Half ? kHalf : kFloat);
    h.u8(0);                    // pLinear
    h.u8(0), h.u8(0), h.u8(0);  // reserved
    h.i32(1), h.i32(1);         // x and y sampling
  }
  h.u8(0);
  h.attribute("compression", "compression", 1);
  h.u8(0);  // NO_COMPRESSION
  for (const char* window : {"dataWindow", "displayWindow"}) {
    h.attribute(window, "box2i", 16);
    h.i32(0), h.i32(0), h.i32(width - 1), h.i32(height - 1);
  }
  h.attribute("lineOrder", "lineOrder", 1);
  h.u8(0);  // INCREASING_Y
  h.attribute("pixelAspectRatio", "float", 4);
  h.f32(1.0f);
  h.attribute("screenWindowCenter", "v2f", 8);
  h.f32(0.0f), h.f32(0.0f);
  h.attribute("screenWindowWidth", "float", 4);
  h.f32(1.0f);
  h.u8(0);
}

std::string why() {
  return std::strerror(errno);
}

// Writes every byte of the iovecs (modified as it goes), at most kChunk bytes a call, each call
// ending at a multiple of kChunk in the file.
void write_all(int fd, std::vector<iovec>& iov, const std::filesystem::path& path) {
  std::size_t i = 0;
  std::uint64_t pos = 0;
  std::vector<iovec> call;
  while (i < iov.size()) {
    const std::uint64_t end = (pos / kChunk + 1) * kChunk;
    std::uint64_t want = 0;
    call.clear();
    for (std::size_t j = i; j < iov.size() && pos + want < end && call.size() < IOV_MAX; ++j) {
      iovec v = iov[j];
      v.iov_len = std::size_t(std::min<std::uint64_t>(v.iov_len, end - pos - want));
      call.push_back(v);
      want += v.iov_len;
    }
    const ssize_t n = ::writev(fd, call.data(), int(call.size()));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw Error(path.string() + ": cannot write EXR (" + (n < 0 ? why() : "no progress") +
                  "; disk full?)");
    pos += std::uint64_t(n);
    std::size_t left = std::size_t(n);
    while (left > 0) {
      if (left >= iov[i].iov_len) {
        left -= iov[i].iov_len;
        ++i;
      } else {
        iov[i].iov_base = static_cast<char*>(iov[i].iov_base) + left;
        iov[i].iov_len -= left;
        left = 0;
      }
    }
  }
}

// n floats (stride apart) to halves as Imath's half(float) rounds them (nearest, ties to
// even). With F16C, 8 at a time: the same bits for every float but the signalling NaNs
// (compared over all 2^32 bit patterns; Imath itself converts with F16C when built for it), so a
// block of 8 holding a NaN goes through half().
__attribute__((target("avx,f16c"))) void to_half_f16c(const float* src, std::size_t stride,
                                                      std::size_t n, half* dst) {
  std::size_t i = 0;
  alignas(32) float block[8];
  for (; i + 8 <= n; i += 8) {
    for (std::size_t k = 0; k < 8; ++k) block[k] = src[(i + k) * stride];
    const __m256 v = _mm256_load_ps(block);
    if (_mm256_movemask_ps(_mm256_cmp_ps(v, v, _CMP_UNORD_Q)) != 0) {
      for (std::size_t k = 0; k < 8; ++k) dst[i + k] = half(block[k]);
      continue;
    }
    const __m128i h = _mm256_cvtps_ph(v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), h);
  }
  for (; i < n; ++i) dst[i] = half(src[i * stride]);
}

void to_half(const float* src, std::size_t stride, std::size_t n, half* dst) {
  static const bool f16c = __builtin_cpu_supports("avx") && __builtin_cpu_supports("f16c");
  static_assert(sizeof(half) == 2);
  if (f16c) return to_half_f16c(src, stride, n, dst);
  for (std::size_t i = 0; i < n; ++i) dst[i] = half(src[i * stride]);
}

}  // namespace

bool write_exr_plain(const std::filesystem::path& path, int width, int height,
                     const std::vector<ExrStridedChannel>& channels) {
  if (std::endian::native != std::endian::little) return false;
  if (channels.empty() || width <= 0 || height <= 0) return false;
  std::vector<const ExrStridedChannel*> ch;
  std::size_t pixel_bytes = 0;
  for (const ExrStridedChannel& c : channels) {
    if (c.name.empty() || c.name.size() > kShortName || c.name.find('\0') != std::string::npos)
      return false;
    if (c.type == ChannelType::Float && c.stride != 1) return false;
    if (c.stride == 0 || !c.base) return false;
    ch.push_back(&c);
    pixel_bytes += c.type == ChannelType::Half ? 2 : 4;
  }
  std::sort(ch.begin(), ch.end(), [](const ExrStridedChannel* a, const ExrStridedChannel* b) {
    return std::strcmp(a->name.c_str(), b->name.c_str()) < 0;  // Imf::ChannelList's order
  });
  for (std::size_t k = 1; k < ch.size(); ++k)
    if (ch[k - 1]->name == ch[k]->name) return false;
  const std::size_t w = std::size_t(width), h = std::size_t(height);
  const std::size_t row_bytes = w * pixel_bytes;
  if (row_bytes > std::size_t(INT32_MAX)) return false;

  // The half channels converted as OpenEXR is given them (Imath's half(float)).
  std::vector<std::vector<half>> halves(ch.size());
  for (std::size_t k = 0; k < ch.size(); ++k) {
    if (ch[k]->type != ChannelType::Half) continue;
    std::vector<half>& hv = halves[k];
    hv.resize(w * h);
    to_half(ch[k]->base, ch[k]->stride, hv.size(), hv.data());
  }

  Bytes head;
  header(head, width, height, ch);
  const std::uint64_t first = head.b.size() + 8 * h;
  for (std::size_t y = 0; y < h; ++y) head.u64(first + y * (8 + row_bytes));
  std::vector<std::int32_t> line(2 * h);  // each chunk's y and byte count
  std::vector<iovec> iov;
  iov.reserve(1 + h * (1 + ch.size()));
  iov.push_back({head.b.data(), head.b.size()});
  for (std::size_t y = 0; y < h; ++y) {
    line[2 * y] = std::int32_t(y);
    line[2 * y + 1] = std::int32_t(row_bytes);
    iov.push_back({&line[2 * y], 8});
    for (std::size_t k = 0; k < ch.size(); ++k) {
      if (ch[k]->type == ChannelType::Half)
        iov.push_back({halves[k].data() + y * w, 2 * w});
      else
        iov.push_back({const_cast<float*>(ch[k]->base) + y * w, 4 * w});
    }
  }

  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw Error(path.string() + ": cannot write EXR (" + why() + ")");
  try {
    write_all(fd, iov, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw Error(path.string() + ": cannot write EXR (" + why() + ")");
  return true;
}

}  // namespace wc
