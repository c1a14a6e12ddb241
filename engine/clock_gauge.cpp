#include "detail/clock_gauge.hpp"

namespace radreg::detail {

std::vector<bool> removeClockGauge(BiasInformation& info, const std::vector<bool>& fixed,
                                   const VecX& scale, std::vector<bool>& anchors) {
  const int m = info.numRadars();
  std::vector<bool> relative(static_cast<std::size_t>(info.dim()), false);
  anchors = relative;
  std::vector<int> parent(static_cast<std::size_t>(m));
  for (int r = 0; r < m; ++r) parent[static_cast<std::size_t>(r)] = r;
  const auto find = [&](int r) {
    while (parent[static_cast<std::size_t>(r)] != r)
      r = parent[static_cast<std::size_t>(r)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(r)])];
    return r;
  };
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      if (info.Y.block<kBiasDim, kBiasDim>(biasOffset(i), biasOffset(j)).cwiseAbs().maxCoeff() >
          0.0)
        parent[static_cast<std::size_t>(find(j))] = find(i);
  for (int root = 0; root < m; ++root) {
    bool gauge = false, all_clocks = true;
    for (int r = 0; r < m; ++r) {
      if (find(r) != root) continue;
      gauge = true;
      all_clocks = all_clocks && !fixed[static_cast<std::size_t>(biasOffset(r) + kTimeOffset)];
    }
    if (!gauge || !all_clocks) continue;
    VecX u = VecX::Zero(info.dim());
    anchors[static_cast<std::size_t>(biasOffset(root) + kTimeOffset)] = true;
    for (int r = 0; r < m; ++r)
      if (find(r) == root) {
        u[biasOffset(r) + kTimeOffset] = 1.0;
        relative[static_cast<std::size_t>(biasOffset(r) + kTimeOffset)] = true;
      }
    VecX a = u.cwiseQuotient(scale.cwiseAbs2());
    a /= u.dot(a);
    const VecX Yu = info.Y * u;
    const double uYu = u.dot(Yu);
    info.Y -= a * Yu.transpose() + Yu * a.transpose();
    info.Y += uYu * a * a.transpose();
    info.y -= u.dot(info.y) * a;
  }
  return relative;
}

}  // namespace radreg::detail
