#include "radreg/engine/target_grouping.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <optional>
#include <utility>

namespace radreg {

void TargetScans::clear() {
  targets.clear();
  offsets.assign(1, 0);
  reports.clear();
  radars.clear();
  references.clear();
}

namespace {

// Blocks of reports are the tasks of the first passes; like the buckets, they depend on the
// data only.
constexpr std::size_t kBlock = 4096;
constexpr std::uint32_t kRejected = ~std::uint32_t{0};

std::size_t blocksOf(std::size_t reports) { return (reports + kBlock - 1) / kBlock; }

// Calls f(block, i) for every report i of blocks [b0, b1).
template <class F>
void forReports(std::size_t nr, std::size_t b0, std::size_t b1, F&& f) {
  for (std::size_t blk = b0; blk < b1; ++blk)
    for (std::size_t i = blk * kBlock; i < std::min(nr, (blk + 1) * kBlock); ++i) f(blk, i);
}

struct TargetRange {
  std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
  std::int64_t rejected = 0;
};

// Checks every report (buf.bucket[i] = 0 when valid, kRejected otherwise), counts the rejected
// ones in `intake` and gives the range of the valid reports' targets.
TargetRange checkReports(const Scan& scan, const std::vector<RadarSite>& sites,
                         IntakeCounts& intake, GroupingBuffer& buf, const Parallel& parallel) {
  struct BlockStat {
    IntakeCounts rejected;
    TargetRange range;
  };
  const std::size_t nr = scan.reports.size();
  std::vector<BlockStat> stats(blocksOf(nr));
  buf.bucket.resize(nr);
  parallel.forRange(stats.size(), 1, [&](std::size_t b0, std::size_t b1) {
    forReports(nr, b0, b1, [&](std::size_t blk, std::size_t i) {
      BlockStat& st = stats[blk];
      const Report& rep = scan.reports[i];
      buf.bucket[i] = kRejected;
      if (const ReportFault f = checkReport(rep, sites); f != ReportFault::kNone) {
        st.rejected.reject(f);
      } else {
        buf.bucket[i] = 0;
        st.range.lo = std::min(st.range.lo, rep.target);
        st.range.hi = std::max(st.range.hi, rep.target);
      }
    });
  });
  intake.received += static_cast<std::int64_t>(nr);
  TargetRange all;
  for (const BlockStat& st : stats) {
    intake += st.rejected;
    all.rejected += st.rejected.rejected();
    all.lo = std::min(all.lo, st.range.lo);
    all.hi = std::max(all.hi, st.range.hi);
  }
  return all;
}

// The valid cooperative references, sorted by (target, position in the scan). The first of a
// target's references counts and the others are counted as duplicates; sets `unique` to the
// number of targets with one.
std::vector<std::pair<std::uint64_t, std::size_t>> validReferences(const Scan& scan,
                                                                   IntakeCounts& intake,
                                                                   std::int64_t& unique) {
  std::vector<std::pair<std::uint64_t, std::size_t>> refs;
  intake.references_received += static_cast<std::int64_t>(scan.references.size());
  for (std::size_t i = 0; i < scan.references.size(); ++i) {
    const ReferenceReport& r = scan.references[i];
    if (r.position.allFinite() && r.sigma_m > 0.0)
      refs.emplace_back(r.target, i);
    else
      ++intake.references_rejected_invalid;
  }
  std::sort(refs.begin(), refs.end());
  unique = 0;
  for (std::size_t i = 0; i < refs.size(); ++i)
    if (i == 0 || refs[i].first != refs[i - 1].first)
      ++unique;
    else
      ++intake.references_rejected_duplicate;
  return refs;
}

// Scatters the `nk` valid reports into `nb` buckets by target range (buf.sorted, delimited by
// buf.bucket_start). The bucket is non-decreasing in the target and a target never spans two
// buckets, so the sorted buckets concatenate to the sorted keys. Counts per (block, bucket), then
// positions in (bucket, block) order, so that each bucket keeps the scan order of its reports;
// then every block scatters its own keys.
void bucketReports(const Scan& scan, const TargetRange& range, std::size_t nk, std::size_t nb,
                   GroupingBuffer& buf, const Parallel& parallel) {
  const std::size_t nr = scan.reports.size();
  const std::size_t nblk = blocksOf(nr);
  const double width = (static_cast<double>(range.hi - range.lo) + 1.0) / static_cast<double>(nb);
  std::vector<std::uint32_t> pos(nblk * nb, 0);
  parallel.forRange(nblk, 1, [&](std::size_t b0, std::size_t b1) {
    forReports(nr, b0, b1, [&](std::size_t blk, std::size_t i) {
      if (buf.bucket[i] == kRejected) return;
      const double x = static_cast<double>(scan.reports[i].target - range.lo) / width;
      const auto b = std::min(nb - 1, static_cast<std::size_t>(x));
      buf.bucket[i] = static_cast<std::uint32_t>(b);
      ++pos[blk * nb + b];
    });
  });
  buf.bucket_start.assign(nb + 1, 0);
  std::uint32_t at = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    buf.bucket_start[b] = at;
    for (std::size_t blk = 0; blk < nblk; ++blk) {
      const std::uint32_t count = pos[blk * nb + b];
      pos[blk * nb + b] = at;
      at += count;
    }
  }
  buf.bucket_start[nb] = at;
  buf.sorted.resize(nk);
  parallel.forRange(nblk, 1, [&](std::size_t b0, std::size_t b1) {
    forReports(nr, b0, b1, [&](std::size_t blk, std::size_t i) {
      if (buf.bucket[i] == kRejected) return;
      const Report& rep = scan.reports[i];
      // Packed so that the sort compares plain integers: by target, radar, then index.
      buf.sorted[pos[blk * nb + buf.bucket[i]]++] = {
          rep.target, (static_cast<std::uint64_t>(rep.radar) << 32) | i};
    });
  });
}

// Walks the sorted buckets' groups of one target: count() counts a bucket's target-scans, and
// write() stores its kept target-scans from the bucket's first output positions on.
class BucketWalk {
 public:
  BucketWalk(const Scan& scan, const std::vector<std::pair<std::uint64_t, std::size_t>>& refs,
             GroupingBuffer& buf, TargetScans& out)
      : scan_(scan), refs_(refs), buf_(buf), out_(out) {}

