#include "app/workstation/session_recorder.h"

#include <string>

namespace slamr {

SessionRecorder::SessionRecorder(LogSink log, std::function<void()> on_new_data, std::size_t capacity)
    : m_log(std::move(log)), m_on_new_data(std::move(on_new_data)), m_capacity(capacity) {
  m_thread = std::jthread([this](std::stop_token stop) { run(stop); });
}

SessionRecorder::~SessionRecorder() {
  m_thread.request_stop();
  m_wake.notify_all();
}

void SessionRecorder::record(const Measurement& measurement) {
  std::lock_guard lock(m_mutex);
  if (!m_writer) return;
  if (m_queued_measurements >= m_capacity) {
    // One line per thousand, so a stalled disk does not also flood the log.
    if (m_dropped++ % 1000 == 0)
      logTo(m_log, LogLevel::Error, "session: the disk is not keeping up, " + std::to_string(m_dropped) +
                                        " measurement(s) not recorded");
    return;
  }
  m_queue.emplace_back(measurement);
  ++m_queued_measurements;
  ++m_recorded;
  if (!m_new_since_save) {
    m_new_since_save = true;
    if (m_on_new_data) m_on_new_data();
  }
  m_wake.notify_one();
}

void SessionRecorder::post(Task task) {
  std::lock_guard lock(m_mutex);
  m_queue.emplace_back(std::move(task));
  m_wake.notify_one();
}

std::shared_ptr<SessionWriter> SessionRecorder::setWriter(std::shared_ptr<SessionWriter> writer) {
  std::unique_lock lock(m_mutex);
  m_idle.wait(lock, [this] { return idleLocked(); });
  m_recorded = m_dropped = 0;
  m_new_since_save = false;
  std::swap(m_writer, writer);
  return writer;
}

void SessionRecorder::drain() {
  std::unique_lock lock(m_mutex);
  m_idle.wait(lock, [this] { return idleLocked(); });
}

void SessionRecorder::markSaved() {
  std::lock_guard lock(m_mutex);
  m_new_since_save = false;
}

bool SessionRecorder::hasNewSinceSave() const {
  std::lock_guard lock(m_mutex);
  return m_new_since_save;
}

std::uint64_t SessionRecorder::recorded() const {
  std::lock_guard lock(m_mutex);
  return m_recorded;
}

std::uint64_t SessionRecorder::dropped() const {
  std::lock_guard lock(m_mutex);
  return m_dropped;
}

void SessionRecorder::run(std::stop_token stop) {
  std::unique_lock lock(m_mutex);
  for (;;) {
    m_wake.wait(lock, stop, [this] { return !m_queue.empty(); });
    if (m_queue.empty()) return;  // stopping, nothing left to write
    std::deque<Item> batch;
    batch.swap(m_queue);
    m_queued_measurements = 0;
    std::shared_ptr<SessionWriter> writer = m_writer;
    m_writing = true;
    lock.unlock();
    writeBatch(batch, writer);
    lock.lock();
    m_writing = false;
    m_idle.notify_all();
  }
}

void SessionRecorder::writeBatch(std::deque<Item>& batch, const std::shared_ptr<SessionWriter>& writer) {
  for (Item& item : batch) {
    if (Task* task = std::get_if<Task>(&item)) {
      if (*task) (*task)();
      continue;
    }
    if (!writer) continue;
    if (auto appended = writer->append(std::get<Measurement>(item)); !appended) {
      // The first failure of a run of them (a full disk would otherwise flood the log).
      if (m_failures++ == 0) logTo(m_log, LogLevel::Error, "session: " + appended.error().message);
    } else {
      m_failures = 0;
    }
  }
}

}  // namespace slamr
