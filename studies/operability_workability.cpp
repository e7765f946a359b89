#include "operability_workability.h"

namespace gsp::studies {

std::size_t firstSeedIndex(const OperabilityOptions& o, std::size_t heading, std::size_t tp, std::size_t hs) {
  return ((heading * o.tp.size() + tp) * o.hs.size() + hs) * static_cast<std::size_t>(o.seeds);
}

const SweepCase* limitingSeed(const OperabilityOptions& o, const std::vector<SweepCase>& cases, std::size_t heading,
                              std::size_t tp, std::size_t hs) {
  const auto seeds = static_cast<std::size_t>(o.seeds);
  const std::size_t first = firstSeedIndex(o, heading, tp, hs);
  for (std::size_t s = 0; s < seeds; ++s)
    if (!cases[first + s].outcome.workable()) return &cases[first + s];
  return nullptr;
}

std::vector<Workability> workabilityByHeading(const OperabilityOptions& o, const ScatterDiagram& scatter,
                                              const std::vector<SweepCase>& cases) {
  std::vector<Workability> out;
  for (std::size_t h = 0; h < o.headings.size(); ++h) {
    std::vector<GridPoint> points;
    for (std::size_t t = 0; t < o.tp.size(); ++t)
      for (std::size_t i = 0; i < o.hs.size(); ++i)
        points.push_back({o.hs[i], o.tp[t], limitingSeed(o, cases, h, t, i) == nullptr});
    out.push_back(workability(scatter, points));
  }
  return out;
}

}  // namespace gsp::studies
