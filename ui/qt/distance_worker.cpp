#include "ui/qt/distance_worker.h"

#include <QMetaObject>
#include <exception>

namespace attache::ui {

DistanceWorker::DistanceWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::vector<DistanceSegment>>("std::vector<attache::ui::DistanceSegment>");
  thread_ = std::thread([this] { run(); });
}

DistanceWorker::~DistanceWorker() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void DistanceWorker::setBackend(std::shared_ptr<const DistanceBackend> backend) {
  const std::lock_guard<std::mutex> lock(mutex_);
  backend_ = std::move(backend);
  pending_.reset();
  serial_ = 0;
}

void DistanceWorker::request(const WorldState& state) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!backend_ || !backend_->available()) return;
    pending_ = state;
    ++serial_;
  }
  wake_.notify_all();
}

bool DistanceWorker::busy() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return running_query_ || pending_.has_value();
}

void DistanceWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
    if (stop_) return;
    WorldState state = std::move(*pending_);
    pending_.reset();
    const quint64 serial = serial_;
    std::shared_ptr<const DistanceBackend> backend = backend_;
    running_query_ = true;
    lock.unlock();
    std::vector<DistanceSegment> segments;
    try {
      segments = backend->distances(state);
    } catch (const std::exception&) {
      // The backend contract says it does not throw; an empty answer keeps the GUI alive.
      segments.clear();
    }
    lock.lock();
    running_query_ = false;
    // A newer request supersedes this answer unless nothing else is queued.
    if (backend == backend_ && !pending_) {
      QMetaObject::invokeMethod(
          this, [this, serial, segments = std::move(segments)] { emit ready(serial, segments); },
          Qt::QueuedConnection);
    }
  }
}

}  // namespace attache::ui
