#include "output_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "commands.hpp"

namespace mrtsltp::app {

namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& folder,
                         const std::string& what) {
  throw UsageError(where + ": '" + folder + "': " + what);
}

}  // namespace

void prepare_output_folder(const std::string& folder, const std::vector<std::string>& subfolders,
                           const std::string& where) {
  namespace fs = std::filesystem;
  if (folder.empty()) throw UsageError(where + ": the output folder's name is empty");
  std::error_code error;
  const fs::file_status status = fs::status(folder, error);
  if (fs::exists(status) && !fs::is_directory(status))
    refuse(where, folder, "is a file, not a folder");
  if (!fs::exists(status) && !fs::create_directories(folder, error) && error)
    refuse(where, folder, "cannot create the folder: " + error.message());
  // Permission bits do not tell (root ignores them; a read-only mount does not show in them):
  // only writing a file does.
  const std::string probe = folder + "/.mrtsltp-write-test." + std::to_string(::getpid());
  {
    std::ofstream out(probe, std::ios::binary);
    if (!out || !(out << "x") || !out.flush()) {
      const int reason = errno;
      fs::remove(probe, error);
      refuse(where, folder, std::string("cannot write in the folder: ") + std::strerror(reason));
    }
  }
  fs::remove(probe, error);
  for (const std::string& sub : subfolders) {
    const std::string path = folder + "/" + sub;
    if (fs::exists(path, error) && !fs::is_directory(path, error))
      refuse(
          where, folder,
          "'" + sub + "' in it is a file, where the folder of scenario or sweep " + sub + " goes");
  }
}

}  // namespace mrtsltp::app
