#include "widgets/link_indicator.h"

namespace slamr {

LinkIndicator linkIndicator(const DeviceStatus& status) {
  switch (status.state) {
    case DeviceState::Disconnected: return LinkIndicator::Off;
    // Reopening after a loss is still "lost" to the operator until data flows again.
    case DeviceState::Connecting: return status.lost ? LinkIndicator::Lost : LinkIndicator::Connecting;
    case DeviceState::Error: return status.lost || status.was_up ? LinkIndicator::Lost : LinkIndicator::Failed;
    case DeviceState::Connected: return status.receiving ? LinkIndicator::Streaming : LinkIndicator::Connected;
  }
  return LinkIndicator::Failed;
}

}  // namespace slamr
