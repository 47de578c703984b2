// ThreadSanitizer happens-before shim for an uninstrumented Qt 6 (linked into the Qt tests of a
// -fsanitize=thread build only; see cmake/SlamrTsanQtShim.cmake and docs/hardening.md).
//
// Debian's Qt is not built with TSan: its futex-based QMutex, QSemaphore and posted-event queue are
// invisible, so TSan misses the edges Qt guarantees and reports our data handed over by queued calls.
// This file restores those edges, and only those, at exported Qt entry points that OUR code calls: it
// defines the same symbols in the executable (which our objects bind to at link time) and forwards to
// Qt's own definition found with dlsym(RTLD_NEXT). Calls made inside libQt6Core bind to Qt's copy
// (it is linked with -Bsymbolic-functions), which is why signal emissions are hooked per connection
// (below) rather than in QMetaObject::activate or QCoreApplication::postEvent's internal callers.
//
// Sync keys (addresses TSan keeps a clock for; freed with the object's memory):
//   the receiver object itself        "an event posted to R has been delivered to R"
//   the QThread object + 1            "the thread has finished running"
//   a stack byte of a blocking call   "the slot of this BlockingQueuedConnection call has returned"
//   a QMutex / QSemaphore             "unlocked / released" (the same address its inline atomics use)
//   a pool function's wrapper         "handed to QThreadPool"
#include "tests/support/tsan_qt_shim.h"

#include <dlfcn.h>
#include <sanitizer/tsan_interface.h>

// From the TSan runtime (not in its public header): the calling thread's memory accesses, and the
// allocations it makes, are not recorded until the matching end.
extern "C" void __tsan_ignore_thread_begin();
extern "C" void __tsan_ignore_thread_end();

#include <QCoreApplication>
#include <QMetaObject>
#include <QMutex>
#include <QObject>
#include <QRunnable>
#include <QSemaphore>
#include <QThreadPool>
#include <QThread>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <thread>

namespace {

std::atomic<long> g_releases_posted{0}, g_releases_emitted{0}, g_acquires_delivered{0};
std::atomic<long> g_hooks_connected{0}, g_thread_ends{0}, g_thread_joins{0}, g_blocking_returns{0};
std::atomic<long> g_wait_timeouts{0}, g_cut_windows{0};

template <typename Fn>
Fn realFunction(const char* mangled) {
  void* f = dlsym(RTLD_NEXT, mangled);
  if (f == nullptr) {
    std::fprintf(stderr, "tsan_qt_shim: %s not found after the executable: %s\n", mangled, dlerror());
    std::abort();  // a shim that silently forwards nowhere would make every result meaningless
  }
  return reinterpret_cast<Fn>(f);
}

void* deliveryKey(const QObject* receiver) { return const_cast<QObject*>(receiver); }
void* threadEndKey(const QThread* thread) { return reinterpret_cast<char*>(const_cast<QThread*>(thread)) + 1; }

void waitForPostsTo(const QObject* receiver);

void releaseForDelivery(const QObject* receiver, std::atomic<long>& counter) {
  __tsan_release(deliveryKey(receiver));
  counter.fetch_add(1, std::memory_order_relaxed);
}

bool isDirect(Qt::ConnectionType type) {
  return (type & ~(Qt::UniqueConnection | Qt::SingleShotConnection)) == Qt::DirectConnection;
}

// Models: QCoreApplicationPrivate::sendPostedEvents delivers an event only after taking it from the
// receiver's thread's post-event list under that list's mutex, which the poster held while adding it;
// so everything a thread did before posting to R happens before R's thread handles that event.
// notifyInternal2 runs this callback on the receiver's thread before every delivery to R.
bool acquireOnDelivery(void** data) {
  const auto* receiver = static_cast<QObject*>(data[0]);
  waitForPostsTo(receiver);  // a signal's post to it may not have made its release yet (below)
  __tsan_acquire(deliveryKey(receiver));
  g_acquires_delivered.fetch_add(1, std::memory_order_relaxed);
  return false;  // never consumes the event
}

const bool g_registered = QInternal::registerCallback(QInternal::EventNotifyCallback, acquireOnDelivery);

// A slot object for a functor taking no arguments, as QObject::connect builds for a lambda.
template <typename F>
QtPrivate::QSlotObjectBase* slotFor(F f) {
  return new QtPrivate::QFunctorSlotObject<F, 0, QtPrivate::List<>, void>(std::move(f));
}

// Wraps the slot of a BlockingQueuedConnection call: after the slot returns on the receiver's thread,
// releases the caller's key. Models: QMetaObject::invokeMethodImpl with BlockingQueuedConnection waits
// on a QSemaphore that the receiver releases after the call (QMetaCallEvent), so the slot's effects
// happen before invokeMethodImpl returns.
class BlockingCallSlot : public QtPrivate::QSlotObjectBase {
 public:
  BlockingCallSlot(QtPrivate::QSlotObjectBase* inner, void* done_key)
      : QSlotObjectBase(&impl), m_inner(inner), m_done_key(done_key) {}

