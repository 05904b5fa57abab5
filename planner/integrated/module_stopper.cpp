#include "planner/integrated/module_stopper.h"

#include <utility>

namespace attache::integrated {
namespace {

/// How often the caller's cancel flag is looked at; well inside the GUI's 200 ms cancel bound.
constexpr std::chrono::milliseconds kPollInterval{10};

}  // namespace

ModuleStopper::ModuleStopper(const std::atomic<bool>* cancel, double time_limit_seconds,
                             Clock::time_point start, std::function<void()> on_cancel)
    : cancel_(cancel),
      has_deadline_(time_limit_seconds > 0),
      deadline_(start + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(has_deadline_ ? time_limit_seconds : 0))),
      on_cancel_(std::move(on_cancel)),
      watcher_([this] { watch(); }) {}

ModuleStopper::~ModuleStopper() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = true;
  }
  wake_.notify_all();
  watcher_.join();
}

void ModuleStopper::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!finished_) {
    if (cancel_ != nullptr && cancel_->load()) {
      stop_.store(true);
      if (on_cancel_) on_cancel_();
    }
    if (has_deadline_ && Clock::now() >= deadline_) {
      deadline_passed_.store(true);
      stop_.store(true);
    }
    if (stop_.load()) return;
    Clock::time_point next = Clock::now() + kPollInterval;
    if (has_deadline_ && deadline_ < next) next = deadline_;
    wake_.wait_until(lock, next, [this] { return finished_; });
  }
}

}  // namespace attache::integrated
