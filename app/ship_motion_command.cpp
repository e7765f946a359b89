#include "ship_motion_command.h"

#include "atomic_file.h"
#include "gsp/printable_text.h"
#include "ship_motion_flags.h"

#include "gsp/motion_csv.h"
#include "gsp/ship_motion.h"
#include "gsp/units.h"
#include "simulate_motion.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

namespace gsp::app {

namespace {

// Running rms (about zero) and peak of each component.
struct Statistics {
  Vector6d sum_squares = Vector6d::Zero(), peak = Vector6d::Zero();
  long long count = 0;
  void add(const Vector6d& pose) {
    sum_squares += pose.cwiseAbs2();
    peak = peak.cwiseMax(pose.cwiseAbs());
    ++count;
  }
  Vector6d rms() const { return (sum_squares / static_cast<double>(count)).cwiseSqrt(); }
};

std::string summary(const ShipMotion& m, const ShipMotionRecordOptions& o, long long samples, const Statistics& s) {
  const ShipMotionOptions& mo = m.options();
  const ShipParticulars& ship = mo.ship;
  std::string text =
      fmt::format("ship motion: sea state {}, Hs {:.3f} m, Tp {:.2f} s, heading {:g} deg, {}, {} components, seed {}\n",
                  mo.sea_state, m.significantHeight(), m.peakPeriod(), o.heading_deg,
                  mo.crests == Crests::short_crested ? fmt::format("short-crested (s = {:g})", mo.spreading_exponent)
                                                     : std::string("long-crested"),
                  mo.components, mo.seed);
  if (mo.vessel)
    text += studies::shipText(m) + "\n";
  else
    text += fmt::format("ship {:g} x {:g} x {:g} m, draft {:g} m, C_B {:g}, speed {:g} m/s, roll period {:g} s\n",
                        ship.length, ship.beam, ship.depth, ship.draft, ship.block_coefficient, ship.speed,
                        ship.roll_period);
  text += fmt::format("{} samples, {:g} s at {:g} s, to {}\n", samples, o.duration, o.step,
                      o.out.empty() ? "stdout" : o.out);
  const char* names[6] = {"surge x", "sway y", "heave z", "roll", "pitch", "yaw"};
  const Vector6d rms = s.rms();
  text += fmt::format("  {:<8} {:>10} {:>10}\n", "", "rms", "max");
  for (int j = 0; j < 6; ++j) {
    const double scale = j < 3 ? 1.0 : 1 / kDegToRad;
    text += fmt::format("  {:<8} {:>10.4f} {:>10.4f} {}\n", names[j], rms[j] * scale, s.peak[j] * scale,
                        j < 3 ? "m" : "deg");
  }
  return text;
}

void run(const ShipMotionFlags& flags) {
  const ShipMotionRequest request = checkedShipMotionRequest(flags);
  const ShipMotionRecordOptions& o = request.options;
  const ShipMotionOptions& mo = request.motion;
  std::unique_ptr<ShipMotion> motion;
  try {
    motion = std::make_unique<ShipMotion>(mo);
  } catch (const InvalidShipOption& e) {  // what only the vessel's table shows
    std::cerr << "gsp ship-motion: --" << e.option << ": " << printable(e.what()) << "\n";
    throw CLI::RuntimeError(2);
  }

  // --out is written atomically: the rows go to the file in chunks, and the
  // file takes its name only once complete; a write error is exit 3.
  std::unique_ptr<AtomicFile> file;
  try {
    if (!o.out.empty()) file = std::make_unique<AtomicFile>(o.out);
  } catch (const OutputFileError& e) {
    std::cerr << "gsp ship-motion: " << printable(e.what()) << "\n";
    throw CLI::RuntimeError(3);
  }
  std::ostringstream chunk;
  std::ostream& out = file ? chunk : std::cout;
  const auto pass_on = [&] {
    if (!file) return;
    file->write(chunk.str());
    chunk.str({});
  };
  const AngleUnit angles = o.degrees ? AngleUnit::deg : AngleUnit::rad;
  out << fmt::format(
      "# gsp ship-motion: sea state {}, Hs {} m, Tp {} s, heading {} deg, {}, {} components, seed {}{}\n", mo.sea_state,
      motion->significantHeight(), motion->peakPeriod(), o.heading_deg,
      mo.crests == Crests::short_crested ? "short-crested" : "long-crested", mo.components, mo.seed,
      mo.vessel ? "; " + studies::shipText(*motion) : std::string());
  writeMotionCsvHeader(out, angles);

  // Times as n / rate when the step divides a second evenly (0.01 s prints
  // as 0.35, not 0.35000000000000003); they differ from n step by an ulp at
  // most, far below what the motion resolves.
  const double rate = 1 / o.step;
  const bool whole_rate = std::abs(rate - std::round(rate)) <= 1e-9 * rate;
  const long long count = request.samples;
  ShipMotionSampler sampler(*motion, 0.0, o.step);
  Statistics stats;
  MotionSample s;
  try {
    for (long long n = 0; n < count; ++n) {
      sampler.next(s);
      const double t = whole_rate ? static_cast<double>(n) / std::round(rate) : static_cast<double>(n) * o.step;
      writeMotionCsvRow(out, t, s.pose, angles);
      stats.add(s.pose);
      if (n % 1024 == 1023) pass_on();
    }
    pass_on();
    if (file) file->commit();
  } catch (const OutputFileError& e) {
    std::cerr << "gsp ship-motion: " << printable(e.what()) << "\n";
    throw CLI::RuntimeError(3);
  }
  out.flush();
  if (!out) {
    std::cerr << "gsp ship-motion: writing stdout failed\n";
    throw CLI::RuntimeError(3);
  }
  std::cerr << summary(*motion, o, count, stats);
}

}  // namespace

void addShipMotionCommand(CLI::App& app) {
  auto flags = std::make_shared<ShipMotionFlags>();
  auto* cmd = app.add_subcommand(
      "ship-motion",
      "Ship motion at sea for the lower plate: a Bretschneider sea and closed-form ship responses (or a vessel's\n"
      "RAO table: --vessel), written as a\n"
      "motion CSV (time_s, x_m, y_m, z_m, roll, pitch, yaw) with a summary on stderr. Ship frame: x forward,\n"
      "y to port, z up; roll port up, pitch bow down, yaw bow to port. Defaults: the paper's HMS Norfolk\n"
      "in sea state 6, long-crested head seas.");
  addShipMotionFlags(*cmd, *flags);
  cmd->callback([flags] { run(*flags); });
}

}  // namespace gsp::app
