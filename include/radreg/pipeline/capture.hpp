// Network captures (pcap and pcapng, as ATC recordings often come): the UDP payloads of a
// capture in capture order, each with the capture's timestamp. ASTERIX over UDP carries one or
// more data blocks per datagram, so the payloads concatenated are a raw ASTERIX recording.
// Files are read by libpcap; the link, IP and UDP headers by udpPayload(), which reads only
// inside the frame and counts what it cannot use.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace radreg::pipeline {

/// Whether `head` (the first octets of a file) opens a pcap file (either byte order,
/// microsecond or nanosecond) or a pcapng section header block.
bool isCapture(std::span<const std::uint8_t> head);

/// What became of every packet of a capture.
struct CaptureCounts {
  std::int64_t packets = 0;
  std::int64_t udp = 0;             ///< UDP datagrams whose payload was taken
  std::int64_t not_udp = 0;         ///< other protocols (TCP, ICMP, ARP, ...)
  std::int64_t fragments = 0;       ///< IPv4 fragments (not reassembled)
  std::int64_t truncated = 0;       ///< captured shorter than its headers say (snap length)
  std::int64_t other_link = 0;      ///< a link type this reader does not know
  std::int64_t payload_octets = 0;  ///< octets of the payloads taken
};

/// The link types udpPayload() reads (libpcap's LINKTYPE_ values).
enum class LinkType : int {
  kNull = 0,        ///< BSD loopback: a 4-octet address family
  kEthernet = 1,    ///< Ethernet II, with 802.1Q / 802.1ad tags
  kRaw = 101,       ///< a raw IPv4 or IPv6 packet
  kLinuxSll = 113,  ///< Linux cooked capture v1
  kIpv4 = 228,
  kIpv6 = 229,
  kLinuxSll2 = 276,  ///< Linux cooked capture v2
};

/// The UDP payload of one captured frame of link type `link`, or none (counted in `counts`:
/// not UDP, a fragment, truncated or an unknown link type).
std::optional<std::span<const std::uint8_t>> udpPayload(int link,
                                                        std::span<const std::uint8_t> frame,
                                                        CaptureCounts& counts);

struct Datagram {
  double time_s = 0.0;  ///< the capture's timestamp, s since 1970 (UTC)
  std::vector<std::uint8_t> payload;
};

/// Every UDP payload of the capture file at `path`, in capture order, with its timestamp.
/// Throws InputError naming the file for one libpcap cannot read (and the packet where a
/// capture is cut short), or one past `max_octets` of payload.
std::vector<Datagram> readCapture(const std::string& path, CaptureCounts& counts,
                                  std::size_t max_octets);

}  // namespace radreg::pipeline
