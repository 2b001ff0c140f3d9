// Uncompressed scanline EXR written without OpenEXR's line-by-line path: the same bytes as
// OpenEXR 3's Imf::OutputFile with NO_COMPRESSION and a default Header(width, height) (the
// header's attributes in name order, the line offset table, one chunk per scanline: y, byte
// count, the channels' rows in name order), handed to the kernel straight from the channels'
// memory in writev calls of 16 KiB. OpenEXR writes such a file one scanline a call (~6 KB for
// a 352x288 patch frame), which costs the kernel about twice the CPU (exr_write_plain.cpp,
// kChunk). core/exr_write_plain_test.cpp compares the bytes with OpenEXR's own.
#pragma once
#include <filesystem>
#include <vector>

#include "core/exr_io.h"

namespace wc {

// Writes `path` when the image is one this writer takes: little-endian host, float channels
// of stride 1 (half channels of any stride), distinct non-empty names of at most 31
// characters (OpenEXR's short names). Returns false, having written nothing, otherwise (the
// caller then writes through OpenEXR). Throws Error naming the file when it cannot be written.
bool write_exr_plain(const std::filesystem::path& path, int width, int height,
                     const std::vector<ExrStridedChannel>& channels);

}  // namespace wc
