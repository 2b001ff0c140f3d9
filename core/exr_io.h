// OpenEXR reading and writing of named float/half channels of one W×H image.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/field.h"

namespace wc {

enum class ChannelType { Float, Half };

struct ExrChannelOut {
  std::string name;
  const Field* field;
  ChannelType type = ChannelType::Float;
};

// Writes the channels (all the same size) to `path` (ZIP compression). Not atomic by itself:
// callers write to an AtomicFile's temp().
void write_exr(const std::filesystem::path& path, const std::vector<ExrChannelOut>& channels);

struct ExrImage {
  int width = 0, height = 0;
  std::map<std::string, Field> channels;        // every channel converted to float
  std::map<std::string, ChannelType> types;     // the stored type of each
};

// Reads every channel. Throws Error naming the file when it is missing or not an EXR.
ExrImage read_exr(const std::filesystem::path& path);

}  // namespace wc
