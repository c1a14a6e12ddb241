// The state file's parts of the tracked path: the local trackers and the association front
// end, written to JSON and read back with their fields checked.
#include <limits>

#include "detail/state_io_tracks.hpp"

#include "radreg/engine/error.hpp"

namespace radreg::pipeline::detail {

namespace {

json trackReport(const association::LocalTrackReport& r) {
  return {{"time_s", r.time_s},
          {"radar", r.radar},
          {"local_id", r.local_id},
          {"state", vec(r.state)},
          {"covariance", mat(r.covariance)},
          {"polar", vec(r.polar)}};
}

}  // namespace

RadarIndex readRadarIndex(const Reader& r) {
  return static_cast<RadarIndex>(r.smallInt(0, std::numeric_limits<RadarIndex>::max()));
}

json trackerJson(const association::LocalTracker::State& t) {
  json tracks = json::array();
  for (const auto& k : t.tracks)
    tracks.push_back({{"id", k.id},
                      {"time_s", k.time_s},
                      {"x", vec(k.x)},
                      {"P", mat(k.P)},
                      {"hits", k.hits},
                      {"misses", k.misses},
                      {"age", k.age},
                      {"confirmed", k.confirmed}});
  return {{"next_id", t.next_id}, {"tracks", std::move(tracks)}};
}

json frontEndJson(const association::AssociationFrontEnd::State& f) {
  json tracks = json::array(), links = json::array(), divs = json::array(), last = json::array(),
       period = json::array();
  for (const auto& t : f.tracks)
    tracks.push_back({{"latest", trackReport(t.latest)}, {"used", t.used}, {"partner", t.partner}});
  for (const auto& l : f.links)
    links.push_back({l.ra, l.rb, l.ia, l.ib, l.hits, l.misses, l.isolated_hits, l.confirmed});
  for (const auto& d : f.divergences)
    divs.push_back({{"time_s", d.time_s},
                    {"radar", d.radar},
                    {"statistic", d.statistic},
                    {"threshold", d.threshold}});
  json labels = json::array();
  for (const auto& [k, l] : f.labels) labels.push_back({k.first, k.second, l});
  for (const double t : f.last_batch_s) last.push_back(extended(t));
  for (const double t : f.period_s) period.push_back(extended(t));
  const auto& c = f.counts;
  return {{"tracks", std::move(tracks)},
          {"last_batch_s", std::move(last)},
          {"period_s", std::move(period)},
          {"links", std::move(links)},
          {"b_hat", vec(f.b_hat)},
          {"b0", vec(f.b0)},
          {"P_b", mat(f.P_b)},
          {"divergences", std::move(divs)},
          {"restart_pending", f.restart_pending},
          {"last_time_s", extended(f.last_time_s)},
          {"counts",
           {{"received", c.received},
            {"used", c.used},
            {"unassociated", c.unassociated},
            {"not_aligned", c.not_aligned},
            {"rejected_inconsistent", c.rejected_inconsistent},
            {"rejected_invalid", c.rejected_invalid},
            {"rejected_geometry", c.rejected_geometry},
            {"rejected_unknown_radar", c.rejected_unknown_radar},
            {"rejected_out_of_order", c.rejected_out_of_order},
            {"rejected_duplicate", c.rejected_duplicate},
            {"pending", c.pending}}},
          {"labels", std::move(labels)},
          {"next_label", f.next_label}};
}

association::LocalTracker::State readTracker(const Reader& r) {
  r.object({"next_id", "tracks"});
  association::LocalTracker::State s;
  s.next_id = r.at("next_id").unsignedInteger();
  const Reader tracks = r.at("tracks");
  for (std::size_t i = 0, n = tracks.size(); i < n; ++i) {
    const Reader t = tracks.at(i);
    t.object({"id", "time_s", "x", "P", "hits", "misses", "age", "confirmed"});
    association::LocalTrack k;
    k.id = t.at("id").unsignedInteger();
    k.time_s = t.at("time_s").number();
    k.x = t.at("x").fixed<6>();
    k.P = fixedMatrix<6, 6>(t.at("P"));
    k.hits = t.at("hits").smallInt(0, std::numeric_limits<int>::max());
    k.misses = t.at("misses").smallInt(0, std::numeric_limits<int>::max());
    k.age = t.at("age").smallInt(0, std::numeric_limits<int>::max());
    k.confirmed = t.at("confirmed").boolean();
    s.tracks.push_back(k);
  }
  return s;
}

std::vector<std::pair<std::pair<RadarIndex, std::uint64_t>, std::uint64_t>> readTrackLabels(
    const Reader& labels) {
  std::vector<std::pair<std::pair<RadarIndex, std::uint64_t>, std::uint64_t>> out;
  for (std::size_t i = 0, n = labels.size(); i < n; ++i) {
    const Reader l = labels.at(i);
    if (l.size() != 3) l.fail("must be [radar, local_id, label]");
    out.push_back({{readRadarIndex(l.at(std::size_t{0})), l.at(1).unsignedInteger()},
                   l.at(2).unsignedInteger()});
  }
  return out;
}

namespace {

association::AssociationFrontEnd::State::TrackEntry readTrackEntry(const Reader& t) {
  t.object({"latest", "used", "partner"});
  association::AssociationFrontEnd::State::TrackEntry e;
  const Reader l = t.at("latest");
  l.object({"time_s", "radar", "local_id", "state", "covariance", "polar"});
  e.latest.time_s = l.at("time_s").number();
  e.latest.radar = readRadarIndex(l.at("radar"));
  e.latest.local_id = l.at("local_id").unsignedInteger();
  e.latest.state = l.at("state").fixed<6>();
  e.latest.covariance = fixedMatrix<6, 6>(l.at("covariance"));
  e.latest.polar = l.at("polar").fixed<3>();
  e.used = t.at("used").boolean();
  e.partner = t.at("partner").boolean();
  return e;
}

association::AssociationFrontEnd::State::LinkEntry readLink(const Reader& l) {
  constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
  if (l.size() != 8) l.fail("must be [ra, rb, ia, ib, hits, misses, isolated_hits, confirmed]");
  association::AssociationFrontEnd::State::LinkEntry e;
  e.ra = readRadarIndex(l.at(std::size_t{0}));
  e.rb = readRadarIndex(l.at(1));
  e.ia = l.at(2).unsignedInteger();
  e.ib = l.at(3).unsignedInteger();
  e.hits = l.at(4).smallInt(0, kIntMax);
  e.misses = l.at(5).smallInt(0, kIntMax);
  e.isolated_hits = l.at(6).smallInt(0, kIntMax);
  e.confirmed = l.at(7).boolean();
  return e;
}

association::Divergence readDivergence(const Reader& d) {
  d.object({"time_s", "radar", "statistic", "threshold"});
  association::Divergence v;
  v.time_s = d.at("time_s").number();
  v.radar = readRadarIndex(d.at("radar"));
  v.statistic = d.at("statistic").number();
  v.threshold = d.at("threshold").number();
  return v;
}

association::FrontEndCounts readFrontEndCounts(const Reader& c) {
  c.object({"received", "used", "unassociated", "not_aligned", "rejected_inconsistent",
            "rejected_invalid", "rejected_geometry", "rejected_unknown_radar",
            "rejected_out_of_order", "rejected_duplicate", "pending"});
  association::FrontEndCounts n;
  n.received = c.at("received").integer();
  n.used = c.at("used").integer();
  n.unassociated = c.at("unassociated").integer();
  n.not_aligned = c.at("not_aligned").integer();
  n.rejected_inconsistent = c.at("rejected_inconsistent").integer();
  n.rejected_invalid = c.at("rejected_invalid").integer();
  n.rejected_geometry = c.at("rejected_geometry").integer();
  n.rejected_unknown_radar = c.at("rejected_unknown_radar").integer();
  n.rejected_out_of_order = c.at("rejected_out_of_order").integer();
  n.rejected_duplicate = c.at("rejected_duplicate").integer();
  n.pending = c.at("pending").integer();
  return n;
}

}  // namespace

association::AssociationFrontEnd::State readFrontEnd(const Reader& r) {
  r.object({"tracks", "last_batch_s", "period_s", "links", "b_hat", "b0", "P_b", "divergences",
            "restart_pending", "last_time_s", "counts", "labels", "next_label"});
  association::AssociationFrontEnd::State s;
  const Reader tracks = r.at("tracks");
  for (std::size_t i = 0, n = tracks.size(); i < n; ++i)
    s.tracks.push_back(readTrackEntry(tracks.at(i)));
  s.last_batch_s = r.at("last_batch_s").list<double>(&Reader::extendedNumber);
  s.period_s = r.at("period_s").list<double>(&Reader::extendedNumber);
  const Reader links = r.at("links");
  for (std::size_t i = 0, n = links.size(); i < n; ++i) s.links.push_back(readLink(links.at(i)));
  s.b_hat = r.at("b_hat").vector();
  s.b0 = r.at("b0").vector();
  s.P_b = r.at("P_b").matrix();
  const Reader divs = r.at("divergences");
  for (std::size_t i = 0, n = divs.size(); i < n; ++i)
    s.divergences.push_back(readDivergence(divs.at(i)));
  s.restart_pending = r.at("restart_pending").boolean();
  s.last_time_s = r.at("last_time_s").extendedNumber();
  s.counts = readFrontEndCounts(r.at("counts"));
  for (const auto& entry : readTrackLabels(r.at("labels"))) s.labels.push_back(entry);
  s.next_label = r.at("next_label").unsignedInteger();
  return s;
}

}  // namespace radreg::pipeline::detail

