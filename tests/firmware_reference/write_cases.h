// Writes controller_cases.h (layout in reference_case.h): per law, steps
// every 4 s along the main job, then a NaN and an infinite measurement, a NaN
// reference, a plate 1e200 m away, a rate of 1e306 m/s (both double's only),
// the same overflows at float's range (1e36 m, 1e37 m/s: float's only, whose
// verdict the host's float interface gives), plate 2 in plate 1's plane, and
// a good step again; then per law the limit sequence of
// limit_cases.h under its limits; then per law on the deck (the deck's job,
// deck_job_recording.h, under stage 2's strokes) steps every 0.25 s, a NaN
// deck acceleration, plate 2 raised past a stroke, and a good step again;
// then computed torque with the drives' reflected masses (`driven`'s) along
// the main job and the deck's job. Each is replayed from gsp_controller_init
// through the host's C ABI (double), whose statuses, leg forces and faults
// become the reference. The emulated firmware test replays the same
// sequences.
#pragma once

#include "c_abi_inputs.h"
#include "case_structs.h"
#include "deck_job_recording.h"
#include "limit_cases.h"
#include "main_job_recording.h"
#include "reference_case.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::test {

inline std::vector<double> arrayOf(const PlateMeasurement& m) {
  std::vector<double> v;
  for (const Vector6d* x : {&m.p1, &m.p1d, &m.p2_world, &m.p2d_world, &m.p1dd})
    v.insert(v.end(), x->data(), x->data() + 6);
  return v;
}

inline std::vector<double> arrayOf(const PoseMotion& ref1, const Vector6d& goal2) {
  std::vector<double> v;
  for (const Vector6d* x : {&ref1.p, &ref1.pd, &ref1.pdd, &goal2})
    v.insert(v.end(), x->data(), x->data() + 6);
  return v;
}

inline std::string number(double v) {
  if (std::isnan(v)) return "kNaN";
  if (std::isinf(v)) return v > 0 ? "kInf" : "-kInf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string list(const double* v, int n) {
  std::string s = "{";
  for (int k = 0; k < n; ++k)
    s += (k ? ", " : "") + number(v[k]);
  return s + "}";
}

// One step's inputs; a float-only step is an overflow at float's range,
// which double computes without one.
struct StepInput {
  std::vector<double> measurement, reference;
  bool float_only = false;
};

// A float-only step's status and fault (into `f`): the float interface's
// on `in` from a state prepared on `hold`, which must refuse it.
inline gsp_status floatOnlyVerdict(const gsp_controller_config_f& config, const std::vector<double>& hold,
                                   const StepInput& in, gsp_fault& f) {
  gsp_controller_state_f state;
  const gsp_measurement_f hold_f = firmware_cases::measurementOf<gsp_measurement_f>(hold.data());
  if (gsp_controller_init_f(&config, &hold_f, &state) != GSP_OK)
    throw std::runtime_error("a float-only step needs a hold float takes");
  const gsp_measurement_f m = firmware_cases::measurementOf<gsp_measurement_f>(in.measurement.data());
  const gsp_reference_f r = firmware_cases::referenceOf<gsp_reference_f>(in.reference.data());
  float U[GSP_LEG_FORCES];
  const gsp_status s = gsp_controller_step_f(&config, &state, &m, &r, U);
  if (s == GSP_OK) throw std::runtime_error("a float-only step must be refused in float");
  f = {s, state.fault.stage, state.fault.leg, state.fault.value, state.fault.limit};
  return s;
}

