#pragma once
// Helpers shared by the view tests.

#include <filesystem>
#include <fstream>
#include <string>

namespace wearlab::view::testing {

// writes `text` to a file `name` in the view tests' scratch folder and returns its path
inline std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(WEARLAB_TEST_TMP) / "view";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace wearlab::view::testing
