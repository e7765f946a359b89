#include "operability_setup.h"

#include "simulate_options.h"

#include "gsp/ship_motion.h"
#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>
#include <tuple>

namespace gsp::studies {

namespace {

void within(double v, double lo, double hi, const char* flag) {
  if (!(v >= lo && v <= hi)) throw OptionError(flag, fmt::format("{} is outside {:g}..{:g}", v, lo, hi));
}

}  // namespace

void checkOperabilityOptions(const OperabilityOptions& o) {
  for (const auto& [values, flag, lo, hi] :
       {std::tuple{&o.hs, "--hs (grid.hs)", 0.0, ShipOptionRanges::kMaxHs},
        std::tuple{&o.tp, "--tp (grid.tp)", ShipOptionRanges::kMinTp, ShipOptionRanges::kMaxTp},
        std::tuple{&o.headings, "--headings (grid.headings)", -360.0, 360.0}}) {
    if (values->empty()) throw OptionError(flag, "give at least one value");
    for (double v : *values)
      if (!(v >= lo && v <= hi) || (values == &o.hs && v == 0))
        throw OptionError(flag, fmt::format("{} is outside {:g}..{:g}", v, lo, hi));
  }
  within(o.seeds, 1, 1000, "--seeds (grid.seeds)");
  within(o.duration, 0.01, 3600, "--duration (grid.duration)");
  within(o.limits.stroke_margin, 0, 0.49, "--stroke-margin (limits.stroke_margin)");
  within(o.limits.leg_speed, 1e-9, 1e3, "--max-leg-speed (limits.leg_speed)");
  within(o.limits.leg_force, 1e-9, 1e8, "--max-leg-force (limits.leg_force)");
  within(o.limits.condition, 1, SimulateLimits::kMaxCondition, "--max-condition (limits.condition)");
  within(o.limits.position_error, 1e-12, 100, "--max-position-error (limits.position_error)");
  within(o.angle_error_deg, 1e-12, 180, "--max-angle-error (limits.angle_error)");
  within(o.components, 1, 100000, "--components (case.components)");
  within(o.jobs, 0, 4096, "--jobs");
  if (o.lever_arm.size() != 3) throw OptionError("--lever-arm (case.lever_arm)", "give x,y,z in metres");
  for (double v : o.lever_arm)
    within(v, -SimulateLimits::kMaxLeverArm, SimulateLimits::kMaxLeverArm, "--lever-arm (case.lever_arm)");
  if (o.mounting != Mounting::deck) return;
  // What only the lab has: said, not silently ignored.
  if (o.law == RunKind::paper_decoupled)
    throw OptionError("--law (case.law)",
                      "paper-decoupled puts stage 2 on a still base: on the deck the plant is the moving ship; use "
                      "paper or computed-torque");
  double t = NAN, r = NAN;
  parseReferenceScale(o.scale, t, r);
  if (t != 1 || r != 1)
    throw OptionError("--scale (case.scale)", "on the deck the ship's own motion moves the base: no scale");
  if (o.lower != OperabilityOptions{}.lower)
    throw OptionError("--lower (case.lower)", "on the deck there is no lower stage");
}

OperabilitySetup operabilitySetup(const OperabilityOptions& o, const DualStageModel& m) {
  OperabilitySetup s;
  s.duration = o.duration;
  s.limits = o.limits;
  s.limits.angle_error = o.angle_error_deg * kDegToRad;
  if (o.law == RunKind::computed_torque) {
    s.law = ControlLaw::computed_torque;
    s.gains = ControllerGains::computedTorque();
  } else {
    s.law = ControlLaw::paper_pd;
    s.gains = ControllerGains::paper();
    s.coupled_plant = o.law == RunKind::paper;
  }
  double t = NAN, r = NAN;
  parseReferenceScale(o.scale, t, r);
  if (std::isnan(t) || std::isnan(r))
    throw OptionError("--scale", "an operability case runs at a set scale (a number, or two), not auto");
  s.translation_scale = t;
  s.rotation_scale = r;
  s.crests = o.short_crested ? Crests::short_crested : Crests::long_crested;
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
