// A scratch layout for scenario tests: ROOT/scenarios/ for the files under test and ROOT/models/
// with a copy of the repository's model, so that the default model (../models/robot6.xml relative
// to the scenario) resolves as it does for the bundled scenarios.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace mrtsltp::sim {

class ScenarioDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = std::filesystem::temp_directory_path() /
            ("mrtsltp-scenario-" + test + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "scenarios");
    std::filesystem::create_directories(root_ / "models");
    std::filesystem::copy_file(std::string(MRTSLTP_SOURCE_DIR) + "/models/robot6.xml",
                               root_ / "models/robot6.xml");
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  // Writes `text` to ROOT/scenarios/RELATIVE (creating folders) and returns the absolute path.
  std::string write(const std::string& relative, const std::string& text) const {
    const std::filesystem::path path = root_ / "scenarios" / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  std::string root() const { return root_.string(); }

 private:
  std::filesystem::path root_;
};

}  // namespace mrtsltp::sim
