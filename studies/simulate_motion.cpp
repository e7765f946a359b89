#include "simulate_motion.h"

#include "gsp/motion_csv.h"
#include "gsp/ship_motion.h"

#include "gsp/printable_text.h"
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
  ShipMotionOptions s = seaOf(o);
  s.vessel = vesselOf(o.vessel, o.vessel_raos);
  auto ship = std::make_unique<ShipMotion>(s);
  description = fmt::format(
      "sea state {} (Hs {:.2f} m, Tp {:.1f} s, Bretschneider), {}, waves at {:.0f} deg "
      "({}), seed {}; {}",
      s.sea_state, ship->significantHeight(), ship->peakPeriod(),
      o.crests == Crests::short_crested ? fmt::format("short-crested (s = {:g})", o.spreading) : "long-crested",
      o.heading_deg, std::abs(o.heading_deg - 180) < 1e-9 ? "head seas" : "180 = head seas", o.seed, shipText(*ship));
  return ship;
}

std::shared_ptr<const VesselRaos> vesselOf(const std::string& path, const std::shared_ptr<const VesselRaos>& loaded) {
  if (loaded || path.empty()) return loaded;
  return std::make_shared<const VesselRaos>(readVessel(path));
}

std::string shipText(const ShipMotion& motion) {
  const ShipMotionOptions& o = motion.options();
  if (!o.vessel) return fmt::format("ship {:.0f} x {:.0f} m (closed-form RAOs)", o.ship.length, o.ship.beam);
  const VesselRaos& v = *o.vessel;
  std::string text = printable(v.name);
  if (v.length > 0 && v.beam > 0) text += fmt::format(" ({:g} x {:g} m)", v.length, v.beam);
  text += fmt::format(", RAOs from {}", printable(v.source));
  if (motion.energyBeyondRaos() > 0)
    text += fmt::format(" ({:.1f} % of the sea's energy in waves shorter than its {:g} s: no response)",
                        100 * motion.energyBeyondRaos(), 2 * kPi / v.frequencies.back());
  return text;
}

}  // namespace gsp::studies
