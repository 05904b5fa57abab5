#include "ui/qt/planning_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>
#include <QVBoxLayout>

namespace attache::ui {

namespace {
constexpr double kMaxTimeLimit = 3600.0;  // [s]
constexpr double kMaxSafetyMm = 200.0;
}  // namespace

PlanningDialog::PlanningDialog(const PlanningOptions& options, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Planning options"));
  auto* form = new QFormLayout;
  seed_ = new QSpinBox(this);
  seed_->setObjectName("seed");
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(int(std::min<std::uint64_t>(options.seed, std::numeric_limits<int>::max())));
  seed_->setToolTip(tr("Random seed: the same seed gives the same plan"));
  form->addRow(tr("Seed"), seed_);
  time_limit_ = new QDoubleSpinBox(this);
  time_limit_->setObjectName("timeLimit");
  time_limit_->setRange(0.1, kMaxTimeLimit);
  time_limit_->setDecimals(1);
  time_limit_->setSuffix(" s");
  time_limit_->setValue(options.time_limit_s);
  form->addRow(tr("Time limit"), time_limit_);
  safety_ = new QDoubleSpinBox(this);
  safety_->setObjectName("safetyDistance");
  safety_->setRange(0.0, kMaxSafetyMm);
  safety_->setDecimals(1);
  safety_->setSuffix(" mm");
  safety_->setValue(options.safety_distance * 1000.0);
  safety_->setToolTip(
      tr("Minimum clearance every configuration of the plan keeps; the status "
         "bar turns red below it"));
  form->addRow(tr("Safety distance"), safety_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
}

PlanningOptions PlanningDialog::options() const {
  PlanningOptions o;
  o.seed = static_cast<std::uint64_t>(seed_->value());
  o.time_limit_s = time_limit_->value();
  o.safety_distance = safety_->value() / 1000.0;
  return o;
}

}  // namespace attache::ui
