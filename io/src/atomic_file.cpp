#include "mrtsltp/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <streambuf>
#include <vector>

namespace mrtsltp::io {

namespace {

[[noreturn]] void fail(const std::string& path, const char* what, int error) {
  throw FileError(path + ": " + what + ": " + std::strerror(error));
}

// Unique per process and call, so concurrent writers (threads or processes) never share a
// temporary file.
std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// The temporary files a signal handler must remove: fixed slots (the handler may not allocate or
// lock), each with its path copied in and a flag saying it is live. Lock-free atomics are
// async-signal-safe.
struct TemporarySlot {
  std::atomic<bool> taken{false};  // owned by an AtomicFile
  std::atomic<bool> live{false};   // `path` is complete and names a file to remove
  char path[4096];
};
std::array<TemporarySlot, 32> temporary_slots;

// The slot now recording `path`, or -1 when all are taken or the path is too long (the file is
// then left behind by a signal, as before; never an error).
int record_temporary(const std::string& path) {
  if (path.size() >= sizeof TemporarySlot::path) return -1;
  for (std::size_t i = 0; i < temporary_slots.size(); ++i) {
    TemporarySlot& slot = temporary_slots[i];
    bool expected = false;
    if (!slot.taken.compare_exchange_strong(expected, true)) continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    slot.live.store(true);
    return static_cast<int>(i);
  }
  return -1;
}

void forget_temporary(int slot) {
  if (slot < 0) return;
  temporary_slots[static_cast<std::size_t>(slot)].live.store(false);
  temporary_slots[static_cast<std::size_t>(slot)].taken.store(false);
}

extern "C" void remove_temporaries_and_reraise(int signal) {
  for (TemporarySlot& slot : temporary_slots) {
    if (slot.live.load()) ::unlink(slot.path);
  }
  // The handler was reset to the default on entry (SA_RESETHAND); the signal is blocked until the
  // handler returns, then ends the process as if never caught.
  ::raise(signal);
}

// Where the data of `path` should go: the regular file to replace (following a symbolic link to
// it), or "" when the target exists and is not a regular file (written directly).
std::string replaced_file(const std::string& path) {
  struct stat target;
  if (::stat(path.c_str(), &target) != 0) return path;  // new (or a dangling link): created
  if (S_ISDIR(target.st_mode)) fail(path, "cannot write the output file", EISDIR);
  if (!S_ISREG(target.st_mode)) return "";
  struct stat link;
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    char* resolved = ::realpath(path.c_str(), nullptr);
    if (resolved != nullptr) {
      std::string real(resolved);
      std::free(resolved);
      return real;
    }
  }
  return path;
}

}  // namespace

void remove_temporaries_on_signal() {
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_reraise;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal the process was started with ignored (nohup, a background job) stays ignored.
    struct sigaction current {};
    if (::sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    ::sigaction(signal, &action, nullptr);
  }
}

// A stream buffer over the temporary file's descriptor: buffered writes, and the first error's
// errno kept for commit(), since std::ostream reports only that something failed.
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(1 << 16) {
    setp(data_.data(), data_.data() + data_.size());
  }
  ~Buffer() override {
    if (fd_ >= 0) ::close(fd_);
  }
  int fd() const { return fd_; }
  int error() const { return error_; }
  // Writes out what is buffered; false (error() set) on failure.
  bool drain() {
    const char* data = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0) {
        if (errno != EINTR) error_ = errno;
        continue;
      }
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(data_.data(), data_.data() + data_.size());
    return error_ == 0;
  }
  // Closes the descriptor; false (error() set) on failure.
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0 && error_ == 0) error_ = errno;
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  int fd_;
  int error_ = 0;
  std::vector<char> data_;
};

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  int fd = -1;
  if (path_ == "-") {
    fd = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0);
    if (fd < 0) fail("standard output", "cannot write", errno);
  } else {
    target_ = replaced_file(path_);
    if (target_.empty()) {
      fd = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0) fail(path_, "cannot open the output for writing", errno);
    } else {
      temporary_ = temporary_name(target_);
      fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (fd < 0) fail(path_, "cannot create the output file", errno);
      registration_ = record_temporary(temporary_);
    }
  }
  buffer_ = std::make_unique<Buffer>(fd);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (finished_) return;
  buffer_.reset();  // closes the descriptor
  if (!direct()) ::unlink(temporary_.c_str());
  forget_temporary(registration_);
}

std::ostream& AtomicFile::stream() { return *stream_; }

void AtomicFile::commit() {
  const auto abandon = [&](const char* what, int error) {
    buffer_.reset();
    if (!direct()) ::unlink(temporary_.c_str());
    forget_temporary(registration_);
    finished_ = true;  // nothing left to remove
    fail(path_ == "-" ? "standard output" : path_, what, error);
  };
  if (!buffer_->drain()) abandon("error while writing the output file", buffer_->error());
  if (direct()) {
    if (!buffer_->close()) abandon("cannot close the output", buffer_->error());
    finished_ = true;
    return;
  }
  // Without the flush to disk, a crash of the machine after the rename could leave an empty file
  // under the final name.
  if (::fsync(buffer_->fd()) != 0) abandon("cannot flush the output file to disk", errno);
  if (!buffer_->close()) abandon("cannot close the output file", buffer_->error());
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    abandon("cannot move the finished output into place", errno);
  }
  forget_temporary(registration_);
  finished_ = true;
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace mrtsltp::io