// The header's text for the recordings' laws, in the lab and (`deck`) on
// the deck.
inline std::string casesHeader(const DualStageModel& m, const std::vector<MainJobRecording>& recordings,
                               const std::vector<MainJobRecording>& deck, const DualStageModel& driven) {
  std::string seq_text, step_text;
  int first = 0;
  // One sequence: init on `hold`, then each step, the C ABI's outcomes
  // written. A float-only step's status and fault are the float interface's
  // (on `config_f`, the same configuration in float) on the same hold; it
  // must refuse the step, so the forces are double's held ones, and double's
  // state does not see it.
  using Steps = std::vector<StepInput>;
  const auto add_sequence = [&](gsp_controller_config config, const ControllerGains& g, const std::vector<double>& hold,
                                const Steps& steps, const gsp_controller_config_f* config_f = nullptr) {
    gsp_controller_state state;
    const gsp_measurement hold_c = firmware_cases::measurementOf<gsp_measurement>(hold.data());
    const gsp_status init_status = gsp_controller_init(&config, &hold_c, &state);
    double init_forces[GSP_LEG_FORCES];
    for (int k = 0; k < GSP_LEG_FORCES; ++k)
      init_forces[k] = state.safe_output[k];
    for (const StepInput& in : steps) {
      // A value beyond float's range is infinite in a float image: there
      // the step is a bad measurement, and the float image skips it.
      bool double_only = false;
      for (double v : in.measurement)
        double_only = double_only || (std::isfinite(v) && std::abs(v) > 3.4e38);
      int precision = firmware_cases::kBothPrecisions;
      if (double_only) precision = firmware_cases::kDoubleOnly;
      if (in.float_only) precision = firmware_cases::kFloatOnly;
      double U[GSP_LEG_FORCES];
      gsp_status s;
      gsp_fault f;
      if (in.float_only) {
        if (!config_f) throw std::logic_error("a float-only step needs the sequence's float configuration");
        s = floatOnlyVerdict(*config_f, hold, in, f);
        for (int k = 0; k < GSP_LEG_FORCES; ++k)
          U[k] = state.safe_output[k];
      } else {
        const gsp_measurement mc = firmware_cases::measurementOf<gsp_measurement>(in.measurement.data());
        const gsp_reference rc = firmware_cases::referenceOf<gsp_reference>(in.reference.data());
        s = gsp_controller_step(&config, &state, &mc, &rc, U);
        f = state.fault;
      }
      step_text += "    {" + list(in.measurement.data(), 30) + ",\n     " + list(in.reference.data(), 24) + ",\n     " +
                   std::to_string(s) + ", " + list(U, GSP_LEG_FORCES) + ",\n     " + std::to_string(f.stage) + ", " +
                   std::to_string(f.leg) + ", " + number(f.value) + ", " + number(f.limit) + ", " +
                   std::to_string(precision) + "},\n";
    }
    const double gains[4] = {g.kp1, g.kd1, g.kp2, g.kd2};
    const gsp_stage_limits& l1 = config.lower_limits;
    const gsp_stage_limits& l2 = config.upper_limits;
    const double limits[8] = {l1.leg_min, l1.leg_max, l1.force_limit, l1.max_condition,
                              l2.leg_min, l2.leg_max, l2.force_limit, l2.max_condition};
    double masses[12];
    for (int i = 0; i < 6; ++i) {
      masses[i] = config.lower_reflected_mass[i];
      masses[6 + i] = config.upper_reflected_mass[i];
    }
    seq_text += "    {" + std::to_string(config.law) + ", " + std::to_string(config.mounting) + ", " + list(gains, 4) +
                ", " + list(limits, 8) + ", " + list(masses, 12) + ",\n     " + list(hold.data(), 30) + ",\n     " +
                std::to_string(init_status) + ", " + list(init_forces, GSP_LEG_FORCES) + ", " + std::to_string(first) +
                ", " + std::to_string(steps.size()) + "},\n";
    first += static_cast<int>(steps.size());
  };
  // Every `every`-th tick of a recording, as it was measured and commanded.
  const auto stepsAlong = [](const MainJobRecording& r, size_t every) {
    Steps steps;
    for (size_t k = 0; k < r.ticks.size(); k += every)
      steps.push_back({arrayOf(r.ticks[k].measurement), arrayOf(r.ticks[k].reference1, r.goal2)});
    return steps;
  };
  for (const MainJobRecording& r : recordings) {
    Steps steps = stepsAlong(r, 4000);
    const auto good = steps.back();
    auto nan_measurement = good, inf_measurement = good, nan_reference = good, far = good, fast = good, planar = good;
    auto far_f = good, fast_f = good;
    nan_measurement.measurement[14] = firmware_cases::kNaN;  // plate 2's z
    inf_measurement.measurement[3] = firmware_cases::kInf;   // plate 1's alpha
    nan_reference.reference[12 + 2] = firmware_cases::kNaN;  // plate 1's commanded z''
    // Overflow inside the step, and a J_d singular to the last bit.
    far.measurement[12] = 1e200;  // plate 2 1e200 m away: the legs' directions are 0/0
    fast.measurement[6] = 1e306;  // plate 1 at 1e306 m/s: the forces overflow
    // The same at float's range, which double computes without overflow.
    far_f.measurement[12] = 1e36;
    fast_f.measurement[6] = 1e37;
    far_f.float_only = fast_f.float_only = true;
    // Both plates still at home, plate 2 lowered into plate 1's plane: no leg has a vertical component.
    const Vector12d home = dualHome(m, r.goal2);
    Vector6d lowered = r.goal2;
    lowered[2] = home[2];
    planar.measurement = arrayOf(stillPlates(home.head<6>(), lowered));
    steps.insert(steps.end(),
                 {nan_measurement, inf_measurement, nan_reference, far, fast, far_f, fast_f, planar, good});
    const gsp_controller_config_f config_f = cAbiConfig<gsp_controller_config_f>(m, r.law, r.gains);
    add_sequence(cAbiConfig<gsp_controller_config>(m, r.law, r.gains), r.gains, arrayOf(r.start), steps, &config_f);
  }
  for (const MainJobRecording& r : recordings) {
    const LimitSequence seq = limitSequence(m, r.law, r.gains, r.goal2);
    gsp_controller_config config = cAbiConfig<gsp_controller_config>(seq.model, r.law, r.gains);
    config.lower_limits = cAbiLimits<gsp_stage_limits>(seq.model.lower);
    config.upper_limits = cAbiLimits<gsp_stage_limits>(seq.model.upper);
    Steps steps;
    for (const LimitStep& step : seq.steps)
      steps.push_back({arrayOf(step.measurement), arrayOf(step.reference1, step.goal2)});
    const Vector12d home = dualHome(seq.model, r.goal2);
    add_sequence(config, r.gains, arrayOf(stillPlates(home.head<6>(), r.goal2)), steps);
  }
  const DualStageModel& on_deck = deckJobModel();
  for (const MainJobRecording& r : deck) {
    gsp_controller_config config = cAbiConfig<gsp_controller_config>(on_deck, r.law, r.gains);
    config.upper_limits = cAbiLimits<gsp_stage_limits>(on_deck.upper);
    Steps steps = stepsAlong(r, 250);
    const auto good = steps.back();
    auto nan_accel = good, raised = good;
    nan_accel.measurement[24 + 3] = firmware_cases::kNaN;  // the deck's roll acceleration
    raised.measurement[12 + 2] += 0.3;                     // plate 2 0.3 m up: past the M600's strokes
    steps.insert(steps.end(), {nan_accel, raised, good});
    add_sequence(config, r.gains, arrayOf(r.start), steps);
  }
  // Computed torque with the drives' reflected masses in its model, in the
  // lab along the main job and on the deck along the deck's job (the paper's
  // law has no model to carry them).
  for (const MainJobRecording& r : recordings) {
    if (r.law != ControlLaw::computed_torque) continue;
    Steps steps = stepsAlong(r, 4000);
    add_sequence(cAbiConfig<gsp_controller_config>(driven, r.law, r.gains), r.gains, arrayOf(r.start), steps);
  }
  for (const MainJobRecording& r : deck) {
    if (r.law != ControlLaw::computed_torque) continue;
    gsp_controller_config config = cAbiConfig<gsp_controller_config>(on_deck, r.law, r.gains);
    config.upper_limits = cAbiLimits<gsp_stage_limits>(on_deck.upper);
    for (int i = 0; i < 6; ++i)
      config.upper_reflected_mass[i] = driven.upper.reflected_mass[i];
    Steps steps = stepsAlong(r, 250);
    add_sequence(config, r.gains, arrayOf(r.start), steps);
  }
  std::string text =
      "// Generated by tests/controller_core_test.cpp (FirmwareReference) from the host runtime's C ABI;\n"
      "// do not edit. Steps along the main job for both laws, then refused inputs, then each limit tripped,\n"
      "// then the deck's job, then computed torque with the drives' reflected masses.\n"
      "// Refresh: GSP_WRITE_FIRMWARE_CASES=<this file> <build>/tests/controller_core_test "
      "--gtest_filter=FirmwareReference.*\n"
      "#pragma once\n\n#include \"reference_case.h\"\n\nnamespace firmware_cases {\n\n";
  text += "inline constexpr double kLowerParam[256] = " + list(m.lower.param.data(), 256) + ";\n";
  text += "inline constexpr double kUpperParam[256] = " + list(m.upper.param.data(), 256) + ";\n";
  text += "inline constexpr double kDeckUpperParam[256] = " + list(on_deck.upper.param.data(), 256) + ";\n";
  text += "inline constexpr double kGravity[3] = " + list(m.lower.robot.gravity.data(), 3) + ";\n";
  text += "inline constexpr double kLowerLegDamping = " + number(m.lower.leg_damping) + ";\n";
  text += "inline constexpr double kUpperLegDamping = " + number(m.upper.leg_damping) + ";\n\n";
  text += "inline constexpr Sequence kSequences[] = {\n" + seq_text + "};\n\n";
  text += "inline constexpr Step kSteps[] = {\n" + step_text + "};\n\n}  // namespace firmware_cases\n";
  return text;
}

}  // namespace gsp::test
