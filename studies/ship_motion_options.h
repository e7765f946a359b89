// Everything `gsp ship-motion` and `gsp.ship_motion` can say, and its one
// table (shipMotionOptionTable): the sea, the ship's particulars and the
// record's span, each row's key the runtime's own option name
// (validateShipMotionOptions names what it refuses by it), so a refusal
// found once merged is blamed on the row's flag or keyword.
#pragma once

#include "option_table.h"

#include "gsp/ship_motion.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace gsp::studies {

struct ShipMotionRecordOptions {
  int sea_state = 6;
  double hs = NAN, tp = NAN;  // NaN: the sea state's Hs, a fully developed Tp
  double heading_deg = 180;
  Crests crests = Crests::long_crested;
  double spreading = ShipMotionOptions{}.spreading_exponent;
  int components = ShipMotionOptions{}.components;
  std::uint64_t seed = ShipMotionOptions{}.seed;
  ShipParticulars ship;
  // A vessel's RAO table instead of the closed-form ship (whose particulars
  // then must keep their defaults): its file, or the table loaded.
  std::string vessel;
  std::shared_ptr<const VesselRaos> vessel_raos;
  double duration = 60, step = 0.01;  // s: the record's span and spacing
  // The command line's own:
  std::string out;  // empty: stdout
  bool degrees = false;
};

// 7 numbers a row: 1e8 rows are several GB of text.
inline constexpr double kMaxShipMotionSamples = 1e8;

// Every option of `gsp ship-motion`, one row each.
const OptionTable<ShipMotionRecordOptions>& shipMotionOptionTable();

// The record the options ask for.
struct ShipMotionRecord {
  ShipMotionOptions motion;  // validated (validateShipMotionOptions)
  long long samples = 0;     // rows, at most kMaxShipMotionSamples
  double step = 0.01;        // s
};

// Every row's range, then the runtime's own checks between options (a
// draft below the depth, a fully developed sea's Tp) and the record's size.
std::optional<OptionProblem> findShipMotionProblem(const ShipMotionRecordOptions& o);

// The record of checked options (findShipMotionProblem found none), its
// vessel read. Throws VesselFileError.
ShipMotionRecord shipMotionRecord(const ShipMotionRecordOptions& o);

}  // namespace gsp::studies