  void count(std::size_t b) { buf_.counts[b] = walk(b, false); }
  void write(std::size_t b) { walk(b, true); }

 private:
  static std::size_t index(std::uint64_t packed) {
    return static_cast<std::size_t>(packed & 0xffffffffULL);
  }
  static std::uint64_t radar(std::uint64_t packed) { return packed >> 32; }

  std::optional<ReferencePosition> referenceOf(std::uint64_t target) const {
    if (refs_.empty()) return std::nullopt;
    const auto it = std::lower_bound(refs_.begin(), refs_.end(), std::make_pair(target, 0UL));
    if (it == refs_.end() || it->first != target) return std::nullopt;
    const ReferenceReport& r = scan_.references[it->second];
    return ReferencePosition{r.position, r.sigma_m};
  }

  GroupingBuffer::BucketCount walk(std::size_t b, bool write) {
    std::size_t si = 0, ri = 0;
    if (write) {
      si = buf_.counts[b].scans;  // here: the bucket's first output target-scan and report
      ri = buf_.counts[b].reports;
    }
    GroupingBuffer::BucketCount n;
    const auto& v = buf_.sorted;
    const std::size_t last = buf_.bucket_start[b + 1];
    for (std::size_t g = buf_.bucket_start[b]; g < last;) {
      std::size_t end = g;
      bool duplicate = false;
      while (end < last && v[end].first == v[g].first) {
        if (end > g && radar(v[end].second) == radar(v[end - 1].second)) duplicate = true;
        ++end;
      }
      const auto size = static_cast<std::int64_t>(end - g);
      if (duplicate) {
        n.duplicate += size;  // ambiguous: which report is the target?
      } else if (std::optional<ReferencePosition> ref = referenceOf(v[g].first); size >= 2 || ref) {
        if (write) {
          out_.targets[si] = v[g].first;
          out_.references[si] = ref;
          for (std::size_t i = g; i < end; ++i, ++ri) {
            out_.reports[ri] = &scan_.reports[index(v[i].second)];
            out_.radars[ri] = static_cast<RadarIndex>(radar(v[i].second));
          }
          out_.offsets[++si] = static_cast<std::uint32_t>(ri);
        }
        ++n.scans;
        n.reports += static_cast<std::uint32_t>(size);
        n.used += size;
      } else {
        n.unpaired += size;
      }
      g = end;
    }
    return n;
  }

