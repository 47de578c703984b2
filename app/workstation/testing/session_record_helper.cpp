// Test helper for session_controller_test and session_save_kill_test: records like the workstation (a
// SessionController with its autosave folder, named tags, the devices' measurement tap) until it is killed.
// Usage:
//   session_record_helper AUTOSAVE_DIR [SAVE_PATH]
// Prints "recorded N" on stdout every 20 measurements; never exits by itself. With SAVE_PATH, every line on
// stdin is a File ▸ Save As to SAVE_PATH: it prints "saving N" (N measurements recorded before it) when the
// save starts and "saved N" once the controller reports the file used (the save completed).
#include <QApplication>
#include <QSocketNotifier>
#include <QTimer>

#include <unistd.h>

#include <cstdio>

#include "app/workstation/testing/session_test_support.h"

namespace {

void say(const char* what, int n) {
  std::printf("%s %d\n", what, n);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: session_record_helper AUTOSAVE_DIR [SAVE_PATH]\n");
    return 2;
  }
  slamr::testing::SessionRig rig(QString::fromLocal8Bit(argv[1]), slamr::SessionPrompts{});
  if (!rig.sessions->start()) return 1;
  rig.tags->addNamedTag(QStringLiteral("TAG1"), QStringLiteral("Kitchen door"));
  rig.tags->addNamedTag(QStringLiteral("TAG2"), QStringLiteral("Fire extinguisher, 2nd floor"));
  int next = 0;
  int saving = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] {
    // A few measurements per tick: a sensor rate, not a disk-filling loop.
    for (int k = 0; k < 4; ++k) rig.feed(slamr::testing::roomMeasurement(next++));
    if (next % 20 == 0) say("recorded", next);
  });
  timer.start(5);

  QSocketNotifier commands(STDIN_FILENO, QSocketNotifier::Read);
  const QString save_path = argc == 3 ? QString::fromLocal8Bit(argv[2]) : QString();
  if (argc == 3) {
    QObject::connect(rig.sessions, &slamr::SessionController::fileUsed, [&] { say("saved", saving); });
    QObject::connect(&commands, &QSocketNotifier::activated, [&] {
      char line[64];
      if (::read(STDIN_FILENO, line, sizeof line) <= 0) {
        commands.setEnabled(false);  // the test closed its end
        return;
      }
      saving = next;
      say("saving", saving);
      rig.sessions->saveAs(save_path);
    });
  } else {
    commands.setEnabled(false);
  }
  return app.exec();
}
