#include "app/workstation/closure_result_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QVBoxLayout>

namespace slamr {
namespace {
constexpr int kPlotSidePx = 640;  // fits a laptop screen with the numbers below
}

ClosureResultDialog::ClosureResultDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("closureResultDialog"));
  m_plot = new QLabel;
  m_plot->setAlignment(Qt::AlignCenter);
  m_plot->setMinimumSize(200, 200);
  m_numbers = new QLabel;
  m_numbers->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  m_numbers->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  QPushButton* save = buttons->addButton(tr("Save plot…"), QDialogButtonBox::ActionRole);
  connect(save, &QPushButton::clicked, this, &ClosureResultDialog::savePlot);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_plot, 1);
  layout->addWidget(m_numbers);
  layout->addWidget(buttons);
}

void ClosureResultDialog::showReport(const ClosureReport& report) {
  m_report = report;
  setWindowTitle(tr("Cycle-closure test: %1").arg(report.title));
  m_plot->setPixmap(QPixmap::fromImage(
      report.plot.scaled(kPlotSidePx, kPlotSidePx, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
  m_numbers->setText(report.summary.trimmed());
  show();
  raise();
}

void ClosureResultDialog::savePlot() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save plot"), QStringLiteral("closure.png"),
                                                    tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  QSaveFile file(path);  // all or nothing
  if (!file.open(QIODevice::WriteOnly) || !m_report.plot.save(&file, "PNG") || !file.commit())
    QMessageBox::warning(this, tr("Save plot"), tr("Could not write %1: %2").arg(path, file.errorString()));
}

}  // namespace slamr
