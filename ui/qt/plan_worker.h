#pragma once
// Runs PlanningBackend::plan on a worker thread so the window stays responsive; reports
// progress and the result back on the GUI thread.

#include <QObject>
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "ui/planning_backend.h"

namespace attache::ui {

class PlanWorker : public QObject {
  Q_OBJECT

 public:
  /// `backend` must outlive the worker.
  explicit PlanWorker(PlanningBackend& backend, QObject* parent = nullptr);
  /// Cancels a running plan and waits for it (the backend's 200 ms contract bounds the wait).
  ~PlanWorker() override;

  bool running() const { return running_; }
  /// Starts planning. Precondition: !running().
  void start(std::shared_ptr<const Scene> scene, std::vector<Goal> goals, PlanningOptions options);
  /// Asks the running plan to stop; finished() follows with status Cancelled.
  void cancel();
  /// Of the last cancelled run: time from cancel() until the backend returned [ms] (what the
  /// 200 ms contract bounds; the GUI sees finished() once its event loop gets to it). < 0: none.
  double lastCancelLatencyMs() const { return cancel_latency_ms_; }

 signals:
  void progressed(const attache::ui::PlanningProgress& progress);
  void finished(const std::shared_ptr<const attache::ui::PlanningResult>& result);

 private:
  void join();

  PlanningBackend& backend_;
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<std::int64_t> cancel_time_ns_{0};
  std::atomic<double> cancel_latency_ms_{-1.0};
  bool running_ = false;
};

}  // namespace attache::ui
