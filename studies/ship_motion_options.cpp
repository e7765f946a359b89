#include "ship_motion_options.h"

#include "option_rows.h"
#include "simulate_motion.h"
#include "study_rows.h"

#include "gsp/units.h"

#include <fmt/format.h>

namespace gsp::studies {

namespace {

using O = ShipMotionRecordOptions;
using R = ShipOptionRanges;

// A particular of the ship, in its range.
OptionRow<O> ship_row(const char* key, const char* flag, double ShipParticulars::*field, Range r, const char* unit,
                      const char* help) {
  OptionRow<O> row;
  row.key = key;
  row.flag = flag;
  row.unit = unit;
  row.range = r.words();
  row.help = help;
  const std::string u = unit;
  row.parse = [field, r, u](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 1, "one number");
    o.ship.*field = parseNumberIn(t[0], r, u);
  };
  row.format = [field](const O& o) { return std::vector<std::string>{exactNumber(o.ship.*field)}; };
  row.copy = [field](const O& from, O& to) { to.ship.*field = from.ship.*field; };
  return row;
}

OptionRow<O> with_alias(OptionRow<O> row, const char* alias) {
  row.flag_aliases = {alias};
  return row;
}

OptionTable<O> make_table() {
  return {
      integerRow<O, int>("sea_state", "--sea-state", &O::sea_state, 0, 8, "WMO sea state code (sets Hs and Tp)"),
      with_alias(optionalNumberRow<O>("significant_height", "--hs", &O::hs, closed(0, R::kMaxHs), "m",
                                      "significant wave height", "the middle of the sea state's range"),
                 "--significant-height"),
      with_alias(optionalNumberRow<O>("peak_period", "--tp", &O::tp, closed(R::kMinTp, R::kMaxTp), "s", "peak period",
                                      "a fully developed sea, 2 pi / (0.4 sqrt(g / Hs))"),
                 "--peak-period"),
      numberRow<O>("heading", "--heading", &O::heading_deg, closed(-360, 360), "deg",
                   "wave heading relative to the ship: 180 head seas, 90 beam seas from starboard, 0 following seas"),
      crestsRow<O>("crests", &O::crests, "short-crested waves, cos^(2s) spread around the heading"),
      spreadingRow<O>("spreading_exponent", &O::spreading),
      integerRow<O, int>("components", "--components", &O::components, 1, 100000,
                         "number of wave components (equal energy)"),
      integerRow<O, std::uint64_t>("seed", "--seed", &O::seed, 0,
                                   static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()),
                                   "random seed of the phases, frequencies and directions"),
      ship_row("ship.length", "--length", &ShipParticulars::length, closed(R::kMinLength, R::kMaxLength), "m",
               "ship length between perpendiculars"),
      ship_row("ship.beam", "--beam", &ShipParticulars::beam, closed(R::kMinBeam, R::kMaxBeam), "m", "ship beam"),
      ship_row("ship.depth", "--depth", &ShipParticulars::depth, closed(R::kMinDepth, R::kMaxDepth), "m",
               "ship moulded depth, only checked against the draft"),
      ship_row("ship.draft", "--draft", &ShipParticulars::draft, openLow(0, R::kMaxDepth), "m",
               "ship mean draft, below the depth"),
      ship_row("ship.block_coefficient", "--block-coefficient", &ShipParticulars::block_coefficient, openLow(0, 1), "",
               "block coefficient C_B"),
      ship_row("ship.speed", "--speed", &ShipParticulars::speed, closed(0, R::kMaxSpeed), "m/s", "ship speed"),
      ship_row("ship.roll_period", "--roll-period", &ShipParticulars::roll_period,
               closed(R::kMinRollPeriod, R::kMaxRollPeriod), "s", "natural roll period"),
      ship_row("ship.roll_damping_ratio", "--roll-damping", &ShipParticulars::roll_damping_ratio,
               openLow(0, R::kMaxRollDamping), "", "roll damping ratio (fraction of critical)"),
      vesselRow<O>("vessel", &O::vessel),
      numberRow<O>("duration", "--duration", &O::duration, openLow(0, 1e9), "s", "length of the record"),
      numberRow<O>("step", "--step", &O::step, openLow(0, 1e9), "s", "sample step"),
      textRow<O>("", "--out", &O::out, "CSV file to write; default: stdout"),
      flagRow<O>("", "--deg", &O::degrees, "write the angles in degrees (roll_deg, ...) instead of rad"),
  };
}

ShipMotionOptions motion_options(const O& o) {
  ShipMotionOptions m = seaOf(o);
  m.ship = o.ship;
  return m;
}

// With a vessel the closed-form ship's particulars are not read: one given
// is refused, not ignored.
std::optional<OptionProblem> particular_beside_vessel(const O& o) {
  if (o.vessel.empty() && !o.vessel_raos) return std::nullopt;
  const O defaults;
  for (const OptionRow<O>& r : shipMotionOptionTable())
    if (r.key.rfind("ship.", 0) == 0 && r.format(o) != r.format(defaults))
      return OptionProblem{{r.key, "vessel"},
                           fmt::format("{} is the closed-form ship's: with a vessel's RAO table its hull is the "
                                       "table's (and its speed zero)",
                                       r.key)};
  return std::nullopt;
}

}  // namespace

const OptionTable<ShipMotionRecordOptions>& shipMotionOptionTable() {
  static const OptionTable<ShipMotionRecordOptions> table = make_table();
  return table;
}

std::optional<OptionProblem> findShipMotionProblem(const ShipMotionRecordOptions& o) {
  if (auto p = findRowProblem(shipMotionOptionTable(), o)) return OptionProblem{{p->first}, p->second};
  if (auto p = particular_beside_vessel(o)) return p;
  try {
    validateShipMotionOptions(motion_options(o));
  } catch (const InvalidShipOption& e) {
    return OptionProblem{{e.option}, e.what()};
  }
  const double steps = std::round(o.duration / o.step);
  if (!(steps + 1 <= kMaxShipMotionSamples))
    return OptionProblem{{"step", "duration"},
                         fmt::format("{:g} s over {:g} s is {:.3g} samples, more than the limit of {:.0e}", o.step,
                                     o.duration, steps + 1, kMaxShipMotionSamples)};
  return std::nullopt;
}

ShipMotionRecord shipMotionRecord(const ShipMotionRecordOptions& o) {
  ShipMotionRecord r;
  r.motion = motion_options(o);
  r.motion.vessel = vesselOf(o.vessel, o.vessel_raos);
  r.samples = static_cast<long long>(std::round(o.duration / o.step)) + 1;
  r.step = o.step;
  return r;
}

}  // namespace gsp::studies
