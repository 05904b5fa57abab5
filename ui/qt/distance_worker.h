#pragma once
// Live distance lines without blocking the GUI thread: request() hands a world state to a
// background thread; the newest request wins (states queued while a query runs collapse into
// one), and ready() delivers its segments on the GUI thread.

#include <QObject>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "ui/distance_backend.h"

namespace attache::ui {

class DistanceWorker : public QObject {
  Q_OBJECT

 public:
  explicit DistanceWorker(QObject* parent = nullptr);
  /// Stops the thread after the query in flight.
  ~DistanceWorker() override;

  /// Uses `backend` from now on (nullptr: none); pending requests are dropped.
  void setBackend(std::shared_ptr<const DistanceBackend> backend);
  /// Queues `state` (replacing anything still queued). Ignored without a backend.
  void request(const WorldState& state);
  /// True while a query is queued or running.
  bool busy() const;

 signals:
  /// Segments for the state of request `serial` (requests are numbered from 1 per backend).
  void ready(quint64 serial, const std::vector<attache::ui::DistanceSegment>& segments);

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<const DistanceBackend> backend_;
  std::optional<WorldState> pending_;
  quint64 serial_ = 0;
  bool running_query_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace attache::ui
