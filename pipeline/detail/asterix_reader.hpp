// The ASTERIX decoder's reading machinery, shared by the categories' decoders (asterix.cpp,
// asterix_service.cpp): item kinds of a UAP, a cursor that reads only inside its block and
// names where anything is malformed, and the walk over one record's FSPEC and items. Private
// to pipeline/.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"

namespace radreg::pipeline::asterix::detail {

enum class Kind : std::uint8_t {
  kAbsent,      // no item at this FRN: its FSPEC bit must not be set
  kFixed,       // `size` octets
  kExtended,    // octets of `size` while the last one's low bit (FX) is set
  kRepetitive,  // a repetition count, then that many elements of `size` octets
  kCompound,    // a primary subfield (7 presence bits + FX per octet), then the subfields
  kExplicit,    // a length octet that counts itself
};

struct Sub {
  Kind kind;
  std::uint8_t size;
};

struct Item {
  const char* name;
  Kind kind;
  std::uint8_t size;
  std::span<const Sub> subs = {};  // compound items
};

constexpr Sub kF1{Kind::kFixed, 1}, kF2{Kind::kFixed, 2}, kE1{Kind::kExtended, 1};
constexpr std::array<Sub, 7> k048_130{kF1, kF1, kF1, kF1, kF1, kF1, kF1};
constexpr std::array<Sub, 2> k048_120{kF2, Sub{Kind::kRepetitive, 6}};
constexpr std::array<Sub, 4> k021_220{kF2, kF2, kF2, kF1};
constexpr std::array<Sub, 2> k021_110{kE1, Sub{Kind::kRepetitive, 15}};
constexpr std::array<Sub, 23> k021_295{kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1,
                                       kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1, kF1};

constexpr Item F(const char* n, int size) {
  return {n, Kind::kFixed, static_cast<std::uint8_t>(size)};
}
constexpr Item E(const char* n) { return {n, Kind::kExtended, 1}; }
constexpr Item R(const char* n, int size) {
  return {n, Kind::kRepetitive, static_cast<std::uint8_t>(size)};
}
constexpr Item C(const char* n, std::span<const Sub> subs) { return {n, Kind::kCompound, 0, subs}; }
constexpr Item X(const char* n) { return {n, Kind::kExplicit, 0}; }
constexpr Item kNone{"(none)", Kind::kAbsent, 0};

// ---- Reading -------------------------------------------------------------------------------

// Reads inside [begin, end) of the buffer; every failure names where it is.
class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> bytes, std::size_t begin, std::size_t end,
         const std::string& source, int category)
      : bytes_(bytes), pos_(begin), end_(end), source_(source), category_(category) {}
  std::size_t pos() const { return pos_; }
  bool done() const { return pos_ >= end_; }
  std::uint8_t byte(const char* what) {
    need(1, what);
    return bytes_[pos_++];
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    pos_ += n;
  }
  std::span<const std::uint8_t> take(std::size_t n, const char* what) {
    need(n, what);
    const auto s = bytes_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  std::span<const std::uint8_t> since(std::size_t start) const {
    return bytes_.subspan(start, pos_ - start);
  }
  void nextRecord() { ++record_; }
  [[noreturn]] void fail(const std::string& what) const {
    std::ostringstream os;
    os << source_ << ": byte " << pos_ << ": CAT" << (category_ < 100 ? "0" : "")
       << (category_ < 10 ? "0" : "") << category_ << " record " << record_ << ": " << what;
    throw InputError("asterix", os.str(), InputError::Verbatim{});
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (n > end_ - pos_)
      fail(std::string(what) + " needs " + std::to_string(n) + " octet(s), the block has " +
           std::to_string(end_ - pos_) + " left");
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_, end_;
  const std::string& source_;
  int category_;
  int record_ = 0;
};

// The octets of one present item, found by walking its structure.
inline std::span<const std::uint8_t> readItem(Cursor& c, const Item& item) {
  const std::size_t start = c.pos();
  switch (item.kind) {
    case Kind::kAbsent:
      c.fail("its FSPEC announces an item this category's UAP does not have");
    case Kind::kFixed:
      return c.take(item.size, item.name);
    case Kind::kExtended: {
      std::size_t n = 0;
      while (c.byte(item.name) & 0x01) {
        if (++n > 64) c.fail(std::string(item.name) + ": more than 64 extension octets");
      }
      break;
    }
    case Kind::kRepetitive: {
      const std::uint8_t rep = c.byte(item.name);
      c.skip(static_cast<std::size_t>(rep) * item.size, item.name);
      break;
    }
    case Kind::kCompound: {
      std::vector<bool> present;
      for (std::uint8_t o = 0x01; o & 0x01;) {
        o = c.byte(item.name);
        for (int b = 7; b >= 1; --b) present.push_back((o >> b) & 0x01);
        if (present.size() > 7 * 8) c.fail(std::string(item.name) + ": primary subfield too long");
      }
      for (std::size_t k = 0; k < present.size(); ++k) {
        if (!present[k]) continue;
        if (k >= item.subs.size())
          c.fail(std::string(item.name) + ": subfield " + std::to_string(k + 1) +
                 " is announced, the item has " + std::to_string(item.subs.size()));
        const Sub& s = item.subs[k];
        if (s.kind == Kind::kFixed) {
          c.skip(s.size, item.name);
        } else if (s.kind == Kind::kRepetitive) {
          c.skip(static_cast<std::size_t>(c.byte(item.name)) * s.size, item.name);
        } else {
          while (c.byte(item.name) & 0x01) {
          }
        }
      }
      break;
    }
    case Kind::kExplicit: {
      const std::uint8_t len = c.byte(item.name);
      if (len < 1) c.fail(std::string(item.name) + ": length 0 (it counts itself, so >= 1)");
      c.skip(len - 1u, item.name);
      break;
    }
  }
  return c.since(start);
}

inline std::uint32_t u(std::span<const std::uint8_t> b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | b[at + static_cast<std::size_t>(i)];
  return v;
}
// The low `bits` of v as a two's complement number.
inline std::int64_t signedField(std::uint32_t v, int bits) {
  const std::uint32_t mask = bits == 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u);
  v &= mask;
  const std::uint32_t sign = 1u << (bits - 1);
  return (v & sign) ? static_cast<std::int64_t>(v) - (static_cast<std::int64_t>(1) << bits)
                    : static_cast<std::int64_t>(v);
}

