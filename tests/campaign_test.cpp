// sim/campaign and MonteCarloStudy: runs split over studies (as over processes) give the
// summary of one study; the campaign's task list and chunk sizes.
#include "radreg/sim/campaign.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "radreg/engine/error.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

Scenario load(const std::string& name) { return loadScenario(test::scenarioPath(name)); }

// One study per shipped scenario file, `runs` runs each on the serial path.
std::vector<MonteCarloStudy> studiesOf(const std::vector<std::string>& files, int runs) {
  std::vector<MonteCarloStudy> out;
  for (const std::string& f : files) {
    MonteCarloOptions o;
    o.runs = runs;
    o.threads = 1;
    out.emplace_back(load(f), o);
  }
  return out;
}

// Bitwise equal (NaN equals NaN): a summary reduced from unpacked runs is the same numbers.
void expectSame(double a, double b, const std::string& what) {
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": " << a << " vs " << b;
}

void expectSameSummary(const MonteCarloSummary& a, const MonteCarloSummary& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.runs, b.runs);
  expectSame(a.nees_mean, b.nees_mean, "nees_mean");
  EXPECT_EQ(a.nees_runs, b.nees_runs);
  expectSame(a.condition_median, b.condition_median, "condition_median");
  EXPECT_EQ(a.rank_min, b.rank_min);
  EXPECT_EQ(a.final_status_counts, b.final_status_counts);
  EXPECT_EQ(a.intake.received, b.intake.received);
  EXPECT_EQ(a.intake.used, b.intake.used);
  EXPECT_EQ(a.intake.rejected(), b.intake.rejected());
  ASSERT_EQ(a.radars.size(), b.radars.size());
  for (std::size_t r = 0; r < a.radars.size(); ++r) {
    expectSame(a.radars[r].position_rms_compensated_m, b.radars[r].position_rms_compensated_m,
               "position rms");
    for (int k = 0; k < kBiasDim; ++k) {
      const ComponentStats &x = a.radars[r].components[k], &y = b.radars[r].components[k];
      const std::string at = a.radars[r].id + " component " + std::to_string(k);
      expectSame(x.mean_estimate, y.mean_estimate, at + " mean");
      expectSame(x.rms_error, y.rms_error, at + " rms");
      expectSame(x.mean_sigma_over_sigma, y.mean_sigma_over_sigma, at + " sigma");
      expectSame(x.crlb_over_sigma, y.crlb_over_sigma, at + " crlb");
      expectSame(x.crlb_dynamic_over_sigma, y.crlb_dynamic_over_sigma, at + " dynamic crlb");
      expectSame(x.applied_fraction, y.applied_fraction, at + " applied");
    }
  }
  ASSERT_EQ(a.rms_over_sigma_series.rows(), b.rms_over_sigma_series.rows());
  ASSERT_EQ(a.rms_over_sigma_series.cols(), b.rms_over_sigma_series.cols());
  for (Eigen::Index i = 0; i < a.rms_over_sigma_series.size(); ++i)
    expectSame(a.rms_over_sigma_series.data()[i], b.rms_over_sigma_series.data()[i], "series");
  EXPECT_EQ(a.components.size(), b.components.size());
  EXPECT_EQ(a.edges.size(), b.edges.size());
  EXPECT_EQ(a.consistency.enabled, b.consistency.enabled);
  expectSame(a.consistency.alarm_rate, b.consistency.alarm_rate, "alarm rate");
  EXPECT_EQ(a.consistency.run0.tests.size(), b.consistency.run0.tests.size());
  EXPECT_EQ(a.motion.enabled, b.motion.enabled);
  expectSame(a.motion.mean_chi2_over_dof, b.motion.mean_chi2_over_dof, "motion chi2");
  EXPECT_EQ(a.association.enabled, b.association.enabled);
  expectSame(a.association.gospa_after, b.association.gospa_after, "gospa");
  expectSame(a.association.convergence_scans, b.association.convergence_scans, "convergence");
  EXPECT_EQ(a.association.counts.used, b.association.counts.used);
  EXPECT_EQ(a.association.pairs.size(), b.association.pairs.size());
  for (std::size_t i = 0; i < std::min(a.association.pairs.size(), b.association.pairs.size()); ++i)
    EXPECT_EQ(a.association.pairs[i].true_links, b.association.pairs[i].true_links);
  EXPECT_EQ(a.association.picture_run0.size(), b.association.picture_run0.size());
}

