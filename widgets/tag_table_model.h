#pragma once
// The ID → name table merged with the estimator's landmarks. User edits (rename, add a named tag
// before it is read, delete, CSV import) go through the model's QUndoStack; estimator merges and names
// the program suggests do not, and no undo ever removes a detected tag (tag_commands.h).
#include <QAbstractTableModel>
#include <QUndoStack>

#include <vector>

#include "core/types/landmark.h"
#include "widgets/map_canvas.h"
#include "widgets/tag_entry.h"

namespace slamr {

class TagTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { IdColumn, NameColumn, XColumn, YColumn, ReadsColumn, LastSeenColumn, MovedColumn, ColumnCount };
  // The raw value behind a cell (numbers as numbers, last seen in seconds) for sorting.
  static constexpr int SortRole = Qt::UserRole;

  explicit TagTableModel(QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  QUndoStack* undoStack() { return &m_undo; }
  const std::vector<TagEntry>& entries() const { return m_entries; }
  int rowOf(const QString& tag_id) const;  // -1 when absent
  QString tagIdAt(int row) const;
  std::vector<TagMarker> markers() const;  // the tags that have a position

  // Undoable user actions; false (and nothing pushed) when they would change nothing.
  bool renameTag(const QString& tag_id, const QString& name);
  bool addNamedTag(const QString& tag_id, const QString& name);
  // A detected tag keeps its row: only its name goes (false when it has none).
  bool deleteTag(const QString& tag_id);
  // Adds unknown ids and renames known ones as one undoable step; returns the bad lines.
  QStringList importCsv(const QString& text, const QString& source_name);
  QString exportCsv() const;

  // A name the program suggests (a simulated world's labels): not an operator edit, so not undoable.
  // Never overrides a name the table has; false when it changes nothing.
  bool suggestName(const QString& tag_id, const QString& name);

  // Positions and read counts from the estimator; new ids get a row without a name.
  void mergeLandmarks(const std::vector<Landmark>& landmarks);
  // Replaces the whole table (a session opened, or a new one) and forgets the undo history.
  void resetEntries(std::vector<TagEntry> entries);

  // The primitive edits the undo commands replay (not for other callers).
  void applyName(const QString& tag_id, const QString& name);
  void insertEntry(int row, const TagEntry& entry);
  TagEntry removeEntry(int row);

 signals:
  void tagLabelChanged(const QString& tag_id, const QString& label);
  void markersChanged();

 private:
  std::vector<TagEntry> m_entries;
  QUndoStack m_undo;
};

}  // namespace slamr
