#include "radreg/engine/network_estimator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "radreg/engine/error.hpp"
#include "radreg/engine/information.hpp"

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
  const std::size_t nk = nr - static_cast<std::size_t>(rejected);
  if (nk == 0) return;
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
  // Valid cooperative references by (target, position in the scan): the first one counts.
  std::vector<std::pair<std::uint64_t, std::size_t>> refs;
  for (std::size_t i = 0; i < scan.references.size(); ++i) {
    const ReferenceReport& r = scan.references[i];
    if (r.position.allFinite() && r.sigma_m > 0.0) refs.emplace_back(r.target, i);
  }
  std::sort(refs.begin(), refs.end());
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
}

TargetScans groupTargetScans(const Scan& scan, const std::vector<RadarSite>& sites,
                             IntakeCounts& intake, GroupingBuffer& order) {
  TargetScans out;
  groupTargetScans(scan, sites, intake, order, out);
  return out;
}

namespace {

LocalInformation& unitFor(std::map<std::vector<RadarIndex>, LocalInformation>& units,
                          std::vector<RadarIndex> radars) {
  auto it = units.find(radars);
  if (it == units.end()) {
    LocalInformation li;
    const auto n = static_cast<Eigen::Index>(kBiasDim * radars.size());
    li.Y = MatX::Zero(n, n);
    li.y = VecX::Zero(n);
    li.radars = radars;
    it = units.emplace(std::move(radars), std::move(li)).first;
  }
  return it->second;
}

std::vector<LocalInformation> values(std::map<std::vector<RadarIndex>, LocalInformation>& units) {
  std::vector<LocalInformation> out;
  out.reserve(units.size());
  for (auto& [key, li] : units) out.push_back(std::move(li));
  return out;
}

}  // namespace

std::vector<LocalInformation> ExactFusion::evaluate(const std::vector<RadarSite>& sites,
                                                    const BiasModel& model,
                                                    const TargetScans& target_scans,
                                                    const VecX& b_lin, JacobianPoint point) const {
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  for (std::size_t t = 0; t < target_scans.size(); ++t) {
    const auto radars = target_scans.radarsOf(t);
    addTargetScanInformation(sites, model, target_scans.reportsOf(t), target_scans.references[t],
                             b_lin, point, unitFor(units, {radars.begin(), radars.end()}));
  }
  return values(units);
}

std::vector<LocalInformation> NaivePairsFusion::evaluate(const std::vector<RadarSite>& sites,
                                                         const BiasModel& model,
                                                         const TargetScans& target_scans,
                                                         const VecX& b_lin,
                                                         JacobianPoint point) const {
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  for (std::size_t t = 0; t < target_scans.size(); ++t) {
    const auto reports = target_scans.reportsOf(t);
    for (std::size_t i = 0; i < reports.size(); ++i) {
      for (std::size_t j = i + 1; j < reports.size(); ++j) {
        const Report& a = *reports[i];
        const Report& b = *reports[j];
        const Vec6 bl = pairBiases(b_lin, a.radar, b.radar);
        const PairLinearization lin =
            linearizePair(sites[a.radar], sites[b.radar], model, a.polar, b.polar, bl, point, true,
                          a.extra_sigma_m * a.extra_sigma_m, b.extra_sigma_m * b.extra_sigma_m);
        LocalInformation& u = unitFor(units, {a.radar, b.radar});
        addPseudoMeasurement(lin, bl, u.Y, u.y);
        ++u.measurements;
      }
    }
  }
  return values(units);
}

