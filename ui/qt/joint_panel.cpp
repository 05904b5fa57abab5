#include "ui/qt/joint_panel.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "core/robot_model.h"

namespace attache::ui {

namespace {
constexpr double kPi = 3.14159265358979323846;
// Slider resolution: ticks per degree (revolute) or per millimetre (prismatic).
constexpr int kTicksPerUnit = 10;
// Shown units: degrees for revolute joints, millimetres for prismatic ones.
double to_display(double v, bool revolute) {
  return revolute ? v * 180.0 / kPi : v * 1000.0;
}
double from_display(double v, bool revolute) {
  return revolute ? v * kPi / 180.0 : v / 1000.0;
}
}  // namespace

JointPanel::JointPanel(QWidget* parent) : QWidget(parent) {
  layout_ = new QVBoxLayout(this);
  empty_label_ = new QLabel(tr("No robot loaded."), this);
  layout_->addWidget(empty_label_);
  auto* reset = new QPushButton(tr("Reset to scene configuration"), this);
  reset->setObjectName("resetJoints");
  connect(reset, &QPushButton::clicked, this, &JointPanel::resetRequested);
  layout_->addWidget(reset);
  layout_->addStretch(1);
}

void JointPanel::setRobot(const RobotModel* robot, const Eigen::VectorXd& q) {
  robot_ = robot;
  delete rows_;
  rows_ = nullptr;
  sliders_.clear();
  spins_.clear();
  revolute_.clear();
  empty_label_->setVisible(robot == nullptr);
  if (!robot) return;
  rows_ = new QWidget(this);
  auto* grid = new QGridLayout(rows_);
  grid->setContentsMargins(0, 0, 0, 0);
  for (int i = 0; i < robot->dof(); ++i) {
    const Joint& joint = robot->joints()[robot->joint_of_q(i)];
    const bool revolute = joint.type == JointType::Revolute;
    const double lo = to_display(robot->lower_limits()[i], revolute);
    const double hi = to_display(robot->upper_limits()[i], revolute);
    auto* name = new QLabel(QString::fromStdString(joint.name), rows_);
    auto* slider = new QSlider(Qt::Horizontal, rows_);
    slider->setObjectName(QString("jointSlider%1").arg(i));
    slider->setRange(int(std::floor(lo * kTicksPerUnit)), int(std::ceil(hi * kTicksPerUnit)));
    auto* spin = new QDoubleSpinBox(rows_);
    spin->setRange(lo, hi);
    spin->setDecimals(1);
    spin->setSuffix(revolute ? QStringLiteral("°") : QStringLiteral(" mm"));
    spin->setKeyboardTracking(false);
    spin->setToolTip(tr("Limits %1 … %2").arg(lo, 0, 'f', 1).arg(hi, 0, 'f', 1));
    grid->addWidget(name, i, 0);
    grid->addWidget(slider, i, 1);
    grid->addWidget(spin, i, 2);
    connect(slider, &QSlider::valueChanged, this, [this, i](int v) { onSlider(i, v); });
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, i](double v) { onSpin(i, v); });
    sliders_.push_back(slider);
    spins_.push_back(spin);
    revolute_.push_back(revolute);
  }
  grid->setColumnStretch(1, 1);
  layout_->insertWidget(0, rows_);
  showConfiguration(q);
}

void JointPanel::showConfiguration(const Eigen::VectorXd& q) {
  q_ = q;
  for (int i = 0; i < jointCount() && i < q.size(); ++i) {
    const double v = to_display(q[i], revolute_[i]);
    const QSignalBlocker b1(sliders_[i]), b2(spins_[i]);
    sliders_[i]->setValue(int(std::lround(v * kTicksPerUnit)));
    spins_[i]->setValue(v);
  }
}

void JointPanel::onSlider(int i, int value) {
  const double v = double(value) / kTicksPerUnit;
  {
    const QSignalBlocker b(spins_[i]);
    spins_[i]->setValue(v);
  }
  q_[i] = std::clamp(from_display(v, revolute_[i]), robot_->lower_limits()[i],
                     robot_->upper_limits()[i]);
  emit configurationChanged(q_);
}

void JointPanel::onSpin(int i, double value) {
  {
    const QSignalBlocker b(sliders_[i]);
    sliders_[i]->setValue(int(std::lround(value * kTicksPerUnit)));
  }
  q_[i] = std::clamp(from_display(value, revolute_[i]), robot_->lower_limits()[i],
                     robot_->upper_limits()[i]);
  emit configurationChanged(q_);
}

}  // namespace attache::ui
