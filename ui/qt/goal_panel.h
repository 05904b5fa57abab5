#pragma once
// The goal list with its buttons, and the planning controls (Plan, Cancel, progress).

#include <QWidget>
#include <vector>

#include "ui/goal.h"
#include "ui/planning_backend.h"

class QLabel;
class QListWidget;
class QTextEdit;
class QProgressBar;
class QPushButton;

namespace attache::ui {

class GoalPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GoalPanel(QWidget* parent = nullptr);

  void setGoals(const std::vector<Goal>& goals);
  QListWidget* list() const { return list_; }
  QPushButton* planButton() const { return plan_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* progressLabel() const { return progress_label_; }

  /// Switches between idle and planning (progress visible, Cancel enabled).
  void setPlanning(bool planning);
  void showProgress(const PlanningProgress& progress);
  /// The outcome under the buttons: a short headline ("Solved: 6 steps", "Cancelled", ...)
  /// and optional details (statistics, the full reason of a failure) in a scrolling box.
  void showOutcome(const QString& headline, const QString& details = QString());
  QTextEdit* statistics() const { return details_; }

 signals:
  void removeRequested(int index);
  void clearRequested();
  void planRequested();
  void cancelRequested();

 private:
  void updateButtons();

  QListWidget* list_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* clear_ = nullptr;
  QPushButton* plan_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* progress_label_ = nullptr;
  QTextEdit* details_ = nullptr;
  bool planning_ = false;
};

}  // namespace attache::ui