 private:
  static void impl(int which, QSlotObjectBase* self_base, QObject* receiver, void** args, bool* ret) {
    auto* self = static_cast<BlockingCallSlot*>(self_base);
    switch (which) {
      case Destroy:
        self->m_inner->destroyIfLastRef();
        delete self;
        break;
      case Call:
        self->m_inner->call(receiver, args);
        __tsan_release(self->m_done_key);
        break;
      case Compare:
        *ret = self->m_inner->compare(args);
        break;
      default:
        break;
    }
  }
  QSlotObjectBase* m_inner;
  void* m_done_key;
};

}  // namespace

// --- posting ---------------------------------------------------------------------------------------

// Only Qt runs inside postEvent, deleteLater, a queued invokeMethod and QThread::quit/exit on the calling
// thread, and what it touches there is Qt's own: the event it allocates, the receiving thread's wake-up
// eventfd, which that thread frees or closes later. TSan is told to ignore those accesses (IgnoreQtOnly);
// the edge that makes them safe is the one modelled here (the post-list mutex, QThreadPrivate::mutex).
namespace {
class IgnoreQtOnly {
 public:
  IgnoreQtOnly() { __tsan_ignore_thread_begin(); }
  ~IgnoreQtOnly() { __tsan_ignore_thread_end(); }
  IgnoreQtOnly(const IgnoreQtOnly&) = delete;
  IgnoreQtOnly& operator=(const IgnoreQtOnly&) = delete;
};
}  // namespace

void QCoreApplication::postEvent(QObject* receiver, QEvent* event, int priority) {
  static const auto real =
      realFunction<void (*)(QObject*, QEvent*, int)>("_ZN16QCoreApplication9postEventEP7QObjectP6QEventi");
  if (receiver != nullptr) releaseForDelivery(receiver, g_releases_posted);  // see acquireOnDelivery
  const IgnoreQtOnly qt_only;
  real(receiver, event, priority);
}

// QObject::deleteLater posts a DeferredDelete event to this object (same guarantee as postEvent).
void QObject::deleteLater() {
  static const auto real = realFunction<void (*)(QObject*)>("_ZN7QObject11deleteLaterEv");
  releaseForDelivery(this, g_releases_posted);
  const IgnoreQtOnly qt_only;
  real(this);
}

// invokeMethod with a functor or member pointer: queued (or auto, to another thread) posts a
// QMetaCallEvent to obj; blocking queued also waits for the slot (BlockingCallSlot). Only Qt runs inside
// such a call on the calling thread (IgnoreQtOnly); a direct or same-thread call runs our slot inside
// and is left alone.
bool QMetaObject::invokeMethodImpl(QObject* obj, QtPrivate::QSlotObjectBase* slot, Qt::ConnectionType type,
                                   void* ret) {
  static const auto real = realFunction<bool (*)(QObject*, QtPrivate::QSlotObjectBase*, Qt::ConnectionType, void*)>(
      "_ZN11QMetaObject16invokeMethodImplEP7QObjectPN9QtPrivate15QSlotObjectBaseEN2Qt14ConnectionTypeEPv");
  if (obj == nullptr || isDirect(type) || (type == Qt::AutoConnection && obj->thread() == QThread::currentThread()))
    return real(obj, slot, type, ret);
  releaseForDelivery(obj, g_releases_posted);
  if (type != Qt::BlockingQueuedConnection) {
    const IgnoreQtOnly qt_only;
    return real(obj, slot, type, ret);
  }
  char done_key = 0;
  bool ok = false;
  {
    const IgnoreQtOnly qt_only;
    ok = real(obj, new BlockingCallSlot(slot, &done_key), type, ret);
  }
  if (ok) {
    __tsan_acquire(&done_key);
    g_blocking_returns.fetch_add(1, std::memory_order_relaxed);
  }
  return ok;
}

