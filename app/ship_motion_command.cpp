#include "ship_motion_command.h"

#include "atomic_file.h"
#include "printable_text.h"

#include "gsp/motion_csv.h"
#include "gsp/ship_motion.h"
#include "gsp/units.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <utility>

namespace gsp::app {

namespace {

constexpr double kMaxSamples = 1e8;  // 7 numbers a row: several GB of text

struct Options {
  ShipMotionOptions motion;
  double hs = 0, tp = 0, heading_deg = 180;
  bool short_crested = false, degrees = false;
  double duration = 60, step = 0.01;
  std::string out;
  const CLI::Option *hs_option = nullptr, *tp_option = nullptr;
};

// The command's flag for each option that validation names
// (InvalidShipOption::option), so errors point at what to change.
constexpr std::pair<const char*, const char*> kFlags[] = {
    {"sea_state", "--sea-state"},
    {"significant_height", "--hs"},
    {"peak_period", "--tp"},
    {"heading", "--heading"},
    {"spreading_exponent", "--spreading"},
    {"components", "--components"},
    {"ship.length", "--length"},
    {"ship.beam", "--beam"},
    {"ship.depth", "--depth"},
    {"ship.draft", "--draft"},
    {"ship.block_coefficient", "--block-coefficient"},
    {"ship.speed", "--speed"},
    {"ship.roll_period", "--roll-period"},
    {"ship.roll_damping_ratio", "--roll-damping"},
};

std::string flag_for(const std::string& option) {
  for (const auto& [name, flag] : kFlags)
    if (option == name) return flag;
  return "ship-motion";
}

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

std::string summary(const ShipMotion& m, const Options& o, long long samples, const Statistics& s) {
  const ShipMotionOptions& mo = m.options();
  const ShipParticulars& ship = mo.ship;
  std::string text =
      fmt::format("ship motion: sea state {}, Hs {:.3f} m, Tp {:.2f} s, heading {:g} deg, {}, {} components, seed {}\n",
                  mo.sea_state, m.significantHeight(), m.peakPeriod(), o.heading_deg,
                  mo.crests == Crests::short_crested ? fmt::format("short-crested (s = {:g})", mo.spreading_exponent)
                                                     : std::string("long-crested"),
                  mo.components, mo.seed);
  text +=
      fmt::format("ship {:g} x {:g} x {:g} m, draft {:g} m, C_B {:g}, speed {:g} m/s, roll period {:g} s\n",
                  ship.length, ship.beam, ship.depth, ship.draft, ship.block_coefficient, ship.speed, ship.roll_period);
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

void run(Options& o) {
  ShipMotionOptions mo = o.motion;
  mo.heading = o.heading_deg * kDegToRad;
  mo.crests = o.short_crested ? Crests::short_crested : Crests::long_crested;
  if (o.hs_option->count()) mo.significant_height = o.hs;
  if (o.tp_option->count()) mo.peak_period = o.tp;
  if (!(std::isfinite(o.duration) && o.duration > 0))
    throw CLI::ValidationError("--duration", fmt::format("must be a finite number > 0 (s), got {}", o.duration));
  if (!(std::isfinite(o.step) && o.step > 0))
    throw CLI::ValidationError("--step", fmt::format("must be a finite number > 0 (s), got {}", o.step));
  const double steps = std::round(o.duration / o.step);
  if (steps + 1 > kMaxSamples)
    throw CLI::ValidationError("--step",
                               fmt::format("{:g} s over {:g} s is more than 1e8 samples", o.step, o.duration));
  std::unique_ptr<ShipMotion> motion;
  try {
    motion = std::make_unique<ShipMotion>(mo);
  } catch (const InvalidShipOption& e) {
    throw CLI::ValidationError(flag_for(e.option), e.what());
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
  out << fmt::format("# gsp ship-motion: sea state {}, Hs {} m, Tp {} s, heading {} deg, {}, {} components, seed {}\n",
                     mo.sea_state, motion->significantHeight(), motion->peakPeriod(), o.heading_deg,
                     o.short_crested ? "short-crested" : "long-crested", mo.components, mo.seed);
  writeMotionCsvHeader(out, angles);

  // Times as n / rate when the step divides a second evenly (0.01 s prints
  // as 0.35, not 0.35000000000000003); they differ from n step by an ulp at
  // most, far below what the motion resolves.
  const double rate = 1 / o.step;
  const bool whole_rate = std::abs(rate - std::round(rate)) <= 1e-9 * rate;
  const auto count = static_cast<long long>(steps) + 1;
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
  auto o = std::make_shared<Options>();
  ShipMotionOptions& m = o->motion;
  ShipParticulars& ship = m.ship;
  auto* cmd = app.add_subcommand(
      "ship-motion",
      "Ship motion at sea for the lower plate: a Bretschneider sea and closed-form ship responses, written as a\n"
      "motion CSV (time_s, x_m, y_m, z_m, roll, pitch, yaw) with a summary on stderr. Ship frame: x forward,\n"
      "y to port, z up; roll port up, pitch bow down, yaw bow to port. Defaults: the paper's HMS Norfolk\n"
      "in sea state 6, long-crested head seas.");
  cmd->add_option("--sea-state", m.sea_state, "WMO sea state code 0..8 (sets Hs and Tp)")->capture_default_str();
  o->hs_option = cmd->add_option("--hs,--significant-height", o->hs,
                                 "significant wave height (m); default: the middle of the sea state's range");
  o->tp_option = cmd->add_option("--tp,--peak-period", o->tp,
                                 "peak period (s); default: a fully developed sea, 2 pi / (0.4 sqrt(g / Hs))");
  cmd->add_option("--heading", o->heading_deg,
                  "wave heading relative to the ship (deg): 180 head seas, 90 beam seas "
                  "from starboard, 0 following seas")
      ->capture_default_str();
  cmd->add_flag("--short-crested", o->short_crested, "short-crested waves, cos^(2s) spread around the heading");
  cmd->add_option("--spreading", m.spreading_exponent, "spreading exponent s of cos^(2s), short-crested only")
      ->capture_default_str();
  cmd->add_option("--components", m.components, "number of wave components (equal energy)")->capture_default_str();
  cmd->add_option("--seed", m.seed, "random seed of the phases, frequencies and directions")->capture_default_str();
  cmd->add_option("--length", ship.length, "ship length between perpendiculars (m)")->capture_default_str();
  cmd->add_option("--beam", ship.beam, "ship beam (m)")->capture_default_str();
  cmd->add_option("--depth", ship.depth, "ship moulded depth (m), only checked against the draft")
      ->capture_default_str();
  cmd->add_option("--draft", ship.draft, "ship mean draft (m)")->capture_default_str();
  cmd->add_option("--block-coefficient", ship.block_coefficient, "block coefficient C_B")->capture_default_str();
  cmd->add_option("--speed", ship.speed, "ship speed (m/s)")->capture_default_str();
  cmd->add_option("--roll-period", ship.roll_period, "natural roll period (s)")->capture_default_str();
  cmd->add_option("--roll-damping", ship.roll_damping_ratio, "roll damping ratio (fraction of critical)")
      ->capture_default_str();
  cmd->add_option("--duration", o->duration, "length of the record (s)")->capture_default_str();
  cmd->add_option("--step", o->step, "sample step (s)")->capture_default_str();
  cmd->add_option("--out", o->out, "CSV file to write; default: stdout");
  cmd->add_flag("--deg", o->degrees, "write the angles in degrees (roll_deg, ...) instead of rad");
  cmd->callback([o] { run(*o); });
}

}  // namespace gsp::app
