#include "core/devices/id12_driver.h"

namespace slamr::devices {

Id12Driver::Id12Driver(Id12Options options, QObject* parent)
    : DeviceDriver(QStringLiteral("rfid"), options.link, parent),
      m_options(std::move(options)),
      m_filter(m_options.reread_hold_s) {}

void Id12Driver::onOpened() {
  m_decoder.reset();
  // The reader has no handshake: an open port is a working link (it is silent until a tag comes).
  setState(DeviceState::Streaming);
}

void Id12Driver::onBytes(const QByteArray& bytes) {
  const auto frames = m_decoder.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  for (const auto& frame : frames) {
    if (!frame.ok) {
      emit logMessage(tr("rfid: bad checksum in frame for %1").arg(QString::fromStdString(frame.tag_id)));
      continue;
    }
    TagRead read;
    read.time_s = now_s();
    read.tag_id = frame.tag_id;
    read.reread = m_filter.isReread(read.tag_id, read.time_s);
    countMeasurement();
    emit tagRead(read);
  }
}

}  // namespace slamr::devices
