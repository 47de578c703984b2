#include "widgets/tag_commands.h"

#include <QCoreApplication>

#include "widgets/tag_table_model.h"

namespace slamr {

RenameTagCommand::RenameTagCommand(TagTableModel& model, QString tag_id, QString old_name, QString new_name,
                                   QUndoCommand* parent)
    : QUndoCommand(parent),
      m_model(model),
      m_tag_id(std::move(tag_id)),
      m_old_name(std::move(old_name)),
      m_new_name(std::move(new_name)) {
  setText(QCoreApplication::translate("slamr::TagTableModel", "Rename tag %1").arg(m_tag_id));
}

void RenameTagCommand::redo() { m_model.applyName(m_tag_id, m_new_name); }
void RenameTagCommand::undo() { m_model.applyName(m_tag_id, m_old_name); }

AddTagCommand::AddTagCommand(TagTableModel& model, TagEntry entry, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_entry(std::move(entry)) {
  setText(QCoreApplication::translate("slamr::TagTableModel", "Add tag %1").arg(m_entry.tag_id));
}

// The reader may have detected the tag since the undo: then the row is there and only the name comes back.
void AddTagCommand::redo() {
  if (m_model.rowOf(m_entry.tag_id) >= 0) return m_model.applyName(m_entry.tag_id, m_entry.name);
  m_model.insertEntry(m_model.rowCount(), m_entry);
}

// A tag detected since it was added stays as a detection: only the operator's name goes.
void AddTagCommand::undo() {
  const int row = m_model.rowOf(m_entry.tag_id);
  if (row < 0) return;
  if (m_model.entries()[static_cast<std::size_t>(row)].detected()) return m_model.applyName(m_entry.tag_id, {});
  m_model.removeEntry(row);
}

DeleteTagCommand::DeleteTagCommand(TagTableModel& model, QString tag_id, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_tag_id(std::move(tag_id)) {
  setText(QCoreApplication::translate("slamr::TagTableModel", "Delete tag %1").arg(m_tag_id));
}

// Deleting a detected tag forgets the operator's name; the detection stays on the map and in the table.
void DeleteTagCommand::redo() {
  m_row = m_model.rowOf(m_tag_id);
  if (m_row < 0) return;
  m_removed = m_model.entries()[static_cast<std::size_t>(m_row)];
  m_removed_row = !m_removed.detected();
  if (m_removed_row) {
    m_model.removeEntry(m_row);
  } else {
    m_model.applyName(m_tag_id, {});
  }
}

void DeleteTagCommand::undo() {
  if (m_row < 0) return;
  // The estimator may have read the tag meanwhile: then only the name comes back.
  if (m_model.rowOf(m_tag_id) >= 0) return m_model.applyName(m_tag_id, m_removed.name);
  m_model.insertEntry(std::min(m_row, m_model.rowCount()), m_removed);
}

}  // namespace slamr
