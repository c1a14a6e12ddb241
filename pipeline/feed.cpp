#include "radreg/pipeline/feed.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "radreg/engine/error.hpp"

namespace radreg::pipeline {

RecordedFeed::RecordedFeed(std::vector<RadarScan> scans, std::vector<TimedReference> references,
                           bool labelled, std::vector<NorthMarker> north)
    : scans_(std::move(scans)),
      references_(std::move(references)),
      labelled_(labelled),
      north_(std::move(north)) {}

bool RecordedFeed::next(FeedItem& item) {
  item.scan.reset();
  item.references.clear();
  item.north.reset();
  const bool scans_left = scan_ < scans_.size();
  if (north_next_ < north_.size() &&
      (reference_ >= references_.size() ||
       north_[north_next_].time_s < references_[reference_].time_s) &&
      (!scans_left || north_[north_next_].time_s <= scans_[scan_].time_s)) {
    item.time_s = north_[north_next_].time_s;
    item.north = north_[north_next_++].radar;
    return true;
  }
  if (reference_ < references_.size() &&
      (!scans_left || references_[reference_].time_s <= scans_[scan_].time_s)) {
    // Every reference of that time, one batch.
    item.time_s = references_[reference_].time_s;
    for (; reference_ < references_.size() && references_[reference_].time_s == item.time_s;
         ++reference_)
      item.references.push_back(references_[reference_].reference);
    return true;
  }
  if (!scans_left) return false;
  item.time_s = scans_[scan_].time_s;
  item.scan = scans_[scan_++];
  return true;
}

CsvFeed::CsvFeed(std::istream& in, std::string source, const std::vector<RadarSite>& sites)
    : reader_(in, std::move(source), sites) {}

bool CsvFeed::next(FeedItem& item) {
  ReportRow row;
  if (!reader_.next(row)) return false;
  item.references.clear();
  item.time_s = row.time_s;
  RadarScan s;
  s.time_s = row.time_s;
  s.radar = row.radar;
  Report rep;
  rep.radar = row.radar;
  rep.polar = row.polar;
  s.reports.push_back(rep);
  if (reader_.labelled()) s.labels.push_back(row.label);
  item.scan = std::move(s);
  return true;
}

AsterixStreamFeed::AsterixStreamFeed(std::istream& in, std::string source,
                                     std::vector<RadarSite> sites,
                                     const std::vector<AsterixSource>& sources,
                                     const GeodeticFrame* frame, asterix::Framing framing)
    : feed_(in, std::move(source), std::move(sites), sources, frame, framing) {}

RecordedFeed unitFeed(Recording& unit) {
  RecordedFeed f(std::move(unit.scans), std::move(unit.references), true, std::move(unit.north));
  unit.scans.clear();
  unit.references.clear();
  unit.north.clear();
  return f;
}

bool AsterixStreamFeed::next(FeedItem& item) {
  while (!items_.next(item)) {
    // The unit's scans and references, each list in time order, merged.
    if (!feed_.next(unit_)) return false;
    items_ = unitFeed(unit_);
  }
  return true;
}

ReorderFeed::ReorderFeed(Feed& source, double max_latency_s, std::size_t max_held)
    : source_(source), max_latency_s_(max_latency_s), max_held_(max_held) {
  if (!(std::isfinite(max_latency_s) && max_latency_s >= 0.0))
    throw InputError("max_latency_s",
                     "must be a number of seconds >= 0, got " + std::to_string(max_latency_s));
  if (max_held < 1) throw InputError("max_held", "must be at least 1, got 0");
}

bool ReorderFeed::next(FeedItem& item) {
  while (!ended_ &&
         (held_.empty() || newest_s_ - std::get<0>(held_.begin()->first) < max_latency_s_)) {
    if (held_.size() >= max_held_) {
      ++counts_.forced;
      break;
    }
    FeedItem in;
    if (!source_.next(in)) {
      ended_ = true;
      break;
    }
    ++counts_.items;
    // Too late to be put in its place; or a time that orders nothing (the pipeline refuses it).
    if (in.time_s < released_s_ || !std::isfinite(in.time_s)) {
      if (std::isfinite(in.time_s)) ++counts_.late;
      item = std::move(in);
      return true;
    }
    if (in.time_s < newest_s_) ++counts_.reordered;
    newest_s_ = std::max(newest_s_, in.time_s);
    const Key key{in.time_s, in.scan ? 2 : (in.north ? 1 : 0),
                  in.scan ? in.scan->radar : (in.north ? *in.north : RadarIndex{-1}),
                  counts_.items};
    held_.emplace(key, std::move(in));
  }
  if (held_.empty()) return false;
  auto first = held_.begin();
  item = std::move(first->second);
  released_s_ = std::max(released_s_, std::get<0>(first->first));
  held_.erase(first);
  return true;
}

MergedFeed::MergedFeed(std::vector<std::unique_ptr<Feed>> feeds)
    : feeds_(std::move(feeds)), heads_(feeds_.size()) {}

bool MergedFeed::next(FeedItem& item) {
  auto pull = [&](std::size_t i) {
    FeedItem f;
    if (feeds_[i]->next(f))
      heads_[i] = std::move(f);
    else
      heads_[i].reset();
  };
  if (!started_) {
    for (std::size_t i = 0; i < feeds_.size(); ++i) pull(i);
    started_ = true;
  }
  std::size_t best = heads_.size();
  for (std::size_t i = 0; i < heads_.size(); ++i)
    if (heads_[i] && (best == heads_.size() || heads_[i]->time_s < heads_[best]->time_s)) best = i;
  if (best == heads_.size()) return false;
  item = std::move(*heads_[best]);
  pull(best);
  return true;
}

bool MergedFeed::labelled() const {
  for (const auto& f : feeds_)
    if (!f->labelled()) return false;
  return !feeds_.empty();
}

}  // namespace radreg::pipeline
