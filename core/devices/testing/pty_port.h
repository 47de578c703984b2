#pragma once
// Test fake: the device end of a pseudo-terminal, reachable by the driver through a stable symlink.
// plug() makes a new pty pair with the simulator's sim::PtyPort (raw, close-on-exec) and keeps a slave
// descriptor open so the master never sees EIO; unplug() closes both so the driver's descriptor hangs up,
// as a USB device pulled out. Writes never block (output nobody reads is dropped). Fault hooks corrupt
// bytes and insert garbage.
#include <cstdint>
#include <random>

#include <QByteArray>
#include <QObject>
#include <QSocketNotifier>
#include <QString>

#include "core/sim/emulators/pty_port.h"

namespace slamr::devices::testing {

class PtyPort final : public QObject {
  Q_OBJECT

 public:
  explicit PtyPort(QString link_path, QObject* parent = nullptr);
  ~PtyPort() override;

  bool plug();
  void unplug();
  bool plugged() const { return m_pty.isOpen(); }
  QString path() const { return m_link_path; }

  // Each byte written is changed (XOR with a random non-zero value) with this chance; each frame is
  // preceded by random garbage with `garbage_probability`.
  void setFaults(double corrupt_fraction, double garbage_probability, std::uint64_t seed = 7);
  // Writes one message; returns true when it left intact (no byte corrupted).
  bool writeFrame(const QByteArray& bytes);
  std::uint64_t bytesCorrupted() const { return m_corrupted; }

 signals:
  void received(const QByteArray& bytes);

 private:
  void onReadable();

  QString m_link_path;
  sim::PtyPort m_pty;
  int m_slave = -1;
  QSocketNotifier* m_notifier = nullptr;
  double m_corrupt_fraction = 0.0;
  double m_garbage_probability = 0.0;
  std::mt19937_64 m_rng{7};
  std::uint64_t m_corrupted = 0;
};

}  // namespace slamr::devices::testing
