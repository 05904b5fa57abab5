#pragma once
// A scoped file size limit: the output tests' stand-in for a disk that fills up half-way
// through a write. Header-only and free of GoogleTest, so the QTest GUI test can use it too.

#include <sys/resource.h>

#include <csignal>

namespace attache::test {

/// Lowers the soft RLIMIT_FSIZE to `bytes` for its lifetime, so write(2) fails with EFBIG past
/// that size (as a full disk fails with ENOSPC), and ignores SIGXFSZ, which would otherwise
/// kill the process at the first write beyond the limit. The destructor (or `restore()`)
/// puts back the old limit and signal disposition, also when an assertion leaves the scope
/// early. Both are per process: not for tests that write files from other threads meanwhile.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    if (::getrlimit(RLIMIT_FSIZE, &saved_) != 0) return;
    struct rlimit lowered = saved_;
    lowered.rlim_cur = bytes;
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    active_ = ::setrlimit(RLIMIT_FSIZE, &lowered) == 0;
    if (!active_) std::signal(SIGXFSZ, old_handler_);
  }
  ~FileSizeLimit() { restore(); }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  /// True while the lowered limit is in force; a test asserts it before relying on it.
  bool active() const { return active_; }

  /// Ends the limit early (idempotent).
  void restore() {
    if (!active_) return;
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
    active_ = false;
  }

 private:
  struct rlimit saved_ {};
  void (*old_handler_)(int) = SIG_DFL;
  bool active_ = false;
};

}  // namespace attache::test
