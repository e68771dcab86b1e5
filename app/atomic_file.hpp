// Output files are written completely or not at all: into a temporary file beside the target,
// renamed over it only after everything was written and flushed.
#pragma once

#include <fstream>
#include <string>

namespace mrtsltp::app {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws UsageError if the file cannot be created
  ~AtomicFile();                          // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flushes, closes and renames; throws UsageError on an I/O error

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace mrtsltp::app
