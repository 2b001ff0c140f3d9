// Helpers shared by the fuzz targets: a per-process scratch folder in /dev/shm (or /tmp).
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace wc::fuzz {

inline std::filesystem::path scratch_file(const std::string& name) {
  static const std::filesystem::path dir = [] {
    std::filesystem::path base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    auto d = base / ("wc_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir / name;
}

inline void write_bytes(const std::filesystem::path& p, const std::uint8_t* data,
                        std::size_t size) {
  std::ofstream o(p, std::ios::binary | std::ios::trunc);
  o.write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

}  // namespace wc::fuzz