struct Case {
  const char* scenario;
  EstimatorKind kind;
  association::AssociationMode association;
};

class SplitRuns : public ::testing::TestWithParam<Case> {};

// Study A makes the even runs and B the odd ones; A takes B's packed results. Its summary is
// the one of all runs made in one study (the network fusion's edge tests, the motion test,
// the association scores and run 0's picture included).
TEST_P(SplitRuns, GiveTheSummaryOfOneStudy) {
  const Case c = GetParam();
  const Scenario sc = load(c.scenario);
  MonteCarloOptions o;
  o.runs = 6;
  o.threads = 1;
  o.estimator_kind = c.kind;
  o.association.mode = c.association;
  const MonteCarloSummary whole = runMonteCarlo(sc, o);
  MonteCarloStudy a(sc, o), b(sc, o);
  std::vector<int> odd;
  for (int k = 0; k < o.runs; ++k) {
    if (k % 2 == 0) {
      a.run(k);
    } else {
      b.run(k);
      odd.push_back(k);
    }
  }
  EXPECT_THROW((void)a.summary(), Error);  // the odd runs are missing
  a.unpack(b.pack(odd));
  expectSameSummary(a.summary(), whole);
}

INSTANTIATE_TEST_SUITE_P(Studies, SplitRuns,
                         ::testing::Values(Case{"network-4-short.yaml", EstimatorKind::kPseudo,
                                                association::AssociationMode::kTruth},
                                           Case{"paper-4.2-L1km-manoeuvring.yaml",
                                                EstimatorKind::kDynamic,
                                                association::AssociationMode::kTruth},
                                           Case{"association-small.yaml", EstimatorKind::kPseudo,
                                                association::AssociationMode::kEstimated}));

TEST(MonteCarloStudy, BytesThatAreNotRunResultsAreRefused) {
  const Scenario sc = load("paper-4.2-L2km.yaml");
  MonteCarloOptions o;
  o.runs = 3;
  o.threads = 1;
  MonteCarloStudy a(sc, o);
  a.run(1);
  const std::string bytes = a.pack({1});
  MonteCarloStudy b(sc, o);
  // Every truncation ends early or leaves a part that is not a run.
  for (std::size_t n = 1; n < bytes.size(); n += 7)
    EXPECT_THROW(b.unpack(std::string_view(bytes).substr(0, n)), Error) << n;
  // Random bytes: refused, never read past the message (the sanitizer builds check that).
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::string junk = bytes;
    for (int i = 0; i < 4; ++i) junk[rng() % junk.size()] = static_cast<char>(rng() & 0xff);
    try {
      b.unpack(junk);
    } catch (const Error&) {
    }
  }
  // A study of another size: the run index does not fit.
  o.runs = 1;
  MonteCarloStudy c(sc, o);
  EXPECT_THROW(c.unpack(bytes), Error);
}

TEST(Campaign, TasksAreTheStudiesRunsInOrder) {
  const Scenario sc = load("paper-4.2-L2km.yaml");
  std::vector<MonteCarloStudy> studies;
  for (int runs : {3, 1, 4}) {
    MonteCarloOptions o;
    o.runs = runs;
    studies.emplace_back(sc, o);
  }
  const Campaign c(std::move(studies));
  EXPECT_EQ(c.tasks(), 8);
  EXPECT_EQ(c.task(0), (std::pair<int, int>{0, 0}));
  EXPECT_EQ(c.task(2), (std::pair<int, int>{0, 2}));
  EXPECT_EQ(c.task(3), (std::pair<int, int>{1, 0}));
  EXPECT_EQ(c.task(4), (std::pair<int, int>{2, 0}));
  EXPECT_EQ(c.task(7), (std::pair<int, int>{2, 3}));
}

