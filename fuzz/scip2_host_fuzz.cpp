// SCIP 2.0 host side: the sensor's byte stream into replies, then each reply into its typed value.
// Invariants: the same replies and counters whether the stream comes whole, byte by byte or in pieces
// (fragment safety), and the buffer never holds more than the documented bound.
#include <cstddef>
#include <cstdint>

#include "core/devices/protocol/scip2_host.h"
#include "fuzz/fuzz_support.h"

namespace {

using slamr::scip2::HostParser;
using slamr::scip2::Reply;

constexpr std::size_t kBufferBound =
    HostParser::kMaxReplyLines * (slamr::scip2::kMaxLineLength + 1) + slamr::scip2::kMaxLineLength;

bool sameReply(const Reply& a, const Reply& b) {
  return a.echo == b.echo && a.status == b.status && a.lines == b.lines;
}

// Every typed view must return a value or an error, never crash; a scan's values must match its request.
void interpret(const Reply& reply) {
  (void)reply.command();
  (void)reply.tag();
  (void)slamr::scip2::parseVersion(reply);
  (void)slamr::scip2::parseParameters(reply);
  (void)slamr::scip2::parseStatusInfo(reply);
  (void)slamr::scip2::parseTimestamp(reply);
  if (auto scan = slamr::scip2::parseScan(reply)) {
    SLAMR_FUZZ_CHECK(scan->timestamp_ms < (1u << 24));
    for (std::size_t i = 0; i < scan->ranges_mm.size(); ++i) (void)scan->stepOf(i);
  }
}

std::vector<Reply> feedAll(HostParser& parser, const std::vector<std::string_view>& pieces) {
  std::vector<Reply> all;
  for (const auto piece : pieces) {
    for (auto& reply : parser.feed(piece)) all.push_back(std::move(reply));
    SLAMR_FUZZ_CHECK(parser.bufferedBytes() <= kBufferBound);
  }
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = slamr::fuzz::asText(data, size);

  HostParser whole;
  const auto replies = feedAll(whole, {bytes});
  for (const auto& reply : replies) interpret(reply);

  const auto singles = slamr::fuzz::singleBytes(bytes);
  HostParser by_byte;
  const auto replies_by_byte = feedAll(by_byte, singles);
  HostParser by_piece;
  const auto replies_by_piece = feedAll(by_piece, slamr::fuzz::pieces(bytes));

  for (const auto* other : {&replies_by_byte, &replies_by_piece}) {
    SLAMR_FUZZ_CHECK(other->size() == replies.size());
    for (std::size_t i = 0; i < replies.size(); ++i) SLAMR_FUZZ_CHECK(sameReply((*other)[i], replies[i]));
  }
  SLAMR_FUZZ_CHECK(by_byte.counters() == whole.counters());
  SLAMR_FUZZ_CHECK(by_piece.counters() == whole.counters());
  SLAMR_FUZZ_CHECK(whole.counters().good == replies.size());
  return 0;
}
