#include "widgets/tag_table_model.h"

#include <QColor>
#include <QFont>

#include "widgets/tag_commands.h"
#include "widgets/tag_csv.h"
#include "widgets/time_text.h"

namespace slamr {
namespace {

// Names are one line: a newline would break the CSV and the map label.
QString cleanName(const QString& name) { return name.simplified(); }

QVariant sortValue(const TagEntry& e, int column) {
  switch (column) {
    case TagTableModel::IdColumn: return e.tag_id;
    case TagTableModel::NameColumn: return e.label();
    case TagTableModel::XColumn: return e.has_position ? QVariant(e.x_m) : QVariant();
    case TagTableModel::YColumn: return e.has_position ? QVariant(e.y_m) : QVariant();
    case TagTableModel::ReadsColumn: return e.reads;
    case TagTableModel::LastSeenColumn: return e.reads > 0 ? QVariant(e.last_seen_s) : QVariant();
    case TagTableModel::MovedColumn: return e.moves.empty() ? QVariant() : QVariant(e.moves.back().distance_m());
    default: return {};
  }
}

// "moved 1.2 m at 12:03": the latest relocation, at the time the reader found it.
QString movedText(const TagMove& m) {
  return TagTableModel::tr("moved %1 m at %2").arg(m.distance_m(), 0, 'f', 1).arg(timeStampText(m.time_s));
}

// Every relocation, one a line, with where from and where to.
QString movesToolTip(const std::vector<TagMove>& moves) {
  QStringList lines;
  for (const TagMove& m : moves) {
    lines << TagTableModel::tr("%1: from (%2, %3) to (%4, %5)")
                 .arg(movedText(m))
                 .arg(m.from_x_m, 0, 'f', 2)
                 .arg(m.from_y_m, 0, 'f', 2)
                 .arg(m.to_x_m, 0, 'f', 2)
                 .arg(m.to_y_m, 0, 'f', 2);
  }
  return lines.join(QLatin1Char('\n'));
}

}  // namespace

TagTableModel::TagTableModel(QObject* parent) : QAbstractTableModel(parent) {}

int TagTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_entries.size());
}

int TagTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant TagTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const TagEntry& e = m_entries[static_cast<std::size_t>(index.row())];
  if (role == SortRole) return sortValue(e, index.column());
  if (role == Qt::ToolTipRole && index.column() == LastSeenColumn && e.reads > 0) {
    const QString detail = timeStampDetail(e.last_seen_s);
    return detail.isEmpty() ? tr("%1 s after the run began").arg(e.last_seen_s, 0, 'f', 3) : detail;
  }
  if (role == Qt::ToolTipRole && index.column() == MovedColumn && !e.moves.empty()) return movesToolTip(e.moves);
  const bool unnamed = e.name.isEmpty();
  if (role == Qt::EditRole && index.column() == NameColumn) return e.name;
  if (role == Qt::ForegroundRole && index.column() == NameColumn && unnamed) return QColor(Qt::gray);
  if (role == Qt::FontRole && index.column() == NameColumn && unnamed) {
    QFont font;
    font.setItalic(true);
    return font;
  }
  if (role == Qt::TextAlignmentRole && index.column() >= XColumn) {
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  }
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case IdColumn: return e.tag_id;
    case NameColumn: return e.label();
    case XColumn: return e.has_position ? QString::number(e.x_m, 'f', 2) : QStringLiteral("—");
    case YColumn: return e.has_position ? QString::number(e.y_m, 'f', 2) : QStringLiteral("—");
    case ReadsColumn: return e.reads;
    case LastSeenColumn: return e.reads > 0 ? timeStampText(e.last_seen_s) : QStringLiteral("—");
    case MovedColumn: return e.moves.empty() ? QString() : movedText(e.moves.back());
    default: return {};
  }
}

QVariant TagTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
  switch (section) {
    case IdColumn: return tr("ID");
    case NameColumn: return tr("Name");
    case XColumn: return tr("x (m)");
    case YColumn: return tr("y (m)");
    case ReadsColumn: return tr("Reads");
    case LastSeenColumn: return tr("Last seen");
    case MovedColumn: return tr("Moved");
    default: return {};
  }
}

Qt::ItemFlags TagTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.isValid() && index.column() == NameColumn) f |= Qt::ItemIsEditable;
  return f;
}

bool TagTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid() || index.column() != NameColumn) return false;
  return renameTag(tagIdAt(index.row()), value.toString());
}

int TagTableModel::rowOf(const QString& tag_id) const {
  for (std::size_t i = 0; i < m_entries.size(); ++i) {
    if (m_entries[i].tag_id == tag_id) return static_cast<int>(i);
  }
  return -1;
}

QString TagTableModel::tagIdAt(int row) const {
  return row >= 0 && row < rowCount() ? m_entries[static_cast<std::size_t>(row)].tag_id : QString();
}

std::vector<TagMarker> TagTableModel::markers() const {
  std::vector<TagMarker> out;
  for (const TagEntry& e : m_entries) {
    if (e.has_position) out.push_back({e.tag_id, e.label(), e.x_m, e.y_m});
  }
  return out;
}

