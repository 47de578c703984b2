// Test helper for session_controller_test: records like the workstation (a SessionController with its
// autosave folder, named tags, the devices' measurement tap) until it is killed. Usage:
//   session_record_helper AUTOSAVE_DIR
// Prints "recorded N" on stdout every 20 measurements; never exits by itself.
#include <QApplication>
#include <QTimer>

#include <cstdio>

#include "app/workstation/session_test_support.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: session_record_helper AUTOSAVE_DIR\n");
    return 2;
  }
  slamr::testing::SessionRig rig(QString::fromLocal8Bit(argv[1]), slamr::SessionPrompts{});
  if (!rig.sessions->start()) return 1;
  rig.tags->addNamedTag(QStringLiteral("TAG1"), QStringLiteral("Kitchen door"));
  rig.tags->addNamedTag(QStringLiteral("TAG2"), QStringLiteral("Fire extinguisher, 2nd floor"));
  int next = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] {
    // A few measurements per tick: a sensor rate, not a disk-filling loop.
    for (int k = 0; k < 4; ++k) rig.feed(slamr::testing::roomMeasurement(next++));
    if (next % 20 == 0) {
      std::printf("recorded %d\n", next);
      std::fflush(stdout);
    }
  });
  timer.start(5);
  return app.exec();
}
