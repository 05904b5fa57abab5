#include "ui/qt/goal_panel.h"

#include <QAbstractTextDocumentLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QTextEdit>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace attache::ui {

namespace {
/// The details box grows with its text up to this many lines, then scrolls.
constexpr int kMaxDetailLines = 14;
}  // namespace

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
  // Its text changes with every progress report and outcome; a width hint taken from the text
  // would make the dock, and with it the 3D view, change width as planning goes on.
  progress_label_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  layout->addWidget(progress_label_);
  // The outcome's details (the planner's statistics, a failure's full reason) in a read-only
  // text box of fixed height that wraps anywhere (long paths too) and scrolls, so nothing is
  // cut off however narrow the dock or long the text.
  details_ = new QTextEdit(this);
  details_->setObjectName("planStatistics");
  details_->setReadOnly(true);
  details_->setAcceptRichText(false);
  details_->setWordWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
  details_->setLineWrapMode(QTextEdit::WidgetWidth);
  details_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  details_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  // Fit the box to its wrapped text (re-laid out whenever the dock changes width).
  connect(details_->document()->documentLayout(), &QAbstractTextDocumentLayout::documentSizeChanged,
          this, [this](const QSizeF& size) {
            const int max = details_->fontMetrics().lineSpacing() * kMaxDetailLines;
            details_->setFixedHeight(std::min(int(std::ceil(size.height())), max) +
                                     2 * details_->frameWidth());
          });
  details_->setVisible(false);
  layout->addWidget(details_);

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
    details_->clear();
    details_->setVisible(false);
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
  progress_label_->setText(tr("%1 — %2 nodes expanded, %3 geometric calls, %4 s")
                               .arg(QString::fromStdString(p.phase.empty() ? "planning" : p.phase))
                               .arg(p.expanded_nodes)
                               .arg(p.module_calls)
                               .arg(p.elapsed_s, 0, 'f', 1));
}

void GoalPanel::showOutcome(const QString& headline, const QString& details) {
  progress_label_->setText(headline);
  details_->setPlainText(details);
  details_->setVisible(!details.isEmpty());
}

}  // namespace attache::ui
