#pragma once
// A fresh folder per test, under the build tree, holding the one-grasper
// tools.toml that the `toolsight view` tests share; `view(args)` runs the
// binary with its stdout and stderr captured in that folder (paths in args
// are given in full).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_run.hpp"

namespace ts::testing {

// Blue strip marker, hue 200-250 deg, as the simulator draws the grasper.
inline constexpr const char* kGrasperTools =
    "[[tool]]\nname = \"grasper\"\nrole = \"grasper\"\nhue = [200, 250]\nmin_saturation = 0.5\n"
    "min_value = 0.12\ndiameter_mm = 5.0\nmarker_width_mm = 2.0\n";

class ViewFolder : public ::testing::Test {
 protected:
  // suite: the folder under the build tree that holds one folder per test.
  explicit ViewFolder(std::string suite) : suite_(std::move(suite)) {}
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(TOOLSIGHT_BINARY_DIR) / suite_ / info->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "tools.toml") << kGrasperTools;
  }
  CliResult view(std::vector<std::string> args) const {
    args.insert(args.begin(), "view");
    return runCli(TOOLSIGHT_EXE, args, dir_);
  }
  std::filesystem::path dir_;

 private:
  std::string suite_;
};

}  // namespace ts::testing
