#include "operability_screening.h"

#include "named_model.h"
#include "operability_case.h"
#include "simulate_motion.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace gsp::studies {

LegMoments ScreeningMoments::at(double tp, double heading_deg, const std::function<LegMoments()>& compute) {
  const std::pair<double, double> key{tp, heading_deg};
  {
    const std::lock_guard<std::mutex> g(lock_);
    if (const auto it = moments_.find(key); it != moments_.end()) return it->second;
  }
  const LegMoments m = compute();  // outside the lock: the threads screen other entries meanwhile
  const std::lock_guard<std::mutex> g(lock_);
  return moments_.emplace(key, m).first->second;
}

std::shared_ptr<const LinearLegModel> sweepLinearLegs(const OperabilityOptions& o) {
  std::vector<std::string> warnings;  // the sweep's loading reports them
  const DualStageModel m =
      namedModel(o.mounting, o.lower, o.upper, o.lever_arm, o.strict_inertia, o.robots, warnings, o.actuators);
  const Vector6d goal = o.mounting == Mounting::deck ? deckGoal(m) : Vector6d(kPlate2Goal.data());
  return std::make_shared<const LinearLegModel>(linearLegModel(m, goal, o.stroke_margin));
}

LegScreening screenedLegs(const OperabilityOptions& o, const OperabilityCase& c) {
  if (!o.linear_legs) throw std::logic_error("screenedLegs: the sweep's legs are not linearised (loadSweepInputs)");
  LinearLegModel lin = *o.linear_legs;
  lin.per_motion.leftCols<3>() *= o.translation_scale;
  lin.per_motion.rightCols<3>() *= o.rotation_scale;
  const ShipMotionOptions sea = seaOf(operabilityScenario(o, c));
  const auto compute = [&] { return legMoments(lin, sea, c.tp, sea.heading, sea.crests, sea.spreading_exponent); };
  const LegMoments unit = o.screening_moments ? o.screening_moments->at(c.tp, c.heading_deg, compute) : compute();
  return legScreening(unit, c.hs, o.sea_duration);
}

CaseOutcome screenOperabilityCase(const OperabilityOptions& o, const OperabilityCase& c) {
  const LegScreening s = screenedLegs(o, c);
  const LinearLegModel& lin = *o.linear_legs;
  CaseOutcome out;
  out.method = CaseMethod::screened;
  const StrokeUse stroke = largestStrokeUse(lin, s);
  int fastest = -1;
  for (int i = lin.deck ? 6 : 0; i < 12; ++i) {
    out.max_stroke_use =
        std::max(out.max_stroke_use, (std::abs(lin.home[i] - lin.mid[i]) + s.excursion_mpm[i]) / lin.half[i]);
    if (s.speed_mpm[i] > out.max_leg_speed) out.max_leg_speed = s.speed_mpm[i], fastest = i;
  }
  const bool speed = out.max_leg_speed / o.max_leg_speed > stroke.use;
  const int worst = speed ? fastest : stroke.leg;
  out.screened_use = speed ? out.max_leg_speed / o.max_leg_speed : stroke.use;
  if (out.screened_use <= 1 || worst < 0) return out;
  out.stage = worst < 6 ? 1 : 2;
  out.leg = worst % 6 + 1;
  const std::string over = fmt::format("screened over {:g} h", o.sea_duration / 3600);
  if (speed) {
    out.limit = OperabilityLimit::leg_speed;
    out.value = s.speed_mpm[worst];
    out.bound = o.max_leg_speed;
    out.cause = fmt::format("{}: stage {} leg {}'s most probable largest speed {:.3g} m/s, over {:g} m/s", over,
                            out.stage, out.leg, out.value, out.bound);
    return out;
  }
  out.limit = OperabilityLimit::reference;
  const double kept = 2 * lin.half[worst] * lin.stroke_margin;
  const double lo = lin.mid[worst] - lin.half[worst] + kept, hi = lin.mid[worst] + lin.half[worst] - kept;
  const bool low = lin.home[worst] - lo < hi - lin.home[worst];
  out.value = low ? lin.home[worst] - s.excursion_mpm[worst] : lin.home[worst] + s.excursion_mpm[worst];
  out.bound = low ? lo : hi;
  out.cause = fmt::format(
      "{}: stage {} leg {}'s most probable largest excursion {:.3g} m leaves its stroke ({:.3g} m "
      "of room from home)",
      over, out.stage, out.leg, s.excursion_mpm[worst], lin.room[worst]);
  return out;
}

}  // namespace gsp::studies
