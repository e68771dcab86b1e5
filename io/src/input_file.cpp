#include "mrtsltp/io/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace mrtsltp::io {

std::ifstream open_input_file(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw FileError(path + ": is a directory, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int reason = errno;
    throw FileError(path + ": cannot open the file" +
                    (reason != 0 ? std::string(": ") + std::strerror(reason) : std::string()));
  }
  return in;
}

}  // namespace mrtsltp::io
