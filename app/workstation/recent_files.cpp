#include "app/workstation/recent_files.h"

#include <QFileInfo>

namespace slamr {

RecentFiles::RecentFiles(QSettings& settings, QString key) : m_settings(settings), m_key(std::move(key)) {}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList list = m_settings.value(m_key).toStringList();
  list.removeAll(absolute);
  list.prepend(absolute);
  store(list);
}

void RecentFiles::remove(const QString& path) {
  QStringList list = m_settings.value(m_key).toStringList();
  list.removeAll(QFileInfo(path).absoluteFilePath());
  store(list);
}

QStringList RecentFiles::files() {
  QStringList list = m_settings.value(m_key).toStringList();
  const qsizetype before = list.size();
  list.removeIf([](const QString& path) { return !QFileInfo::exists(path); });
  if (list.size() != before) store(list);
  return list.mid(0, kMaxEntries);
}

void RecentFiles::store(const QStringList& files) { m_settings.setValue(m_key, files.mid(0, kMaxEntries)); }

}  // namespace slamr
