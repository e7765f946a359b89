#include "simulate_report.h"

#include "run_metrics.h"

#include "gsp/printable_text.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

namespace gsp::app {

using namespace gsp::studies;  // the studies this file renders

using studies::compensationWords;
using studies::describeMeasurement;
using studies::describeReference;
using studies::kGoalAxisNames;
using studies::runOutcome;

namespace {

// The paper's section 5 figures (docs/model.md section 8).
struct Published {
  double mean_p_cm, mean_a_deg, max_p_cm, max_a_deg, max_force;
};
constexpr Published kPaper[2] = {{0.2201, 0.0705, 0.2432, 0.0754, 881.1206},
                                 {0.0056, 0.0006, 0.0120, 0.0021, 103.2423}};

// Four decimals like the paper, or four significant digits below 1e-3.
std::string figure(double v) { return v >= 1e-3 || v == 0 ? fmt::format("{:.4f}", v) : fmt::format("{:.3e}", v); }

// Saturation is --force-limits' documented behaviour; it is never silent:
// the count, and the first recorded row where a leg sat at its limit.
void report_saturation(const SimulateRun& r) {
  const SimulationResult& res = r.result;
  if (res.saturated_commands == 0) return;
  std::string first = "between the recorded rows";
  if (const SaturatedRow& row = res.first_saturated_row; row.leg >= 0)
    first = fmt::format("first recorded at t = {:.3f} s, stage {} leg {} at {:.1f} N", row.t, row.leg / 6 + 1,
                        row.leg % 6 + 1, row.force);
  std::cerr << fmt::format("warning: {}: {} leg force commands saturated at the force limits (--force-limits; {})\n",
                           r.label, res.saturated_commands, first);
}

}  // namespace

void printPlan(const SimulateOptions& o, const DualStageModel& m, const std::string& motion_description,
               const ReferencePlan& plan, const PlateReference& reference) {
  fmt::print("gsp simulate: {:g} s of {}\n", o.duration, printable(motion_description));
  if (m.mounting == Mounting::deck) {
    fmt::print(
        "{} on the deck, its base at ({:g}, {:g}, {:g}) m in the ship frame; plate 2 held at ({:.3f}, {:.3f}, {:.3f}) "
        "m in the world; control {:.0f} Hz, RK4 {:.3g} ms\n",
        printable(m.upper.robot.name), o.lever_arm[0], o.lever_arm[1], o.lever_arm[2], plan.plate2_goal[0],
        plan.plate2_goal[1], plan.plate2_goal[2], o.control_rate, o.dt * 1e3);
  } else {
    fmt::print(
        "{} below, {} above; plate 2 held at ({:.3f}, {:.3f}, {:.3f}) m in the world; control {:.0f} Hz, "
        "RK4 {:.3g} ms\n",
        printable(m.lower.robot.name), printable(m.upper.robot.name), plan.plate2_goal[0], plan.plate2_goal[1],
        plan.plate2_goal[2], o.control_rate, o.dt * 1e3);
  }
  if (!o.upper_motion_file.empty())
    fmt::print(
        "plate 2 follows {} about {}'s home on its base (--upper-motion), not the world pose above; its "
        "errors are against that motion\n",
        printable(o.upper_motion_file), printable(m.upper.robot.name));
  fmt::print("{}\n", describeReference(o, plan, reference));
  fmt::print("{}\n", describeMeasurement(o));
  if (const std::string integral = studies::describeIntegralAction(o); !integral.empty()) fmt::print("{}\n", integral);
}

void reportRunProblems(const SimulateRun& r) {
  if (!r.result.status.ok()) std::cerr << fmt::format("gsp simulate: {}: {}\n", r.label, runOutcome(r.result));
  report_saturation(r);
  if (r.result.controller_faults)
    std::cerr << fmt::format("warning: {}: the controller refused {} measurements and held its last output\n", r.label,
                             r.result.controller_faults);
}

void printResults(const std::vector<SimulateRun>& runs, const DualStageModel& m, bool paper_scenario,
                  bool plate2_follows_motion) {
  fmt::print("\n{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11} {:>9}\n", "stage", "", "mean |e_p|", "mean e_R",
             "max |e_p|", "max e_R", "max |U|", "U noise");
  fmt::print("{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11} {:>9}\n", "", "", "(cm)", "(deg)", "(cm)", "(deg)", "(N)",
             "(N rms)");
  for (int s = m.mounting == Mounting::deck ? 1 : 0; s < 2; ++s) {
    const std::string name = printable(s == 0 ? m.lower.robot.name : m.upper.robot.name);
    const Published& p = kPaper[s];
    if (paper_scenario)
      fmt::print("{:<7} {:<34} {:>10.4f} {:>10.4f} {:>10.4f} {:>10.4f} {:>11.4f}\n", name, "the paper (published)",
                 p.mean_p_cm, p.mean_a_deg, p.max_p_cm, p.max_a_deg, p.max_force);
    for (const SimulateRun& r : runs) {
      if (!r.result.status.ok()) {
        fmt::print("{:<7} {:<34} {}\n", name, r.label, runOutcome(r.result));
        continue;
      }
      const StageMetrics& sm = r.result.stage[s];
      fmt::print("{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11.4f} {:>9.3f}\n", name, r.label,
                 figure(sm.mean_position_error * 100), figure(sm.mean_angle_error / kDegToRad),
                 figure(sm.max_position_error * 100), figure(sm.max_angle_error / kDegToRad), sm.max_leg_force,
                 sm.leg_force_noise);
    }
  }
  // Plate 2 moving on purpose compensates nothing.
  if (plate2_follows_motion) return;
  // A rate is 1 - the ratio of the rms motions: above 1 it is said as an amplification, not a negative rate.
  fmt::print("\ncompensation rate (1 - rms of plate 2's world motion / rms of {}):\n",
             m.mounting == Mounting::deck ? "the deck's" : "plate 1's");
  for (const SimulateRun& r : runs)
    if (r.result.status.ok())
      fmt::print(
          "  {:<34} position {:>10}   orientation {:>10}{}\n", r.label,
          compensationWords(1 - r.result.compensation_position, 1),
          compensationWords(1 - r.result.compensation_angle, 1),
          r.result.saturated_commands ? fmt::format("   ({} saturated commands)", r.result.saturated_commands) : "");
  fmt::print(
      "per axis of plate 2's goal frame, against its world motion with stage 2 held at its home on the moving base\n"
      "(metrics.json: compensation_per_axis):\n");
  for (const SimulateRun& r : runs) {
    if (!r.result.status.ok()) continue;
    std::string axes;
    for (int k = 0; k < 6; ++k)
      axes +=
          fmt::format("{}{} {}",
                      k == 0   ? ""
                      : k == 3 ? ";\n  " + std::string(36, ' ')
                               : ", ",
                      kGoalAxisNames[k],
                      compensationWords(r.result.plate2_rms[k], r.result.uncompensated_rms[k], k < 3 ? "m" : "rad"));
    fmt::print("  {:<34}  {}\n", r.label, axes);
  }
}

void printFiles(const std::vector<std::string>& files, size_t run_count, double duration, double wall_seconds) {
  fmt::print("\nfiles:\n");
  for (const std::string& f : files)
    fmt::print("  {}\n", printable(f));
  fmt::print("wall time {:.2f} s for {} runs of {:.0f} s\n", wall_seconds, run_count, duration);
}

}  // namespace gsp::app
