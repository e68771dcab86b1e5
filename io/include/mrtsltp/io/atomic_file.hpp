// Output files are written completely or not at all: into a temporary file beside the target,
// flushed to disk (fsync) and renamed over it only once everything is written, so that neither a
// killed process nor a crash of the machine leaves a truncated file under the final name for a
// later step to take for a good one. Renaming is atomic on POSIX file systems.
#pragma once

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mrtsltp::io {

// "PATH: what failed: the system's reason".
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  // Creates the temporary file (PATH.tmp.PID.N, unique per process and call). Throws FileError.
  explicit AtomicFile(std::string path);
  // Removes the temporary file unless commit() succeeded; `path` is left as it was.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Buffered; write errors surface in commit().
  std::ostream& stream();
  // Writes out, fsyncs, closes and renames over the path. Throws FileError (and removes the
  // temporary file) when any of it fails.
  void commit();

 private:
  class Buffer;
  std::string path_, temporary_;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool finished_ = false;  // the temporary file is gone: renamed, or removed after a failure
};

// `bytes` as the whole content of `path`, through an AtomicFile.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace mrtsltp::io
