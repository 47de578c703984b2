// The status bar's live fields change at sensor rate: a change must repaint that field alone, never ask
// the bar (and the window above it) for a new layout, which repainted the whole bar at every pose.
#include <QCoreApplication>
#include <QEvent>
#include <QLabel>
#include <QMainWindow>
#include <QStatusBar>
#include <QTest>

#include <cmath>

#include "app/workstation/status_bar_controller.h"

namespace slamr {
namespace {

// Counts the layout requests a widget receives.
class LayoutRequests : public QObject {
 public:
  explicit LayoutRequests(QWidget& widget) { widget.installEventFilter(this); }
  int count = 0;

 protected:
  bool eventFilter(QObject* /*watched*/, QEvent* event) override {
    if (event->type() == QEvent::LayoutRequest) ++count;
    return false;
  }
};

}  // namespace

class StatusBarControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void liveFieldsDoNotRelayTheBarOut() {
    QMainWindow window;
    StatusBarController status(*window.statusBar());
    window.resize(1400, 300);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCoreApplication::sendPostedEvents();
    const QList<QLabel*> labels = window.statusBar()->findChildren<QLabel*>();
    QCOMPARE(labels.size(), 6);
    std::vector<QRect> geometry;
    for (const QLabel* label : labels) geometry.push_back(label->geometry());

    LayoutRequests requests(*window.statusBar());
    WorkerStats stats;
    for (int i = 0; i < 20; ++i) {
      // Texts of very different widths: short and long numbers, negative and positive.
      const double v = (i % 2 ? -1.0 : 1.0) * std::pow(10.0, i % 4);
      status.onPose(i * 0.1, Pose2D{v * 1.234, -v * 5.678, v * 0.001});
      stats.scans = std::uint64_t(i) * 1000;
      stats.queued = std::size_t(i % 3) * 999;
      stats.queue_capacity = 4096;
      stats.dropped = std::uint64_t(i) * 12345;
      status.onStats(stats);
      auto map = std::make_shared<GridSnapshot>();
      map->width_cells = 1 + i * 211;
      map->height_cells = 1 + i * 97;
      status.onMap(map);
      status.onCursor(v * 3.21, -v * 0.5);
      QCoreApplication::sendPostedEvents();
    }
    QCOMPARE(requests.count, 0);
    for (int i = 0; i < labels.size(); ++i) QCOMPARE(labels[i]->geometry(), geometry[std::size_t(i)]);
    // The fields did show the new values.
    bool pose_shown = false;
    for (const QLabel* label : labels) pose_shown |= label->text().startsWith(QStringLiteral("t 1.9 s"));
    QVERIFY(pose_shown);

    // The probe does see a relayout: a label sized to its text asks for one when its text changes.
    auto* sized_to_text = new QLabel(QStringLiteral("x"));
    window.statusBar()->addPermanentWidget(sized_to_text);
    QCoreApplication::sendPostedEvents();
    requests.count = 0;
    sized_to_text->setText(QStringLiteral("a much longer text than before"));
    QCoreApplication::sendPostedEvents();
    QVERIFY(requests.count > 0);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::StatusBarControllerTest)
#include "status_bar_controller_test.moc"
