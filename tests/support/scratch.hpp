#pragma once
// Scratch directories and whole-file text helpers for tests.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vleader::test {

/// A fresh, empty directory under the system's temporary directory, unique to this process.
inline std::filesystem::path scratchDir(const std::string& name) {
  const auto p =
      std::filesystem::temp_directory_path() / ("vleader_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace vleader::test