// invokeMethod by name (e.g. LogConsole's appendLine): a queued call posts a QMetaCallEvent to obj.
bool QMetaObject::invokeMethod(QObject* obj, const char* member, Qt::ConnectionType type,
                               QGenericReturnArgument ret, QGenericArgument a0, QGenericArgument a1,
                               QGenericArgument a2, QGenericArgument a3, QGenericArgument a4,
                               QGenericArgument a5, QGenericArgument a6, QGenericArgument a7,
                               QGenericArgument a8, QGenericArgument a9) {
  using Fn = bool (*)(QObject*, const char*, Qt::ConnectionType, QGenericReturnArgument, QGenericArgument,
                      QGenericArgument, QGenericArgument, QGenericArgument, QGenericArgument, QGenericArgument,
                      QGenericArgument, QGenericArgument, QGenericArgument, QGenericArgument);
  static const auto real = realFunction<Fn>(
      "_ZN11QMetaObject12invokeMethodEP7QObjectPKcN2Qt14ConnectionTypeE22QGenericReturnArgument16QGenericArgumentS7_"
      "S7_S7_S7_S7_S7_S7_S7_S7_");
  // Blocking calls by name are not used by this project; they keep only the post edge.
  if (obj != nullptr && !isDirect(type)) releaseForDelivery(obj, g_releases_posted);
  return real(obj, member, type, ret, a0, a1, a2, a3, a4, a5, a6, a7, a8, a9);
}

// --- signals ----------------------------------------------------------------------------------------

// A queued (or auto, to another thread) connection posts a QMetaCallEvent to the receiver from inside
// QMetaObject::activate, which may itself run inside Qt (QThread::finished, QProcess, QTimer), after
// copying the signal's arguments on the emitting thread. So around such a connection the same signal
// gets two direct connections of ours, made just before and just after it (Qt calls a signal's
// connections in the order they were made): the first marks a post to R as in progress, the second
// releases R's key after the copy and the post, then clears the mark. Delivery to R waits for the marks
// to clear before acquiring (waitForPostsTo), so the release it needs has always happened. Between the
// two hooks only Qt's queued_activate runs (copy, allocate, post: never a wait on another thread), so
// the wait is short and cannot deadlock. The hooks go when the sender or the receiver (their context)
// does; a disconnect of the user's connection leaves them, which can only add releases to R.
namespace {

constexpr std::size_t kPendingBuckets = 1024;
std::atomic<int> g_posts_in_progress[kPendingBuckets];  // relaxed: no edge of their own
thread_local const QObject* tl_posting_to = nullptr;

// The bucket of a per-object mark: objects are at least 16-byte aligned, so the low bits carry nothing.
std::size_t bucketOf(const void* object, std::size_t buckets) {
  return (reinterpret_cast<std::uintptr_t>(object) >> 4) % buckets;
}

std::atomic<int>& postsInProgress(const QObject* receiver) {
  return g_posts_in_progress[bucketOf(receiver, kPendingBuckets)];
}

// Waits until `mark` clears. Bounded, so that a mark left set (a hook pair cut in half by connectImpl racing
// with an emission, a thread that never emits finished(), a bucket shared with a busy object) costs at worst a
// missed edge, which TSan then reports, never a hang. Counted in wait_timeouts.
void waitWhileMarked(const std::atomic<int>& mark) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
  while (mark.load(std::memory_order_relaxed) > 0) {
    if (std::chrono::steady_clock::now() > give_up) {
      g_wait_timeouts.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    std::this_thread::yield();
  }
}

// Qt's own rule (QMetaObject::activate): auto is queued when the receiver lives in another thread.
bool willBeQueued(const QObject* receiver, Qt::ConnectionType type) {
  const int kind = type & ~(Qt::UniqueConnection | Qt::SingleShotConnection);
  if (kind == Qt::QueuedConnection) return true;
  return kind == Qt::AutoConnection && receiver->thread() != QThread::currentThread();
}

// Between the two hooks TSan ignores the emitting thread's accesses, as in IgnoreQtOnly: Qt appends the
// event to the receiving thread's post-event list there (a buffer that thread also moves, all under the
// list's mutex). The argument copies made there are ignored too: they are exactly what is handed over.
void endPostWindow() {
  postsInProgress(tl_posting_to).fetch_sub(1, std::memory_order_relaxed);
  tl_posting_to = nullptr;
  __tsan_ignore_thread_end();
}

void beforeQueuedPost(const QObject* receiver, Qt::ConnectionType type) {
  if (tl_posting_to != nullptr) {  // its after-hook did not run (connected while the signal was emitted)
    g_cut_windows.fetch_add(1, std::memory_order_relaxed);
    endPostWindow();
  }
  if (!willBeQueued(receiver, type)) return;
  __tsan_release(deliveryKey(receiver));  // what the emitter did before emitting
  postsInProgress(receiver).fetch_add(1, std::memory_order_relaxed);
  tl_posting_to = receiver;
  __tsan_ignore_thread_begin();
}

void afterQueuedPost(const QObject* receiver) {
  if (tl_posting_to != receiver) return;  // it was a direct call
  releaseForDelivery(receiver, g_releases_emitted);  // ...and the argument copies and the event
  endPostWindow();
}

void waitForPostsTo(const QObject* receiver) { waitWhileMarked(postsInProgress(receiver)); }

}  // namespace

