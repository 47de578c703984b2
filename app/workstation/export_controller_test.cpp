// File ▸ Export through the controller: every file reads back to what the workstation held, and a failed
// export (a folder that cannot be written) reports a message and leaves no file behind.
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <functional>

#include "app/workstation/export_controller.h"
#include "app/workstation/main_window.h"
#include "app/workstation/testing/synthetic_log_test_util.h"
#include "core/io/map_export.h"
#include "core/io/map_image.h"
#include "core/io/tag_csv.h"
#include "core/io/trajectory_io.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {

// A 37 x 23 grid with a gradient, so a flipped or transposed image shows up.
GridSnapshotPtr testMap() {
  auto map = std::make_shared<GridSnapshot>();
  map->width_cells = 37;
  map->height_cells = 23;
  map->resolution_m = 0.05;
  map->origin_x_m = -1.25;
  map->origin_y_m = 0.5;
  for (int row = 0; row < map->height_cells; ++row)
    for (int col = 0; col < map->width_cells; ++col)
      map->cells.push_back(static_cast<std::uint16_t>(col * 1700 + row * 60));
  return map;
}

TrajectoryPtr testTrajectory() {
  auto t = std::make_shared<std::vector<TrajectoryPoint>>();
  for (int k = 0; k < 20; ++k) t->push_back({100.0 + 0.1 * k, Pose2D{-1.0 + 0.05 * k, 0.6 + 0.02 * k, 0.01 * k}});
  return t;
}

bool waitFinished(QSignalSpy& spy) {
  return spy.count() > 0 || spy.wait(20000);
}

// A folder this process cannot create files in. Root ignores permission bits, so then /sys stands in
// (sysfs refuses new files even to root).
QString unwritableDir(const QTemporaryDir& tmp) {
  const QString dir = tmp.filePath("read_only");
  QDir().mkpath(dir);
  QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
  QFile probe(dir + "/probe");
  if (!probe.open(QIODevice::WriteOnly)) return dir;
  probe.close();
  probe.remove();
  return QStringLiteral("/sys");
}

}  // namespace

class ExportControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void init() {
    m_settings = std::make_unique<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
    m_tags = std::make_unique<TagTableModel>();
    m_tags->mergeLandmarks(
        {{"0415A3B2C1", 0.2, 0.9, 0.0, 4, 1.0, 101.5, {}}, {"04FFEE0011", -0.8, 1.4, 0.0, 2, 1.0, 101.9, {}}});
    QVERIFY(m_tags->renameTag("0415A3B2C1", "Kitchen, \"main\" door"));
    QVERIFY(m_tags->addNamedTag("0400000000", "Never read"));
    m_exporter = std::make_unique<ExportController>(*m_tags, *m_settings, nullptr);
    m_exporter->setMap(testMap());
    m_exporter->setTrajectory(testTrajectory());
  }

  void cleanup() {
    m_exporter.reset();
    m_tags.reset();
    m_settings.reset();
  }

  void pgmAndYamlReadBack() {
    const QString pgm = m_dir.filePath("map.pgm");
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QVERIFY(m_exporter->exportMapPgmYaml(pgm));
    QVERIFY(waitFinished(done));
    QCOMPARE(done.count(), 1);
    QVERIFY2(done.at(0).at(1).toBool(), qPrintable(done.at(0).at(2).toString()));

    // The PGM through Qt's own reader: size, and every pixel (image row 0 = the grid's top row).
    const GridSnapshotPtr map = testMap();
    QImage image(pgm, "PGM");
    QVERIFY(!image.isNull());
    QCOMPARE(image.width(), map->width_cells);
    QCOMPARE(image.height(), map->height_cells);
    for (int row = 0; row < map->height_cells; ++row)
      for (int col = 0; col < map->width_cells; ++col)
        QCOMPARE(qGray(image.pixel(col, map->height_cells - 1 - row)), int(greyOfCell(map->at(col, row))));

    // The YAML: the PGM's name, resolution and origin.
    auto loaded = loadMapYaml(m_dir.filePath("map.yaml").toStdString());
    QVERIFY2(loaded.has_value(), loaded ? "" : loaded.error().message.c_str());
    QCOMPARE(QString::fromStdString(loaded->yaml.image), QStringLiteral("map.pgm"));
    QCOMPARE(loaded->yaml.resolution_m, map->resolution_m);
    QCOMPARE(loaded->yaml.origin_x_m, map->origin_x_m);
    QCOMPARE(loaded->yaml.origin_y_m, map->origin_y_m);
    QCOMPARE(loaded->grid.width_cells, map->width_cells);
  }

  // The picture is core/render's labelled map: the grid (all of it is known here) plus a 0.5 m margin, scaled,
  // between a title band and a legend; the labels and the path are drawn in colour, a plain export has none.
  void pictureIsTheCroppedMapTimesTheScaleBetweenItsBands() {
    const QString plain = m_dir.filePath("plain.png"), drawn = m_dir.filePath("drawn.png");
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QVERIFY(m_exporter->exportMapPng(plain, MapPngOptions{false, false, 1, {}, {}}));
    QVERIFY(waitFinished(done));
    QVERIFY(m_exporter->exportMapPng(drawn, MapPngOptions{true, true, 3, {}, {}}));
    QVERIFY(done.count() == 2 || done.wait(20000));
    QVERIFY(done.at(0).at(1).toBool() && done.at(1).at(1).toBool());

    const QImage a(plain, "PNG"), b(drawn, "PNG");
    QVERIFY(!a.isNull() && !b.isNull());
    const int margin_cells = 10;  // 0.5 m at 5 cm
    QCOMPARE(b.height() - a.height(), (3 - 1) * (23 + 2 * margin_cells));
    QVERIFY(a.width() >= 37 + 2 * margin_cells);
    QCOMPARE(a.dotsPerMeterX(), 7874);  // 200 dpi, for printing
    const auto colouredPixels = [](const QImage& image) {
      int n = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
          const QRgb p = image.pixel(x, y);
          n += std::abs(qRed(p) - qBlue(p)) > 60;
        }
      return n;
    };
    QCOMPARE(colouredPixels(a), 0);
    QVERIFY(colouredPixels(b) > 50);
  }

  void svgExportKeepsTheTagNamesAsText() {
    const QString svg = m_dir.filePath("drawn.svg");
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QVERIFY(m_exporter->exportMapPng(svg, MapPngOptions{}));
    QVERIFY(waitFinished(done));
    QVERIFY2(done.at(0).at(1).toBool(), qPrintable(done.at(0).at(2).toString()));
    QFile file(svg);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    QVERIFY(text.contains("<svg"));
    QVERIFY(text.contains("Kitchen, &quot;main&quot; door") || text.contains("Kitchen, \"main\" door"));
    QVERIFY(text.contains("04FFEE0011"));  // an unnamed tag shows its ID
  }

  // File > Export trajectory offers TUM beside ours: a .tum path (or the TUM filter) writes t x y z qx qy qz qw.
  void trajectoryExportsInTumFormat() {
    const QString path = m_dir.filePath("trajectory.tum");
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QVERIFY(m_exporter->exportTrajectory(path));
    QVERIFY(waitFinished(done));
    QVERIFY(done.at(0).at(1).toBool());
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
    QVERIFY(lines.first().startsWith("# slamr tum v1"));
    const TrajectoryPtr want = testTrajectory();
    QStringList poses = lines.filter(QRegularExpression("^[^#]"));
    QCOMPARE(poses.size(), qsizetype(want->size()));
    const QStringList f = poses.first().split(' ');
    QCOMPARE(f.size(), 8);
    QCOMPARE(f[1].toDouble(), want->front().pose.x_m);
    QVERIFY(std::abs(2.0 * std::atan2(f[6].toDouble(), f[7].toDouble()) - want->front().pose.heading_rad) < 1e-8);
    // The same path with the format asked for explicitly: ours.
    done.clear();
    QVERIFY(m_exporter->exportTrajectory(path, TrajectoryFormat::Slamr));
    QVERIFY(waitFinished(done));
    QVERIFY(readTrajectoryFile(path.toStdString(), {}).has_value());
  }

  void trajectoryReadsBackToTheSamePoses() {
    const QString path = m_dir.filePath("trajectory.txt");
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QVERIFY(m_exporter->exportTrajectory(path));
    QVERIFY(waitFinished(done));
    QVERIFY(done.at(0).at(1).toBool());
    TrajectoryReadStats stats;
    auto back = readTrajectoryFile(path.toStdString(), {}, &stats);
    QVERIFY(back.has_value());
    QCOMPARE(stats.version, kTrajectoryVersion);
    QCOMPARE(stats.malformed, std::size_t{0});
    const TrajectoryPtr want = testTrajectory();
    QCOMPARE(back->size(), want->size());
    for (std::size_t i = 0; i < want->size(); ++i) {
      QVERIFY(std::abs((*back)[i].time_s - (*want)[i].time_s) < 1e-6);
      QVERIFY(std::abs((*back)[i].pose.x_m - (*want)[i].pose.x_m) < 1e-6);
      QVERIFY(std::abs((*back)[i].pose.y_m - (*want)[i].pose.y_m) < 1e-6);
      QVERIFY(std::abs((*back)[i].pose.heading_rad - (*want)[i].pose.heading_rad) < 1e-6);
    }
  }

  void tagCsvReadsBackToTheSameTags() {
    const QString path = m_dir.filePath("tags.csv");
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QVERIFY(m_exporter->exportTags(path));
    QVERIFY(waitFinished(done));
    QVERIFY(done.at(0).at(1).toBool());
    auto back = readTagCsvFile(path.toStdString(), {});
    QVERIFY(back.has_value());
    const std::vector<TagRecord> want = tagRecordsOf(m_tags->entries());
    QCOMPARE(back->size(), std::size_t{3});
    for (const TagRecord& w : want) {
      const auto it =
          std::find_if(back->begin(), back->end(), [&](const TagRecord& r) { return r.tag_id == w.tag_id; });
      QVERIFY(it != back->end());
      QCOMPARE(QString::fromStdString(it->name), QString::fromStdString(w.name));
      QCOMPARE(it->has_position, w.has_position);
      QVERIFY(std::abs(it->x_m - w.x_m) < 1e-6 && std::abs(it->y_m - w.y_m) < 1e-6);
      QCOMPARE(it->reads, w.reads);
    }
  }

  void unwritableFolderFailsWithAMessageAndLeavesNoFile() {
    const QString dir = unwritableDir(m_dir);
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QSignalSpy messages(m_exporter.get(), &ExportController::message);
    const QStringList targets = {dir + "/map.pgm", dir + "/map.png", dir + "/trajectory.txt", dir + "/tags.csv"};
    QVERIFY(m_exporter->exportMapPgmYaml(targets[0]));
    QVERIFY(waitFinished(done));
    QVERIFY(m_exporter->exportMapPng(targets[1], {}));
    QVERIFY(done.count() >= 2 || done.wait(20000));
    QVERIFY(m_exporter->exportTrajectory(targets[2]));
    QVERIFY(done.count() >= 3 || done.wait(20000));
    QVERIFY(m_exporter->exportTags(targets[3]));
    QVERIFY(done.count() >= 4 || done.wait(20000));
    QCOMPARE(done.count(), 4);
    for (int i = 0; i < 4; ++i) {
      QVERIFY(!done.at(i).at(1).toBool());
      QVERIFY(done.at(i).at(2).toString().contains(QFileInfo(targets[i]).fileName()));  // names the file
      QVERIFY(!QFile::exists(targets[i]));
    }
    QVERIFY(!QFile::exists(dir + "/map.yaml"));
    // Nothing else either (no temporary left beside the target).
    if (dir != QStringLiteral("/sys")) QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden).size(), 0);
    int errors = 0;
    for (const auto& m : messages) errors += m.at(0).toInt() == int(LogLevel::Error);
    QCOMPARE(errors, 4);
  }

  // A YAML that cannot be written takes its PGM with it: the pair appears whole or not at all.
  void pgmNeverAppearsWithoutItsYaml() {
    const FileSinkFactory disk = diskSinkFactory();
    m_exporter->setSinkFactory([disk](const std::string& path) -> Result<std::unique_ptr<FileSink>> {
      if (path.ends_with(".yaml")) return makeError(path + ": refused by the test");
      return disk(path);
    });
    const QString pgm = m_dir.filePath("lonely.pgm");
    QSignalSpy done(m_exporter.get(), &ExportController::exportFinished);
    QVERIFY(m_exporter->exportMapPgmYaml(pgm));
    QVERIFY(waitFinished(done));
    QVERIFY(!done.at(0).at(1).toBool());
    QVERIFY(done.at(0).at(2).toString().contains(QStringLiteral("lonely.yaml")));
    QVERIFY(!QFile::exists(pgm));
    QCOMPARE(QDir(m_dir.path()).entryList({QStringLiteral("lonely*")}, QDir::Files | QDir::Hidden).size(), 0);
  }

  // The menu's path: the file dialog picks the name, the export runs, the folder is remembered.
  void menuExportRemembersTheFolder() {
    QWidget window;
    ExportController exporter(*m_tags, *m_settings, &window);
    const QString path = m_dir.filePath("picked/tags.csv");
    QVERIFY(QDir().mkpath(m_dir.filePath("picked")));
    // Answers the file dialog once it is up (it runs its own event loop).
    bool answered = false;
    std::function<void()> answer = [&] {
      auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
      if (!dialog) return void(QTimer::singleShot(20, this, answer));
      dialog->selectFile(path);
      static_cast<QDialog*>(dialog)->accept();
      answered = true;
    };
    QTimer::singleShot(0, this, answer);
    QSignalSpy done(&exporter, &ExportController::exportFinished);
    exporter.exportTagsWithDialog();
    QVERIFY(answered);
    QVERIFY(waitFinished(done));
    QVERIFY(done.at(0).at(1).toBool());
    QCOMPARE(QFileInfo(done.at(0).at(0).toString()).canonicalFilePath(), QFileInfo(path).canonicalFilePath());
    QVERIFY(readTagCsvFile(path.toStdString(), {}).has_value());
    QCOMPARE(m_settings->value("export/last_dir").toString(), QFileInfo(path).absolutePath());
  }

  // The window: the exporter hears the worker's map and trajectory, and File has an Export submenu.
  void windowExportsTheReplayedMap() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("window.ini"), QSettings::IniFormat);
    MainWindow window(settings);
    auto* menu = window.findChild<QMenu*>(QStringLiteral("exportMenu"));
    QVERIFY(menu);
    QCOMPARE(menu->actions().size(), 4);
    window.openLog(writeOutAndBackLog(dir, 41));
    ExportController* exporter = window.exporter();
    QTRY_VERIFY_WITH_TIMEOUT(exporter->hasMap(), 20000);
    QSignalSpy done(exporter, &ExportController::exportFinished);
    // The trajectory arrives at its own rate: retry until one with every scan has been published.
    const QString path = dir.filePath("trajectory.txt");
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          if (!exporter->exportTrajectory(path) || !waitFinished(done)) return false;
          const bool ok = done.takeLast().at(1).toBool();
          auto back = readTrajectoryFile(path.toStdString(), {});
          return ok && back && back->size() == 41;
        }(),
        20000);
    QVERIFY(exporter->exportMapPgmYaml(dir.filePath("map.pgm")));
    QVERIFY(waitFinished(done));
    QVERIFY(done.takeLast().at(1).toBool());
    auto map = loadMapYaml(dir.filePath("map.yaml").toStdString());
    QVERIFY(map.has_value());
    QVERIFY(map->grid.width_cells > 0);
  }

  void nothingToExportIsRefusedWithAMessage() {
    ExportController empty(*m_tags, *m_settings, nullptr);
    QSignalSpy messages(&empty, &ExportController::message);
    QVERIFY(!empty.exportMapPgmYaml(m_dir.filePath("none.pgm")));
    QVERIFY(!empty.exportTrajectory(m_dir.filePath("none.txt")));
    QCOMPARE(messages.count(), 2);
    QVERIFY(!QFile::exists(m_dir.filePath("none.pgm")));
  }

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<QSettings> m_settings;
  std::unique_ptr<TagTableModel> m_tags;
  std::unique_ptr<ExportController> m_exporter;
};

}  // namespace slamr

QTEST_MAIN(slamr::ExportControllerTest)
#include "export_controller_test.moc"
