// The host's reference cases (tests/firmware_reference/controller_cases.h:
// steps along the main job for both laws, refused steps, and each of the
// configuration's limits tripped, with the state's fault) replayed
// through gsp_controller.h on the emulated Cortex-M, in the image's
// precision. Statuses must match exactly; leg forces within a tolerance
// relative to max(|U_host|, 1 N):
//   double (Cortex-M7): 1e-12, some 5000 ulps. Same code and inputs; only
//     libm's sin/cos/atan2 (newlib against glibc, each within an ulp or so)
//     and GCC's contraction into fused multiply-adds differ, amplified by
//     the solves (cond(J_d) ~ 14) and by the cancellation of terms up to
//     ~1e4 N into forces of ~100 N (measured: 3e-15).
//   float (Cortex-M4F): 2e-4, the host's bound for float against double on
//     the whole main job (controller_core_test, MainJob.FloatAgainstDouble:
//     3e-5 at worst over 60001 ticks; float_main_job_test), which these
//     steps are drawn from (measured: 5e-6).
// On the deck (the deck's job: stage 2 alone, its base 40 m from the
// unit's reference point) the world poses are 20 times larger and their
// last bits cost more: one ulp of each pose moves the forces by 1.3e-12
// (paper's law) and 1.8e-11 (computed torque) on the host, against 8.2e-15
// and 1.3e-13 in the lab (controller_core_test,
// CAbi.OnTheDeckALastBitOfThePosesCostsMore). Tolerances: double 1e-10
// (measured: 3.7e-11), float 3e-2, the host's bound for float against
// double on the deck (controller_core_test,
// CAbi.OnTheDeckThePoseStepIsTheRuntimes, measured 1.1e-2).
// Each image replays the overflows at its own range: double a plate 1e200 m
// away and a rate of 1e306 m/s (infinite in float), float 1e36 m and
// 1e37 m/s (which double computes), whose status and fault are the host's
// float interface's; with plate 2 in plate 1's plane they trip
// GSP_SINGULAR, GSP_UNREACHABLE and GSP_NOT_FINITE in either precision.
// Then the encoder-input cases (encoder_cases.h): per law 40 consecutive
// ticks of the main job from the leg lengths, a NaN length, a length past
// its stroke, a jump forward kinematics cannot follow in its two steps and
// a NaN reference, each followed by a good tick. Tolerances: double 1e-9,
// since the estimator differentiates the poses forward kinematics gives and
// carries libm's last bits through K_D (measured: 4.5e-11); float 0.1,
// the host's bound for the float encoder step against double
// (encoder_step_test, EncoderStep.FloatFollowsDouble, measured 4e-2 at
// worst over 1000 ticks): float's forward kinematics resolves the plates to
// a few um, which the estimator's rates carry through K_D. The same follow
// on the deck's job, with the unit's deck motion and a NaN deck roll
// (EncoderStep.OnTheDeckFloatFollowsDouble: 3.9e-2 on the host).
// After each pose sequence, what the interface refuses by its own
// definition (GSP_BAD_ARGUMENT: an unknown law, another mounting than
// init's, a null measurement) must hold the host's last forces.
// The run must return every status gsp_controller.h defines, each where the
// host returned it. Also measures each law's deepest step stack by painting
// the stack first.
// With GSP_PERTURBED_STEP=<i> the host's forces of step i are nudged by ten
// tolerances, so that step, and only it, must fail (CTest checks that).
#include "case_inputs.h"
#include "semihosting.h"

#include <cmath>
#include <cstdint>

extern "C" std::uint32_t __stack_limit[];