// A time of day (24 bits, 1/128 s): since midnight, so below 86400 s.
inline double timeOfDayOf(const Cursor& c, std::span<const std::uint8_t> b, const char* item) {
  const double t = u(b, 0, 3) / 128.0;
  if (t >= 86400.0) {
    std::ostringstream os;
    os << item << ": a time of day must be below 86400 s, got " << t;
    c.fail(os.str());
  }
  return t;
}

// Walks one record: its FSPEC, then every present item in FRN order; `use(frn, octets)` gets
// each item's octets.
template <std::size_t N, class Use>
void readRecord(Cursor& c, const std::array<Item, N>& uap, Use use) {
  std::vector<int> frns;
  for (std::uint8_t o = 0x01; o & 0x01;) {
    o = c.byte("FSPEC");
    for (int b = 7; b >= 1; --b) frns.push_back((o >> b) & 0x01);
    if (frns.size() > N + 7) c.fail("FSPEC longer than the UAP");
  }
  bool any = false;
  for (std::size_t k = 0; k < frns.size(); ++k) {
    if (!frns[k]) continue;
    any = true;
    if (k >= N)
      c.fail("FSPEC announces FRN " + std::to_string(k + 1) + ", the UAP has " + std::to_string(N));
    use(static_cast<int>(k + 1), readItem(c, uap[k]));
  }
  if (!any) c.fail("an FSPEC with no item");
}

/// Calls `use(category, offset, length)` for every data block of `bytes` in order. Throws
/// InputError naming `source` and the byte of a block header cut short or a length under 4 or
/// past the end.
void forEachBlock(std::span<const std::uint8_t> bytes, const std::string& source,
                  const std::function<void(int, std::size_t, std::size_t)>& use);

/// CAT034 and CAT002 (service messages) and CAT001 (legacy plots) records, decoded in
/// asterix_service.cpp. A CAT001 track (I001/020 TYP 1) is walked and returned as none.
ServiceMessage cat034Of(Cursor& c);
ServiceMessage cat002Of(Cursor& c);
std::optional<Cat048Plot> cat001Of(Cursor& c);

}  // namespace radreg::pipeline::asterix::detail
