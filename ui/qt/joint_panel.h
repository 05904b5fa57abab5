#pragma once
// Operator assist: one slider and spin box per joint (degrees or millimetres), within the
// joint limits, to move the arm by hand.

#include <Eigen/Core>
#include <QWidget>
#include <vector>

class QDoubleSpinBox;
class QSlider;
class QLabel;
class QVBoxLayout;

namespace attache {
class RobotModel;
}

namespace attache::ui {

class JointPanel : public QWidget {
  Q_OBJECT

 public:
  explicit JointPanel(QWidget* parent = nullptr);

  /// Rebuilds the controls for `robot` (nullptr: none) and shows `q`.
  void setRobot(const RobotModel* robot, const Eigen::VectorXd& q);
  /// Shows q without emitting configurationChanged (plan playback, reset).
  void showConfiguration(const Eigen::VectorXd& q);
  Eigen::VectorXd configuration() const { return q_; }
  int jointCount() const { return static_cast<int>(sliders_.size()); }
  QSlider* slider(int i) const { return sliders_[i]; }

 signals:
  /// The operator moved joint(s); q in radians / metres.
  void configurationChanged(const Eigen::VectorXd& q);
  void resetRequested();

 private:
  void onSlider(int i, int value);
  void onSpin(int i, double value);

  const RobotModel* robot_ = nullptr;
  Eigen::VectorXd q_;
  std::vector<QSlider*> sliders_;
  std::vector<QDoubleSpinBox*> spins_;
  std::vector<bool> revolute_;
  QWidget* rows_ = nullptr;
  QVBoxLayout* layout_ = nullptr;
  QLabel* empty_label_ = nullptr;
};

}  // namespace attache::ui