void NetworkOptions::validate(std::size_t num_radars) const {
  if (max_iterations < 1)
    throw InputError("max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
  if (!(iteration_step > 0.0))
    throw InputError("iteration_step", "must be > 0, got " + std::to_string(iteration_step));
  if (!(relinearize_growth >= 0.0))
    throw InputError("relinearize_growth",
                     "must be >= 0, got " + std::to_string(relinearize_growth));
  if (lookahead < 1)
    throw InputError("lookahead", "must be >= 1, got " + std::to_string(lookahead));
  observability.validate();
  validatePriors(priors, num_radars);
  prior.validate(kBiasDim * static_cast<int>(num_radars));
}

NetworkEstimator::NetworkEstimator(std::vector<RadarSite> sites,
                                   std::shared_ptr<const BiasModel> model,
                                   std::shared_ptr<const ScanFusion> fusion, NetworkOptions options)
    : sites_(std::move(sites)),
      model_(std::move(model)),
      fusion_(std::move(fusion)),
      options_(std::move(options)) {
  validateSites(sites_);
  options_.validate(sites_.size());
  if (!model_) throw InputError("model", "a bias model is required");
  if (!fusion_) throw InputError("fusion", "a fusion strategy is required");
  const int m = static_cast<int>(sites_.size());
  info_ = BlockInformation(m);
  b_lin_ = VecX::Zero(info_.dim());
  fixed_ = referenceMask(options_.priors, info_.dim());
}

BiasInformation NetworkEstimator::withPriors(const BiasInformation& info) const {
  BiasInformation out = info;
  const BiasInformation p = priorTerm(options_.priors, options_.prior, info.dim());
  out.Y += p.Y;
  out.y += p.y;
  return out;
}

BiasInformation NetworkEstimator::information() const {
  BiasInformation out(static_cast<int>(sites_.size()));
  for (const auto& [radars, li] : units_) mergeLocal(li, out);
  return out;
}

BiasEstimate NetworkEstimator::estimate() const {
  return solveBias(withPriors(information()), sites_, fixed_, options_.observability);
}

struct NetworkEstimator::SolveCache {
  std::vector<int> slot;  // free component -> row of the reduced system, -1 if fixed
  int size = 0;
  VecX scale;
  // The priors' information, noise-normalised over the reduced system's rows (lower triangle
  // for the factorisation, full for the product), and their information vector.
  Eigen::SparseMatrix<double> prior_lower, prior_full;
  VecX prior_y;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  std::uint64_t analyzed_version = ~std::uint64_t{0};
  bool factorized = false;  // ldlt holds a factorisation usable as a preconditioner
  bool refresh = false;     // the last iterative solve was slow: factorise next time
  VecX full_in, full_out;   // scratch of the product
};

NetworkEstimator::NetworkEstimator(NetworkEstimator&&) noexcept = default;
NetworkEstimator& NetworkEstimator::operator=(NetworkEstimator&&) noexcept = default;
NetworkEstimator::~NetworkEstimator() = default;

bool NetworkEstimator::linearizationSolve(VecX& b) {
  if (!solve_) {
    solve_ = std::make_unique<SolveCache>();
    const int n = info_.dim();
    solve_->slot.assign(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i)
      if (!fixed_[i]) solve_->slot[i] = solve_->size++;
    solve_->scale = noiseScale(sites_);
    const BiasInformation p = priorTerm(options_.priors, options_.prior, n);
    solve_->prior_y = p.y;
    std::vector<Eigen::Triplet<double>> lower, full;
    const VecX& s = solve_->scale;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int si = solve_->slot[i], sj = solve_->slot[j];
        if (p.Y(i, j) == 0.0 || si < 0 || sj < 0) continue;
        full.emplace_back(si, sj, p.Y(i, j) * s[i] * s[j]);
        if (si >= sj) lower.emplace_back(si, sj, p.Y(i, j) * s[i] * s[j]);
      }
    solve_->prior_lower.resize(solve_->size, solve_->size);
    solve_->prior_lower.setFromTriplets(lower.begin(), lower.end());
    solve_->prior_full.resize(solve_->size, solve_->size);
    solve_->prior_full.setFromTriplets(full.begin(), full.end());
  }
  SolveCache& c = *solve_;
  const VecX& s = c.scale;
  const int radars = info_.numRadars();
  // Largest normalised diagonal, for the ridge.
  double dmax = 0.0;
  for (int r = 0; r < radars; ++r) {
    const auto& row = info_.row(r);
    const auto it = std::lower_bound(row.cols.begin(), row.cols.end(), r);
    const bool has = it != row.cols.end() && *it == r;
    for (int k = 0; k < kBiasDim; ++k) {
      const int g = biasOffset(r) + k;
      if (c.slot[g] < 0) continue;
      const double d =
          has ? row.blocks[static_cast<std::size_t>(it - row.cols.begin())](k, k) : 0.0;
      dmax = std::max(dmax, d * s[g] * s[g] + c.prior_full.coeff(c.slot[g], c.slot[g]));
    }
  }
  if (!(dmax > 0.0)) return false;
  const double ridge = 1e-9 * dmax;
  const int n = info_.dim();
  VecX rhs(c.size);
  for (int i = 0; i < n; ++i)
    if (c.slot[i] >= 0) rhs[c.slot[i]] = s[i] * (info_.y()[i] + c.prior_y[i]);
  auto finish = [&](const VecX& x) {
    b = VecX::Zero(n);
    for (int i = 0; i < n; ++i)
      if (c.slot[i] >= 0) b[i] = s[i] * x[c.slot[i]];
    return b.allFinite();
  };
  VecX x;
  if (c.factorized && !c.refresh && iterativeSolve(rhs, ridge, b_lin_, c, x)) return finish(x);
  // Factorise: the lower triangle (SimplicialLDLT reads only it), with every diagonal entry
  // present so that the pattern depends on the blocks only.
  c.triplets.clear();
  for (int i = 0; i < n; ++i)
    if (c.slot[i] >= 0) c.triplets.emplace_back(c.slot[i], c.slot[i], ridge);
  for (int k = 0; k < c.prior_lower.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(c.prior_lower, k); it; ++it)
      c.triplets.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  for (int ra = 0; ra < radars; ++ra) {
    const auto& row = info_.row(ra);
    for (std::size_t bi = 0; bi < row.cols.size() && row.cols[bi] <= ra; ++bi) {
      const int rb = row.cols[bi];
      const Mat3& blk = row.blocks[bi];
      for (int i = 0; i < kBiasDim; ++i)
        for (int j = 0; j < kBiasDim; ++j) {
          const int gi = biasOffset(ra) + i, gj = biasOffset(rb) + j;
          if (gj > gi || c.slot[gi] < 0 || c.slot[gj] < 0) continue;
          c.triplets.emplace_back(c.slot[gi], c.slot[gj], blk(i, j) * s[gi] * s[gj]);
        }
    }
  }
  c.A.resize(c.size, c.size);
  c.A.setFromTriplets(c.triplets.begin(), c.triplets.end());
  if (c.analyzed_version != info_.patternVersion()) {
    c.ldlt.analyzePattern(c.A);
    c.analyzed_version = info_.patternVersion();
  }
  c.ldlt.factorize(c.A);
  c.factorized = c.ldlt.info() == Eigen::Success;
  c.refresh = false;
  if (!c.factorized) return false;
  return finish(c.ldlt.solve(rhs));
}

