#pragma once
// The one-glance state of a device link, from a DeviceStatus: what the panel's coloured dot and its
// word say (never the colour alone).
#include "widgets/device_status.h"

namespace slamr {

enum class LinkIndicator {
  Off,         // not connected (by the operator's choice)
  Connecting,  // opening the port or in the handshake, first time
  Failed,      // never came up (cannot open the port, no answer); retrying
  Connected,   // up, but no measurement in the last second (an RFID reader with no tag in range)
  Streaming,   // measurements flowing
  Lost,        // was up, the link went away; reconnecting
};

LinkIndicator linkIndicator(const DeviceStatus& status);

}  // namespace slamr
