// Writes encoder_cases.h (layout in encoder_case.h): per law, the first
// ticks of the main job as the legs' encoders measure them (the recorded
// plates' leg lengths), then on consecutive ticks a NaN length, a length
// past its stroke, a 10 cm jump that two Newton steps cannot follow, a NaN
// reference, each followed by a good tick; then per law the same on the
// deck's job (deck_job_recording.h), the unit's deck motion with the
// lengths and a NaN deck roll first among the refused ticks. Each sequence
// is replayed from gsp_controller_init_legs through the host's C ABI
// (double), whose statuses, leg forces and faults become the reference;
// the emulated firmware replays them (emulated_controller_test.cpp).
#pragma once

#include "deck_job_recording.h"
#include "encoder_inputs.h"
#include "limit_cases.h"
#include "main_job_recording.h"
#include "write_cases.h"

#include <string>
#include <vector>

namespace gsp::test {

// One tick's input: the lengths, the world measurement they come from
// (plate 1's motion is the deck's on the deck), the reference
// (gsp_reference's order).
struct EncoderTick {
  Vector12d legs;
  PlateMeasurement measured;
  std::vector<double> reference;
};

inline std::vector<EncoderTick> encoderTicks(const DualStageModel& m, const MainJobRecording& r, int good_ticks) {
  const bool deck = m.mounting == Mounting::deck;
  std::vector<EncoderTick> ticks;
  const auto tick = [&](int k) {
    const PlateMeasurement& meas = r.ticks[k].measurement;
    return EncoderTick{legLengthsOf(m, meas), meas, arrayOf(r.ticks[k].reference1, r.goal2)};
  };
  for (int k = 1; k <= good_ticks; ++k)
    ticks.push_back(tick(k));
  int k = good_ticks;
  const auto refused = [&](auto&& spoil) {
    EncoderTick t = tick(++k);
    spoil(t);
    ticks.push_back(t);
    ticks.push_back(tick(++k));  // and a good tick after it
  };
  if (deck) refused([](EncoderTick& t) { t.measured.p1[3] = firmware_cases::kNaN; });  // the deck's roll
  const int first_leg = deck ? 6 : 0;
  refused([&](EncoderTick& t) { t.legs[first_leg + 3] = firmware_cases::kNaN; });  // leg 4
  refused([&](EncoderTick& t) { t.legs[8] = m.upper.leg_max + 0.01; });            // stage 2, leg 3 past its stroke
  refused([&](EncoderTick& t) { t.legs[first_leg] += 0.1; });                      // leg 1 jumps 10 cm
  // Plate 1's commanded z'' in the lab, plate 2's goal z on the deck.
  refused([&](EncoderTick& t) { t.reference[deck ? 18 + 2 : 12 + 2] = firmware_cases::kNaN; });
  return ticks;
}

inline std::vector<double> deckArray(const PlateMeasurement& meas) {
  std::vector<double> v;
  for (const Vector6d* x : {&meas.p1, &meas.p1d, &meas.p1dd})
    v.insert(v.end(), x->data(), x->data() + 6);
  return v;
}

// One sequence per recording of the model `m` (the lab's or the deck's).
inline void addEncoderSequences(const DualStageModel& m, const std::vector<MainJobRecording>& recordings,
                                int good_ticks, std::string& seq_text, std::string& step_text, int& first) {
  const bool deck = m.mounting == Mounting::deck;
  EncoderCaseSettings settings;
  if (deck) setDeckUnit(m, SensorModel{}, settings);
  for (const MainJobRecording& r : recordings) {
    gsp_controller_config config = cAbiConfig<gsp_controller_config>(m, r.law, r.gains);
    if (!deck) config.lower_limits = cAbiLimits<gsp_stage_limits>(m.lower);
    config.upper_limits = cAbiLimits<gsp_stage_limits>(m.upper);
    const gsp_encoder_config encoders = cAbiEncoders<gsp_encoder_config>(settings);
    // Forward kinematics starts 5 mm off in z on both plates.
    PlateMeasurement near = r.ticks[0].measurement;
    near.p1[2] += 5e-3;
    near.p2_world[2] += 5e-3;
    const PlateMeasurement& at0 = r.ticks[0].measurement;
    const Vector12d hold = legLengthsOf(m, at0);
    const gsp_encoder_measurement hold_c = cAbiLegs<gsp_encoder_measurement>(hold, at0);
    const gsp_measurement guess = cAbiMeasurement<gsp_measurement>(near);
    gsp_encoder_state state;
    const gsp_status init_status = gsp_controller_init_legs(&config, &encoders, &hold_c, &guess, &state);
    const std::string init_forces = list(state.controller.safe_output, GSP_LEG_FORCES);

    const std::vector<EncoderTick> ticks = encoderTicks(m, r, good_ticks);
    for (const EncoderTick& t : ticks) {
      const gsp_encoder_measurement legs_c = cAbiLegs<gsp_encoder_measurement>(t.legs, t.measured);
      const gsp_reference ref_c = firmware_cases::referenceOf<gsp_reference>(t.reference.data());
      double U[GSP_LEG_FORCES];
      const gsp_status s = gsp_controller_step_legs(&config, &encoders, &state, &legs_c, &ref_c, U);
      const gsp_fault& f = state.controller.fault;
      const std::vector<double> deck_motion = deck ? deckArray(t.measured) : std::vector<double>(18, 0.0);
      step_text += "    {" + list(t.legs.data(), 12) + ",\n     " + list(deck_motion.data(), 18) + ",\n     " +
                   list(t.reference.data(), 24) + ",\n     " + std::to_string(s) + ", " + list(U, GSP_LEG_FORCES) +
                   ",\n     " + std::to_string(f.stage) + ", " + std::to_string(f.leg) + ", " + number(f.value) + ", " +
                   number(f.limit) + "},\n";
    }
    const double gains[4] = {r.gains.kp1, r.gains.kd1, r.gains.kp2, r.gains.kd2};
    const gsp_stage_limits& l1 = config.lower_limits;
    const gsp_stage_limits& l2 = config.upper_limits;
    const double limits[8] = {l1.leg_min, l1.leg_max, l1.force_limit, l1.max_condition,
                              l2.leg_min, l2.leg_max, l2.force_limit, l2.max_condition};
    const firmware_cases::EncoderSequence arrays = encoderArrays(settings);
    std::vector<double> hold_all(hold.data(), hold.data() + 12);
    const std::vector<double> hold_deck = deck ? deckArray(at0) : std::vector<double>(18, 0.0);
    hold_all.insert(hold_all.end(), hold_deck.begin(), hold_deck.end());
    seq_text += "    {" + std::to_string(config.law) + ", " + std::to_string(config.mounting) + ", " + list(gains, 4) +
                ", " + list(limits, 8) + ",\n     " + list(arrays.encoders, 7) + ", " +
                std::to_string(arrays.kinematics_iterations) + ", " + list(arrays.deck_unit, 14) + ",\n     " +
                list(hold_all.data(), 30) + ",\n     " + list(arrayOf(near).data(), 30) + ",\n     " +
                std::to_string(init_status) + ", " + init_forces + ", " + std::to_string(first) + ", " +
                std::to_string(ticks.size()) + "},\n";
    first += static_cast<int>(ticks.size());
  }
}

inline std::string encoderCasesHeader(const DualStageModel& m, const std::vector<MainJobRecording>& recordings,
                                      const std::vector<MainJobRecording>& deck, int good_ticks) {
  std::string seq_text, step_text;
  int first = 0;
  addEncoderSequences(m, recordings, good_ticks, seq_text, step_text, first);
  addEncoderSequences(deckJobModel(), deck, good_ticks, seq_text, step_text, first);
  return "// Generated by tests/encoder_step_test.cpp (EncoderReference) from the host runtime's C ABI;\n"
         "// do not edit. Per law the main job's first ticks from the leg lengths, then refused inputs;\n"
         "// then the same on the deck's job.\n"
         "// Refresh: GSP_WRITE_ENCODER_CASES=<this file> <build>/tests/encoder_step_test "
         "--gtest_filter=EncoderReference.*\n"
         "#pragma once\n\n#include \"encoder_case.h\"\n\nnamespace firmware_cases {\n\n"
         "inline constexpr EncoderSequence kEncoderSequences[] = {\n" +
         seq_text + "};\n\ninline constexpr EncoderStep kEncoderSteps[] = {\n" + step_text +
         "};\n\n}  // namespace firmware_cases\n";
}

}  // namespace gsp::test
