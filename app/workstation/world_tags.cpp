#include "app/workstation/world_tags.h"

#include <QStringList>

#include "core/sim/world_catalog.h"
#include "widgets/tag_table_model.h"

namespace slamr {

int preloadWorldTagNames(TagTableModel& model, const QString& world, QString* error) {
  auto loaded = sim::loadWorldByName(world.toStdString());
  if (!loaded) {
    if (error) *error = QString::fromStdString(loaded.error().message);
    return -1;
  }
  int named = 0;
  for (const sim::WorldTag& tag : loaded->tags) {
    if (tag.label.empty()) continue;
    // A name the user already gave (e.g. from --tags) wins over the world's suggestion, and the
    // suggestion is no operator edit: Undo never takes it (nor a tag detected since) away.
    if (model.suggestName(QString::fromStdString(tag.id), QString::fromStdString(tag.label))) ++named;
  }
  return named;
}

QStringList shippedWorlds() {
  QStringList names;
  for (const std::string& name : sim::shippedWorldNames()) names << QString::fromStdString(name);
  return names;
}

bool hasShippedDrive(const QString& name) { return sim::loadDriveByName(name.toStdString()).has_value(); }

}  // namespace slamr
