#include "radreg/engine/information.hpp"

#include <gtest/gtest.h>

#include <random>

#include "radreg/engine/target_scan.hpp"

namespace radreg {
namespace {

LocalInformation randomUnit(std::vector<RadarIndex> radars, std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  LocalInformation li;
  li.radars = std::move(radars);
  const int d = kBiasDim * static_cast<int>(li.radars.size());
  MatX A(d, d);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) A(i, j) = n(rng);
  li.Y = A * A.transpose();
  li.y = VecX(d);
  for (int i = 0; i < d; ++i) li.y[i] = n(rng);
  li.measurements = 3;
  return li;
}

TEST(BlockInformation, DenseEqualsTheDenseMergeOfTheSameUnits) {
  std::mt19937_64 rng(1);
  const std::vector<LocalInformation> units = {randomUnit({0, 2}, rng), randomUnit({1, 2, 4}, rng),
                                               randomUnit({0, 2}, rng), randomUnit({3, 4}, rng)};
  BlockInformation blocks(5);
  blocks.add(units, 1.0);
  BiasInformation dense(5);
  for (const LocalInformation& u : units) mergeLocal(u, dense);
  const BiasInformation got = blocks.dense();
  EXPECT_LT((got.Y - dense.Y).norm(), 1e-12 * dense.Y.norm());
  EXPECT_LT((got.y - dense.y).norm(), 1e-12 * dense.y.norm());
  EXPECT_EQ(got.measurements, 12);
  // Only the blocks that exist are kept: radar 0 sees 0 and 2.
  EXPECT_EQ(blocks.row(0).cols, (std::vector<RadarIndex>{0, 2}));
  EXPECT_EQ(blocks.row(2).cols, (std::vector<RadarIndex>{0, 1, 2, 4}));
}

TEST(BlockInformation, PatternVersionChangesOnlyWithNewBlocks) {
  std::mt19937_64 rng(2);
  BlockInformation blocks(4);
  blocks.add({randomUnit({0, 1}, rng)}, 1.0);
  const auto v1 = blocks.patternVersion();
  blocks.add({randomUnit({0, 1}, rng)}, 1.0);
  EXPECT_EQ(blocks.patternVersion(), v1);
  blocks.add({randomUnit({1, 3}, rng)}, 1.0);
  EXPECT_NE(blocks.patternVersion(), v1);
}

TEST(BlockInformation, SubtractingTheSameUnitsRestoresTheInformation) {
  std::mt19937_64 rng(3);
  BlockInformation blocks(3);
  blocks.add({randomUnit({0, 1, 2}, rng)}, 1.0);
  const BiasInformation before = blocks.dense();
  const std::vector<LocalInformation> more = {randomUnit({0, 2}, rng)};
  blocks.add(more, 1.0);
  blocks.add(more, -1.0);
  const BiasInformation after = blocks.dense();
  EXPECT_LT((after.Y - before.Y).norm(), 1e-12 * before.Y.norm());
  EXPECT_EQ(after.measurements, before.measurements);
}

TEST(BlockInformation, NormalizedTraceIsTheScaledDiagonal) {
  std::mt19937_64 rng(4);
  BlockInformation blocks(3);
  blocks.add({randomUnit({0, 2}, rng)}, 1.0);
  const VecX scale = VecX::LinSpaced(3 * kBiasDim, 1.0, 3.0 * kBiasDim);
  const BiasInformation d = blocks.dense();
  double expected = 0.0;
  for (int i = 0; i < 3 * kBiasDim; ++i) expected += d.Y(i, i) * scale[i] * scale[i];
  EXPECT_NEAR(blocks.normalizedTrace(scale), expected, 1e-12 * expected);
}

TEST(BlockInformation, AssignKeepsThePatternAndSumsTheGivenUnits) {
  std::mt19937_64 rng(5);
  const std::vector<LocalInformation> old = {randomUnit({0, 1}, rng), randomUnit({1, 3}, rng)};
  const std::vector<LocalInformation> now = {randomUnit({0, 2}, rng), randomUnit({0, 1}, rng)};
  BlockInformation blocks(4);
  blocks.add(old, 1.0);
  const auto v1 = blocks.patternVersion();
  blocks.assign({&now[1]});  // blocks (0, 1) exist: the pattern stays
  EXPECT_EQ(blocks.patternVersion(), v1);
  BiasInformation expected(4);
  mergeLocal(now[1], expected);
  BiasInformation got = blocks.dense();
  EXPECT_EQ((got.Y - expected.Y).norm(), 0.0);  // the old blocks are zero, not just small
  EXPECT_EQ((got.y - expected.y).norm(), 0.0);
  EXPECT_EQ(got.measurements, now[1].measurements);
  blocks.assign({&now[0], &now[1]});  // (0, 2) is new
  EXPECT_NE(blocks.patternVersion(), v1);
  mergeLocal(now[0], expected);
  got = blocks.dense();
  EXPECT_LT((got.Y - expected.Y).norm(), 1e-12 * expected.Y.norm());
  EXPECT_EQ(got.measurements, 6);
}

TEST(LocalInformation, NormalizedTraceOfUnitsIsTheTraceOfTheirSum) {
  std::mt19937_64 rng(6);
  const std::vector<LocalInformation> units = {randomUnit({0, 2}, rng), randomUnit({1, 2}, rng)};
  BlockInformation blocks(3);
  blocks.add(units, 1.0);
  const VecX scale = VecX::LinSpaced(3 * kBiasDim, 1.0, 3.0 * kBiasDim);
  EXPECT_NEAR(normalizedTrace(units, scale), blocks.normalizedTrace(scale),
              1e-12 * blocks.normalizedTrace(scale));
}

}  // namespace
}  // namespace radreg
