// The TSan shim for Qt (tsan_qt_shim.cpp) must remove exactly the reports Qt's guarantees rule out.
// Built twice under -fsanitize=thread: tsan_qt_shim_test links the shim and must run without a report;
// tsan_qt_shim_control_test is the same code without it, where each hand-off below must be reported
// (so the clean run is the shim's doing), and one write made after the post must be reported even
// with the shim (so it adds no edge Qt does not give). tests/CMakeLists.txt registers those runs.
//
// The receiving thread takes posted events with sendPostedEvents() and never blocks in the event
// loop, so the only edge between the threads is the one Qt's own (invisible) post-list mutex gives.
#include "tests/support/tsan_qt_shim.h"

#include <QCoreApplication>
#include <QObject>
#include <QTest>
#include <QThread>

#include <atomic>
#include <thread>
#include <vector>

namespace {

// Plain (non-atomic) data handed from one thread to the other: what TSan watches.
int g_before_post = 0;
int g_after_post = 0;
int g_before_signal = 0;
int g_in_thread = 0;

// Relaxed: tells the main thread when to look, without a happens-before edge of its own.
std::atomic<bool> g_posted{false};

void waitForPost() {
  while (!g_posted.load(std::memory_order_relaxed)) std::this_thread::yield();
  g_posted.store(false, std::memory_order_relaxed);
}

}  // namespace

class Emitter : public QObject {
  Q_OBJECT
 signals:
  void fired();
  void carried(std::vector<int> values);
};

class TsanQtShimTest : public QObject {
  Q_OBJECT

 private slots:
  void shimIsLinkedAndCounts() {
    if (!slamr_tsan_qt_shim_counts) QSKIP("built without the shim (control binary)");
    const SlamrTsanQtShimCounts before = slamr_tsan_qt_shim_counts();
    QVERIFY(before.registered);
    QObject receiver;
    QMetaObject::invokeMethod(&receiver, [] {}, Qt::QueuedConnection);
    QCoreApplication::sendPostedEvents(&receiver, QEvent::MetaCall);
    const SlamrTsanQtShimCounts after = slamr_tsan_qt_shim_counts();
    QCOMPARE(after.releases_posted, before.releases_posted + 1);
    QVERIFY(after.acquires_delivered > before.acquires_delivered);
    QCOMPARE(after.wait_timeouts, 0L);
  }

  // Qt: an event posted to R is delivered after the post (the post-list mutex orders them).
  void writesBeforeAQueuedCallAreSeenByIt() {
    QObject receiver;
    int seen = -1;
    std::thread poster([&] {
      g_before_post = 42;
      QMetaObject::invokeMethod(&receiver, [&seen] { seen = g_before_post; }, Qt::QueuedConnection);
      g_posted.store(true, std::memory_order_relaxed);
    });
    waitForPost();
    QCoreApplication::sendPostedEvents(&receiver, QEvent::MetaCall);
    poster.join();
    QCOMPARE(seen, 42);
  }

  // Qt: a signal emitted on another thread reaches an auto-connected slot as a posted event.
  void writesBeforeAQueuedSignalAreSeenByItsSlot() {
    Emitter emitter;
    QObject receiver;
    int seen = -1;
    connect(&emitter, &Emitter::fired, &receiver, [&seen] { seen = g_before_signal; });
    std::thread sender([&] {
      g_before_signal = 7;
      emit emitter.fired();
      g_posted.store(true, std::memory_order_relaxed);
    });
    waitForPost();
    QCoreApplication::sendPostedEvents(&receiver, QEvent::MetaCall);
    sender.join();
    QCOMPARE(seen, 7);
  }

  // Qt: the queued copy of a signal's arguments is made on the emitting thread, then posted.
  void argumentsCopiedForAQueuedSignalAreSeenByItsSlot() {
    Emitter emitter;
    QObject receiver;
    std::vector<int> seen;
    connect(&emitter, &Emitter::carried, &receiver, [&seen](const std::vector<int>& values) { seen = values; });
    std::thread sender([&] {
      emit emitter.carried(std::vector<int>{1, 2, 3});
      g_posted.store(true, std::memory_order_relaxed);
    });
    waitForPost();
    QCoreApplication::sendPostedEvents(&receiver, QEvent::MetaCall);
    sender.join();
    QCOMPARE(seen, (std::vector<int>{1, 2, 3}));
  }

  // Qt: isFinished() is true only once the thread's function has returned.
  void writesOfAFinishedThreadAreSeenAfterIsFinished() {
    std::unique_ptr<QThread> thread(QThread::create([] { g_in_thread = 3; }));
    thread->start();
    while (!thread->isFinished()) std::this_thread::yield();
    QCOMPARE(g_in_thread, 3);
    QVERIFY(thread->wait());
  }

  // Negative control (its own ctest, which expects a TSan report): Qt orders nothing after the post,
  // so a shim that hid this would be adding an edge that does not exist.
  void writesAfterThePostAreStillARace() {
    if (!qEnvironmentVariableIsSet("SLAMR_TSAN_EXPECT_RACE")) QSKIP("run by tsan_qt_shim_no_extra_edge");
    QObject receiver;
    int seen = -1;
    std::thread poster([&] {
      QMetaObject::invokeMethod(&receiver, [&seen] { seen = g_after_post; }, Qt::QueuedConnection);
      g_after_post = 9;
      g_posted.store(true, std::memory_order_relaxed);
    });
    waitForPost();
    QCoreApplication::sendPostedEvents(&receiver, QEvent::MetaCall);
    poster.join();
    QVERIFY(seen == 0 || seen == 9);
  }
};

QTEST_GUILESS_MAIN(TsanQtShimTest)
#include "tsan_qt_shim_test.moc"
