// ASTERIX (Eurocontrol surveillance data exchange) recordings: category 048 (monoradar target
// reports, ed. 1.21+) and category 021 (ADS-B target reports, ed. 2.1+), read and written.
//
// A recording is a raw concatenation of data blocks: CAT (1 octet), LEN (2 octets, big-endian,
// the whole block), then records. A record is an FSPEC (octets of 7 presence bits, FRN 1 first,
// and an FX bit that says another octet follows) and the data items it announces, in FRN order.
// Every item of the two UAPs is skipped correctly when it is not used (fixed, extended,
// repetitive, compound and explicit items, docs/asterix.md). The decoder reads only inside the
// buffer and names the byte offset, category, record and item of anything malformed.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace radreg::pipeline::asterix {

/// The units of the items: a nautical mile and a foot in metres.
inline constexpr double kNmToM = 1852.0, kFtToM = 0.3048;

/// One CAT048 target report (SI units; optional items are empty when absent), or a CAT001 plot
/// of a legacy radar (`category` 1: ed. 1.1-1.4, I001/040 RHO in 1/128 NM, no 3-D height nor
/// aircraft address; its I001/141 time of day is truncated to 512 s and completed from the
/// radar's CAT002 messages, `time_of_day_s` unset until then).
struct Cat048Plot {
  std::uint8_t category = 48;
  std::uint8_t sac = 0, sic = 0;           ///< I048/010
  double time_of_day_s = 0.0;              ///< I048/140, since midnight UTC, 1/128 s
  std::optional<double> truncated_time_s;  ///< I001/141: the time of day modulo 512 s
  std::uint8_t type = 0;                   ///< I048/020 TYP (0 .. 7)
  bool simulated = false;                  ///< I048/020 SIM
  /// I048/040 RHO (1/256 NM; past 256 NM the Extended Range Report of I048/RE), THETA
  /// (2^-16 turn).
  std::optional<double> range_m, azimuth_rad;
  std::optional<double> flight_level;             ///< I048/090, in flight levels (1/4 FL)
  std::optional<double> height_m;                 ///< I048/110, 3-D radar height, 25 ft
  std::optional<std::uint16_t> track_number;      ///< I048/161 (12 bits)
  std::optional<std::uint32_t> aircraft_address;  ///< I048/220 (24 bits)
};

/// One CAT021 ADS-B report.
struct Cat021Report {
  std::uint8_t sac = 0, sic = 0;                ///< I021/010
  std::optional<double> time_of_day_s;          ///< I021/071, or I021/073 without it
  std::optional<double> lat_deg, lon_deg;       ///< I021/131 (180 / 2^30 deg), or I021/130
  std::optional<double> geometric_height_m;     ///< I021/140, 6.25 ft
  std::optional<double> flight_level;           ///< I021/145, 1/4 FL (read, not used)
  std::optional<std::uint32_t> target_address;  ///< I021/080
  std::optional<int> nacp;                      ///< I021/090 NACp (0 .. 15)
  /// I021/090 NUCp (0 .. 9), of an aircraft of MOPS version 0 (I021/210 VN 0, DO-260), whose
  /// reports give the position's accuracy by it rather than by NACp.
  std::optional<int> nucp;
};

/// One radar service message: CAT034 (ed. 1.27+) or its predecessor CAT002 (ed. 1.0-1.1), a
/// radar's north marker, sector crossing and the like. Only what registration uses is kept;
/// every item is walked.
struct ServiceMessage {
  std::uint8_t category = 34;     ///< 34, or 2
  std::uint8_t sac = 0, sic = 0;  ///< I034/010, I002/010
  /// I034/000: 1 north marker, 2 sector crossing, 3 geographical filtering, 4 jamming strobe;
  /// I002/000: 1 north marker, 2 sector crossing, 3 south marker, 8 and 9 blind zone filtering.
  std::uint8_t type = 0;
  std::optional<double> time_of_day_s;      ///< I034/030, I002/030, 1/128 s
  std::optional<double> sector_deg;         ///< I034/020, I002/020, 360 / 2^8 deg
  std::optional<double> rotation_period_s;  ///< I034/041, I002/041, 1/128 s
  /// The antenna passed north: a north marker, or the crossing of the sector starting at 0.
  bool north() const { return type == 1 || (type == 2 && sector_deg && *sector_deg == 0.0); }
};

/// The data blocks of a category the decoder does not read, skipped whole.
struct SkippedCategory {
  std::int64_t blocks = 0;
  std::int64_t octets = 0;  ///< including the blocks' headers
};

/// What a recording held.
struct Decoded {
  std::vector<Cat048Plot> plots;
  std::vector<Cat021Report> adsb;
  std::vector<ServiceMessage> services;
  std::int64_t blocks = 0;
  std::int64_t records = 0;
  /// Blocks of other categories, skipped whole (their records are not counted as reports),
  /// and the same by category.
  std::int64_t other_blocks = 0;
  std::map<int, SkippedCategory> skipped;
  /// CAT001 track reports: walked, not read (radreg takes the radars' plots).
  std::int64_t tracks_not_read = 0;
  /// Every record, and every block of a category not read, in the buffer's order: its byte
  /// offset in the buffer, its category and its index in plots, adsb or services (-1 for a
  /// block skipped whole, -2 for a CAT001 track).
  struct Entry {
    std::size_t offset = 0;
    int category = 0;
    std::int64_t index = -1;
  };
  std::vector<Entry> order;
};

