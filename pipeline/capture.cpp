#include "radreg/pipeline/capture.hpp"

#include <pcap/pcap.h>

#include <memory>

#include "radreg/engine/error.hpp"

namespace radreg::pipeline {
namespace {

constexpr std::uint16_t kIpv4 = 0x0800, kIpv6 = 0x86DD, kVlan = 0x8100, kQinQ = 0x88A8;
constexpr std::uint8_t kUdp = 17;

std::uint16_t be16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] << 8 | b[at + 1]);
}

// The UDP payload of an IP packet (IPv4 or IPv6, told by its version nibble).
std::optional<std::span<const std::uint8_t>> ipPayload(std::span<const std::uint8_t> ip,
                                                       CaptureCounts& c) {
  if (ip.empty()) {
    ++c.truncated;
    return std::nullopt;
  }
  std::size_t header = 0;
  std::size_t total = ip.size();
  const int version = ip[0] >> 4;
  if (version == 4) {
    if (ip.size() < 20) {
      ++c.truncated;
      return std::nullopt;
    }
    header = static_cast<std::size_t>(ip[0] & 0x0F) * 4;
    total = be16(ip, 2);
    const std::uint16_t frag = be16(ip, 6);
    if (header < 20 || total < header) {
      ++c.not_udp;  // not a valid IPv4 header
      return std::nullopt;
    }
    if ((frag & 0x3FFF) != 0) {  // more fragments, or an offset: part of a datagram
      ++c.fragments;
      return std::nullopt;
    }
    if (ip[9] != kUdp) {
      ++c.not_udp;
      return std::nullopt;
    }
  } else if (version == 6) {
    if (ip.size() < 40) {
      ++c.truncated;
      return std::nullopt;
    }
    header = 40;
    total = 40 + std::size_t{be16(ip, 4)};
    if (ip[6] != kUdp) {  // extension headers are not followed
      ++c.not_udp;
      return std::nullopt;
    }
  } else {
    ++c.not_udp;
    return std::nullopt;
  }
  if (total > ip.size() || header + 8 > total) {
    ++c.truncated;
    return std::nullopt;
  }
  const std::span<const std::uint8_t> udp = ip.subspan(header, total - header);
  const std::size_t length = be16(udp, 4);
  if (length < 8 || length > udp.size()) {
    ++c.truncated;
    return std::nullopt;
  }
  ++c.udp;
  c.payload_octets += static_cast<std::int64_t>(length - 8);
  return udp.subspan(8, length - 8);
}

// An EtherType-framed payload after `at` octets of `frame`, through VLAN tags.
std::optional<std::span<const std::uint8_t>> etherPayload(std::span<const std::uint8_t> frame,
                                                          std::size_t at, std::uint16_t type,
                                                          CaptureCounts& c) {
  while (type == kVlan || type == kQinQ) {
    if (frame.size() < at + 4) {
      ++c.truncated;
      return std::nullopt;
    }
    type = be16(frame, at + 2);
    at += 4;
  }
  if (type != kIpv4 && type != kIpv6) {
    ++c.not_udp;
    return std::nullopt;
  }
  return ipPayload(frame.subspan(at), c);
}

}  // namespace

bool isCapture(std::span<const std::uint8_t> h) {
  if (h.size() < 4) return false;
  const std::uint32_t m =
      std::uint32_t{h[0]} << 24 | std::uint32_t{h[1]} << 16 | std::uint32_t{h[2]} << 8 | h[3];
  return m == 0xA1B2C3D4u || m == 0xD4C3B2A1u || m == 0xA1B23C4Du || m == 0x4D3CB2A1u ||
         m == 0x0A0D0D0Au;
}

std::optional<std::span<const std::uint8_t>> udpPayload(int link, std::span<const std::uint8_t> f,
                                                        CaptureCounts& c) {
  switch (static_cast<LinkType>(link)) {
    case LinkType::kEthernet:
      if (f.size() < 14) break;
      return etherPayload(f, 14, be16(f, 12), c);
    case LinkType::kLinuxSll:
      if (f.size() < 16) break;
      return etherPayload(f, 16, be16(f, 14), c);
    case LinkType::kLinuxSll2:
      if (f.size() < 20) break;
      return etherPayload(f, 20, be16(f, 0), c);
    case LinkType::kNull:
      if (f.size() < 4) break;
      return ipPayload(f.subspan(4), c);  // the family says IPv4 or IPv6; so does the version
    case LinkType::kRaw:
    case LinkType::kIpv4:
    case LinkType::kIpv6:
      return ipPayload(f, c);
    default:
      ++c.other_link;
      return std::nullopt;
  }
  ++c.truncated;
  return std::nullopt;
}

std::vector<Datagram> readCapture(const std::string& path, CaptureCounts& counts,
                                  std::size_t max_octets) {
  char err[PCAP_ERRBUF_SIZE] = {};
  std::unique_ptr<pcap_t, void (*)(pcap_t*)> p(
      pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO, err),
      pcap_close);
  if (!p)
    throw InputError("(file)", path + ": not a capture libpcap reads: " + err,
                     InputError::Verbatim{});
  std::vector<Datagram> out;
  std::size_t octets = 0;
  for (;;) {
    pcap_pkthdr* h = nullptr;
    const std::uint8_t* data = nullptr;
    const int rc = pcap_next_ex(p.get(), &h, &data);
    if (rc == PCAP_ERROR_BREAK) break;  // the end of the file
    if (rc != 1)
      throw InputError("(file)",
                       path + ": packet " + std::to_string(counts.packets + 1) +
                           " cannot be read: " + pcap_geterr(p.get()),
                       InputError::Verbatim{});
    ++counts.packets;
    // A link type per interface in pcapng: libpcap gives the current one.
    const int link = pcap_datalink(p.get());
    const auto payload = udpPayload(link, std::span<const std::uint8_t>(data, h->caplen), counts);
    if (!payload) continue;
    octets += payload->size();
    if (octets > max_octets)
      throw InputError("(file)",
                       path + ": more than " + std::to_string(max_octets) +
                           " octets of UDP payload (the limit of one run)",
                       InputError::Verbatim{});
    out.push_back({static_cast<double>(h->ts.tv_sec) + 1e-9 * static_cast<double>(h->ts.tv_usec),
                   std::vector<std::uint8_t>(payload->begin(), payload->end())});
  }
  return out;
}

}  // namespace radreg::pipeline
