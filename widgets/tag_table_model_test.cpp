// The tag table: rename reaches the canvas, undo/redo of rename/add/delete, landmark merge,
// CSV round trip through the model, and selection shared between table and canvas.
#include <QItemSelectionModel>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>

#include "widgets/map_canvas.h"
#include "widgets/tag_canvas_controller.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {

Landmark landmark(const char* id, double x, double y, int reads) {
  Landmark l;
  l.tag_id = id;
  l.x_m = x;
  l.y_m = y;
  l.reads = reads;
  l.last_seen_s = 10.0 * reads;
  return l;
}

}  // namespace

class TagTableModelTest : public QObject {
  Q_OBJECT

 private slots:
  void unnamedTagShowsItsId() {
    TagTableModel model;
    model.mergeLandmarks({landmark("04AB", 1.0, 2.0, 3)});
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.data(model.index(0, TagTableModel::NameColumn)).toString(), QStringLiteral("04AB"));
    QCOMPARE(model.data(model.index(0, TagTableModel::NameColumn), Qt::EditRole).toString(), QString());
    QCOMPARE(model.data(model.index(0, TagTableModel::ReadsColumn)).toInt(), 3);
    QVERIFY(model.flags(model.index(0, TagTableModel::NameColumn)) & Qt::ItemIsEditable);
    QVERIFY(!(model.flags(model.index(0, TagTableModel::IdColumn)) & Qt::ItemIsEditable));
  }

  void renameReachesTheCanvasAndUndoes() {
    TagTableModel model;
    QItemSelectionModel selection(&model);
    MapCanvas canvas;
    TagCanvasController controller(model, selection, canvas);
    model.mergeLandmarks({landmark("04AB", 1.0, 2.0, 3), landmark("0C11", -1.0, 0.5, 1)});
    QCOMPARE(canvas.tagLabel("04AB"), QStringLiteral("04AB"));

    QVERIFY(model.setData(model.index(0, TagTableModel::NameColumn), "Kitchen door"));
    QCOMPARE(canvas.tagLabel("04AB"), QStringLiteral("Kitchen door"));
    QCOMPARE(canvas.tagLabel("0C11"), QStringLiteral("0C11"));

    model.undoStack()->undo();
    QCOMPARE(canvas.tagLabel("04AB"), QStringLiteral("04AB"));
    QCOMPARE(model.entries()[0].name, QString());
    model.undoStack()->redo();
    QCOMPARE(canvas.tagLabel("04AB"), QStringLiteral("Kitchen door"));
    QCOMPARE(model.data(model.index(0, TagTableModel::NameColumn)).toString(), QStringLiteral("Kitchen door"));
  }

  void renameToTheSameNamePushesNothing() {
    TagTableModel model;
    model.addNamedTag("A1", "Lab");
    const int before = model.undoStack()->count();
    QVERIFY(!model.renameTag("A1", "Lab"));
    QVERIFY(!model.renameTag("missing", "x"));
    QCOMPARE(model.undoStack()->count(), before);
  }

  void addAndDeleteAreUndoable() {
    TagTableModel model;
    QVERIFY(model.addNamedTag("FF00", "Charger"));
    QVERIFY(!model.addNamedTag("FF00", "Again"));  // ids are unique
    QCOMPARE(model.rowCount(), 1);
    QVERIFY(!model.entries()[0].has_position);  // named before it was ever read
    model.undoStack()->undo();
    QCOMPARE(model.rowCount(), 0);
    model.undoStack()->redo();
    QCOMPARE(model.rowOf("FF00"), 0);

    QVERIFY(model.addNamedTag("FF01", "Bin"));
    QVERIFY(model.deleteTag("FF01"));  // never read: the row goes
    QCOMPARE(model.rowOf("FF01"), -1);
    model.undoStack()->undo();
    QCOMPARE(model.rowOf("FF01"), 1);  // back in its old row, with its name
    QCOMPARE(model.entries()[1].name, QStringLiteral("Bin"));
    model.undoStack()->redo();
    QCOMPARE(model.rowOf("FF01"), -1);
  }

  // A detection is not the operator's to delete: Delete forgets the name and the tag stays on the map.
  void deletingADetectedTagKeepsTheDetection() {
    TagTableModel model;
    model.mergeLandmarks({landmark("0001", 0.5, 0.25, 1), landmark("0002", 1, 1, 2)});
    QVERIFY(!model.deleteTag("0001"));  // unnamed: nothing of the operator's
    QVERIFY(model.renameTag("0001", "Door"));
    QVERIFY(model.deleteTag("0001"));
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.entries()[0].name, QString());
    QCOMPARE(model.entries()[0].x_m, 0.5);
    model.undoStack()->undo();
    QCOMPARE(model.entries()[0].name, QStringLiteral("Door"));
    QCOMPARE(model.markers().size(), std::size_t{2});
  }

  // Issue 19: a tag named before it was read, then detected, then another renamed; Ctrl+Z twice deleted the
  // detected tag and Redo brought it back without its position (so the PNG export left it out).
  void undoNeverRemovesADetection() {
    TagTableModel model;
    QVERIFY(model.addNamedTag("A", "Fridge"));
    model.mergeLandmarks({landmark("A", 3.0, 4.0, 2), landmark("B", 1.0, 1.0, 1)});
    QVERIFY(model.renameTag("B", "Door"));
    model.undoStack()->undo();
    model.undoStack()->undo();
    QCOMPARE(model.rowCount(), 2);
    const TagEntry& a = model.entries()[static_cast<std::size_t>(model.rowOf("A"))];
    QCOMPARE(a.name, QString());  // only the operator's part went
    QVERIFY(a.has_position);
    QCOMPARE(a.x_m, 3.0);
    QCOMPARE(a.reads, 2);
    model.undoStack()->redo();
    model.undoStack()->redo();
    QCOMPARE(model.rowCount(), 2);
    const TagEntry& back = model.entries()[static_cast<std::size_t>(model.rowOf("A"))];
    QCOMPARE(back.name, QStringLiteral("Fridge"));
    QVERIFY(back.has_position);
    QCOMPARE(back.y_m, 4.0);
    QCOMPARE(model.markers().size(), std::size_t{2});  // what the PNG export draws
  }

  // Names the program suggests (a simulated world's) are not operator edits: nothing to undo.
  void suggestedNamesAreNotUndoable() {
    TagTableModel model;
    QVERIFY(model.addNamedTag("A", "mine"));
    const int before = model.undoStack()->count();
    QVERIFY(!model.suggestName("A", "world"));  // never over a name the table has
    QVERIFY(model.suggestName("B", "world"));
    model.mergeLandmarks({landmark("C", 0, 0, 1)});
    QVERIFY(model.suggestName("C", "shelf"));
    QCOMPARE(model.undoStack()->count(), before);
    QCOMPARE(model.entries()[0].name, QStringLiteral("mine"));
    QCOMPARE(model.entries()[static_cast<std::size_t>(model.rowOf("B"))].name, QStringLiteral("world"));
    QCOMPARE(model.entries()[static_cast<std::size_t>(model.rowOf("C"))].name, QStringLiteral("shelf"));
  }

  void mergeUpdatesPositionsAndKeepsNames() {
    TagTableModel model;
    model.addNamedTag("77", "Fridge");
    QSignalSpy markers(&model, &TagTableModel::markersChanged);
    model.mergeLandmarks({landmark("77", 3.0, 4.0, 5)});
    QCOMPARE(model.rowCount(), 1);
    const TagEntry& e = model.entries()[0];
    QCOMPARE(e.name, QStringLiteral("Fridge"));
    QVERIFY(e.has_position);
    QCOMPARE(e.x_m, 3.0);
    QCOMPARE(e.reads, 5);
    QCOMPARE(markers.count(), 1);
    model.mergeLandmarks({landmark("77", 3.0, 4.0, 5)});  // nothing changed
    QCOMPARE(markers.count(), 1);
    QCOMPARE(model.markers().size(), std::size_t{1});
    QCOMPARE(model.markers()[0].label, QStringLiteral("Fridge"));
  }

  void csvImportIsOneUndoableStep() {
    TagTableModel source;
    source.mergeLandmarks({landmark("A", 1.5, -2.25, 4)});
    source.renameTag("A", "Door, north");
    source.addNamedTag("B", "Shelf \"3\"");
    const QString csv = source.exportCsv();

    TagTableModel target;
    target.mergeLandmarks({landmark("A", 9.0, 9.0, 1)});
    const QStringList errors = target.importCsv(csv, "tags.csv");
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join('\n')));
    QCOMPARE(target.rowCount(), 2);
    QCOMPARE(target.entries()[0].name, QStringLiteral("Door, north"));
    QCOMPARE(target.entries()[0].x_m, 9.0);  // estimator positions are not overwritten by a file
    QCOMPARE(target.entries()[1].name, QStringLiteral("Shelf \"3\""));
    target.undoStack()->undo();
    QCOMPARE(target.rowCount(), 1);
    QCOMPARE(target.entries()[0].name, QString());
  }

  void resetReplacesTheTableAndForgetsUndo() {
    TagTableModel model;
    QVERIFY(model.addNamedTag("A1", "Old"));
    QSignalSpy markers(&model, &TagTableModel::markersChanged);
    model.resetEntries({TagEntry{"B1", "Door", true, 1.0, 2.0, 3, 4.0, {}}, TagEntry{"B2", {}, false, 0, 0, 0, 0, {}}});
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.rowOf("A1"), -1);
    QCOMPARE(model.data(model.index(0, TagTableModel::NameColumn)).toString(), QStringLiteral("Door"));
    QVERIFY(!model.undoStack()->canUndo());  // the old table's edits cannot be replayed on the new one
    QCOMPARE(markers.count(), 1);
  }

  void selectionIsSharedBetweenTableAndCanvas() {
    TagTableModel model;
    QItemSelectionModel selection(&model);
    MapCanvas canvas;
    TagCanvasController controller(model, selection, canvas);
    model.mergeLandmarks({landmark("X1", 0, 0, 1), landmark("X2", 1, 0, 1)});
    emit canvas.tagClicked("X2");
    QCOMPARE(selection.selectedRows().size(), 1);
    QCOMPARE(selection.selectedRows().front().row(), 1);
    QCOMPARE(canvas.selectedTag(), QStringLiteral("X2"));
    selection.setCurrentIndex(model.index(0, 0), QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    QCOMPARE(canvas.selectedTag(), QStringLiteral("X1"));
  }

  void lastSeenReadsAsRunTimeOrClockAndSortsRaw() {
    TagTableModel model;
    Landmark epoch = landmark("0E", 0.0, 0.0, 1);
    epoch.last_seen_s = 1196412800.5;  // a CARMEN ipc timestamp
    model.mergeLandmarks({landmark("04AB", 1.0, 2.0, 3), epoch});
    const QModelIndex run_time = model.index(0, TagTableModel::LastSeenColumn);
    const QModelIndex clock = model.index(1, TagTableModel::LastSeenColumn);
    QCOMPARE(model.data(run_time).toString(), QStringLiteral("30.0 s"));
    QVERIFY2(!model.data(clock).toString().contains(QLatin1String("1196412800")), qPrintable(model.data(clock).toString()));
    QVERIFY(QRegularExpression(QStringLiteral("^\\d\\d:\\d\\d:20$")).match(model.data(clock).toString()).hasMatch());
    QVERIFY(model.data(clock, Qt::ToolTipRole).toString().contains(QLatin1String("2007-11-")));
    QCOMPARE(model.data(run_time, TagTableModel::SortRole).toDouble(), 30.0);
    QCOMPARE(model.data(clock, TagTableModel::SortRole).toDouble(), 1196412800.5);
    QCOMPARE(model.data(model.index(0, TagTableModel::XColumn), TagTableModel::SortRole).toDouble(), 1.0);
    QVERIFY(model.exportCsv().contains(QLatin1String("1196412800.500")));  // the CSV keeps the raw seconds
  }

  // A moved object (issue 18): the Moved column says how far and when, the tooltip lists every relocation.
  void movedTagShowsItsHistory() {
    TagTableModel model;
    Landmark pot = landmark("04AB", 1.2, 0.0, 3);
    pot.moves = {{12.0, 0.0, 0.0, 0.5, 0.0}, {40.0, 0.5, 0.0, 1.7, 0.0}};
    model.mergeLandmarks({pot, landmark("0C11", -1.0, 0.5, 1)});
    const QModelIndex moved = model.index(0, TagTableModel::MovedColumn);
    QCOMPARE(model.headerData(TagTableModel::MovedColumn, Qt::Horizontal).toString(), QStringLiteral("Moved"));
    QCOMPARE(model.data(moved).toString(), QStringLiteral("moved 1.2 m at 40.0 s"));
    const QString tip = model.data(moved, Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains(QLatin1String("moved 0.5 m at 12.0 s: from (0.00, 0.00) to (0.50, 0.00)")), qPrintable(tip));
    QCOMPARE(tip.count(QLatin1Char('\n')), 1);
    QCOMPARE(model.data(moved, TagTableModel::SortRole).toDouble(), 1.2);
    QCOMPARE(model.data(model.index(1, TagTableModel::MovedColumn)).toString(), QString());  // never moved
  }

  // The moved text is the estimator's move as it is (its "from" is the object's last labelled centre before the
  // move, core/slam/rfid_landmarks.h), not a distance from where the table last showed the tag; and as the new
  // object's outline grows, only the move's end follows it.
  void movedTextMeasuresFromTheMovesFromPoint() {
    TagTableModel model;
    model.mergeLandmarks({landmark("04AB", 0.80, 0.0, 1)});  // the table's position just before the moving read
    Landmark pot = landmark("04AB", 1.82, 0.0, 2);
    pot.moves = {{40.0, 0.62, 0.0, 1.82, 0.0}};
    model.mergeLandmarks({pot});
    const QModelIndex moved = model.index(0, TagTableModel::MovedColumn);
    QCOMPARE(model.data(moved).toString(), QStringLiteral("moved 1.2 m at 40.0 s"));  // 1.02 m from the table's 0.80
    QVERIFY2(model.data(moved, Qt::ToolTipRole).toString().contains(QLatin1String("from (0.62, 0.00) to (1.82, 0.00)")),
             qPrintable(model.data(moved, Qt::ToolTipRole).toString()));
    pot.x_m = 1.95;
    pot.moves.back().to_x_m = 1.95;
    model.mergeLandmarks({pot});
    QCOMPARE(model.data(moved).toString(), QStringLiteral("moved 1.3 m at 40.0 s"));
    QVERIFY(model.data(moved, Qt::ToolTipRole).toString().contains(QLatin1String("from (0.62, 0.00) to (1.95, 0.00)")));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::TagTableModelTest)
#include "tag_table_model_test.moc"