namespace radreg::pipeline::detail {

namespace {

json plotRow(double time_s, const Report& r) {
  return {time_s, r.radar, r.target, r.polar[0], r.polar[1], r.polar[2], r.extra_sigma_m};
}

std::pair<double, Report> readPlotRow(const Reader& row) {
  if (row.size() != 7)
    row.fail("must be [time_s, radar, target, range, azimuth, elevation, extra]");
  Report r;
  r.radar = readRadarIndex(row.at(1));
  r.target = row.at(2).unsignedInteger();
  for (std::size_t k = 0; k < 3; ++k) r.polar[static_cast<int>(k)] = row.at(3 + k).number();
  r.extra_sigma_m = row.at(6).number();
  return {row.at(std::size_t{0}).number(), r};
}

}  // namespace

json revolutionJson(const association::RevolutionSplitter::State& s) {
  json plots = json::array();
  const association::Revolution& o = s.open;
  for (std::size_t i = 0; i < o.reports.size(); ++i) {
    json row = plotRow(o.times[i], o.reports[i]);
    row[2] = o.labels[i];  // the report's label, as the feed gave it
    plots.push_back(std::move(row));
  }
  return {{"stamps", association::toString(s.stamps)}, {"open", std::move(plots)}};
}

association::RevolutionSplitter::State readRevolution(const Reader& r) {
  r.object({"stamps", "open"});
  association::RevolutionSplitter::State s;
  try {
    s.stamps = association::timeStampsFromString(r.at("stamps").string(), "stamps");
  } catch (const InputError& e) {
    r.at("stamps").fail(e.what());
  }
  const Reader open = r.at("open");
  for (std::size_t i = 0, n = open.size(); i < n; ++i) {
    auto [t, rep] = readPlotRow(open.at(i));
    s.open.times.push_back(t);
    s.open.labels.push_back(rep.target);
    rep.target = 0;
    s.open.reports.push_back(rep);
  }
  return s;
}

json heldPlotsJson(const std::vector<std::pair<double, Report>>& plots) {
  json out = json::array();
  for (const auto& [t, r] : plots) out.push_back(plotRow(t, r));
  return out;
}

std::vector<std::pair<double, Report>> readHeldPlots(const Reader& r) {
  std::vector<std::pair<double, Report>> out;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) out.push_back(readPlotRow(r.at(i)));
  return out;
}

}  // namespace radreg::pipeline::detail
