#pragma once
// Test fake: the device end of a serial cable, reachable by the driver through a stable symlink. It is not a
// second pseudo-terminal class: the pair is the simulator's sim::PtyPort (posix_openpt with O_CLOEXEC,
// ptsname_r, raw on both ends), and the faults are the simulator's sim::FaultInjector. What it adds is what a
// driver test needs of a USB device: plug() makes a new pair behind the symlink and keeps a slave descriptor
// open so the master never sees EIO; unplug() closes both so the driver's descriptor hangs up, as a device
// pulled out; what the driver writes arrives as a Qt signal. Writes never block (output nobody reads is dropped).
#include <cstdint>

#include <QByteArray>
#include <QObject>
#include <QSocketNotifier>
#include <QString>

#include "core/sim/emulators/fault_injector.h"
#include "core/sim/emulators/pty_port.h"

namespace slamr::devices::testing {

class FakeDevicePort final : public QObject {
  Q_OBJECT

 public:
  explicit FakeDevicePort(QString link_path, QObject* parent = nullptr);
  ~FakeDevicePort() override;

  bool plug();
  void unplug();
  bool plugged() const { return m_pty.isOpen(); }
  QString path() const { return m_link_path; }

  // Each byte written is changed (XOR with a random non-zero value) with this chance; each frame is
  // preceded by 1 to 12 random bytes with `garbage_probability`.
  void setFaults(double corrupt_fraction, double garbage_probability, std::uint64_t seed = 7);
  // Writes one message; returns true when it left intact (no byte of it changed, garbage before it or not).
  bool writeFrame(const QByteArray& bytes);

 signals:
  void received(const QByteArray& bytes);

 private:
  void onReadable();

  QString m_link_path;
  sim::PtyPort m_pty;
  int m_slave = -1;
  QSocketNotifier* m_notifier = nullptr;
  sim::FaultInjector m_faults{sim::FaultOptions{}, 7};
};

}  // namespace slamr::devices::testing