  const Scan& scan_;
  const std::vector<std::pair<std::uint64_t, std::size_t>>& refs_;
  GroupingBuffer& buf_;
  TargetScans& out_;
};

// Counts of the buckets into `intake`, and each bucket's count replaced by its first output
// positions (exclusive prefix sums); `out` sized for all of them.
void placeBuckets(GroupingBuffer& buf, IntakeCounts& intake, TargetScans& out) {
  std::uint32_t scans = 0, reports = 0;
  for (GroupingBuffer::BucketCount& c : buf.counts) {
    intake.used += c.used;
    intake.rejected_duplicate += c.duplicate;
    intake.rejected_unpaired += c.unpaired;
    const std::uint32_t s = c.scans, r = c.reports;
    c.scans = scans;
    c.reports = reports;
    scans += s;
    reports += r;
  }
  out.targets.resize(scans);
  out.references.resize(scans);
  out.offsets.assign(scans + 1, 0);
  out.reports.resize(reports);
  out.radars.resize(reports);
}

}  // namespace

void groupTargetScans(const Scan& scan, const std::vector<RadarSite>& sites, IntakeCounts& intake,
                      GroupingBuffer& buf, TargetScans& out, const Parallel& parallel) {
  out.clear();
  const TargetRange range = checkReports(scan, sites, intake, buf, parallel);
  std::int64_t unique_refs = 0;
  const auto refs = validReferences(scan, intake, unique_refs);
  // The used references are those whose target made a target-scan.
  const std::size_t nk = scan.reports.size() - static_cast<std::size_t>(range.rejected);
  if (nk == 0) {
    intake.references_rejected_unpaired += unique_refs;  // no radar report beside them
    return;
  }
  // Buckets of about 32 keys, each sorted on its own (a sort of a few dozen keys is a few
  // compares per key); at most 2^20 (block, bucket) counters.
  const std::size_t nb =
      std::clamp<std::size_t>(nk / 32, 1, std::max<std::size_t>(1, (1u << 20) / blocksOf(nk)));
  bucketReports(scan, range, nk, nb, buf, parallel);
  BucketWalk walk(scan, refs, buf, out);
  buf.counts.assign(nb, {});
  parallel.forRange(nb, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) {
      std::sort(buf.sorted.begin() + buf.bucket_start[b],
                buf.sorted.begin() + buf.bucket_start[b + 1]);
      walk.count(b);
    }
  });
  placeBuckets(buf, intake, out);
  parallel.forRange(nb, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) walk.write(b);
  });
  std::int64_t used_refs = 0;
  for (const auto& r : out.references) used_refs += r ? 1 : 0;
  intake.references_used += used_refs;
  intake.references_rejected_unpaired += unique_refs - used_refs;
}

TargetScans groupTargetScans(const Scan& scan, const std::vector<RadarSite>& sites,
                             IntakeCounts& intake, GroupingBuffer& order) {
  TargetScans out;
  groupTargetScans(scan, sites, intake, order, out);
  return out;
}

}  // namespace radreg
