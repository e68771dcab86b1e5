#include "atomic_file.hpp"

#include <cstdio>
#include <unistd.h>

#include "commands.hpp"

namespace mrtsltp::app {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".tmp." + std::to_string(::getpid())) {
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw UsageError(path_ + ": cannot create the output file");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  out_.close();
  if (!out_) throw UsageError(path_ + ": error while writing the output file");
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    throw UsageError(path_ + ": cannot move the finished output into place");
  }
  committed_ = true;
}

}  // namespace mrtsltp::app
