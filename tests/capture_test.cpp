// Network captures (pipeline/capture): the UDP payload of a frame through each link type, VLAN
// tags, IPv4 and IPv6, with every frame that is not one counted by its reason; pcap and pcapng
// files written here octet by octet (not by libpcap), read back with their timestamps; and the
// ORADIS headers some recorders put in each datagram.
#include "radreg/pipeline/capture.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"

namespace radreg::pipeline {
namespace {

using Bytes = std::vector<std::uint8_t>;

void be16(Bytes& b, unsigned v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v));
}
void le16(Bytes& b, unsigned v) {
  b.push_back(static_cast<std::uint8_t>(v));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void le32(Bytes& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

const Bytes kPayload = {0x30, 0x00, 0x06, 0x80, 0x19, 0xC9};  // a CAT048 block

Bytes udp(const Bytes& payload) {
  Bytes u;
  be16(u, 40000);
  be16(u, 8600);
  be16(u, static_cast<unsigned>(8 + payload.size()));
  be16(u, 0);
  u.insert(u.end(), payload.begin(), payload.end());
  return u;
}

Bytes ipv4(const Bytes& body, std::uint8_t protocol = 17, unsigned fragment = 0x4000) {
  Bytes ip = {0x45, 0x00};
  be16(ip, static_cast<unsigned>(20 + body.size()));
  be16(ip, 1);
  be16(ip, fragment);
  ip.push_back(64);
  ip.push_back(protocol);
  be16(ip, 0);
  for (int k = 0; k < 8; ++k) ip.push_back(static_cast<std::uint8_t>(k == 4 ? 239 : 10));
  ip.insert(ip.end(), body.begin(), body.end());
  return ip;
}

Bytes ipv6(const Bytes& body) {
  Bytes ip = {0x60, 0, 0, 0};
  be16(ip, static_cast<unsigned>(body.size()));
  ip.push_back(17);
  ip.push_back(64);
  ip.insert(ip.end(), 32, 0);
  ip.insert(ip.end(), body.begin(), body.end());
  return ip;
}

Bytes ethernet(const Bytes& ip, bool vlan = false, unsigned type = 0x0800) {
  Bytes f(12, 0xAA);
  if (vlan) {
    be16(f, 0x8100);
    be16(f, 5);
  }
  be16(f, type);
  f.insert(f.end(), ip.begin(), ip.end());
  return f;
}

TEST(Capture, TheUdpPayloadOfEveryLinkTypeAndWhatIsNotOneIsCounted) {
  CaptureCounts c;
  auto payloadOf = [&](int link, const Bytes& frame) {
    const auto p = udpPayload(link, frame, c);
    return p ? Bytes(p->begin(), p->end()) : Bytes{};
  };
  EXPECT_EQ(payloadOf(1, ethernet(ipv4(udp(kPayload)))), kPayload);
  EXPECT_EQ(payloadOf(1, ethernet(ipv4(udp(kPayload)), true)), kPayload);
  EXPECT_EQ(payloadOf(1, ethernet(ipv6(udp(kPayload)), false, 0x86DD)), kPayload);
  Bytes sll(14, 0);
  be16(sll, 0x0800);
  const Bytes v4 = ipv4(udp(kPayload));
  sll.insert(sll.end(), v4.begin(), v4.end());
  EXPECT_EQ(payloadOf(113, sll), kPayload);
  Bytes sll2;
  be16(sll2, 0x0800);
  sll2.insert(sll2.end(), 18, 0);
  sll2.insert(sll2.end(), v4.begin(), v4.end());
  EXPECT_EQ(payloadOf(276, sll2), kPayload);
  EXPECT_EQ(payloadOf(101, ipv6(udp(kPayload))), kPayload);
  Bytes loop = {2, 0, 0, 0};
  loop.insert(loop.end(), v4.begin(), v4.end());
  EXPECT_EQ(payloadOf(0, loop), kPayload);
  EXPECT_EQ(c.udp, 7);
  EXPECT_EQ(c.payload_octets, 7 * 6);
  // Not a payload, each for its reason.
  EXPECT_TRUE(payloadOf(1, ethernet(ipv4(udp(kPayload), 6))).empty());              // TCP
  EXPECT_TRUE(payloadOf(1, ethernet(ipv4(udp(kPayload)), false, 0x0806)).empty());  // ARP
  EXPECT_EQ(c.not_udp, 2);
  EXPECT_TRUE(payloadOf(1, ethernet(ipv4(udp(kPayload), 17, 0x2000))).empty());  // more fragments
  EXPECT_EQ(c.fragments, 1);
  Bytes cut = ethernet(ipv4(udp(kPayload)));
  cut.resize(cut.size() - 3);  // captured shorter than the IP length says
  EXPECT_TRUE(payloadOf(1, cut).empty());
  EXPECT_TRUE(payloadOf(1, Bytes(10, 0)).empty());
  EXPECT_EQ(c.truncated, 2);
  EXPECT_TRUE(payloadOf(147, v4).empty());
  EXPECT_EQ(c.other_link, 1);
}

std::string writeFile(const std::string& name, const Bytes& b) {
  const auto path = std::filesystem::temp_directory_path() / ("radreg_capture_" + name);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return path.string();
}

TEST(Capture, PcapAndPcapngFilesGiveTheirPayloadsInOrderWithTheirTimes) {
  const Bytes f1 = ethernet(ipv4(udp(kPayload)));
  const Bytes other = {0x22, 0x00, 0x05, 0x40, 0x01};
  const Bytes f2 = ethernet(ipv4(udp(other)));
  const Bytes tcp = ethernet(ipv4(udp(kPayload), 6));
  // pcap: the global header (microseconds, little-endian), then per packet its time, captured
  // and original lengths.
  Bytes pcap;
  le32(pcap, 0xA1B2C3D4u);
  le16(pcap, 2);
  le16(pcap, 4);
  le32(pcap, 0);
  le32(pcap, 0);
  le32(pcap, 65535);
  le32(pcap, 1);  // Ethernet
  std::uint32_t sec = 1766570400;
  for (const Bytes* f : {&f1, &tcp, &f2}) {
    le32(pcap, sec++);
    le32(pcap, 250000);
    le32(pcap, static_cast<std::uint32_t>(f->size()));
    le32(pcap, static_cast<std::uint32_t>(f->size()));
    pcap.insert(pcap.end(), f->begin(), f->end());
  }
  // pcapng: a section header, an interface description (Ethernet) and enhanced packet blocks
  // (timestamps in microseconds, the default resolution).
  Bytes ng;
  auto block = [&](std::uint32_t type, const Bytes& body) {
    const std::uint32_t len = static_cast<std::uint32_t>(12 + body.size());
    le32(ng, type);
    le32(ng, len);
    ng.insert(ng.end(), body.begin(), body.end());
    le32(ng, len);
  };
  Bytes shb;
  le32(shb, 0x1A2B3C4Du);
  le16(shb, 1);
  le16(shb, 0);
  for (int i = 0; i < 8; ++i) shb.push_back(0xFF);  // section length unknown
  block(0x0A0D0D0Au, shb);
  Bytes idb;
  le16(idb, 1);
  le16(idb, 0);
  le32(idb, 65535);
  block(1, idb);
  std::uint64_t us = 1766570400ull * 1000000ull + 250000ull;
  for (const Bytes* f : {&f1, &tcp, &f2}) {
    Bytes epb;
    le32(epb, 0);
    le32(epb, static_cast<std::uint32_t>(us >> 32));
    le32(epb, static_cast<std::uint32_t>(us));
    le32(epb, static_cast<std::uint32_t>(f->size()));
    le32(epb, static_cast<std::uint32_t>(f->size()));
    epb.insert(epb.end(), f->begin(), f->end());
    while (epb.size() % 4) epb.push_back(0);
    block(6, epb);
    us += 1000000;
  }
  for (const auto& [name, bytes] : {std::pair{"a.pcap", pcap}, std::pair{"a.pcapng", ng}}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(isCapture(bytes));
    CaptureCounts c;
    const std::vector<Datagram> d = readCapture(writeFile(name, bytes), c, 1 << 20);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].payload, kPayload);
    EXPECT_EQ(d[1].payload, other);
    EXPECT_DOUBLE_EQ(d[0].time_s, 1766570400.25);
    EXPECT_DOUBLE_EQ(d[1].time_s, 1766570402.25);
    EXPECT_EQ(c.packets, 3);
    EXPECT_EQ(c.not_udp, 1);
    EXPECT_THROW((void)readCapture(writeFile(name, bytes), c, 8), InputError);  // past the limit
  }
  EXPECT_FALSE(isCapture(kPayload));
  Bytes cut = pcap;
  cut.resize(cut.size() - 5);
  CaptureCounts c;
  EXPECT_THROW((void)readCapture(writeFile("cut.pcap", cut), c, 1 << 20), InputError);
  EXPECT_THROW((void)readCapture(writeFile("none.pcap", kPayload), c, 1 << 20), InputError);
}

TEST(Capture, OradisHeadersInADatagramAreTakenOff) {
  Bytes d;
  for (int k = 0; k < 2; ++k) {
    be16(d, static_cast<unsigned>(6 + kPayload.size()));
    for (int i = 0; i < 4; ++i) d.push_back(static_cast<std::uint8_t>(k));
    d.insert(d.end(), kPayload.begin(), kPayload.end());
  }
  ASSERT_TRUE(asterix::isOradis(d));
  Bytes two = kPayload;
  two.insert(two.end(), kPayload.begin(), kPayload.end());
  EXPECT_EQ(asterix::unwrapOradis(d, "d"), two);
  EXPECT_FALSE(asterix::isOradis(kPayload));  // an ASTERIX block starts with its category
  d.resize(d.size() - 1);
  EXPECT_THROW((void)asterix::unwrapOradis(d, "d"), InputError);
}

}  // namespace
}  // namespace radreg::pipeline
