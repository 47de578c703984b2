#pragma once
// The tags dock's content: the tag table plus add / delete / import / export. File choice and
// reading happen here; problems (bad CSV lines, unreadable files) go out as messages.
#include <QWidget>

#include <memory>

class QMenu;
class QModelIndex;
class QTableView;

namespace slamr {

class TagTableModel;

class TagPanel : public QWidget {
  Q_OBJECT

 public:
  TagPanel(TagTableModel& model, QWidget* parent = nullptr);

  QTableView* view() const { return m_view; }
  // The table's right-click menu for a row: "Go to NAME" (null for no row).
  std::unique_ptr<QMenu> contextMenuFor(const QModelIndex& index);

  // Without dialogs, for tests and scripted use. Return false when the file could not be used.
  bool importFile(const QString& path);
  bool exportFile(const QString& path);

 public slots:
  void addNamedTag();      // asks for id and name
  void deleteSelected();
  void importWithDialog();
  void exportWithDialog();

 signals:
  void message(int level, const QString& text);  // level is a slamr::LogLevel
  void goToTagRequested(const QString& tag_id);

 private:
  TagTableModel& m_model;
  QTableView* m_view = nullptr;
};

}  // namespace slamr
