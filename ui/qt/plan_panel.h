#pragma once
// The plan's symbolic steps, and playback: play/pause, speed, a timeline over the whole plan.
// Emits the time the view should show; owns the playback timer.

#include <QWidget>
#include <memory>

#include "ui/plan_preview.h"

class QComboBox;
class QLabel;
class QListWidget;
class QSlider;
class QTimer;
class QToolButton;

namespace attache::ui {

class PlanPanel : public QWidget {
  Q_OBJECT

 public:
  /// Timeline resolution.
  static constexpr int kTicksPerSecond = 1000;
  static constexpr int kFrameIntervalMs = 33;

  explicit PlanPanel(QWidget* parent = nullptr);

  /// Shows a plan (nullptr: none); selects the first step at time 0.
  void setPlan(std::shared_ptr<const PlanPreview> plan);
  const std::shared_ptr<const PlanPreview>& plan() const { return plan_; }

  double time() const { return time_; }
  int selectedStep() const;
  bool playing() const;
  double speed() const;

  /// Moves the timeline (clamped); emits timeChanged.
  void setTime(double t);
  void selectStep(int k);
  void play();
  void pause();

  QListWidget* stepList() const { return steps_; }
  QSlider* timeline() const { return timeline_; }
  QToolButton* playButton() const { return play_; }
  QComboBox* speedBox() const { return speed_; }

 signals:
  /// Plan time to display [s] and the step it falls into.
  void timeChanged(double t, int step);
  /// A step was chosen from the list (its trajectory should be previewed).
  void stepSelected(int step);

 private:
  void tick();
  void showTime();

  std::shared_ptr<const PlanPreview> plan_;
  double time_ = 0;
  QListWidget* steps_ = nullptr;
  QToolButton* play_ = nullptr;
  QComboBox* speed_ = nullptr;
  QSlider* timeline_ = nullptr;
  QLabel* time_label_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace attache::ui
