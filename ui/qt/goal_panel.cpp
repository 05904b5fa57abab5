#include "ui/qt/goal_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QVBoxLayout>

namespace attache::ui {

GoalPanel::GoalPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* hint = new QLabel(tr("Add goals from the <b>Goals</b> menu."), this);
  hint->setWordWrap(true);
  layout->addWidget(hint);
  list_ = new QListWidget(this);
  list_->setObjectName("goalList");
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  layout->addWidget(list_, 1);

  auto* edit_row = new QHBoxLayout;
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setObjectName("removeGoal");
  clear_ = new QPushButton(tr("Clear"), this);
  clear_->setObjectName("clearGoals");
  edit_row->addWidget(remove_);
  edit_row->addWidget(clear_);
  layout->addLayout(edit_row);

  auto* plan_row = new QHBoxLayout;
  plan_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Plan"), this);
  plan_->setObjectName("planButton");
  cancel_ = new QPushButton(style()->standardIcon(QStyle::SP_BrowserStop), tr("Cancel"), this);
  cancel_->setObjectName("cancelButton");
  plan_row->addWidget(plan_);
  plan_row->addWidget(cancel_);
  layout->addLayout(plan_row);

  progress_ = new QProgressBar(this);
  progress_->setObjectName("planProgress");
  progress_->setTextVisible(false);
  layout->addWidget(progress_);
  progress_label_ = new QLabel(this);
  progress_label_->setObjectName("planProgressLabel");
  progress_label_->setWordWrap(true);
  layout->addWidget(progress_label_);

  connect(remove_, &QPushButton::clicked, this, [this] {
    if (list_->currentRow() >= 0) emit removeRequested(list_->currentRow());
  });
  connect(clear_, &QPushButton::clicked, this, &GoalPanel::clearRequested);
  connect(plan_, &QPushButton::clicked, this, &GoalPanel::planRequested);
  connect(cancel_, &QPushButton::clicked, this, &GoalPanel::cancelRequested);
  connect(list_, &QListWidget::currentRowChanged, this, [this] { updateButtons(); });
  setPlanning(false);
}

void GoalPanel::setGoals(const std::vector<Goal>& goals) {
  const int row = list_->currentRow();
  list_->clear();
  for (const auto& g : goals) {
    auto* item = new QListWidgetItem(QString::fromStdString(g.label()), list_);
    item->setToolTip(QString::fromStdString(g.atom()));
  }
  if (row >= 0 && row < list_->count()) list_->setCurrentRow(row);
  updateButtons();
}

void GoalPanel::updateButtons() {
  remove_->setEnabled(!planning_ && list_->currentRow() >= 0);
  clear_->setEnabled(!planning_ && list_->count() > 0);
  plan_->setEnabled(!planning_ && list_->count() > 0);
  cancel_->setEnabled(planning_);
}

void GoalPanel::setPlanning(bool planning) {
  planning_ = planning;
  progress_->setVisible(planning);
  if (planning) {
    progress_->setRange(0, 0);  // busy until the first progress report
    progress_label_->setText(tr("Planning…"));
  }
  updateButtons();
}

void GoalPanel::showProgress(const PlanningProgress& p) {
  if (p.fraction >= 0) {
    progress_->setRange(0, 1000);
    progress_->setValue(int(p.fraction * 1000));
  } else {
    progress_->setRange(0, 0);
  }
  progress_label_->setText(tr("%1 — %2 nodes expanded, %3 module calls, %4 s")
                               .arg(QString::fromStdString(p.phase.empty() ? "planning" : p.phase))
                               .arg(p.expanded_nodes)
                               .arg(p.module_calls)
                               .arg(p.elapsed_s, 0, 'f', 1));
}

void GoalPanel::showOutcome(const QString& text) {
  progress_label_->setText(text);
}

}  // namespace attache::ui
