#include "core/slam/loop_search_worker.h"

#include <utility>

namespace slamr {

LoopSearchWorker::~LoopSearchWorker() {
  {
    const std::lock_guard lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  if (m_thread.joinable()) m_thread.join();
}

void LoopSearchWorker::start(LoopSearchInput input, const LoopClosureOptions& options) {
  {
    const std::lock_guard lock(m_mutex);
    m_input = std::move(input);
    m_options = options;
    m_result.reset();
  }
  m_started = true;
  if (!m_thread.joinable()) m_thread = std::thread([this] { run(); });
  m_wake.notify_all();
}

LoopClosureResult LoopSearchWorker::collect() {
  std::unique_lock lock(m_mutex);
  m_wake.wait(lock, [this] { return m_result.has_value(); });
  m_started = false;
  LoopClosureResult result = std::move(*m_result);
  m_result.reset();
  return result;
}

void LoopSearchWorker::run() {
  std::unique_lock lock(m_mutex);
  for (;;) {
    m_wake.wait(lock, [this] { return m_stop || m_input.has_value(); });
    if (m_stop) return;
    const LoopSearchInput input = std::move(*m_input);
    m_input.reset();
    const LoopClosureOptions options = m_options;
    lock.unlock();
    LoopClosureResult result = solveLoopSearch(input, options, &m_scratch);
    lock.lock();
    m_result = std::move(result);
    m_wake.notify_all();
  }
}

}  // namespace slamr