/// Decodes a raw concatenation of data blocks. Throws InputError naming `source`, the byte
/// offset, the category and the item of the first malformed block or record (a length that
/// runs past the block, an FSPEC bit for an item the UAP does not have, a truncated file).
Decoded decode(std::span<const std::uint8_t> bytes, const std::string& source);

/// The data blocks of a raw concatenation, each as its octets (header included). Throws
/// InputError naming `source` and the byte of a header cut short or a length under 4 or past
/// the end.
std::vector<std::span<const std::uint8_t>> dataBlocks(std::span<const std::uint8_t> bytes,
                                                      const std::string& source);

/// Data blocks holding `plots` (and `reports`): each block at most 65523 octets (so that it
/// fits a final envelope). The values are rounded to the format's resolution; a range of 256 NM
/// or more is written as I048/040's largest value with the Extended Range Report in I048/RE.
/// A value outside what the format can carry (a range past 65536 NM, a height past the 14-bit
/// field) throws InputError naming the field and the value.
std::vector<std::uint8_t> encodeCat048(std::span<const Cat048Plot> plots);
std::vector<std::uint8_t> encodeCat021(std::span<const Cat021Report> reports);
std::vector<std::uint8_t> encodeCat034(std::span<const ServiceMessage> messages);

/// How a recording's data blocks are stored: a raw concatenation, or the common "final"
/// framing of recorders and replay tools (docs/asterix.md): envelopes of an 8-octet header
/// (length of the whole envelope, MSB first; board, line and recording day, unused; time of
/// day in hundredths of a second, 3 octets) with data blocks inside and the footer A5 A5 A5 A5.
/// kGps: the GPS recording format of some recorders: a 2200-octet file header, then each data
/// block followed by 10 octets of its own (a GPS time stamp, unused).
enum class Framing { kRaw, kFinal, kGps };
inline constexpr std::size_t kGpsHeader = 2200, kGpsPost = 10;
const char* toString(Framing f);

/// kFinal when `bytes` open with a final envelope (a length of at least 12 octets within the
/// file, ending in the footer); kGps when they do not open with a data block but hold a chain
/// of data blocks and their 10 octets from octet 2200 (to the end, or for 8 blocks); else kRaw.
Framing detectFraming(std::span<const std::uint8_t> bytes);

/// The data blocks inside the final envelopes of `bytes`, concatenated; `envelopes` gets their
/// count. Throws InputError naming `source`, the byte offset and the envelope of the first bad
/// one (a length under 12 or past the end, a footer other than A5 A5 A5 A5).
std::vector<std::uint8_t> unwrapFinal(std::span<const std::uint8_t> bytes,
                                      const std::string& source, std::int64_t* envelopes = nullptr);

/// Whether a UDP datagram's payload is in the ORADIS framing of some recorders: packets of a
/// 6-octet header (the packet's length with its header, 2 octets MSB first; a time, 4 octets,
/// unused) and a data block. Told by a first octet of 0 (no category 0 exists) and a first
/// packet whose length is its data block's plus 6.
bool isOradis(std::span<const std::uint8_t> payload);
/// The data blocks of an ORADIS payload, concatenated. Throws InputError naming `source` and
/// the byte of a packet whose length is under 9 octets or runs past the payload.
std::vector<std::uint8_t> unwrapOradis(std::span<const std::uint8_t> payload,
                                       const std::string& source);
/// A UDP datagram's data blocks: unwrapOradis when isOradis, else the payload as it is.
std::vector<std::uint8_t> datagramBlocks(std::span<const std::uint8_t> payload,
                                         const std::string& source);

/// The data blocks of a GPS recording (kGps), concatenated. Throws InputError naming `source`
/// and the byte of a block that runs past the file or is not followed by its 10 octets.
std::vector<std::uint8_t> unwrapGps(std::span<const std::uint8_t> bytes, const std::string& source);

/// Each data block of the raw recording `raw` in its own final envelope, stamped with the time
/// of day of the block's first record (0 for a block of another category).
std::vector<std::uint8_t> wrapFinal(std::span<const std::uint8_t> raw);

/// The horizontal position accuracy NACp stands for: the 95 % bound on the error (m), 0 for
/// NACp 0 (unknown) or a reserved value. And the NACp of a 95 % bound (the best category that
/// still contains it).
double nacpBound95(int nacp);
int nacpOf(double bound95_m);
/// The 95 % bound on the horizontal position error NUCp stands for (DO-260: its accuracy
/// figure of merit), 0 for NUCp 0 (unknown) or a value past 9.
double nucpBound95(int nucp);

}  // namespace radreg::pipeline::asterix
