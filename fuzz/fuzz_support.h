#pragma once
// Shared by the fuzz targets: readers that take a path get the fuzzer's bytes through a
// scratch file of this process, and data files come from the source tree.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace wearlab::fuzz {

/// The fuzzer's input as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Writes the input to `name` in a scratch folder of this process and returns its path.
inline std::filesystem::path scratch_file(const std::uint8_t* data, std::size_t size,
                                          const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wearlab-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// The source tree (robots/, data/).
inline std::filesystem::path data_dir() {
  return WEARLAB_DATA_DIR;
}

}  // namespace wearlab::fuzz