bool NetworkEstimator::iterativeSolve(const VecX& rhs, double ridge, const VecX& start,
                                      SolveCache& c, VecX& x) const {
  // Preconditioned conjugate gradients on the normalised system, preconditioned by the last
  // factorisation and started at the current linearisation point. Between solves the
  // information grows by about relinearize_growth, so the old factor is a close inverse and a
  // few iterations reach the direct solution; the product uses the blocks directly.
  const int n = info_.dim(), m = c.size;
  const VecX& s = c.scale;
  auto product = [&](const VecX& v, VecX& out) {  // out = A v, reduced coordinates
    c.full_in.setZero(n);
    for (int i = 0; i < n; ++i)
      if (c.slot[i] >= 0) c.full_in[i] = s[i] * v[c.slot[i]];
    c.full_out.setZero(n);
    for (int ra = 0; ra < info_.numRadars(); ++ra) {
      const auto& row = info_.row(ra);
      Vec3 acc = Vec3::Zero();
      for (std::size_t bi = 0; bi < row.cols.size(); ++bi)
        acc += row.blocks[bi] * c.full_in.segment<kBiasDim>(biasOffset(row.cols[bi]));
      c.full_out.segment<kBiasDim>(biasOffset(ra)) = acc;
    }
    out = c.prior_full * v + ridge * v;
    for (int i = 0; i < n; ++i)
      if (c.slot[i] >= 0) out[c.slot[i]] += s[i] * c.full_out[i];
  };
  x.resize(m);
  for (int i = 0; i < n; ++i)
    if (c.slot[i] >= 0) x[c.slot[i]] = start[i] / s[i];
  VecX r, Ap;
  product(x, Ap);
  r = rhs - Ap;
  // Converged when the error's energy norm (r' P r, P ~ A^-1) is 1e-10 of the solution's
  // (rhs' P rhs): that bounds the error along the weakest (gauge) directions as well.
  const double target = 1e-20 * rhs.dot(c.ldlt.solve(rhs));
  VecX z = c.ldlt.solve(r);
  double rz = r.dot(z);
  VecX p = z;
  constexpr int kMaxIterations = 20, kSlow = 8;
  int it = 0;
  while (rz > target && it < kMaxIterations) {
    ++it;
    product(p, Ap);
    const double pAp = p.dot(Ap);
    if (!(pAp > 0.0)) return false;
    const double alpha = rz / pAp;
    x += alpha * p;
    r -= alpha * Ap;
    z = c.ldlt.solve(r);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  if (!(rz <= target)) return false;
  c.refresh = it > kSlow;
  return true;
}

void NetworkEstimator::addScan(const Scan& scan) {
  groupTargetScans(scan, sites_, intake_, order_, scan_targets_, fusion_->parallel());
  update(scan_targets_, nullptr);
}

bool NetworkEstimator::solveExpected(int ahead) const {
  if (!options_.relinearize) return false;
  return !(trace_at_solve_ > 0.0) ||
         trace_ + ahead * last_trace_ > (1.0 + options_.relinearize_growth) * trace_at_solve_;
}

void NetworkEstimator::addScans(std::span<const Scan> scans) {
  const Parallel& par = fusion_->parallel();
  const auto depth = static_cast<std::size_t>(options_.lookahead);
  const bool pipelined = par.concurrency() >= 2 && depth >= 2;
  if (pipelined && slots_.size() < depth) slots_.resize(depth);
  // Spent units go back to the thread that allocated them, to be freed there. Freed by the
  // thread that ran the update, each block would take the allocating thread's malloc arena
  // lock while that thread allocates the next scan's units under it: the two contend for
  // as long as an evaluation (docs/model.md sec. 9).
  std::mutex spent_mutex;
  std::vector<std::pair<std::thread::id, std::vector<LocalInformation>>> spent;
  auto freeOwnSpent = [&] {
    std::vector<std::vector<LocalInformation>> own;
    const std::thread::id me = std::this_thread::get_id();
    {
      const std::lock_guard lock(spent_mutex);
      std::erase_if(spent, [&](auto& entry) {
        if (entry.first != me) return false;
        own.push_back(std::move(entry.second));
        return true;
      });
    }
  };  // `own` freed here, outside the lock
  // Scan `grouped` (if < scans.size()) is already grouped in next_: during the re-solve that
  // ends a run, which its evaluation has to wait for, the other thread groups it.
  std::size_t grouped = scans.size();
  for (std::size_t k = 0; k < scans.size();) {
    if (!pipelined) {
      addScan(scans[k++]);
      continue;
    }
    // The run: scans k .. k + r - 1, up to and including the next one expected to re-solve.
    std::size_t r = 1;
    while (k + r < scans.size() && !solveExpected(static_cast<int>(r))) ++r;
    // Each scan grouped and evaluated at the run's point, serially in one task (its data
    // stays on one core), while the updates run in scan order as the evaluations come in.
    const VecX b_spec = b_lin_;
    const std::span<const Scan> run = scans.subspan(k, r);
    par.pipeline(
        r, depth,
        [&](std::size_t i) {
          freeOwnSpent();
          BatchSlot& s = slots_[i % depth];
          s.counts = IntakeCounts{};
          s.units.clear();
          s.owner = std::this_thread::get_id();
          // The last scan of a run is split across the threads: nothing follows it for
          // the other thread to take up, so alone it would leave that thread waiting.
          const Parallel& inner = i + 1 == r ? par : serialParallel();
          if (k + i == grouped) {
            std::swap(s.counts, next_.counts);
            std::swap(s.order, next_.order);
            std::swap(s.target_scans, next_.target_scans);
          } else {
            groupTargetScans(run[i], sites_, s.counts, s.order, s.target_scans, inner);
          }
          if (!s.target_scans.empty())
            s.units = fusion_->evaluateOn(sites_, *model_, s.target_scans, b_spec,
                                          options_.jacobian, inner);
        },
        [&](std::size_t i) {
          BatchSlot& s = slots_[i % depth];
          intake_ += s.counts;
          // A scan's information stands if the ones before it left the point where it was.
          const bool stands = b_lin_ == b_spec;
          if (!stands) ++batch_.re_evaluated;
          if (k + i == grouped) ++batch_.grouped_ahead;
          std::vector<LocalInformation>* const evaluated = stands ? &s.units : nullptr;
          const std::size_t after = k + r;
          if (i + 1 < r || after >= scans.size()) {
            update(s.target_scans, evaluated);
          } else {
            // Two jobs side by side: the update (the re-solve) and the next run's first
            // scan's grouping, for the thread that would otherwise wait for the re-solve.
            par.forRange(2, 1, [&](std::size_t begin, std::size_t end) {
              for (std::size_t job = begin; job < end; ++job) {
                if (job == 0) {
                  update(s.target_scans, evaluated);
                } else {
                  next_.counts = IntakeCounts{};
                  groupTargetScans(scans[after], sites_, next_.counts, next_.order,
                                   next_.target_scans, serialParallel());
                }
              }
            });
            grouped = after;
          }
          {
            const std::lock_guard lock(spent_mutex);
            spent.emplace_back(s.owner, std::move(s.units));
          }
          // The block sums the run's last scan will re-solve on, built while the other
          // thread still evaluates that scan rather than after it, when nothing is left to
          // overlap them (the same sums either way).
          if (i + 2 == r) ensureBlockInformation();
        });
    batch_.pipelined += static_cast<std::int64_t>(r);
    k += r;
  }
}

void NetworkEstimator::ensureBlockInformation() {
  if (info_current_) return;
  info_.assign(unit_list_, fusion_->parallel());  // each row in radar-set order: deterministic
  info_current_ = true;
}

void NetworkEstimator::update(const TargetScans& target_scans,
                              std::vector<LocalInformation>* evaluated) {
  if (target_scans.empty()) return;
  const Parallel& par = fusion_->parallel();
  const VecX scale = noiseScale(sites_);
  std::vector<LocalInformation> units;
  double units_trace = 0.0;
  for (int iter = 1;; ++iter) {
    if (iter == 1 && evaluated)
      units = std::move(*evaluated);
    else
      units = fusion_->evaluate(sites_, *model_, target_scans, b_lin_, options_.jacobian);
    units_trace = normalizedTrace(units, scale);
    if (!options_.relinearize) break;
    const double trace = trace_ + units_trace;
    if (iter == 1 && trace_at_solve_ > 0.0 &&
        trace <= (1.0 + options_.relinearize_growth) * trace_at_solve_)
      break;
    trace_at_solve_ = trace;
    // Iterated update: re-linearise this scan at the estimate that includes it (Pitfall 2).
    ensureBlockInformation();
    info_.add(units, 1.0, par);  // each row in unit order: deterministic
    VecX b_new;
    const bool solved = linearizationSolve(b_new);
    if (!solved) break;
    const double step = (b_new - b_lin_).cwiseQuotient(scale).cwiseAbs().maxCoeff();
    b_lin_ = b_new;
    if (step <= options_.iteration_step || iter >= options_.max_iterations) break;
    info_.add(units, -1.0, par);  // info_ the sum of units_ again, for the next iteration
  }
  last_trace_ = units_trace;
  trace_ += last_trace_;
  info_current_ = false;  // units_ changes below (and info_ may still hold this scan's units)
  accumulateUnits(units);
  if (evaluated) *evaluated = std::move(units);  // spent: the caller frees them
}

std::size_t NetworkEstimator::RadarSetHash::operator()(
    const std::vector<RadarIndex>& radars) const {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
  for (RadarIndex r : radars) h = (h ^ static_cast<std::uint32_t>(r)) * 0x100000001b3ULL;
  return static_cast<std::size_t>(h ^ (h >> 32));
}

NetworkEstimator::State NetworkEstimator::state() const {
  State s;
  for (const auto& [radars, li] : units_) s.units.push_back(li);
  s.linearization_point = b_lin_;
  s.trace = trace_;
  s.last_trace = last_trace_;
  s.trace_at_solve = trace_at_solve_;
  s.intake = intake_;
  s.batch = batch_;
  return s;
}

void NetworkEstimator::restore(const State& state) {
  const int m = static_cast<int>(sites_.size());
  checkVector("linearization_point", state.linearization_point, kBiasDim * m);
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  for (std::size_t u = 0; u < state.units.size(); ++u) {
    const LocalInformation& li = state.units[u];
    checkLocalInformation("units[" + std::to_string(u) + "]", li, m);
    if (!units.emplace(li.radars, li).second)
      throw InputError("units[" + std::to_string(u) + "].radars", "a radar set given twice");
  }
  for (const double t : {state.trace, state.last_trace, state.trace_at_solve})
    if (!(std::isfinite(t) && t >= 0.0))
      throw InputError("trace", "must be finite and >= 0, got " + std::to_string(t));
  state.intake.validate("intake");
  units_ = std::move(units);
  unit_index_.clear();
  unit_list_.clear();
  for (auto& [radars, li] : units_) {
    unit_index_.emplace(radars, &li);
    unit_list_.push_back(&li);
  }
  info_ = BlockInformation(m);
  info_current_ = false;
  ensureBlockInformation();
  b_lin_ = state.linearization_point;
  trace_ = state.trace;
  last_trace_ = state.last_trace;
  trace_at_solve_ = state.trace_at_solve;
  intake_ = state.intake;
  batch_ = state.batch;
  solve_.reset();
}

void NetworkEstimator::accumulateUnits(std::vector<LocalInformation>& units) {
  // Lookups in parallel (the index is only read), insertions of new radar sets serially, then
  // each unit's sum in parallel: every total is written by one task.
  const Parallel& par = fusion_->parallel();
  std::vector<LocalInformation*> slot(units.size(), nullptr);
  par.forRange(units.size(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t u = begin; u < end; ++u) {
      const auto it = unit_index_.find(units[u].radars);
      if (it != unit_index_.end()) slot[u] = it->second;
    }
  });
  bool inserted = false;
  for (std::size_t u = 0; u < units.size(); ++u)
    if (!slot[u]) {
      std::vector<RadarIndex> key = units[u].radars;
      const auto it = units_.emplace(std::move(key), std::move(units[u])).first;
      unit_index_.emplace(it->first, &it->second);
      inserted = true;
    }
  if (inserted) {
    unit_list_.clear();
    for (const auto& [radars, li] : units_) unit_list_.push_back(&li);
  }
  par.forRange(units.size(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t u = begin; u < end; ++u) {
      if (!slot[u]) continue;
      slot[u]->Y += units[u].Y;
      slot[u]->y += units[u].y;
      slot[u]->measurements += units[u].measurements;
    }
  });
}

}  // namespace radreg
