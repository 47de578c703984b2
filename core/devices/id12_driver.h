#pragma once
// ID Innovations ID-12 / ID-20LA (125 kHz) over a serial port: the reader only talks. Each frame with a
// good checksum becomes a TagRead stamped on arrival; a tag read again while still in the field is
// reported as a re-read (RereadFilter), never as a new sighting.
#include "core/devices/device_driver.h"
#include "core/devices/protocol/id12.h"
#include "core/devices/protocol/id12_reread_filter.h"
#include "core/types/measurements.h"

namespace slamr::devices {

struct Id12Options {
  LinkOptions link = {QString(), 9600, 0.5, 0.0};  // silence is normal: no tag in the field
  double reread_hold_s = 1.0;  // device seconds: the same tag within this is a re-read
};

class Id12Driver final : public DeviceDriver {
  Q_OBJECT

 public:
  explicit Id12Driver(Id12Options options, QObject* parent = nullptr);

 signals:
  void tagRead(const slamr::TagRead& read);

 protected:
  void onOpened() override;
  void onBytes(const QByteArray& bytes) override;
  void onClosed() override { m_decoder.reset(); }
  void onSilence() override {}
  protocol::CodecCounters codecCounters() const override { return m_decoder.counters(); }

 private:
  Id12Options m_options;
  id12::Decoder m_decoder;
  id12::RereadFilter m_filter;
};

}  // namespace slamr::devices
