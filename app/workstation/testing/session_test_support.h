#pragma once
// Shared by the session tests and their recording helper: the measurement stream a session records, and
// the Workstation the window uses (worker thread, tag table, landmark merges), without the window.
#include <QSettings>
#include <QString>

#include <memory>
#include <vector>

#include "app/workstation/session_controller.h"
#include "app/workstation/workstation_app.h"
#include "core/runtime/slam_worker_host.h"
#include "core/types/measurements.h"
#include "widgets/tag_table_model.h"

namespace slamr::testing {

// A robot creeping through tests/support/synthetic_room.h: odometry, a scan, and every fifth step a tag read
// (tags "TAG0" … "TAG3"). Element i is the same on every call.
Measurement roomMeasurement(int i);
std::vector<Measurement> roomStream(int count);

struct SessionRig {
  // `save_copy`: how Save copies the live file (SessionControllerOptions::save_copy; empty: the real one).
  SessionRig(const QString& autosave_dir, SessionPrompts prompts, const SlamOptions& options = {},
             std::function<Result<void>(SessionWriter&, const std::string&)> save_copy = {});
  ~SessionRig();
  // Into the session (as the devices' tap does) and into the worker.
  void feed(const Measurement& measurement);

  QSettings settings;                // beside the autosave folder; written only if a test exports
  std::unique_ptr<Workstation> app;  // its worker is started, its session is not (the tests start it)
  // Borrowed from app.
  SlamWorkerHost* host = nullptr;
  TagTableModel* tags = nullptr;
  SessionController* sessions = nullptr;
  std::function<void(const Measurement&)> tap;
};

}  // namespace slamr::testing
