#pragma once
// File → Open Recent: the last sessions opened or saved, newest first, kept in QSettings.
#include <QSettings>
#include <QStringList>

namespace slamr {

class RecentFiles {
 public:
  static constexpr int kMaxEntries = 8;

  explicit RecentFiles(QSettings& settings, QString key = QStringLiteral("sessions/recent"));

  // Moves `path` to the front (absolute, no duplicates), keeping at most kMaxEntries.
  void add(const QString& path);
  void remove(const QString& path);
  // The stored list with files that no longer exist pruned (and the pruned list stored).
  QStringList files();

 private:
  void store(const QStringList& files);

  QSettings& m_settings;
  QString m_key;
};

}  // namespace slamr
