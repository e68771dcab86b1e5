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
  // A regular file (or a new one) is written to a temporary file beside it (PATH.tmp.PID.N,
  // unique per process and call), beside the file a symbolic link points to when PATH is one, so
  // that the link stays. A target that exists and is not a regular file (a device such as
  // /dev/null, a FIFO, a terminal) is written directly, never replaced; "-" is standard output,
  // written directly. Throws FileError.
  explicit AtomicFile(std::string path);
  // Removes the temporary file unless commit() succeeded; `path` is left as it was.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Buffered; write errors surface in commit().
  std::ostream& stream();
  // Writes out, fsyncs, closes and renames over the path (a direct target: writes out and
  // closes). Throws FileError (and removes the temporary file) when any of it fails.
  void commit();
  // True when the target is written directly (no temporary file, no rename).
  bool direct() const { return temporary_.empty(); }

 private:
  class Buffer;
  std::string path_, target_, temporary_;  // as given, the file renamed over, the temporary file
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool finished_ = false;  // the temporary file is gone: renamed, or removed after a failure
  int registration_ = -1;  // its slot in the signal handler's list (remove_temporaries_on_signal)
};

// Makes SIGINT, SIGTERM and SIGHUP remove the temporary file of every AtomicFile not yet committed
// before the process ends by the signal as it would have without the handler (its default action,
// so the parent sees the signal). The handler is async-signal-safe: it only unlinks the paths
// recorded when each file was created, then re-raises. Call once, early, in a program whose
// output may be large or slow to write. A signal the process was started with ignored stays so.
void remove_temporaries_on_signal();

// `bytes` as the whole content of `path`, through an AtomicFile.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace mrtsltp::io
