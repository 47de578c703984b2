// The widgets' tag CSV goes through the core format: export → import keeps every field, bad lines are
// reported with their number and skipped, duplicates and newer versions are reported.
#include <QTest>

#include "widgets/tag_csv.h"

namespace slamr {

class TagCsvTest : public QObject {
  Q_OBJECT

 private slots:
  void roundTripKeepsEveryField() {
    const std::vector<TagEntry> entries{
        {"0415A3B2C1", "Kitchen, east door", true, 1.25, -3.4, 12, 845.2, {}},
        {"0415A3B2C2", "", true, -0.001, 1e3, 1, 0.5, {}},
        {"0415A3B2C3", "Said \"hi\"", false, 0.0, 0.0, 0, 0.0, {}},
        {"0415A3B2C4", "Cocina ñandú", true, 0.5, 0.25, 2, 1197000000.125, {}},  // UTF-8 and an epoch time
    };
    const QString csv = writeTagCsv(entries);
    QVERIFY(csv.startsWith("# slamr tags v1\nid,name,x_m,y_m,reads,last_seen_s\n"));
    const TagCsvParse parsed = parseTagCsv(csv, "t.csv");
    QVERIFY2(parsed.errors.isEmpty(), qPrintable(parsed.errors.join('\n')));
    QCOMPARE(parsed.entries.size(), entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) QVERIFY(parsed.entries[i] == entries[i]);
  }

  void badLinesAreReportedAndTheRestKept() {
    const QString csv =
        "# slamr tags v1\n"
        "id,name,x_m,y_m,reads,last_seen_s\n"
        "A1,Door,1,2,3,4\n"
        "A2,Broken,1\n"                 // line 4: x without y
        "A3,Shelf,abc,2,1,1\n"          // line 5: not a number
        "\n"
        "A4,\"Unclosed,1,2,3,4\n"       // line 7
        "A5,Window,,,0,0\r\n"           // CRLF, no position
        "A1,Again,0,0,0,0\n";           // line 9: duplicate, the later row wins
    const TagCsvParse parsed = parseTagCsv(csv, "tags.csv");
    QCOMPARE(parsed.entries.size(), std::size_t{2});
    QCOMPARE(parsed.entries[0].tag_id, QStringLiteral("A1"));
    QCOMPARE(parsed.entries[0].name, QStringLiteral("Again"));
    QCOMPARE(parsed.entries[1].tag_id, QStringLiteral("A5"));
    QVERIFY(!parsed.entries[1].has_position);
    QCOMPARE(parsed.errors.size(), 4);
    QVERIFY2(parsed.errors[0].startsWith("tags.csv:4"), qPrintable(parsed.errors[0]));
    QVERIFY(parsed.errors[1].startsWith("tags.csv:5"));
    QVERIFY(parsed.errors[2].startsWith("tags.csv:7"));
    QVERIFY(parsed.errors[3].contains("1 tag ID(s) listed more than once"));
  }

  void newerVersionIsRefusedAndAHandWrittenTableRead() {
    TagCsvParse parsed = parseTagCsv("# slamr tags v2\nA,B,1,2,3,4\n", "y.csv");
    QVERIFY(parsed.entries.empty());
    QCOMPARE(parsed.errors.size(), 1);
    QVERIFY2(parsed.errors[0].startsWith("y.csv:1") && parsed.errors[0].contains("newer"), qPrintable(parsed.errors[0]));
    // Names typed in a spreadsheet, without the version line or the estimator's columns.
    parsed = parseTagCsv("id,name\nA,B\n", "x.csv");
    QVERIFY(parsed.errors.isEmpty());
    QCOMPARE(parsed.entries.size(), std::size_t{1});
    QCOMPARE(parsed.entries[0].name, QStringLiteral("B"));
    QVERIFY(!parsed.entries[0].has_position);
  }

  // The tag panel reads the file as QString::fromUtf8(bytes): a spreadsheet's byte-order mark must not become a tag.
  void spreadsheetByteOrderMarkIsIgnored() {
    const TagCsvParse parsed = parseTagCsv(QString::fromUtf8("\xEF\xBB\xBFid,name\r\nA1,caj\xC3\xB3n\r\n"), "excel.csv");
    QVERIFY2(parsed.errors.isEmpty(), qPrintable(parsed.errors.join('\n')));
    QCOMPARE(parsed.entries.size(), std::size_t{1});
    QCOMPARE(parsed.entries[0].tag_id, QStringLiteral("A1"));
    QCOMPARE(parsed.entries[0].name, QString::fromUtf8("caj\xC3\xB3n"));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::TagCsvTest)
#include "tag_csv_test.moc"
