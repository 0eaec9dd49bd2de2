#pragma once
// A fresh temporary directory per test for the result files it writes and reads, and the check
// of a malformed file's error.

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include "vleader/common/input_error.hpp"

class ResultsDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("vleader_results_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir / name) << text; }
  std::string readText(const std::string& name) const {
    std::ifstream in(dir / name, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::filesystem::path dir;
};

class Malformed : public ResultsDir {
 protected:
  /// Writes `text` as `name`, reads it with `read`: the error must name the file, `line` (when
  /// not 0) and contain `what`.
  void expectError(const std::string& name, const std::string& text,
                   const std::function<void(const std::string&)>& read, int line, const std::string& what) {
    write(name, text);
    try {
      read(path(name));
      ADD_FAILURE() << name << ": no error";
    } catch (const vleader::InputError& e) {
      EXPECT_EQ(e.where().file, path(name));
      if (line) {
        EXPECT_EQ(e.where().line, line) << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
};
