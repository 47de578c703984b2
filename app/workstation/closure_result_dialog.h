#pragma once
// The cycle-closure test's result: the plot (scaled to the dialog) above the numbers. Not modal, so the
// operator can keep it beside the map.
#include <QDialog>

#include "app/workstation/closure_report.h"

class QLabel;

namespace slamr {

class ClosureResultDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ClosureResultDialog(QWidget* parent = nullptr);

  void showReport(const ClosureReport& report);
  const ClosureReport& report() const { return m_report; }
  QLabel* plotLabel() const { return m_plot; }

 private:
  void savePlot();

  ClosureReport m_report;
  QLabel* m_plot = nullptr;
  QLabel* m_numbers = nullptr;
};

}  // namespace slamr
