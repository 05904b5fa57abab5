#pragma once
// Planning options: seed, time limit, safety distance.

#include <QDialog>

#include "ui/planning_backend.h"

class QDoubleSpinBox;
class QSpinBox;

namespace attache::ui {

class PlanningDialog : public QDialog {
  Q_OBJECT

 public:
  explicit PlanningDialog(const PlanningOptions& options, QWidget* parent = nullptr);
  PlanningOptions options() const;

 private:
  QSpinBox* seed_ = nullptr;
  QDoubleSpinBox* time_limit_ = nullptr;
  QDoubleSpinBox* safety_ = nullptr;
};

}  // namespace attache::ui
