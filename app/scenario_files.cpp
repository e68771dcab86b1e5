#include "scenario_files.hpp"

#include <algorithm>
#include <filesystem>

#include "commands.hpp"

namespace mrtsltp::app {

std::vector<std::string> scenario_files(const std::vector<std::string>& arguments) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& argument : arguments) {
    std::error_code error;
    if (fs::is_directory(argument, error)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(argument)) {
        if (entry.is_regular_file() && entry.path().extension() == ".yaml")
          found.push_back(entry.path().string());
      }
      if (found.empty()) throw UsageError(argument + ": the folder has no *.yaml scenario files");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(argument, error)) {
      files.push_back(argument);
    } else {
      throw UsageError(argument + ": no such file or folder");
    }
  }
  return files;
}

}  // namespace mrtsltp::app
