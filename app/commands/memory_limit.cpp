#include "app/commands/memory_limit.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"

namespace attache::cli {

namespace {
constexpr double kBytesPerMegabyte = 1024.0 * 1024.0;
}  // namespace

std::size_t resident_set_bytes() {
  // statm: "size resident shared ..." in pages. Read with plain syscalls into a stack buffer so
  // the check itself allocates nothing when memory is what is running out.
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buffer[128];
  const ssize_t n = ::read(fd, buffer, sizeof buffer - 1);
  ::close(fd);
  if (n <= 0) return 0;
  buffer[n] = '\0';
  char* end = nullptr;
  std::strtoull(buffer, &end, 10);  // total program size
  const unsigned long long pages = std::strtoull(end, nullptr, 10);
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

MemoryLimit::MemoryLimit(double megabytes, std::function<void()> on_exceeded)
    : megabytes_(megabytes),
      limit_bytes_(megabytes > 0 ? static_cast<std::size_t>(megabytes * kBytesPerMegabyte) : 0),
      on_exceeded_(std::move(on_exceeded)) {
  if (limit_bytes_ > 0) thread_ = std::thread([this] { watch(); });
}

MemoryLimit::~MemoryLimit() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void MemoryLimit::watch() {
  const auto period = std::chrono::duration<double>(kMemoryPollSeconds);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    const std::size_t rss = resident_set_bytes();
    if (rss > limit_bytes_) {
      exceeded_at_.store(rss);
      exceeded_.store(true);
      if (on_exceeded_) on_exceeded_();
      const auto grace = std::chrono::duration<double>(kMemoryGraceSeconds);
      if (wake_.wait_for(lock, grace, [this] { return stop_; })) return;
      // Still planning: a phase that does not poll cancellation. Allocation-free from here.
      char text[256];
      const int n = std::snprintf(text, sizeof text,
                                  "attache-cli: memory limit of %g MB reached (resident set %.1f "
                                  "MB); planning did not stop within %g s of cancellation, "
                                  "exiting\n",
                                  megabytes_, static_cast<double>(rss) / kBytesPerMegabyte,
                                  kMemoryGraceSeconds);
      if (n > 0) {
        const ssize_t written =
            ::write(STDERR_FILENO, text, std::min<std::size_t>(n, sizeof text - 1));
        static_cast<void>(written);  // nothing left to report a failed write to
      }
      std::_Exit(static_cast<int>(ExitCode::ResourceLimit));
    }
    wake_.wait_for(lock, period, [this] { return stop_; });
  }
}

std::string MemoryLimit::message() const {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "memory limit of %g MB reached (resident set %.1f MB)",
                megabytes_, static_cast<double>(exceeded_at_.load()) / kBytesPerMegabyte);
  return buffer;
}

}  // namespace attache::cli
