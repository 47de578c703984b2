// ID-12 RFID reader frames. Invariants: fragment safety, the buffer stays within one frame, every frame
// carries 10 upper-case hex characters, its ok flag agrees with the checksum, and the counters add up.
#include <cstddef>
#include <cstdint>

#include "core/devices/protocol/id12.h"
#include "fuzz/fuzz_support.h"

namespace {

using slamr::id12::Decoder;
using slamr::id12::TagFrame;

bool isUpperHex(char c) { return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'F'); }

std::vector<TagFrame> feedAll(Decoder& decoder, const std::vector<std::string_view>& pieces) {
  std::vector<TagFrame> all;
  for (const auto piece : pieces) {
    for (auto& frame : decoder.feed(piece)) all.push_back(std::move(frame));
    SLAMR_FUZZ_CHECK(decoder.bufferedBytes() <= 14);
  }
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = slamr::fuzz::asText(data, size);

  Decoder whole;
  const auto frames = feedAll(whole, {bytes});
  std::uint64_t good = 0;
  std::uint64_t bad = 0;
  for (const auto& frame : frames) {
    SLAMR_FUZZ_CHECK(frame.tag_id.size() == slamr::id12::kTagChars);
    for (const char c : frame.tag_id) SLAMR_FUZZ_CHECK(isUpperHex(c));
    SLAMR_FUZZ_CHECK(slamr::id12::checksum(frame.tag_id).has_value());
    // A frame re-encoded from its ID decodes to itself with a good checksum.
    const auto encoded = slamr::id12::encodeFrame(frame.tag_id);
    SLAMR_FUZZ_CHECK(encoded.has_value() && encoded->size() == slamr::id12::kFrameBytes);
    Decoder again;
    const auto back = again.feed(*encoded);
    SLAMR_FUZZ_CHECK(back.size() == 1 && back[0].ok && back[0].tag_id == frame.tag_id);
    ++(frame.ok ? good : bad);
  }
  SLAMR_FUZZ_CHECK(whole.counters().good == good);
  SLAMR_FUZZ_CHECK(whole.counters().bad_checksum == bad);

  const auto singles = slamr::fuzz::singleBytes(bytes);
  Decoder by_byte;
  const auto frames_by_byte = feedAll(by_byte, singles);
  Decoder by_piece;
  const auto frames_by_piece = feedAll(by_piece, slamr::fuzz::pieces(bytes));
  for (const auto* other : {&frames_by_byte, &frames_by_piece}) {
    SLAMR_FUZZ_CHECK(other->size() == frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
      SLAMR_FUZZ_CHECK((*other)[i].tag_id == frames[i].tag_id && (*other)[i].ok == frames[i].ok);
  }
  SLAMR_FUZZ_CHECK(by_byte.counters() == whole.counters());
  SLAMR_FUZZ_CHECK(by_piece.counters() == whole.counters());
  return 0;
}
