#pragma once
// The questions the session controller asks the user, as replaceable functions so tests (and the crash
// helper) answer them without a dialog. dialogSessionPrompts() gives the real message boxes and file dialogs.
#include <QDateTime>
#include <QString>

#include <functional>

class QSettings;
class QWidget;

namespace slamr {

enum class UnsavedChoice { Save, Discard, Cancel };
// A run started in an opened session's map could not be localised in it: look again, or map afresh.
enum class RelocalisationChoice { Retry, StartNewMap };

struct SessionPrompts {
  // "Recover the session from <time>?" for a recording left unclosed; false discards it.
  std::function<bool(const QDateTime& recorded_at, const QString& name)> recover;
  // The session `name` has unsaved changes and is about to be replaced or closed.
  std::function<UnsavedChoice(const QString& name)> unsaved;
  // A session file to open / a path to save to; empty when the user cancels.
  std::function<QString()> openPath;
  std::function<QString(const QString& suggested_name)> savePath;
  // A refused file or a failed save, shown to the user (it is also logged).
  std::function<void(const QString& message)> error;
  // Relocalisation refused (why: its reason). None: the run stays unmapped until the operator acts.
  std::function<RelocalisationChoice(const QString& why)> notLocalised;
};

// Message boxes and file dialogs parented to `parent`; the last folder used is kept in `settings`.
SessionPrompts dialogSessionPrompts(QWidget& parent, QSettings& settings);

}  // namespace slamr
