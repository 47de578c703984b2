#include "widgets/tag_panel.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QMenu>
#include <QPushButton>
#include <QSaveFile>
#include <QTableView>
#include <QVBoxLayout>

#include "core/common/log_sink.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {
constexpr qint64 kMaxTagFileBytes = 16 * 1024 * 1024;  // a tag table is small; anything bigger is a mistake
}

TagPanel::TagPanel(TagTableModel& model, QWidget* parent) : QWidget(parent), m_model(model) {
  m_view = new QTableView;
  m_view->setModel(&m_model);
  m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_view->setSelectionMode(QAbstractItemView::SingleSelection);
  m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::SelectedClicked);
  m_view->horizontalHeader()->setStretchLastSection(true);
  m_view->setWordWrap(false);
  // Columns fit their contents when rows come or go; the user can still resize them.
  auto fit = [this] { m_view->resizeColumnsToContents(); };
  connect(&m_model, &QAbstractItemModel::rowsInserted, m_view, fit);
  connect(&m_model, &QAbstractItemModel::modelReset, m_view, fit);
  m_view->verticalHeader()->hide();
  m_view->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(m_view, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
    if (const std::unique_ptr<QMenu> menu = contextMenuFor(m_view->indexAt(pos)))
      menu->exec(m_view->viewport()->mapToGlobal(pos));
  });

  auto button = [this](const QString& text, void (TagPanel::*slot)()) {
    auto* b = new QPushButton(text);
    connect(b, &QPushButton::clicked, this, slot);
    return b;
  };
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(button(tr("Add…"), &TagPanel::addNamedTag));
  buttons->addWidget(button(tr("Delete"), &TagPanel::deleteSelected));
  buttons->addStretch();
  buttons->addWidget(button(tr("Import…"), &TagPanel::importWithDialog));
  buttons->addWidget(button(tr("Export…"), &TagPanel::exportWithDialog));

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(m_view);
  layout->addLayout(buttons);
}

std::unique_ptr<QMenu> TagPanel::contextMenuFor(const QModelIndex& index) {
  if (!index.isValid()) return nullptr;
  const QString tag_id = m_model.tagIdAt(index.row());
  const int row = m_model.rowOf(tag_id);
  if (row < 0) return nullptr;
  auto menu = std::make_unique<QMenu>(this);
  const TagEntry& entry = m_model.entries()[static_cast<std::size_t>(row)];
  QAction* go_to = menu->addAction(tr("Go to %1").arg(entry.label()));
  go_to->setObjectName(QStringLiteral("goToTagAction"));
  // A tag named before it was read can be chosen too: navigation says it is not on the map yet.
  if (!entry.has_position) go_to->setToolTip(tr("Not on the map yet: the reader has not seen this tag"));
  connect(go_to, &QAction::triggered, this, [this, tag_id] { emit goToTagRequested(tag_id); });
  return menu;
}

bool TagPanel::importFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly) || file.size() > kMaxTagFileBytes) {
    emit message(int(LogLevel::Error), tr("Cannot import %1: %2").arg(path, file.errorString()));
    return false;
  }
  const QStringList problems = m_model.importCsv(QString::fromUtf8(file.readAll()), QFileInfo(path).fileName());
  for (const QString& problem : problems) emit message(int(LogLevel::Warning), problem);
  emit message(int(LogLevel::Info), tr("Imported tags from %1 (%n bad line(s))", nullptr, int(problems.size())).arg(path));
  return true;
}

bool TagPanel::exportFile(const QString& path) {
  QSaveFile file(path);  // all or nothing: an interrupted export never leaves half a table
  if (!file.open(QIODevice::WriteOnly) || file.write(m_model.exportCsv().toUtf8()) < 0 || !file.commit()) {
    emit message(int(LogLevel::Error), tr("Cannot export to %1: %2").arg(path, file.errorString()));
    return false;
  }
  emit message(int(LogLevel::Info), tr("Exported %n tag(s) to %1", nullptr, m_model.rowCount()).arg(path));
  return true;
}

void TagPanel::addNamedTag() {
  bool ok = false;
  const QString id = QInputDialog::getText(this, tr("Add tag"), tr("Tag ID (as the reader reports it):"),
                                           QLineEdit::Normal, {}, &ok);
  if (!ok || id.trimmed().isEmpty()) return;
  const QString name = QInputDialog::getText(this, tr("Add tag"), tr("Name:"), QLineEdit::Normal, {}, &ok);
  if (!ok) return;
  if (!m_model.addNamedTag(id, name)) emit message(int(LogLevel::Warning), tr("Tag %1 is already in the table").arg(id));
}

void TagPanel::deleteSelected() {
  const QModelIndexList rows = m_view->selectionModel()->selectedRows();
  if (rows.isEmpty()) return;
  const QString id = m_model.tagIdAt(rows.front().row());
  if (!m_model.deleteTag(id)) {
    emit message(int(LogLevel::Info),
                 tr("Tag %1 was read by the reader: it stays on the map (only a name can be deleted)").arg(id));
  }
}

void TagPanel::importWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import tags"), {}, tr("Tag tables (*.csv);;All files (*)"));
  if (!path.isEmpty()) importFile(path);
}

void TagPanel::exportWithDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export tags"), QStringLiteral("tags.csv"),
                                                    tr("Tag tables (*.csv)"));
  if (!path.isEmpty()) exportFile(path);
}

}  // namespace slamr