bool TagTableModel::renameTag(const QString& tag_id, const QString& name) {
  const int row = rowOf(tag_id);
  const QString clean = cleanName(name);
  if (row < 0 || m_entries[static_cast<std::size_t>(row)].name == clean) return false;
  m_undo.push(new RenameTagCommand(*this, tag_id, m_entries[static_cast<std::size_t>(row)].name, clean));
  return true;
}

bool TagTableModel::addNamedTag(const QString& tag_id, const QString& name) {
  const QString id = tag_id.trimmed();
  if (id.isEmpty() || rowOf(id) >= 0) return false;
  TagEntry entry;
  entry.tag_id = id;
  entry.name = cleanName(name);
  m_undo.push(new AddTagCommand(*this, entry));
  return true;
}

bool TagTableModel::deleteTag(const QString& tag_id) {
  const int row = rowOf(tag_id);
  if (row < 0) return false;
  const TagEntry& e = m_entries[static_cast<std::size_t>(row)];
  if (e.detected() && e.name.isEmpty()) return false;  // nothing of the operator's to delete
  m_undo.push(new DeleteTagCommand(*this, tag_id));
  return true;
}

QStringList TagTableModel::importCsv(const QString& text, const QString& source_name) {
  TagCsvParse parsed = parseTagCsv(text, source_name);
  auto macro = std::make_unique<QUndoCommand>(tr("Import tags from %1").arg(source_name));
  for (TagEntry& entry : parsed.entries) {
    entry.name = cleanName(entry.name);
    const int row = rowOf(entry.tag_id);
    if (row < 0) {
      new AddTagCommand(*this, entry, macro.get());
    } else if (!entry.name.isEmpty() && m_entries[static_cast<std::size_t>(row)].name != entry.name) {
      // An unnamed line never clears a name the table already has.
      new RenameTagCommand(*this, entry.tag_id, m_entries[static_cast<std::size_t>(row)].name, entry.name,
                           macro.get());
    }
  }
  if (macro->childCount() > 0) m_undo.push(macro.release());
  return parsed.errors;
}

bool TagTableModel::suggestName(const QString& tag_id, const QString& name) {
  const QString id = tag_id.trimmed();
  const QString clean = cleanName(name);
  if (id.isEmpty() || clean.isEmpty()) return false;
  const int row = rowOf(id);
  if (row < 0) {
    TagEntry entry;
    entry.tag_id = id;
    entry.name = clean;
    insertEntry(rowCount(), entry);
    return true;
  }
  if (!m_entries[static_cast<std::size_t>(row)].name.isEmpty()) return false;
  applyName(id, clean);
  return true;
}

QString TagTableModel::exportCsv() const { return writeTagCsv(m_entries); }

void TagTableModel::mergeLandmarks(const std::vector<Landmark>& landmarks) {
  bool moved = false;
  for (const Landmark& landmark : landmarks) {
    const QString id = QString::fromStdString(landmark.tag_id);
    const int row = rowOf(id);
    if (row < 0) {
      TagEntry entry{id, {}, true, landmark.x_m, landmark.y_m, landmark.reads, landmark.last_seen_s, landmark.moves};
      insertEntry(rowCount(), entry);
      continue;
    }
    TagEntry& e = m_entries[static_cast<std::size_t>(row)];
    const TagEntry before = e;
    e.has_position = true;
    e.x_m = landmark.x_m;
    e.y_m = landmark.y_m;
    e.reads = landmark.reads;
    e.last_seen_s = landmark.last_seen_s;
    e.moves = landmark.moves;
    if (!(e == before)) {
      moved = true;
      emit dataChanged(index(row, XColumn), index(row, MovedColumn));
    }
  }
  if (moved) emit markersChanged();
}

void TagTableModel::resetEntries(std::vector<TagEntry> entries) {
  m_undo.clear();  // its commands name rows of the table being replaced
  beginResetModel();
  m_entries = std::move(entries);
  endResetModel();
  emit markersChanged();
}

void TagTableModel::applyName(const QString& tag_id, const QString& name) {
  const int row = rowOf(tag_id);
  if (row < 0) return;
  TagEntry& e = m_entries[static_cast<std::size_t>(row)];
  e.name = name;
  emit dataChanged(index(row, NameColumn), index(row, NameColumn));
  emit tagLabelChanged(tag_id, e.label());
}

void TagTableModel::insertEntry(int row, const TagEntry& entry) {
  beginInsertRows({}, row, row);
  m_entries.insert(m_entries.begin() + row, entry);
  endInsertRows();
  emit markersChanged();
}

TagEntry TagTableModel::removeEntry(int row) {
  beginRemoveRows({}, row, row);
  TagEntry removed = m_entries[static_cast<std::size_t>(row)];
  m_entries.erase(m_entries.begin() + row);
  endRemoveRows();
  emit markersChanged();
  return removed;
}

}  // namespace slamr
