#pragma once
// The undoable edits of the tag table. Commands hold tag ids, never row numbers alone, because other
// edits and estimator merges move rows around between redo and undo. They undo the operator's part of a
// row (its name, or a row the operator added) and never a detection: a tag the reader has seen keeps its
// row, position and reads whatever is undone, redone or deleted.
#include <QUndoCommand>

#include "widgets/tag_entry.h"

namespace slamr {

class TagTableModel;

class RenameTagCommand : public QUndoCommand {
 public:
  RenameTagCommand(TagTableModel& model, QString tag_id, QString old_name, QString new_name,
                   QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  TagTableModel& m_model;
  QString m_tag_id, m_old_name, m_new_name;
};

class AddTagCommand : public QUndoCommand {
 public:
  AddTagCommand(TagTableModel& model, TagEntry entry, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  TagTableModel& m_model;
  TagEntry m_entry;
};

class DeleteTagCommand : public QUndoCommand {
 public:
  DeleteTagCommand(TagTableModel& model, QString tag_id, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  TagTableModel& m_model;
  QString m_tag_id;
  TagEntry m_removed;
  int m_row = -1;
  bool m_removed_row = false;  // false when only the name went (the tag had been detected)
};

}  // namespace slamr
