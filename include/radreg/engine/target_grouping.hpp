// Grouping a scan's reports into target-scans (one target at one time, seen by several radars),
// the input of the network estimator's fusion strategies (docs/model.md, sec. 9).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "radreg/engine/estimator.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/parallel.hpp"
#include "radreg/engine/target_scan.hpp"

namespace radreg {

/// One scan's target-scans (one target at one time, seen by several radars), flat so that
/// grouping allocates nothing per target: target-scan i's reports, sorted by radar, are
/// reports[offsets[i] .. offsets[i + 1]), with their radars alongside in `radars`.
struct TargetScans {
  std::vector<std::uint64_t> targets;
  std::vector<std::uint32_t> offsets{0};
  std::vector<const Report*> reports;
  std::vector<RadarIndex> radars;
  std::vector<std::optional<ReferencePosition>> references;  ///< Cooperative targets' own.

  std::size_t size() const { return targets.size(); }
  bool empty() const { return targets.empty(); }
  std::span<const Report* const> reportsOf(std::size_t i) const {
    return {reports.data() + offsets[i], offsets[i + 1] - offsets[i]};
  }
  std::span<const RadarIndex> radarsOf(std::size_t i) const {
    return {radars.data() + offsets[i], offsets[i + 1] - offsets[i]};
  }
  void clear();
};

/// Scratch space of groupTargetScans, reused between scans.
struct GroupingBuffer {
  /// (target, radar << 32 | report index): sorting them groups a target's reports by radar.
  using Key = std::pair<std::uint64_t, std::uint64_t>;
  struct BucketCount {
    std::uint32_t scans = 0, reports = 0;
    std::int64_t used = 0, duplicate = 0, unpaired = 0;
  };
  std::vector<Key> sorted;
  std::vector<std::uint32_t> bucket, bucket_start;
  std::vector<BucketCount> counts;
};

/// Groups a scan's reports into target-scans; counts every report in `intake` as used or
/// rejected. Reports of a target with two reports of one radar are rejected as duplicates;
/// a target seen by one radar without a cooperative reference is unpaired.
/// `out` and `order` are reused between scans. Reports are bucketed by target range, and the
/// buckets are sorted and grouped as independent tasks on `parallel`; the result is in target
/// order whatever the schedule.
void groupTargetScans(const Scan& scan, const std::vector<RadarSite>& sites, IntakeCounts& intake,
                      GroupingBuffer& order, TargetScans& out,
                      const Parallel& parallel = serialParallel());
/// The same, into a fresh TargetScans.
TargetScans groupTargetScans(const Scan& scan, const std::vector<RadarSite>& sites,
                             IntakeCounts& intake, GroupingBuffer& order);

}  // namespace radreg
