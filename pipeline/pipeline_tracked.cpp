// The pipeline's tracked path: each radar's reports in antenna revolutions (per scan or per
// plot time stamps, docs/model.md sec. 11c), its local tracker, the track-to-track front end,
// and the estimator fed with the time-aligned target-scans or, for the dynamic estimator, the
// radars' own plots labelled by the front end in time order.
#include <algorithm>
#include <limits>

#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {

void Pipeline::processTracked(double t) {
  counts_.references_not_used += static_cast<std::int64_t>(pending_references_.size());
  batch_.clear();
  batch_labels_.clear();
  bool any_labels = false;
  std::vector<association::Revolution> done;
  for (RadarIndex r : pending_north_) {
    done.clear();
    splitters_[static_cast<std::size_t>(r)].north(done);
    for (const association::Revolution& rev : done) trackRevolution(r, rev, any_labels);
  }
  for (const RadarScan& s : pending_) {
    any_labels = any_labels || !s.labels.empty();
    done.clear();
    splitters_[static_cast<std::size_t>(s.radar)].add(t, s.reports, s.labels, done);
    for (const association::Revolution& rev : done) trackRevolution(s.radar, rev, any_labels);
  }
  // A revolution open for longer than the slowest antenna's turn is complete: its radar fell
  // silent, and nothing of it, nor the other radars' plots held for the motion model behind it,
  // waits any longer.
  endRevolutions(t, false, any_labels);
  associate(t, any_labels);
}

void Pipeline::endRevolutions(double t, bool all, bool& any_labels) {
  std::vector<association::Revolution> done;
  counts_.in_open_revolutions = 0;
  for (std::size_t r = 0; r < splitters_.size(); ++r) {
    done.clear();
    if (all)
      splitters_[r].close(done);
    else
      splitters_[r].expire(t, done);
    for (const association::Revolution& rev : done)
      trackRevolution(static_cast<RadarIndex>(r), rev, any_labels);
    counts_.in_open_revolutions += static_cast<std::int64_t>(splitters_[r].openSize());
  }
}

void Pipeline::finishTracked() {
  // The revolutions still open are complete: the data end.
  batch_.clear();
  batch_labels_.clear();
  bool any_labels = false;
  endRevolutions(last_time_, true, any_labels);
  if (!batch_.empty()) associate(last_time_, any_labels);
  releasePlots(last_time_, true);
  front_end_->finish();
}

void Pipeline::trackRevolution(RadarIndex radar, const association::Revolution& rev,
                               bool& any_labels) {
  association::LocalTracker& tracker = trackers_[static_cast<std::size_t>(radar)];
  // A scan-stamped radar's scan goes to the tracker as a scan, as it always did.
  const auto tracks = rev.one_time ? tracker.scan(rev.times.front(), rev.reports, &index_)
                                   : tracker.revolution(rev.reports, rev.times, &index_);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    batch_.push_back(tracks[i]);
    const std::uint64_t label = rev.labels[index_[i]];
    batch_labels_.push_back(label);
    any_labels = any_labels || label != association::kNoLabel;
  }
  counts_.tracked += static_cast<std::int64_t>(tracks.size());
  counts_.untracked += static_cast<std::int64_t>(rev.reports.size() - tracks.size());
}

void Pipeline::associate(double t, bool any_labels) {
  if (any_labels) track_labels_->update(batch_, batch_labels_);
  // Reports all of the batch's time (scans) go as one time; others each at its own.
  const bool one_time =
      std::all_of(batch_.begin(), batch_.end(), [t](const auto& r) { return r.time_s == t; });
  const Scan aligned = one_time ? front_end_->process(batch_, estimator_->information())
                                : front_end_->process(batch_, estimator_->information(), t);
  if (any_labels || track_labels_->size() > 0)  // only the live tracks' labels are kept
    track_labels_->retain(
        [&](RadarIndex r, std::uint64_t id) { return front_end_->hasTrack(r, id); });
  if (!front_end_->restartPending() && !aligned.reports.empty()) monitor(aligned);
  if (front_end_->restartPending()) {
    // The joint loop diverged: the estimators restart with no data, as the front end did.
    intake_replaced_ = intake();
    intake_before_younger_ = IntakeCounts{};
    estimator_ = makeEstimator(network_, model_, options_.estimator);
    younger_.reset();
    started_ = false;
    front_end_->restarted();
    ++counts_.restarts;
  } else if (options_.estimator.kind == EstimatorKind::kDynamic) {
    // The motion model takes the radars' own plots (their errors are independent in time,
    // unlike the time-aligned track reports), labelled by the front end's aircraft labels, at
    // their own times.
    const std::vector<std::uint64_t>& labels = front_end_->batchLabels();
    const auto held = static_cast<std::ptrdiff_t>(held_plots_.size());
    for (std::size_t k = 0; k < batch_.size(); ++k)
      if (labels[k] != association::kNoLabel)
        held_plots_.push_back(
            {batch_[k].time_s, Report{batch_[k].radar, labels[k], batch_[k].polar}});
    // Kept in time order (then arrival): this batch's plots sorted, then merged in.
    auto earlier = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::stable_sort(held_plots_.begin() + held, held_plots_.end(), earlier);
    std::inplace_merge(held_plots_.begin(), held_plots_.begin() + held, held_plots_.end(), earlier);
    releasePlots(t, false);
  } else if (!aligned.reports.empty()) {
    feed(aligned);
  }
}

void Pipeline::releasePlots(double t, bool all) {
  if (held_plots_.empty()) return;
  // A revolution still open may yet bring plots from its first time on; a scan-stamped radar's
  // next scan is later than t.
  double before = std::numeric_limits<double>::infinity();
  for (const association::RevolutionSplitter& sp : splitters_)
    before = std::min(before, sp.openSince());
  std::size_t n = 0;  // held_plots_ is in time order
  while (n < held_plots_.size() &&
         (all || (held_plots_[n].first < before && held_plots_[n].first <= t))) {
    Scan plots;
    plots.time_s = held_plots_[n].first;
    for (; n < held_plots_.size() && held_plots_[n].first == plots.time_s; ++n)
      plots.reports.push_back(held_plots_[n].second);
    feed(plots);
  }
  held_plots_.erase(held_plots_.begin(), held_plots_.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace radreg::pipeline
