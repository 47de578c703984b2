// Tag files on disk: export → import round trip, and a bad line reported by number through message().
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "core/common/log_sink.h"
#include "widgets/tag_panel.h"
#include "widgets/tag_table_model.h"

namespace slamr {

class TagPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void exportThenImportRoundTrips() {
    QTemporaryDir dir;
    TagTableModel source;
    Landmark l;
    l.tag_id = "0415A3B2C1";
    l.x_m = 2.5;
    l.y_m = -1.0;
    l.reads = 7;
    l.last_seen_s = 99.5;
    source.mergeLandmarks({l});
    source.renameTag("0415A3B2C1", "Lab, bench 2");
    source.addNamedTag("0415A3B2C9", "Charger");
    TagPanel source_panel(source);
    const QString path = dir.filePath("tags.csv");
    QVERIFY(source_panel.exportFile(path));

    TagTableModel target;
    TagPanel target_panel(target);
    QSignalSpy messages(&target_panel, &TagPanel::message);
    QVERIFY(target_panel.importFile(path));
    QCOMPARE(target.entries(), source.entries());
    for (const auto& m : messages) QVERIFY(m.at(0).toInt() == int(LogLevel::Info));
  }

  void badLineIsReportedWithItsNumber() {
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.csv");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("# slamr tags v1\nid,name,x_m,y_m,reads,last_seen_s\nAA,Door,1,2,3,4\nBB,oops,1\nCC,Desk,,,0,0\n");
    file.close();
    TagTableModel model;
    TagPanel panel(model);
    QSignalSpy messages(&panel, &TagPanel::message);
    QVERIFY(panel.importFile(path));
    QCOMPARE(model.rowCount(), 2);  // the good lines are all kept
    bool reported = false;
    for (const auto& m : messages) {
      reported |= m.at(0).toInt() == int(LogLevel::Warning) && m.at(1).toString().startsWith("broken.csv:4:");
    }
    QVERIFY(reported);
  }

  void missingFileIsAnErrorMessage() {
    TagTableModel model;
    TagPanel panel(model);
    QSignalSpy messages(&panel, &TagPanel::message);
    QVERIFY(!panel.importFile("/nonexistent/tags.csv"));
    QCOMPARE(messages.count(), 1);
    QCOMPARE(messages.front().at(0).toInt(), int(LogLevel::Error));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::TagPanelTest)
#include "tag_panel_test.moc"
