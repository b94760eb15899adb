// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A file a test writes for the code under test to read, in the temp directory under a name
// unique to this test and process; every one is removed when the test program exits.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace behave::test {

class ScratchFiles {
 public:
  ~ScratchFiles() {
    std::error_code ec;
    for (const auto& p : paths_)
      std::filesystem::remove(p, ec);
  }
  std::string write(const std::string& prefix, const std::string& text,
                    const std::string& extension) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto path =
        std::filesystem::temp_directory_path() / (prefix + "-" + (info ? info->name() : "setup") +
                                                  "-" + std::to_string(::getpid()) + extension);
    std::ofstream(path) << text;
    paths_.push_back(path);
    return path.string();
  }

 private:
  std::vector<std::filesystem::path> paths_;
};

inline std::string scratch_file(const std::string& prefix, const std::string& text,
                                const std::string& extension = ".toml") {
  static ScratchFiles files;
  return files.write(prefix, text, extension);
}

}  // namespace behave::test