QMetaObject::Connection QObject::connectImpl(const QObject* sender, void** signal, const QObject* receiver,
                                             void** slot_ptr, QtPrivate::QSlotObjectBase* slot,
                                             Qt::ConnectionType type, const int* types,
                                             const QMetaObject* sender_meta_object) {
  static const auto real = realFunction<decltype(&QObject::connectImpl)>(
      "_ZN7QObject11connectImplEPKS_PPvS1_S3_PN9QtPrivate15QSlotObjectBaseEN2Qt14ConnectionTypeEPKiPK11QMetaObject");
  if (sender == nullptr || receiver == nullptr || isDirect(type) || type == Qt::BlockingQueuedConnection)
    return real(sender, signal, receiver, slot_ptr, slot, type, types, sender_meta_object);
  const auto hook = [&](auto f) {
    return real(sender, signal, receiver, nullptr, slotFor(std::move(f)), Qt::DirectConnection, nullptr,
                sender_meta_object);
  };
  const QMetaObject::Connection before = hook([receiver, type] { beforeQueuedPost(receiver, type); });
  QMetaObject::Connection made = real(sender, signal, receiver, slot_ptr, slot, type, types, sender_meta_object);
  const QMetaObject::Connection after = hook([receiver] { afterQueuedPost(receiver); });
  if (!made) {  // no queued connection, so no edge to model
    QObject::disconnect(before);
    QObject::disconnect(after);
  } else {
    g_hooks_connected.fetch_add(1, std::memory_order_relaxed);
  }
  return made;
}

// ~QObject (tsan_qt_shim_dtor.cpp): wait for posts in progress to it, then acquire its delivery key.
void slamrTsanShimAcquireBeforeDestruction(void* object) {
  const auto* receiver = static_cast<const QObject*>(object);
  waitForPostsTo(receiver);
  __tsan_acquire(deliveryKey(receiver));
}

// --- threads ----------------------------------------------------------------------------------------

// Models: QThread::wait() returns true, isFinished() true and isRunning() false (after a start) only once
// QThreadPrivate::finish has run, which is after the thread's run() returned and finished() was emitted
// (d->mutex orders them). The release is a direct slot on finished(), run by the finishing thread.
// isFinished() turns true (and isRunning() false) as soon as QThreadPrivate::finish begins (isInFinish), a
// moment before finished() is emitted, so an acquire there may come before the release it pairs with. The
// caller then waits, bounded, for the finished() slot to have run; the thread's run() had returned before
// either (found by tsan_qt_shim_test's isFinished case, which raced about once in a few runs).
namespace {
// Started threads whose finished() has not run yet, by bucket. Relaxed atomics, like the post marks above:
// the wait must add no edge of its own (a mutex here would order unrelated callers through the shim).
constexpr std::size_t kThreadBuckets = 256;
std::atomic<int> g_threads_unreleased[kThreadBuckets];

std::atomic<int>& threadsUnreleased(const QThread* thread) {
  return g_threads_unreleased[bucketOf(thread, kThreadBuckets)];
}

void waitForThreadEnd(const QThread* thread) { waitWhileMarked(threadsUnreleased(thread)); }
}  // namespace

