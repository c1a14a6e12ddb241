#include "radreg/engine/bounds.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const AdditivePolarBias kModel;

struct TableRow {
  int baseline_km;
  double st[3];  // static CRLB / sigma: range, azimuth, elevation
  double dy[3];  // dynamic CRLB / sigma
};

// docs/model.md, sec. 4 (from the registration-model notes). The notes' values belong to the
// radar at (-L/2, 0, 0), which is R1 in the shipped files; the radar at +L/2 differs by up to
// 3 % at 15 km, since the targets are not symmetric about the baseline.
constexpr TableRow kTable[] = {
    {1, {1.95, 0.47, 1.36}, {0.110, 0.47, 0.067}},  {2, {0.98, 0.24, 0.68}, {0.110, 0.24, 0.067}},
    {3, {0.66, 0.16, 0.46}, {0.110, 0.16, 0.067}},  {5, {0.41, 0.10, 0.28}, {0.108, 0.10, 0.066}},
    {10, {0.22, 0.05, 0.14}, {0.102, 0.05, 0.062}}, {15, {0.15, 0.04, 0.10}, {0.094, 0.04, 0.058}},
};

// The static column and the dynamic azimuth are printed with 2 decimals, the dynamic range
// and elevation with 3: allow one unit of the last printed digit (half for the table's
// rounding, half for ours).
constexpr double kStaticTol = 0.01;
constexpr double kDynamicTol[3] = {0.001, 0.01, 0.001};

class BoundsTable : public ::testing::TestWithParam<TableRow> {};

TEST_P(BoundsTable, MatchesTheNotes) {
  const TableRow row = GetParam();
  const sim::Scenario sc = sim::loadScenario(
      test::scenarioPath("paper-4.2-L" + std::to_string(row.baseline_km) + "km.yaml"));
  const auto sites = sc.sites();
  const auto tracks = sc.truthTracks();
  const BiasEstimate st = solveBias(staticCrlbInformation(sites, tracks, kModel), sites);
  const BiasEstimate dy = solveBias(dynamicCrlbInformation(sites, tracks, kModel), sites);
  ASSERT_EQ(st.status, SolveStatus::kObservable);
  ASSERT_EQ(dy.status, SolveStatus::kObservable);
  for (int k = 0; k < 3; ++k) {
    const double s = sites[0].sigma[k];
    EXPECT_NEAR(st.sigma[k] / s, row.st[k], kStaticTol) << biasComponentName(k);
    EXPECT_NEAR(dy.sigma[k] / s, row.dy[k], kDynamicTol[k]) << biasComponentName(k);
    // The motion model can only add information.
    EXPECT_LE(dy.sigma[k], st.sigma[k] * (1.0 + 1e-9));
    EXPECT_LE(dy.sigma[3 + k], st.sigma[3 + k] * (1.0 + 1e-9));
  }
}

INSTANTIATE_TEST_SUITE_P(PaperScenario, BoundsTable, ::testing::ValuesIn(kTable));

TEST(Bounds, StaticInformationEqualsPseudoMeasurementInformationForTwoRadars) {
  // Eq. 10: for two radars the Schur complement of the position is H'(R1 + R2)^-1 H exactly,
  // which is why the pseudo-measurement can be efficient.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("paper-4.2-L3km.yaml"));
  const auto sites = sc.sites();
  const auto tracks = sc.truthTracks();
  const BiasInformation st = staticCrlbInformation(sites, tracks, kModel);
  PairMat Y = PairMat::Zero();
  for (int k = 0; k < sc.numScans(); ++k) {
    for (const auto& t : sc.targets) {
      const Vec3 p = t.positionAt(sc.scanTime(k));
      const Vec3 ya = polarFromEnu(p - sites[0].position);
      const Vec3 yb = polarFromEnu(p - sites[1].position);
      const PairLinearization lin = linearizePair(sites[0], sites[1], kModel, ya, yb,
                                                  PairVec::Zero(), JacobianPoint::kMeasured);
      Y += lin.H.transpose() * lin.R.inverse() * lin.H;
    }
  }
  EXPECT_LT((st.Y - MatX(Y)).norm(), 1e-9 * Y.norm());
}

TEST(Bounds, TargetSeenByOneRadarCarriesNoStaticInformation) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("paper-4.2-L3km.yaml"));
  TruthTrack lonely;
  for (int k = 0; k < 10; ++k)
    lonely.samples.push_back({0, 4.0 * k, Vec3(1000.0 * k, 50000, 3000)});
  const BiasInformation st = staticCrlbInformation(sc.sites(), {lonely}, kModel);
  EXPECT_EQ(st.Y.norm(), 0.0);
}

}  // namespace
}  // namespace radreg