TEST(Campaign, ChunksCoverTheTasksShrinkAndKeepEveryThreadBusy) {
  for (int processes : {1, 2, 8, 64})
    for (int threads : {1, 2, 16}) {
      const std::int64_t total = 10000;
      std::int64_t left = total, last = total + 1;
      int chunks = 0;
      while (left > 0) {
        const std::int64_t n = chunkSize(left, processes, threads);
        ASSERT_GE(n, 1);
        EXPECT_LE(n, left);
        EXPECT_LE(n, last);  // non-increasing
        EXPECT_LE(n, 16 * threads);
        if (n < left) {
          EXPECT_GE(n, threads);
        }
        last = n;
        left -= n;
        ++chunks;
      }
      EXPECT_GT(chunks, processes) << processes << " " << threads;
    }
  EXPECT_EQ(chunkSize(0, 2, 1), 0);
}

// Two campaigns of the same studies, each making alternate chunks and taking the other's:
// every summary is the study's own `runMonteCarlo`.
TEST(Campaign, ChunksMadeInTwoCampaignsGiveEachStudysSummary) {
  const std::vector<std::string> files = {"paper-4.2-L2km.yaml", "network-4-short.yaml",
                                          "paper-4.3-L5km.yaml"};
  Campaign first(studiesOf(files, 5)), second(studiesOf(files, 5));
  std::int64_t t = 0;
  for (int chunk = 0; t < first.tasks(); ++chunk) {
    const std::int64_t n = chunkSize(first.tasks() - t, 2, 1);
    if (chunk % 2 == 0) {
      first.run(t, t + n, 2);
    } else {
      second.run(t, t + n, 1);
      first.unpack(second.pack(t, t + n));
    }
    t += n;
  }
  const std::vector<MonteCarloSummary> got = first.summaries(2);
  ASSERT_EQ(got.size(), files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    MonteCarloOptions o;
    o.runs = 5;
    o.threads = 2;
    SCOPED_TRACE(files[i]);
    expectSameSummary(got[i], runMonteCarlo(load(files[i]), o));
  }
  Campaign alone(studiesOf(files, 5));
  alone.runAll(2);
  const std::vector<MonteCarloSummary> all = alone.summaries(1);
  for (std::size_t i = 0; i < files.size(); ++i) expectSameSummary(all[i], got[i]);
}

// Rank 0 reduces each study as soon as its runs are in and frees them; the summaries are the
// same as reducing all at the end.
TEST(Campaign, StudiesReducedAsTheyCompleteGiveTheSameSummaries) {
  const std::vector<std::string> files = {"paper-4.2-L2km.yaml", "paper-4.3-L5km.yaml"};
  Campaign eager(studiesOf(files, 4)), late(studiesOf(files, 4));
  late.runAll(1);
  eager.run(0, 6, 1);  // study 0 and half of study 1
  EXPECT_EQ(eager.study(0).completed(), 4);
  EXPECT_EQ(eager.study(1).completed(), 2);
  eager.reduceCompleted();
  EXPECT_THROW((void)eager.study(0).summary(), Error);  // released
  EXPECT_THROW(eager.unpack(late.pack(0, 1)), Error);
  eager.reduceCompleted();  // study 1 is still under way: nothing
  eager.unpack(late.pack(6, 8));
  EXPECT_EQ(eager.study(1).completed(), 4);
  eager.unpack(late.pack(6, 8));  // twice: counted once
  EXPECT_EQ(eager.study(1).completed(), 4);
  const auto a = eager.summaries(2), b = late.summaries(1);
  for (std::size_t i = 0; i < a.size(); ++i) expectSameSummary(a[i], b[i]);
}

}  // namespace
}  // namespace radreg::sim
