// Opening an input file with an error that says what is wrong with the path: on Linux a directory
// opens for reading like a file and then reads as empty, so it is refused before it is read.
#pragma once

#include <fstream>
#include <string>

#include "mrtsltp/io/atomic_file.hpp"

namespace mrtsltp::io {

// The file at `path`, open for reading in binary mode. Throws FileError "PATH: is a directory, not
// a file" or "PATH: cannot open the file: REASON" (REASON from the system, e.g. No such file or
// directory).
std::ifstream open_input_file(const std::string& path);

}  // namespace mrtsltp::io
