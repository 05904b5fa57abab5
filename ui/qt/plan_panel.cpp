#include "ui/qt/plan_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace attache::ui {

namespace {
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};
constexpr int kDefaultSpeedIndex = 2;
}  // namespace

PlanPanel::PlanPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  steps_ = new QListWidget(this);
  steps_->setObjectName("planSteps");
  steps_->setMinimumWidth(260);
  layout->addWidget(steps_, 2);

  auto* controls = new QVBoxLayout;
  auto* row = new QHBoxLayout;
  play_ = new QToolButton(this);
  play_->setObjectName("playButton");
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play / pause (Space)"));
  speed_ = new QComboBox(this);
  speed_->setObjectName("speedBox");
  for (double s : kSpeeds) speed_->addItem(QString("%1×").arg(s), s);
  speed_->setCurrentIndex(kDefaultSpeedIndex);
  speed_->setToolTip(tr("Playback speed"));
  time_label_ = new QLabel(this);
  time_label_->setObjectName("timeLabel");
  time_label_->setMinimumWidth(120);
  row->addWidget(play_);
  row->addWidget(speed_);
  row->addWidget(time_label_, 1);
  controls->addLayout(row);
  timeline_ = new QSlider(Qt::Horizontal, this);
  timeline_->setObjectName("timeline");
  timeline_->setToolTip(tr("Scrub through the whole plan"));
  controls->addWidget(timeline_);
  controls->addStretch(1);
  layout->addLayout(controls, 3);

  timer_ = new QTimer(this);
  timer_->setInterval(kFrameIntervalMs);
  connect(timer_, &QTimer::timeout, this, &PlanPanel::tick);
  connect(play_, &QToolButton::clicked, this, [this] { playing() ? pause() : play(); });
  connect(timeline_, &QSlider::valueChanged, this,
          [this](int v) { setTime(double(v) / kTicksPerSecond); });
  connect(steps_, &QListWidget::currentRowChanged, this, [this](int k) {
    if (!plan_ || k < 0) return;
    setTime(plan_->step_start(k));
    emit stepSelected(k);
  });
  setPlan(nullptr);
}

void PlanPanel::setPlan(std::shared_ptr<const PlanPreview> plan) {
  pause();
  plan_ = std::move(plan);
  {
    const QSignalBlocker b1(steps_), b2(timeline_);
    steps_->clear();
    if (plan_) {
      for (int k = 0; k < plan_->num_steps(); ++k) {
        const auto& step = plan_->steps()[k];
        auto* item = new QListWidgetItem(
            QString("%1. %2").arg(k + 1).arg(QString::fromStdString(step.label)), steps_);
        item->setToolTip(tr("starts at %1 s, lasts %2 s")
                             .arg(plan_->step_start(k), 0, 'f', 2)
                             .arg(plan_->step_duration(k), 0, 'f', 2));
      }
    }
    timeline_->setRange(0, plan_ ? int(std::ceil(plan_->duration() * kTicksPerSecond)) : 0);
    timeline_->setValue(0);
  }
  const bool has_plan = plan_ && !plan_->empty();
  play_->setEnabled(has_plan);
  timeline_->setEnabled(has_plan);
  speed_->setEnabled(has_plan);
  time_ = 0;
  showTime();
  if (has_plan) {
    const QSignalBlocker b(steps_);
    steps_->setCurrentRow(0);
  }
}

int PlanPanel::selectedStep() const {
  return steps_->currentRow();
}

bool PlanPanel::playing() const {
  return timer_->isActive();
}

double PlanPanel::speed() const {
  return speed_->currentData().toDouble();
}

void PlanPanel::setTime(double t) {
  if (!plan_ || plan_->empty()) return;
  time_ = std::clamp(t, 0.0, plan_->duration());
  const int step = plan_->step_at(time_);
  {
    const QSignalBlocker b1(timeline_), b2(steps_);
    timeline_->setValue(int(std::lround(time_ * kTicksPerSecond)));
    if (steps_->currentRow() != step) steps_->setCurrentRow(step);
  }
  showTime();
  emit timeChanged(time_, step);
}

void PlanPanel::selectStep(int k) {
  if (!plan_ || k < 0 || k >= plan_->num_steps()) return;
  steps_->setCurrentRow(k);  // emits stepSelected via currentRowChanged
}

void PlanPanel::play() {
  if (!plan_ || plan_->empty()) return;
  if (time_ >= plan_->duration()) setTime(0);
  timer_->start();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void PlanPanel::pause() {
  timer_->stop();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
}

void PlanPanel::tick() {
  if (!plan_) return pause();
  const double next = time_ + speed() * kFrameIntervalMs / 1000.0;
  setTime(next);
  if (next >= plan_->duration()) pause();
}

void PlanPanel::showTime() {
  if (!plan_ || plan_->empty()) {
    time_label_->setText(tr("No plan"));
    return;
  }
  time_label_->setText(tr("%1 / %2 s").arg(time_, 0, 'f', 2).arg(plan_->duration(), 0, 'f', 2));
}

}  // namespace attache::ui
