// Qt's own warnings reach the log console while a forwarder lives, from any thread, and still reach the handler
// that was there before (stderr); afterwards they do not.
#include <QFile>
#include <QLoggingCategory>
#include <QTest>
#include <QThread>

#include "widgets/log_console.h"
#include "widgets/qt_message_forwarder.h"

namespace slamr {
namespace {

int g_previous_calls = 0;
void countingHandler(QtMsgType, const QMessageLogContext&, const QString&) { ++g_previous_calls; }

Q_LOGGING_CATEGORY(lcSerial, "qt.serialport.test")

}  // namespace

class QtMessageForwarderTest : public QObject {
  Q_OBJECT

 private slots:
  void aQtWarningFromAnotherThreadReachesTheConsole() {
    LogConsole console;
    const QtMessageForwarder forwarder(console.sink());
    QThread* thread = QThread::create([] {
      QFile nameless;  // Qt itself warns: "QFSFileEngine::open: No file name specified"
      (void)nameless.open(QIODevice::ReadOnly);
    });
    thread->start();
    thread->wait();
    delete thread;
    QTRY_VERIFY2(console.text().contains("[warning] Qt: QFSFileEngine::open: No file name specified"),
                 qPrintable(console.text()));
  }

  void theCategoryIsNamedAndCriticalIsAnError() {
    LogConsole console;
    const QtMessageForwarder forwarder(console.sink());
    qCWarning(lcSerial) << "port vanished";
    qCritical("something broke");
    QTRY_VERIFY2(console.text().contains("[warning] Qt (qt.serialport.test): port vanished"), qPrintable(console.text()));
    QTRY_VERIFY(console.text().contains("[error] Qt: something broke"));
  }

  void thePreviousHandlerStillRunsAndIsBackAfterwards() {
    const QtMessageHandler original = qInstallMessageHandler(countingHandler);
    g_previous_calls = 0;
    LogConsole console;
    {
      const QtMessageForwarder forwarder(console.sink());
      qWarning("while forwarding");
      QCOMPARE(g_previous_calls, 1);
    }
    qWarning("after the forwarder");
    QCOMPARE(g_previous_calls, 2);
    QTest::qWait(300);  // past the console's flush interval
    QVERIFY(console.text().contains("while forwarding"));
    QVERIFY(!console.text().contains("after the forwarder"));
    qInstallMessageHandler(original);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::QtMessageForwarderTest)
#include "qt_message_forwarder_test.moc"