namespace {

using namespace firmware_test;

#if GSP_FIRMWARE_FLOAT
constexpr double kTolerance = 2e-4;
constexpr double kDeckTolerance = 3e-2;
constexpr double kEncoderTolerance = 0.1;
constexpr const char* kName = "float on Cortex-M4F";
#else
constexpr double kTolerance = 1e-12;
constexpr double kDeckTolerance = 1e-10;
constexpr double kEncoderTolerance = 1e-9;
constexpr const char* kName = "double on Cortex-M7";
#endif

Config config;  // 4 kB (double): static rather than on the measured stack
State state;
Encoders encoders;
EncoderState encoder_state;

std::uint32_t* stackPointer() {
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

constexpr std::uint32_t kPaint = 0xC0FFEE11u;

// Paints the free stack below this function's own frame and 64 bytes more.
__attribute__((noinline)) void paintStack() {
  for (std::uint32_t *p = __stack_limit, *end = stackPointer() - 16; p < end; ++p)
    *p = kPaint;
}

// Bytes used below `top` since the last paintStack.
long stackUsedBelow(const std::uint32_t* top) {
  const std::uint32_t* p = __stack_limit;
  while (p < top && *p == kPaint)
    ++p;
  return (top - p) * 4;
}

struct Tally {
  int checked = 0, failed = 0;
  double worst = 0;  // relative difference
  long stack = 0;    // deepest step, bytes
};

// The statuses this image returned as the host did (bit s for status s):
// the run must trip every one the interface defines.
std::uint32_t statuses_matched = 0;

const char* lawName(const firmware_cases::Sequence& s) {
  const bool paper = s.law == GSP_LAW_PAPER_PD;
  if (s.mounting == GSP_MOUNTING_DECK) return paper ? "paper_pd on the deck" : "computed_torque on the deck";
  const bool limited = setsLimits(s);
  if (paper) return limited ? "paper_pd, each limit tripped" : "paper_pd";
  return limited ? "computed_torque, each limit tripped" : "computed_torque";
}

void report(const char* what, const Tally& t, double tolerance = kTolerance) {
  mps2::write(what);
  mps2::write(": ");
  mps2::writeInt(t.checked);
  mps2::write(" host cases, ");
  mps2::writeInt(t.failed);
  if (tolerance > 0) {
    mps2::write(" failed, worst relative leg-force difference ");
    mps2::writeScientific(t.worst);
    mps2::write(" (tolerance ");
    mps2::writeScientific(tolerance);
    mps2::write("), deepest step stack ");
  } else {
    mps2::write(" failed, each group within its tolerance above, deepest step stack ");
  }
  mps2::writeInt(t.stack);
  mps2::write(" bytes (painted)\n");
}

// The host's forces for step i, nudged in the perturbed image.
const double* expectedForces(int i, double (&nudged)[GSP_LEG_FORCES]) {
#ifdef GSP_PERTURBED_STEP
  if (i == GSP_PERTURBED_STEP) {
    for (int k = 0; k < GSP_LEG_FORCES; ++k)
      nudged[k] = firmware_cases::kSteps[i].leg_forces[k];
    nudged[0] *= 1 + 10 * kTolerance;
    return nudged;
  }
#else
  (void)nudged;
#endif
  return firmware_cases::kSteps[i].leg_forces;
}

// The state's fault after step i against the host's: the same stage and
// leg, the value and the limit within the tolerance.
template <class HostStep>
bool sameFault(const State& s, const HostStep& host, double tolerance = kTolerance) {
  const auto near = [tolerance](double a, double b) {
    return std::fabs(a - b) <= tolerance * (std::fabs(b) > 1 ? std::fabs(b) : 1);
  };
  return s.fault.stage == host.fault_stage && s.fault.leg == host.fault_leg && near(s.fault.value, host.fault_value) &&
         near(s.fault.limit, host.fault_limit);
}

void compare(Tally& t, const char* what, int index, int status, int expected_status, const real* U,
             const double* expected, bool fault_ok = true, double tolerance = kTolerance) {
  ++t.checked;
  bool ok = status == expected_status && fault_ok;
  double worst = 0;
  for (int k = 0; k < GSP_LEG_FORCES; ++k) {
    const double scale = std::fabs(expected[k]) > 1 ? std::fabs(expected[k]) : 1;
    const double error = std::fabs(static_cast<double>(U[k]) - expected[k]) / scale;
    if (!(error <= worst)) worst = error;
  }
  ok = ok && worst <= tolerance;
  if (worst > t.worst) t.worst = worst;
  if (ok) {
    statuses_matched |= 1u << status;
    return;
  }
  ++t.failed;
  mps2::write("FAIL: ");
  mps2::write(what);
  mps2::write(" ");
  mps2::writeInt(index);
  mps2::write(": status ");
  mps2::writeInt(status);
  mps2::write(" (host ");
  mps2::writeInt(expected_status);
  mps2::write("), worst relative difference ");
  mps2::writeScientific(worst);
  mps2::write("\n");
}

}  // namespace

int main() {
  using namespace firmware_cases;

  Tally all;
  for (const Sequence& seq : kSequences) {
    Tally t;
    setSequence(config, seq);
    const double tolerance = seq.mounting == GSP_MOUNTING_DECK ? kDeckTolerance : kTolerance;
    const Measurement hold = measurementOf(seq.hold);
    const gsp_status s = init(&config, &hold, &state);
    compare(t, "init of law", seq.law, s, seq.init_status, state.safe_output, seq.init_forces, true, tolerance);

    for (int i = seq.first_step; i < seq.first_step + seq.step_count; ++i) {
      if (!replays(kSteps[i], GSP_FIRMWARE_FLOAT)) continue;  // an overflow at the other precision's range
      const Measurement meas = measurementOf(kSteps[i].measurement);
      const Reference ref = referenceOf(kSteps[i].reference);
      real U[GSP_LEG_FORCES];
      std::uint32_t* top = stackPointer();
      paintStack();
      const gsp_status status = step(&config, &state, &meas, &ref, U);
      const long used = stackUsedBelow(top);
      if (used > t.stack) t.stack = used;
      double nudged[GSP_LEG_FORCES];
      compare(t, "step", i, status, kSteps[i].status, U, expectedForces(i, nudged),
              sameFault(state, kSteps[i], tolerance), tolerance);
    }
    // What the interface refuses by its own definition, whatever the host:
    // an unknown law, a mounting other than init's, a null measurement;
    // each holds the safe output (checked against the host's last forces).
    const Measurement meas = measurementOf(kSteps[seq.first_step].measurement);
    const Reference ref = referenceOf(kSteps[seq.first_step].reference);
    const double* held = kSteps[seq.first_step + seq.step_count - 1].leg_forces;
    real U[GSP_LEG_FORCES];
    config.law = 7;
    compare(t, "unknown law", seq.law, step(&config, &state, &meas, &ref, U), GSP_BAD_ARGUMENT, U, held, true,
            tolerance);
    config.law = seq.law;
    config.mounting = seq.mounting == GSP_MOUNTING_DECK ? GSP_MOUNTING_LAB : GSP_MOUNTING_DECK;
    compare(t, "other mounting", seq.law, step(&config, &state, &meas, &ref, U), GSP_BAD_ARGUMENT, U, held, true,
            tolerance);
    config.mounting = seq.mounting;
    compare(t, "null measurement", seq.law, step(&config, &state, nullptr, &ref, U), GSP_BAD_ARGUMENT, U, held, true,
            tolerance);
    report(lawName(seq), t, tolerance);
    all.checked += t.checked;
    all.failed += t.failed;
    if (t.stack > all.stack) all.stack = t.stack;
  }
  for (const EncoderSequence& seq : kEncoderSequences) {
    Tally t;
    setEncoderSequence(config, encoders, seq);
    const Legs hold = legsOf(seq.hold, seq.hold + 12);
    const Measurement guess = measurementOf(seq.guess);
    const gsp_status s = init_legs(&config, &encoders, &hold, &guess, &encoder_state);
    compare(t, "init from the lengths of law", seq.law, s, seq.init_status, encoder_state.controller.safe_output,
            seq.init_forces, true, kEncoderTolerance);
    for (int i = seq.first_step; i < seq.first_step + seq.step_count; ++i) {
      const EncoderStep& host = kEncoderSteps[i];
      const Legs legs = legsOf(host.legs, host.deck);
      const Reference ref = referenceOf(host.reference);
      real U[GSP_LEG_FORCES];
      std::uint32_t* top = stackPointer();
      paintStack();
      const gsp_status status = step_legs(&config, &encoders, &encoder_state, &legs, &ref, U);
      const long used = stackUsedBelow(top);
      if (used > t.stack) t.stack = used;
      // A jump's residual is the precision's own: only its stage, leg and kind must match.
      const bool fault_ok = status == GSP_NO_CONVERGENCE ? encoder_state.controller.fault.stage == host.fault_stage
                                                         : sameFault(encoder_state.controller, host, kEncoderTolerance);
      compare(t, "encoder step", i, status, host.status, U, host.leg_forces, fault_ok, kEncoderTolerance);
    }
    const bool paper = seq.law == GSP_LAW_PAPER_PD;
    if (seq.mounting == GSP_MOUNTING_DECK)
      report(paper ? "paper_pd from the leg lengths on the deck" : "computed_torque from the leg lengths on the deck",
             t, kEncoderTolerance);
    else
      report(paper ? "paper_pd from the leg lengths" : "computed_torque from the leg lengths", t, kEncoderTolerance);
    all.checked += t.checked;
    all.failed += t.failed;
    if (t.stack > all.stack) all.stack = t.stack;
  }
  report(kName, all, 0);
  // Every status of gsp_controller.h, each returned where the host's was.
  mps2::write("statuses returned as the host's:");
  bool every_status = true;
  for (gsp_status k = GSP_OK; k <= GSP_NO_CONVERGENCE; ++k) {
    const bool matched = (statuses_matched >> k) & 1u;
    every_status = every_status && matched;
    mps2::write(matched ? " " : " (not ");
    mps2::write(gsp_status_name(k));
    if (!matched) mps2::write(")");
  }
  mps2::write(every_status ? ": all\n" : ": FAIL, not every status tripped\n");
  const bool pass = all.failed == 0 && every_status;
  mps2::write(pass ? "PASS\n" : "FAIL\n");
  return pass ? 0 : 1;
}
