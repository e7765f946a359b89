// The image count_instructions.py traces under QEMU (-singlestep -d
// exec,nochain: one trace line per executed instruction) to count what one
// controller step executes. It makes every counted call from a harness of its
// own with a single call site, so the script knows where each call returns
// to, and it names each call on the semihosting console, in order, so the
// script can tell the counts apart:
//   "count calibration <iterations>": the calibration loop below, whose
//     instruction count is known exactly (a wrong count fails the run);
//   "count <law> <case> <status>": one step of a host reference case
//     (tests/firmware_reference/controller_cases.h), filled the way
//     emulated_controller_test.cpp does. The status must be the host's, so
//     the counted paths are the ones the host took; the forces are that
//     test's concern. The lab's sequences that set the configuration's
//     limits are left out: this counts the steps of the main job; the
//     deck's job counts as "<law>_deck";
//   "count <law>_legs <case> <status>": one encoder-input step of the
//     host's encoder cases (encoder_cases.h), every tick of each sequence
//     in order, since the estimator carries from tick to tick ("_legs_deck"
//     on the deck).
#include "case_inputs.h"
#include "semihosting.h"

namespace {

using namespace firmware_test;

// Static, so every field this image does not set is zero ("none").
Config config;
State state;
Encoders encoders;
EncoderState encoder_state;

const char* lawName(int law) { return law == GSP_LAW_PAPER_PD ? "paper_pd" : "computed_torque"; }

// Keeps each harness's call a call (not a tail call), so it returns into the harness.
volatile int last_result;

}  // namespace

// The calibration: 2 + 8 * r0 instructions for r0 >= 1 iterations, from the
// entry to the return (push, pop, and per iteration bl, bx, cmp, ite, moveq,
// movne, subs, bne; the IT block's skipped instruction still counts, as it
// still issues on the core). It covers the kinds of control flow the step
// uses: direct and conditional branches, call and return, a pop into pc.
// count_instructions.py checks the listing is exactly this.
extern "C" void gsp_count_calibration(int iterations);
asm(R"(
  .syntax unified
  .thumb
  .pushsection .text.gsp_count_calibration,"ax",%progbits
  .global gsp_count_calibration
  .type gsp_count_calibration, %function
  .thumb_func
gsp_count_calibration:
  push {r4, lr}
1:
  bl gsp_count_calibration_leaf
  cmp r0, #1
  ite eq
  moveq r4, #1
  movne r4, #0
  subs r0, r0, #1
  bne 1b
  pop {r4, pc}
  .size gsp_count_calibration, .-gsp_count_calibration

  .type gsp_count_calibration_leaf, %function
  .thumb_func
gsp_count_calibration_leaf:
  bx lr
  .size gsp_count_calibration_leaf, .-gsp_count_calibration_leaf
  .popsection
)");

// The harnesses: one call site each (count_instructions.py finds it).
extern "C" __attribute__((noinline)) void gsp_count_calibration_call(int iterations) {
  gsp_count_calibration(iterations);
  last_result = iterations;
}

extern "C" __attribute__((noinline)) gsp_status gsp_count_step_call(const Config* c, State* s, const Measurement* m,
                                                                    const Reference* r, real* U) {
  const gsp_status status = step(c, s, m, r, U);
  last_result = status;
  return status;
}

extern "C" __attribute__((noinline)) gsp_status gsp_count_step_legs_call(const Config* c, const Encoders* e,
                                                                         EncoderState* s, const Legs* l,
                                                                         const Reference* r, real* U) {
  const gsp_status status = step_legs(c, e, s, l, r, U);
  last_result = status;
  return status;
}

namespace {

void announce(const char* law, const char* input, int index, int status) {
  mps2::write("count ");
  mps2::write(law);
  mps2::write(input);
  mps2::write(" ");
  mps2::writeInt(index);
  mps2::write(" ");
  mps2::writeInt(status);
  mps2::write("\n");
}

void calibrate(int iterations) {
  mps2::write("count calibration ");
  mps2::writeInt(iterations);
  mps2::write("\n");
  gsp_count_calibration_call(iterations);
}

}  // namespace

int main() {
  using namespace firmware_cases;
  calibrate(1);
  calibrate(1000);

  bool ok = true;
  for (const Sequence& seq : kSequences) {
    const bool deck = seq.mounting == GSP_MOUNTING_DECK;
    if (setsLimits(seq) && !deck) continue;
    setSequence(config, seq);
    const Measurement hold = measurementOf(seq.hold);
    if (init(&config, &hold, &state) != seq.init_status) {
      mps2::write("FAIL: init of ");
      mps2::write(lawName(seq.law));
      mps2::write(" differs from the host's\n");
      ok = false;
      continue;
    }
    for (int i = seq.first_step; i < seq.first_step + seq.step_count; ++i) {
      if (!replays(kSteps[i], GSP_FIRMWARE_FLOAT)) continue;  // an overflow at the other precision's range
      const Measurement meas = measurementOf(kSteps[i].measurement);
      const Reference ref = referenceOf(kSteps[i].reference);
      real U[GSP_LEG_FORCES];
      announce(lawName(seq.law), deck ? "_deck" : "", i, kSteps[i].status);
      if (gsp_count_step_call(&config, &state, &meas, &ref, U) != kSteps[i].status) {
        mps2::write("FAIL: the status of step ");
        mps2::writeInt(i);
        mps2::write(" differs from the host's\n");
        ok = false;
      }
    }
  }
  for (const EncoderSequence& seq : kEncoderSequences) {
    setEncoderSequence(config, encoders, seq);
    const Legs hold = legsOf(seq.hold, seq.hold + 12);
    const Measurement guess = measurementOf(seq.guess);
    if (init_legs(&config, &encoders, &hold, &guess, &encoder_state) != seq.init_status) {
      mps2::write("FAIL: the init from the lengths differs from the host's\n");
      ok = false;
      continue;
    }
    for (int i = seq.first_step; i < seq.first_step + seq.step_count; ++i) {
      const Legs legs = legsOf(kEncoderSteps[i].legs, kEncoderSteps[i].deck);
      const Reference ref = referenceOf(kEncoderSteps[i].reference);
      real U[GSP_LEG_FORCES];
      announce(lawName(seq.law), seq.mounting == GSP_MOUNTING_DECK ? "_legs_deck" : "_legs", i,
               kEncoderSteps[i].status);
      if (gsp_count_step_legs_call(&config, &encoders, &encoder_state, &legs, &ref, U) != kEncoderSteps[i].status) {
        mps2::write("FAIL: the status of encoder step ");
        mps2::writeInt(i);
        mps2::write(" differs from the host's\n");
        ok = false;
      }
    }
  }
  mps2::write(ok ? "PASS\n" : "FAIL\n");
  return ok ? 0 : 1;
}
