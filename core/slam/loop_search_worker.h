#pragma once
// One loop-closure search at a time on a thread of its own, beside the front end (as Cartographer runs its
// constraint searches off the trajectory builder's thread). The search reads only the copy it was handed
// (LoopSearchInput), and its result is collected when the caller decides, not when it is ready, so no result
// depends on thread timing: the back end collects it at a fixed later keyframe and waits there if need be.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "core/slam/loop_closure.h"
#include "core/slam/loop_search_scratch.h"

namespace slamr {

class LoopSearchWorker {
 public:
  LoopSearchWorker() = default;
  ~LoopSearchWorker();
  LoopSearchWorker(const LoopSearchWorker&) = delete;
  LoopSearchWorker& operator=(const LoopSearchWorker&) = delete;

  // Starts a search; the previous one must have been collected. The thread starts with the first search.
  void start(LoopSearchInput input, const LoopClosureOptions& options);
  bool busy() const { return m_started; }
  // Waits for the started search and returns its result.
  LoopClosureResult collect();

 private:
  void run();

  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::optional<LoopSearchInput> m_input;  // handed to the thread
  LoopClosureOptions m_options;
  std::optional<LoopClosureResult> m_result;  // handed back
  bool m_stop = false;
  bool m_started = false;     // caller side: a search was started and not yet collected
  LoopSearchScratch m_scratch;  // used by the thread only
  std::thread m_thread;       // last: it starts after every member it reads exists
};

}  // namespace slamr
