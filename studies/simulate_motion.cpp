#include "simulate_motion.h"

#include "gsp/motion_csv.h"
#include "gsp/ship_motion.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::studies {

std::unique_ptr<MotionSource> makeMotion(const SimulateOptions& o, std::string& description) {
  if (!o.motion_file.empty()) {
    auto rec = std::make_unique<RecordedMotion>(readRecordedMotion(o.motion_file));
    description =
        fmt::format("recorded motion {} ({:.1f} to {:.1f} s)", o.motion_file, rec->startTime(), rec->endTime());
    return rec;
  }
  const ShipMotionOptions s = seaOf(o);
  auto ship = std::make_unique<ShipMotion>(s);
  description = fmt::format(
      "sea state {} (Hs {:.2f} m, Tp {:.1f} s, Bretschneider), {}, waves at {:.0f} deg "
      "({}), seed {}; ship {:.0f} x {:.0f} m",
      s.sea_state, ship->significantHeight(), ship->peakPeriod(),
      o.crests == Crests::short_crested ? "short-crested" : "long-crested", o.heading_deg,
      std::abs(o.heading_deg - 180) < 1e-9 ? "head seas" : "180 = head seas", o.seed, s.ship.length, s.ship.beam);
  return ship;
}

}  // namespace gsp::studies
