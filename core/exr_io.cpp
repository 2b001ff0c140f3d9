#include "core/exr_io.h"

#include <ImathBox.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <system_error>

#include "core/error.h"

namespace wc {

ExrCompression parse_exr_compression(const std::string& name, const std::string& what) {
  if (name == "none") return ExrCompression::None;
  if (name == "rle") return ExrCompression::Rle;
  if (name == "zip") return ExrCompression::Zip;
  throw UsageError(what + ": " + name + " is not one of none, rle, zip");
}

std::string exr_compression_name(ExrCompression c) {
  switch (c) {
    case ExrCompression::None:
      return "none";
    case ExrCompression::Rle:
      return "rle";
    case ExrCompression::Zip:
      return "zip";
  }
  return "none";
}

void write_exr(const std::filesystem::path& path, const std::vector<ExrChannelOut>& channels,
               ExrCompression compression) {
  if (channels.empty()) throw Error(path.string() + ": no channels to write");
  const int w = channels[0].field->width(), h = channels[0].field->height();
  if (w <= 0 || h <= 0) throw Error(path.string() + ": empty image");
  Imf::Header header(w, h);
  header.compression() = compression == ExrCompression::None  ? Imf::NO_COMPRESSION
                         : compression == ExrCompression::Rle ? Imf::RLE_COMPRESSION
                                                              : Imf::ZIP_COMPRESSION;
  Imf::FrameBuffer fb;
  std::vector<std::vector<half>> halves;
  halves.reserve(channels.size());
  for (const auto& c : channels) {
    if (c.field->width() != w || c.field->height() != h)
      throw Error(path.string() + ": channel " + c.name + " differs in size");
    if (c.type == ChannelType::Float) {
      header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
      fb.insert(c.name, Imf::Slice(Imf::FLOAT, (char*)c.field->data(), sizeof(float),
                                   sizeof(float) * std::size_t(w)));
    } else {
      header.channels().insert(c.name, Imf::Channel(Imf::HALF));
      auto& hv = halves.emplace_back(c.field->size());
      for (std::size_t i = 0; i < hv.size(); ++i) hv[i] = half(c.field->data()[i]);
      fb.insert(c.name, Imf::Slice(Imf::HALF, (char*)hv.data(), sizeof(half),
                                   sizeof(half) * std::size_t(w)));
    }
  }
  try {
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(h);
  } catch (const std::exception& e) {
    throw Error(path.string() + ": cannot write EXR (" + e.what() + ")");
  }
}

ExrImage read_exr(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw Error(path.string() + ": is a folder, expected an EXR file");
  ExrImage img;
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const long long w64 = (long long)dw.max.x - dw.min.x + 1;
    const long long h64 = (long long)dw.max.y - dw.min.y + 1;
    if (w64 <= 0 || h64 <= 0 || w64 > 65536 || h64 > 65536 || w64 * h64 > (1ll << 28))
      throw Error(path.string() + ": unreasonable EXR size " + std::to_string(w64) + "x" +
                  std::to_string(h64));
    img.width = int(w64);
    img.height = int(h64);
    Imf::FrameBuffer fb;
    const std::size_t row_bytes = sizeof(float) * std::size_t(img.width);
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      const Imf::Channel& ch = it.channel();
      if (ch.xSampling != 1 || ch.ySampling != 1)
        throw Error(path.string() + ": channel " + it.name() + " is subsampled");
      auto& f = img.channels[it.name()] = Field(img.width, img.height);
      img.types[it.name()] = ch.type == Imf::HALF ? ChannelType::Half : ChannelType::Float;
      char* base = (char*)f.data() - (std::ptrdiff_t(dw.min.x) * sizeof(float)) -
                   std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(row_bytes);
      fb.insert(it.name(), Imf::Slice(Imf::FLOAT, base, sizeof(float), row_bytes));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path.string() + ": not a readable EXR file (" + e.what() + ")");
  }
  return img;
}

}  // namespace wc
