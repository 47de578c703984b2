#include "core/devices/testing/fake_device_port.h"

#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <string_view>
#include <utility>

namespace slamr::devices::testing {

FakeDevicePort::FakeDevicePort(QString link_path, QObject* parent)
    : QObject(parent), m_link_path(std::move(link_path)) {}

FakeDevicePort::~FakeDevicePort() { unplug(); }

bool FakeDevicePort::plug() {
  if (plugged()) return true;
  auto pty = sim::PtyPort::open();  // raw on both ends, close-on-exec, ptsname_r
  if (!pty) return false;
  const int slave = ::open(pty->slavePath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave < 0) return false;
  const QByteArray link = m_link_path.toLocal8Bit();
  ::unlink(link.constData());
  if (::symlink(pty->slavePath().c_str(), link.constData()) != 0) {
    ::close(slave);
    return false;
  }
  m_pty = std::move(*pty);
  m_slave = slave;
  m_notifier = new QSocketNotifier(m_pty.masterFd(), QSocketNotifier::Read, this);
  connect(m_notifier, &QSocketNotifier::activated, this, &FakeDevicePort::onReadable);
  return true;
}

void FakeDevicePort::unplug() {
  if (!plugged()) return;
  delete m_notifier;
  m_notifier = nullptr;
  ::unlink(m_link_path.toLocal8Bit().constData());
  ::close(m_slave);
  m_slave = -1;
  m_pty.close();
}

void FakeDevicePort::setFaults(double corrupt_fraction, double garbage_probability, std::uint64_t seed) {
  sim::FaultOptions options;
  options.corrupt_fraction = corrupt_fraction;
  options.garbage_probability = garbage_probability;
  options.garbage_burst_max_bytes = 12;
  m_faults = sim::FaultInjector(options, seed);
}

bool FakeDevicePort::writeFrame(const QByteArray& bytes) {
  if (!plugged()) return false;
  const std::string out = m_faults.apply(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  // Non-blocking: when the client does not read, the pty buffer fills and the rest is dropped.
  return m_faults.lastFate() != sim::FrameFate::Corrupted && m_pty.write(out) == out.size();
}

void FakeDevicePort::onReadable() {
  const std::string bytes = m_pty.readAvailable();
  if (!bytes.empty()) emit received(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())));
}

}  // namespace slamr::devices::testing
