// libFuzzer target: the link, IP and UDP headers of a captured frame (pipeline/capture) and the
// ORADIS headers of a datagram's payload. The first octet picks the link type, the rest is the
// frame. Every frame is counted once, a payload lies inside its frame, and bad ORADIS framing
// ends in InputError and nothing else.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/capture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::pipeline;
  if (size < 1) return 0;
  static constexpr std::array<int, 8> kLinks = {0, 1, 101, 113, 228, 229, 276, 147};
  const int link = kLinks[data[0] % kLinks.size()];
  const std::span<const std::uint8_t> frame(data + 1, size - 1);
  CaptureCounts c;
  const auto payload = udpPayload(link, frame, c);
  const std::int64_t counted = c.udp + c.not_udp + c.fragments + c.truncated + c.other_link;
  if (counted != 1 || payload.has_value() != (c.udp == 1)) {
    std::fprintf(stderr, "a frame was not counted exactly once\n");
    std::abort();
  }
  if (payload && (payload->data() < frame.data() ||
                  payload->data() + payload->size() > frame.data() + frame.size())) {
    std::fprintf(stderr, "a payload outside its frame\n");
    std::abort();
  }
  // The frame itself as a datagram's payload, in ORADIS framing or not.
  if (asterix::isOradis(frame)) {
    try {
      (void)asterix::unwrapOradis(frame, "fuzz");
    } catch (const radreg::InputError&) {
    }
  }
  return 0;
}
