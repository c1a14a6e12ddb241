#include "radreg/engine/target_grouping.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace radreg {

void TargetScans::clear() {
  targets.clear();
  offsets.assign(1, 0);
  reports.clear();
  radars.clear();
  references.clear();
}

void groupTargetScans(const Scan& scan, const std::vector<RadarSite>& sites, IntakeCounts& intake,
                      GroupingBuffer& buf, TargetScans& out, const Parallel& parallel) {
  out.clear();
  // Blocks of reports are the tasks of the first passes; like the buckets below, they depend
  // on the data only.
  constexpr std::size_t kBlock = 4096;
  constexpr std::uint32_t kRejected = ~std::uint32_t{0};
  const std::size_t nr = scan.reports.size();
  const std::size_t nblk = (nr + kBlock - 1) / kBlock;
  struct BlockStat {
    IntakeCounts rejected;
    std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
  };
  std::vector<BlockStat> stats(nblk);
  buf.bucket.resize(nr);  // per report: its bucket, or kRejected
  parallel.forRange(nblk, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t blk = b0; blk < b1; ++blk) {
      BlockStat& st = stats[blk];
      for (std::size_t i = blk * kBlock; i < std::min(nr, (blk + 1) * kBlock); ++i) {
        const Report& rep = scan.reports[i];
        buf.bucket[i] = kRejected;
        if (const ReportFault f = checkReport(rep, sites); f != ReportFault::kNone) {
          st.rejected.reject(f);
        } else {
          buf.bucket[i] = 0;
          st.lo = std::min(st.lo, rep.target);
          st.hi = std::max(st.hi, rep.target);
        }
      }
    }
  });
  std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
  intake.received += static_cast<std::int64_t>(nr);
  std::int64_t rejected = 0;
  for (const BlockStat& st : stats) {
    intake += st.rejected;
    rejected += st.rejected.rejected();
    lo = std::min(lo, st.lo);
    hi = std::max(hi, st.hi);
  }
  // Valid cooperative references by (target, position in the scan): the first one counts.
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
  // The first of a target's references counts; the others are duplicates, and the used ones are
  // those whose target made a target-scan (counted once the scan is grouped).
  std::int64_t unique_refs = 0;
  for (std::size_t i = 0; i < refs.size(); ++i)
    if (i == 0 || refs[i].first != refs[i - 1].first)
      ++unique_refs;
    else
      ++intake.references_rejected_duplicate;
  const std::size_t nk = nr - static_cast<std::size_t>(rejected);
  if (nk == 0) {
    intake.references_rejected_unpaired += unique_refs;  // no radar report beside them
    return;
  }
  // Buckets by target range: the bucket is non-decreasing in the target and a target never
  // spans two buckets, so the sorted buckets concatenate to the sorted keys.
  const std::size_t nb = std::clamp<std::size_t>(nk / 512, 1, 4096);
  const double width = (static_cast<double>(hi - lo) + 1.0) / static_cast<double>(nb);
  // Counts per (block, bucket), then positions in (bucket, block) order, so that each bucket
  // keeps the scan order of its reports; then every block scatters its own keys.
  std::vector<std::uint32_t> pos(nblk * nb, 0);
  parallel.forRange(nblk, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t blk = b0; blk < b1; ++blk)
      for (std::size_t i = blk * kBlock; i < std::min(nr, (blk + 1) * kBlock); ++i) {
        if (buf.bucket[i] == kRejected) continue;
        const double x = static_cast<double>(scan.reports[i].target - lo) / width;
        const auto b = std::min(nb - 1, static_cast<std::size_t>(x));
        buf.bucket[i] = static_cast<std::uint32_t>(b);
        ++pos[blk * nb + b];
      }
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
    for (std::size_t blk = b0; blk < b1; ++blk)
      for (std::size_t i = blk * kBlock; i < std::min(nr, (blk + 1) * kBlock); ++i) {
        if (buf.bucket[i] == kRejected) continue;
        const Report& rep = scan.reports[i];
        // Packed so that the sort compares plain integers: by target, radar, then index.
        buf.sorted[pos[blk * nb + buf.bucket[i]]++] = {
            rep.target, (static_cast<std::uint64_t>(rep.radar) << 32) | i};
      }
  });
  auto index = [](std::uint64_t packed) {
    return static_cast<std::size_t>(packed & 0xffffffffULL);
  };
  auto radar = [](std::uint64_t packed) { return packed >> 32; };
  auto reference_of = [&](std::uint64_t target) -> std::optional<ReferencePosition> {
    if (refs.empty()) return std::nullopt;
    const auto it = std::lower_bound(refs.begin(), refs.end(), std::make_pair(target, 0UL));
    if (it == refs.end() || it->first != target) return std::nullopt;
    const ReferenceReport& r = scan.references[it->second];
    return ReferencePosition{r.position, r.sigma_m};
  };
  // Walks bucket b's groups of one target; counts them, and with `write` stores the kept
  // target-scans from the bucket's first output positions on.
  buf.counts.assign(nb, {});
  auto walk = [&](std::size_t b, bool write) {
    GroupingBuffer::BucketCount& c = buf.counts[b];
    std::size_t si = 0, ri = 0;
    if (write) {
      si = c.scans;  // here: the bucket's first output target-scan and report
      ri = c.reports;
    }
    GroupingBuffer::BucketCount n;
    const auto& v = buf.sorted;
    for (std::size_t g = buf.bucket_start[b]; g < buf.bucket_start[b + 1];) {
      std::size_t end = g;
      bool duplicate = false;
      while (end < buf.bucket_start[b + 1] && v[end].first == v[g].first) {
        if (end > g && radar(v[end].second) == radar(v[end - 1].second)) duplicate = true;
        ++end;
      }
      const auto size = static_cast<std::int64_t>(end - g);
      if (duplicate) {
        n.duplicate += size;  // ambiguous: which report is the target?
      } else {
        std::optional<ReferencePosition> ref = reference_of(v[g].first);
        if (size >= 2 || ref) {
          if (write) {
            out.targets[si] = v[g].first;
            out.references[si] = ref;
            for (std::size_t i = g; i < end; ++i, ++ri) {
              out.reports[ri] = &scan.reports[index(v[i].second)];
              out.radars[ri] = static_cast<RadarIndex>(radar(v[i].second));
            }
            out.offsets[++si] = static_cast<std::uint32_t>(ri);
          }
          ++n.scans;
          n.reports += static_cast<std::uint32_t>(size);
          n.used += size;
        } else {
          n.unpaired += size;
        }
      }
      g = end;
    }
    if (!write) c = n;
  };
  parallel.forRange(nb, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) {
      std::sort(buf.sorted.begin() + buf.bucket_start[b],
                buf.sorted.begin() + buf.bucket_start[b + 1]);
      walk(b, false);
    }
  });
  // Output positions by bucket (exclusive prefix sums), then the counts into intake.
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
  parallel.forRange(nb, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) walk(b, true);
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