void QThread::start(Priority priority) {
  static const auto real = realFunction<void (*)(QThread*, Priority)>("_ZN7QThread5startENS_8PriorityE");
  connect(
      this, &QThread::finished, this,
      [this] {
        __tsan_release(threadEndKey(this));
        g_thread_ends.fetch_add(1, std::memory_order_relaxed);
        threadsUnreleased(this).fetch_sub(1, std::memory_order_relaxed);
      },
      Qt::ConnectionType(Qt::DirectConnection | Qt::SingleShotConnection));
  threadsUnreleased(this).fetch_add(1, std::memory_order_relaxed);
  real(this, priority);
}

// Models: QThread::exit()/quit() interrupt the thread's event loop under QThreadPrivate::mutex, which
// the finishing thread takes before it deletes its event dispatcher (and closes its wake-up eventfd).
void QThread::exit(int return_code) {
  static const auto real = realFunction<void (*)(QThread*, int)>("_ZN7QThread4exitEi");
  const IgnoreQtOnly qt_only;
  real(this, return_code);
}

void QThread::quit() {
  static const auto real = realFunction<void (*)(QThread*)>("_ZN7QThread4quitEv");
  const IgnoreQtOnly qt_only;
  real(this);
}

namespace {
void acquireThreadEnd(const QThread* thread) {
  waitForThreadEnd(thread);
  __tsan_acquire(threadEndKey(thread));
  g_thread_joins.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

bool QThread::wait(QDeadlineTimer deadline) {
  static const auto real = realFunction<bool (*)(QThread*, QDeadlineTimer)>("_ZN7QThread4waitE14QDeadlineTimer");
  const bool finished = real(this, deadline);
  if (finished) acquireThreadEnd(this);
  return finished;
}

bool QThread::isFinished() const {
  static const auto real = realFunction<bool (*)(const QThread*)>("_ZNK7QThread10isFinishedEv");
  const bool finished = real(this);
  if (finished) acquireThreadEnd(this);
  return finished;
}

bool QThread::isRunning() const {
  static const auto real = realFunction<bool (*)(const QThread*)>("_ZNK7QThread9isRunningEv");
  const bool running = real(this);
  if (!running) acquireThreadEnd(this);  // before a start there is no release: acquires nothing
  return running;
}

// --- QThreadPool and QSemaphore ----------------------------------------------------------------------

// Models: QThreadPool runs a function on a pool thread after it was handed over (under the pool's
// mutex), and deletes its runnable there afterwards: release before the hand-off, acquire on the pool
// thread before the function runs; Qt's own allocations for the hand-off are ignored. Qt Gui splits
// large image conversions over the global pool this way and joins them with a QSemaphore (below);
// these symbols are exported from the executable (cmake/SlamrTsanQtShim.cmake) so that libQt6Gui's calls
// reach them too.
namespace {
// Heap-stored by std::function (it is larger than the small buffer), so its address survives the moves
// into Qt's runnable and is the key; taking `this` reads nothing the caller wrote.
struct AcquiringCall {
  std::function<void()> f;
  void operator()() {
    __tsan_acquire(this);
    f();
  }
};

std::function<void()> releasedCall(std::function<void()> f) {
  std::function<void()> wrapped = AcquiringCall{std::move(f)};
  __tsan_release(wrapped.target<AcquiringCall>());
  return wrapped;
}
}  // namespace

QRunnable* QRunnable::create(std::function<void()> function_to_run) {
  static const auto real = realFunction<QRunnable* (*)(std::function<void()>)>("_ZN9QRunnable6createESt8functionIFvvEE");
  std::function<void()> wrapped = releasedCall(std::move(function_to_run));
  const IgnoreQtOnly qt_only;
  return real(std::move(wrapped));
}

// One thread per pool under TSan. Our code runs nothing on a QThreadPool; Qt Gui does, for large image
// conversions. Between its pool threads Qt's bookkeeping (the pool's thread and queue lists, guarded by
// QThreadPoolPrivate::mutex inside libQt6Core, where no exported call marks the lock) showed as a race with
// no frame of ours. With one pool thread there is no such pair, and the conversions still run on a pool
// thread beside the caller, which waits on its QSemaphore as before. Later Qt has QT_NO_GUI_THREADPOOL.
void QThreadPool::start(std::function<void()> function_to_run, int priority) {
  static const auto real =
      realFunction<void (*)(QThreadPool*, std::function<void()>, int)>("_ZN11QThreadPool5startESt8functionIFvvEEi");
  if (maxThreadCount() > 1) setMaxThreadCount(1);
  std::function<void()> wrapped = releasedCall(std::move(function_to_run));
  const IgnoreQtOnly qt_only;
  real(this, std::move(wrapped), priority);
}

// Models: QSemaphore::release(n) happens before the acquire that takes those resources.
void QSemaphore::release(int n) {
  static const auto real = realFunction<void (*)(QSemaphore*, int)>("_ZN10QSemaphore7releaseEi");
  __tsan_release(this);
  real(this, n);
}

void QSemaphore::acquire(int n) {
  static const auto real = realFunction<void (*)(QSemaphore*, int)>("_ZN10QSemaphore7acquireEi");
  real(this, n);
  __tsan_acquire(this);
}

bool QSemaphore::tryAcquire(int n) {
  static const auto real = realFunction<bool (*)(QSemaphore*, int)>("_ZN10QSemaphore10tryAcquireEi");
  const bool ok = real(this, n);
  if (ok) __tsan_acquire(this);
  return ok;
}

bool QSemaphore::tryAcquire(int n, int timeout_ms) {
  static const auto real = realFunction<bool (*)(QSemaphore*, int, int)>("_ZN10QSemaphore10tryAcquireEii");
  const bool ok = real(this, n, timeout_ms);
  if (ok) __tsan_acquire(this);
  return ok;
}

// --- QMutex -----------------------------------------------------------------------------------------

// QMutex::lock()/unlock() are inline: the uncontended path is an atomic compare-and-swap on the mutex's
// only member, compiled into our (instrumented) code, so TSan sees it. Under contention they call these
// two, whose futex wait TSan cannot see. Models: a QMutex unlock happens before the next lock; the key
// is the mutex's address, the same one the inline atomics synchronise on.
void QBasicMutex::unlockInternal() noexcept {
  static const auto real = realFunction<void (*)(QBasicMutex*)>("_ZN11QBasicMutex14unlockInternalEv");
  __tsan_release(this);
  real(this);
}

void QBasicMutex::lockInternal() QT_MUTEX_LOCK_NOEXCEPT {
  static const auto real = realFunction<void (*)(QBasicMutex*)>("_ZN11QBasicMutex12lockInternalEv");
  real(this);
  __tsan_acquire(this);
}

bool QBasicMutex::lockInternal(int timeout_ms) QT_MUTEX_LOCK_NOEXCEPT {
  static const auto real = realFunction<bool (*)(QBasicMutex*, int)>("_ZN11QBasicMutex12lockInternalEi");
  const bool locked = real(this, timeout_ms);
  if (locked) __tsan_acquire(this);
  return locked;
}

// A missed edge must not go unnoticed: say so when the process ends.
namespace {
struct ReportTimeoutsAtExit {
  ~ReportTimeoutsAtExit() {
    if (const long n = g_wait_timeouts.load(std::memory_order_relaxed); n > 0)
      std::fprintf(stderr, "tsan_qt_shim: %ld waits stopped waiting for a release (a post's or a thread end's)\n", n);
    if (const long n = g_cut_windows.load(std::memory_order_relaxed); n > 0)
      std::fprintf(stderr, "tsan_qt_shim: %ld queued posts lost their after-hook\n", n);
  }
} g_report_timeouts_at_exit;
}  // namespace

// --- counters -----------------------------------------------------------------------------------------

SlamrTsanQtShimCounts slamr_tsan_qt_shim_counts() {
  const auto get = [](const std::atomic<long>& c) { return c.load(std::memory_order_relaxed); };
  return {g_registered,
          get(g_releases_posted),
          get(g_releases_emitted),
          get(g_acquires_delivered),
          get(g_hooks_connected),
          get(g_thread_ends),
          get(g_thread_joins),
          get(g_blocking_returns),
          get(g_wait_timeouts)};
}
