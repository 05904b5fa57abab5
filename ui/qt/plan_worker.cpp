#include "ui/qt/plan_worker.h"

#include <QMetaObject>
#include <chrono>
#include <exception>

namespace attache::ui {

namespace {
std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

PlanWorker::PlanWorker(PlanningBackend& backend, QObject* parent)
    : QObject(parent), backend_(backend) {}

PlanWorker::~PlanWorker() {
  cancel_ = true;
  join();
}

void PlanWorker::join() {
  if (thread_.joinable()) thread_.join();
}

void PlanWorker::start(std::shared_ptr<const Scene> scene, std::vector<Goal> goals,
                       PlanningOptions options) {
  Q_ASSERT(!running_);
  join();  // the previous run has reported already; reap its thread
  cancel_ = false;
  cancel_latency_ms_ = -1.0;
  running_ = true;
  thread_ = std::thread([this, scene = std::move(scene), goals = std::move(goals), options] {
    auto result = std::make_shared<PlanningResult>();
    try {
      *result = backend_.plan(scene, goals, options, cancel_, [this](const PlanningProgress& p) {
        QMetaObject::invokeMethod(
            this, [this, p] { emit progressed(p); }, Qt::QueuedConnection);
      });
    } catch (const std::exception& e) {
      // The contract says plan() never throws; a bug there must not take the GUI down.
      result->status = PlanningStatus::Failed;
      result->message = std::string("internal planner error: ") + e.what();
    }
    if (cancel_) cancel_latency_ms_ = double(now_ns() - cancel_time_ns_) / 1e6;
    std::shared_ptr<const PlanningResult> done = std::move(result);
    QMetaObject::invokeMethod(
        this,
        [this, done] {
          running_ = false;
          emit finished(done);
        },
        Qt::QueuedConnection);
  });
}

void PlanWorker::cancel() {
  if (!running_ || cancel_) return;
  cancel_time_ns_ = now_ns();
  cancel_ = true;
}

}  // namespace attache::ui
