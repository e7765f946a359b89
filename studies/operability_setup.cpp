#include "operability_setup.h"

namespace gsp::studies {

OperabilitySetup operabilitySetup(const OperabilityOptions& o, const DualStageModel& m) {
  OperabilitySetup s;
  s.duration = o.duration;
  s.limits = operabilityLimits(o);
  if (o.law == RunKind::computed_torque) {
    s.law = ControlLaw::computed_torque;
    s.gains = ControllerGains::computedTorque();
  } else {
    s.law = ControlLaw::paper_pd;
    s.gains = ControllerGains::paper();
    s.coupled_plant = o.law == RunKind::paper;
  }
  s.translation_scale = o.translation_scale;
  s.rotation_scale = o.rotation_scale;
  s.crests = o.crests;
  s.components = o.components;
  if (m.mounting == Mounting::deck) s.plate2_goal = deckGoal(m);
  return s;
}

std::vector<SweepCase> sweepCases(const OperabilityOptions& o) {
  std::vector<SweepCase> cases;
  for (double heading : o.headings)
    for (double tp : o.tp)
      for (double hs : o.hs)
        for (int seed = 1; seed <= o.seeds; ++seed) {
          SweepCase c;
          c.sea = {hs, tp, heading, static_cast<std::uint64_t>(seed)};
          cases.push_back(c);
        }
  return cases;
}

}  // namespace gsp::studies
