#include "core/devices/testing/pty_port.h"

#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <string_view>
#include <utility>

namespace slamr::devices::testing {

PtyPort::PtyPort(QString link_path, QObject* parent) : QObject(parent), m_link_path(std::move(link_path)) {}

PtyPort::~PtyPort() { unplug(); }

bool PtyPort::plug() {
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
  connect(m_notifier, &QSocketNotifier::activated, this, &PtyPort::onReadable);
  return true;
}

void PtyPort::unplug() {
  if (!plugged()) return;
  delete m_notifier;
  m_notifier = nullptr;
  ::unlink(m_link_path.toLocal8Bit().constData());
  ::close(m_slave);
  m_slave = -1;
  m_pty.close();
}

void PtyPort::setFaults(double corrupt_fraction, double garbage_probability, std::uint64_t seed) {
  m_corrupt_fraction = corrupt_fraction;
  m_garbage_probability = garbage_probability;
  m_rng.seed(seed);
}

bool PtyPort::writeFrame(const QByteArray& bytes) {
  if (!plugged()) return false;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> byte(1, 255);
  QByteArray out;
  if (m_garbage_probability > 0.0 && u(m_rng) < m_garbage_probability) {
    const int n = byte(m_rng) % 12 + 1;
    for (int i = 0; i < n; ++i) out.append(static_cast<char>(byte(m_rng)));
  }
  bool intact = true;
  for (char c : bytes) {
    if (m_corrupt_fraction > 0.0 && u(m_rng) < m_corrupt_fraction) {
      c = static_cast<char>(c ^ byte(m_rng));
      intact = false;
      ++m_corrupted;
    }
    out.append(c);
  }
  // Non-blocking: when the client does not read, the pty buffer fills and the rest is dropped.
  const std::size_t written = m_pty.write(std::string_view(out.constData(), static_cast<std::size_t>(out.size())));
  return intact && written == static_cast<std::size_t>(out.size());
}

void PtyPort::onReadable() {
  const std::string bytes = m_pty.readAvailable();
  if (!bytes.empty()) emit received(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())));
}

}  // namespace slamr::devices::testing
