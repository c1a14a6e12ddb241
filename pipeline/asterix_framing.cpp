// ASTERIX framings: the "final" envelopes of recorders and replay tools around data blocks,
// detected, unwrapped and written (docs/asterix.md).
#include <cstddef>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"

namespace radreg::pipeline::asterix {

const char* toString(Framing f) {
  return f == Framing::kFinal ? "final" : f == Framing::kGps ? "gps" : "raw";
}

namespace {

constexpr std::size_t kFinalHeader = 8, kFinalFooter = 4;
constexpr std::uint8_t kFinalPad = 0xA5;

std::size_t finalLength(std::span<const std::uint8_t> b, std::size_t pos) {
  return (static_cast<std::size_t>(b[pos]) << 8) | b[pos + 1];
}

bool finalFooterAt(std::span<const std::uint8_t> b, std::size_t end) {
  for (std::size_t i = end - kFinalFooter; i < end; ++i)
    if (b[i] != kFinalPad) return false;
  return true;
}

}  // namespace

namespace {

// A data block's length at `pos`, if a plausible one fits in `b` (a category, at least one
// octet of records).
std::size_t blockAt(std::span<const std::uint8_t> b, std::size_t pos) {
  if (b.size() < pos + 3) return 0;
  const std::size_t len = std::size_t{b[pos + 1]} << 8 | b[pos + 2];
  return b[pos] != 0 && len >= 4 && len <= b.size() - pos ? len : 0;
}

// Whether a chain of data blocks, each followed by 10 octets, runs from octet 2200 to the end
// (or for 8 blocks).
bool gpsChain(std::span<const std::uint8_t> b) {
  std::size_t pos = kGpsHeader;
  for (int n = 0; n < 8 && pos < b.size(); ++n) {
    const std::size_t len = blockAt(b, pos);
    if (len == 0 || b.size() - pos < len + kGpsPost) return false;
    pos += len + kGpsPost;
  }
  return pos > kGpsHeader;
}

}  // namespace

Framing detectFraming(std::span<const std::uint8_t> bytes) {
  if (bytes.size() >= kFinalHeader + kFinalFooter) {
    const std::size_t len = finalLength(bytes, 0);
    if (len >= kFinalHeader + kFinalFooter && len <= bytes.size() && finalFooterAt(bytes, len))
      return Framing::kFinal;
  }
  if (blockAt(bytes, 0) == 0 && gpsChain(bytes)) return Framing::kGps;
  return Framing::kRaw;
}

std::vector<std::uint8_t> unwrapGps(std::span<const std::uint8_t> b, const std::string& source) {
  std::vector<std::uint8_t> out;
  if (b.empty()) return out;  // no data, as a stream that ends before its header
  if (b.size() < kGpsHeader) {
    std::ostringstream os;
    os << source << ": a GPS recording has a header of " << kGpsHeader << " octets, the file has "
       << b.size();
    throw InputError("asterix", os.str(), InputError::Verbatim{});
  }
  for (std::size_t pos = kGpsHeader; pos < b.size();) {
    const std::size_t len = b.size() - pos >= 3 ? (std::size_t{b[pos + 1]} << 8 | b[pos + 2]) : 0;
    if (len < 4 || b.size() - pos < len + kGpsPost) {
      std::ostringstream os;
      os << source << ": byte " << pos << ": a data block of length " << len
         << " and its 10 GPS octets do not fit the " << b.size() - pos << " octets left";
      throw InputError("asterix", os.str(), InputError::Verbatim{});
    }
    out.insert(out.end(), b.begin() + static_cast<std::ptrdiff_t>(pos),
               b.begin() + static_cast<std::ptrdiff_t>(pos + len));
    pos += len + kGpsPost;
  }
  return out;
}

bool isOradis(std::span<const std::uint8_t> b) {
  if (b.size() < 9 || b[0] != 0) return false;
  const std::size_t count = std::size_t{b[0]} << 8 | b[1];
  const std::size_t block = std::size_t{b[7]} << 8 | b[8];
  return count == block + 6 && count <= b.size();
}

std::vector<std::uint8_t> unwrapOradis(std::span<const std::uint8_t> b, const std::string& source) {
  std::vector<std::uint8_t> out;
  std::size_t pos = 0;
  while (pos < b.size()) {
    const std::size_t count = b.size() - pos >= 2 ? (std::size_t{b[pos]} << 8 | b[pos + 1]) : 0;
    if (count < 9 || count > b.size() - pos) {
      std::ostringstream os;
      os << source << ": byte " << pos << ": an ORADIS packet of length " << count
         << (count < 9 ? " (a 6-octet header and a data block need at least 9)"
                       : " runs past the datagram");
      throw InputError("asterix", os.str(), InputError::Verbatim{});
    }
    out.insert(out.end(), b.begin() + static_cast<std::ptrdiff_t>(pos + 6),
               b.begin() + static_cast<std::ptrdiff_t>(pos + count));
    pos += count;
  }
  return out;
}

std::vector<std::uint8_t> datagramBlocks(std::span<const std::uint8_t> payload,
                                         const std::string& source) {
  if (isOradis(payload)) return unwrapOradis(payload, source);
  return {payload.begin(), payload.end()};
}

std::vector<std::uint8_t> unwrapFinal(std::span<const std::uint8_t> bytes,
                                      const std::string& source, std::int64_t* envelopes) {
  std::vector<std::uint8_t> out;
  out.reserve(bytes.size());
  std::size_t pos = 0;
  std::int64_t n = 0;
  auto fail = [&](const std::string& what) {
    std::ostringstream os;
    os << source << ": byte " << pos << ": final envelope " << n << ": " << what;
    throw InputError("asterix", os.str(), InputError::Verbatim{});
  };
  while (pos < bytes.size()) {
    if (bytes.size() - pos < kFinalHeader + kFinalFooter)
      fail("needs a 12-octet header and footer, the file has " +
           std::to_string(bytes.size() - pos) + " left");
    const std::size_t len = finalLength(bytes, pos);
    if (len < kFinalHeader + kFinalFooter)
      fail("length " + std::to_string(len) + " is under the 12 octets of header and footer");
    if (len > bytes.size() - pos)
      fail("length " + std::to_string(len) + " runs past the end of the file (" +
           std::to_string(bytes.size() - pos) + " octets left)");
    if (!finalFooterAt(bytes, pos + len))
      fail("does not end in the footer A5 A5 A5 A5 (is this a raw recording?)");
    out.insert(out.end(), bytes.begin() + static_cast<std::ptrdiff_t>(pos + kFinalHeader),
               bytes.begin() + static_cast<std::ptrdiff_t>(pos + len - kFinalFooter));
    pos += len;
    ++n;
  }
  if (envelopes) *envelopes = n;
  return out;
}

std::vector<std::uint8_t> wrapFinal(std::span<const std::uint8_t> raw) {
  std::vector<std::uint8_t> out;
  out.reserve(raw.size() + raw.size() / 16);
  std::size_t pos = 0;
  while (pos < raw.size()) {
    // Our own blocks: a malformed one is a broken invariant of the encoder, reported by decode.
    const std::size_t len = (static_cast<std::size_t>(raw[pos + 1]) << 8) | raw[pos + 2];
    const std::span<const std::uint8_t> blk = raw.subspan(pos, len);
    const Decoded d = decode(blk, "(block)");
    double t = 0.0;
    if (!d.plots.empty()) t = d.plots.front().time_of_day_s;
    if (!d.adsb.empty()) t = d.adsb.front().time_of_day_s.value_or(0.0);
    const auto hundredths = static_cast<std::uint32_t>(std::lround(t * 100.0)) % 8640000u;
    const std::size_t total = len + kFinalHeader + kFinalFooter;
    if (total > 0xFFFF)  // a block of another encoder than ours
      throw InputError("asterix", "a data block of " + std::to_string(len) +
                                      " octets does not fit a final envelope (at most 65523)");
    out.push_back(static_cast<std::uint8_t>(total >> 8));
    out.push_back(static_cast<std::uint8_t>(total & 0xFF));
    out.insert(out.end(), {0, 0, 0});  // board, line, recording day: unused
    out.push_back(static_cast<std::uint8_t>(hundredths >> 16));
    out.push_back(static_cast<std::uint8_t>((hundredths >> 8) & 0xFF));
    out.push_back(static_cast<std::uint8_t>(hundredths & 0xFF));
    out.insert(out.end(), blk.begin(), blk.end());
    out.insert(out.end(), kFinalFooter, kFinalPad);
    pos += len;
  }
  return out;
}

}  // namespace radreg::pipeline::asterix
