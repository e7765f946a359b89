// The single-precision controller step (gsp_controller_step_f, what the
// Cortex-M4F firmware runs) against double on the main job (60 s of sea
// state 6, both laws): open loop on the double run's measurements, and in
// the loop in place of double, where its force errors feed back into the
// poses. Prints the figures the README quotes.
#include "test_robots.h"

#include "firmware_reference/c_abi_inputs.h"
#include "firmware_reference/main_job_recording.h"

#include "gsp/pose.h"

#include <cmath>

namespace gsp::test {
namespace {

const char* lawName(ControlLaw law) { return law == ControlLaw::paper_pd ? "paper's law" : "computed torque"; }

class MainJob : public ::testing::TestWithParam<ControlLaw> {};

// Open loop: on every tick of the double run, the C ABI in double gives
// controllerStep's forces bit for bit (the same core and inputs), and the C
// ABI in float, fed the same measurements, stays within the stated tolerance.
TEST_P(MainJob, FloatAgainstDouble) {
  const ControlLaw law = GetParam();
  const PlateReference reference = mainJobReference(dual(), 60.0);
  ASSERT_FALSE(reference.samples.empty());
  const MainJobRecording r = recordMainJob(dual(), reference, law, 60.0);
  ASSERT_EQ(r.ticks.size(), 60001u);

  // The recording is the main job's run: its first 2 s against simulate().
  SimulationOptions o;
  o.duration = 2.0;
  o.law = law;
  o.gains = r.gains;
  SimulationResult sim;
  ASSERT_TRUE(simulate(dual(), r.reference1, r.home1, o, sim).ok());
  for (const SimulationSample& s : sim.samples)
    ASSERT_EQ(s.U, r.ticks[static_cast<size_t>(std::lround(s.t * 1e3))].U) << "t = " << s.t;

  const gsp_controller_config config_d = cAbiConfig<gsp_controller_config>(dual(), law, r.gains);
  const gsp_controller_config_f config_f = cAbiConfig<gsp_controller_config_f>(dual(), law, r.gains);
  gsp_controller_state state_d;
  gsp_controller_state_f state_f;
  const gsp_measurement hold_d = cAbiMeasurement<gsp_measurement>(r.start);
  const gsp_measurement_f hold_f = cAbiMeasurement<gsp_measurement_f>(r.start);
  ASSERT_EQ(gsp_controller_init(&config_d, &hold_d, &state_d), GSP_OK);
  ASSERT_EQ(gsp_controller_init_f(&config_f, &hold_f, &state_f), GSP_OK);

  double max_abs[2] = {0, 0}, max_rel = 0, sum_sq = 0;
  long mismatches = 0;
  for (const ControllerTick& t : r.ticks) {
    ASSERT_TRUE(t.status.ok()) << describe(t.status);
    const gsp_measurement md = cAbiMeasurement<gsp_measurement>(t.measurement);
    const gsp_reference rd = cAbiReference<gsp_reference>(t.reference1, r.goal2);
    const gsp_measurement_f mf = cAbiMeasurement<gsp_measurement_f>(t.measurement);
    const gsp_reference_f rf = cAbiReference<gsp_reference_f>(t.reference1, r.goal2);
    double Ud[GSP_LEG_FORCES];
    float Uf[GSP_LEG_FORCES];
    ASSERT_EQ(gsp_controller_step(&config_d, &state_d, &md, &rd, Ud), GSP_OK);
    ASSERT_EQ(gsp_controller_step_f(&config_f, &state_f, &mf, &rf, Uf), GSP_OK);
    if (Eigen::Map<const Vector12d>(Ud) != t.U) ++mismatches;
    for (int i = 0; i < GSP_LEG_FORCES; ++i) {
      const double e = std::abs(double(Uf[i]) - t.U[i]);
      max_abs[i / 6] = std::max(max_abs[i / 6], e);
      max_rel = std::max(max_rel, e / std::max(std::abs(t.U[i]), 1.0));
      sum_sq += e * e;
    }
  }
  EXPECT_EQ(mismatches, 0) << "ticks where the C ABI (double) differs from controllerStep";
  const double rms = std::sqrt(sum_sq / (12.0 * static_cast<double>(r.ticks.size())));
  std::cout << "[ info ] main job, " << (law == ControlLaw::paper_pd ? "paper's law" : "computed torque")
            << ", float against double over " << r.ticks.size() << " ticks: max |dU| " << max_abs[0] << " N (E1500), "
            << max_abs[1] << " N (M600); rms " << rms << " N; max relative " << max_rel << "\n";
  // Float rounds the inputs to ~1e-7 (2e-7 m at 2 m, which K_P = 1e4 N/m
  // makes 2e-3 N) and every term of the model to 6e-8 of its size (terms up
  // to ~1e4 N before they cancel into forces of 100-1200 N). Measured: 8e-6
  // (paper's law) and 3e-5 (computed torque); 2e-4 keeps a margin of ~6x and
  // is also the emulated M4F test's tolerance against these host results.
  EXPECT_LT(max_rel, 2e-4);
}

// Plate 1 against its reference and plate 2 against its goal, as simulate()
// measures them (docs/model.md section 8): position error norm (m), rotation
// angle of R_d^T R (rad).
struct PoseErrors {
  double e1p, e1a, e2p, e2a;
};

PoseErrors poseErrors(const ControllerTick& t, const Vector6d& goal2) {
  const Transform T1 = poseTransform(t.measurement.p1), T2 = poseTransform(t.measurement.p2_world);
  const Transform R1 = poseTransform(t.reference1.p), G = poseTransform(goal2);
  return {(R1.t - T1.t).norm(), rotationAngle(R1.R, T1.R), (G.t - T2.t).norm(), rotationAngle(G.R, T2.R)};
}

// In the loop: the same start, reference and (double) plant, with the float
// C ABI as the controller; against the double run tick by tick.
TEST_P(MainJob, FloatInTheLoop) {
  const ControlLaw law = GetParam();
  const PlateReference reference = mainJobReference(dual(), 60.0);
  ASSERT_FALSE(reference.samples.empty());
  const MainJobRecording d = recordMainJob(dual(), reference, law, 60.0);
  ASSERT_EQ(d.ticks.size(), 60001u);

  MainJobRecording f = mainJobStart(dual(), reference, law, 60.0);
  const gsp_controller_config_f config = cAbiConfig<gsp_controller_config_f>(dual(), law, f.gains);
  gsp_controller_state_f state;
  const gsp_measurement_f hold = cAbiMeasurement<gsp_measurement_f>(f.start);
  ASSERT_EQ(gsp_controller_init_f(&config, &hold, &state), GSP_OK);
  runMainJob(dual(), f, [&](const PlateMeasurement& meas, const PoseMotion& ref1, Vector12d& U) {
    const gsp_measurement_f mf = cAbiMeasurement<gsp_measurement_f>(meas);
    const gsp_reference_f rf = cAbiReference<gsp_reference_f>(ref1, f.goal2);
    float Uf[GSP_LEG_FORCES];
    const gsp_status s = gsp_controller_step_f(&config, &state, &mf, &rf, Uf);
    for (int i = 0; i < GSP_LEG_FORCES; ++i)
      U[i] = Uf[i];
    return s == GSP_OK ? Status::success() : Status::failure(StatusCode::not_finite);
  });
  ASSERT_EQ(f.ticks.size(), d.ticks.size()) << "the float loop stopped early";

  double max_dU[2] = {0, 0}, sum_sq = 0;
  double max_dp[2] = {0, 0}, max_da[2] = {0, 0};  // plate 1, plate 2: pose difference between the runs
  double max_de[4] = {0, 0, 0, 0};                // |error_float - error_double|: e1p, e1a, e2p, e2a
  double max_e[4] = {0, 0, 0, 0};                 // the double run's own errors, for scale
  for (size_t k = 0; k < d.ticks.size(); ++k) {
    const ControllerTick &td = d.ticks[k], &tf = f.ticks[k];
    ASSERT_TRUE(tf.status.ok()) << "float step refused at t = " << 1e-3 * double(k);
    for (int i = 0; i < GSP_LEG_FORCES; ++i) {
      const double e = std::abs(tf.U[i] - td.U[i]);
      max_dU[i / 6] = std::max(max_dU[i / 6], e);
      sum_sq += e * e;
    }
    const Vector6d* pd[2] = {&td.measurement.p1, &td.measurement.p2_world};
    const Vector6d* pf[2] = {&tf.measurement.p1, &tf.measurement.p2_world};
    for (int s = 0; s < 2; ++s) {
      const Transform A = poseTransform(*pd[s]), B = poseTransform(*pf[s]);
      max_dp[s] = std::max(max_dp[s], (A.t - B.t).norm());
      max_da[s] = std::max(max_da[s], rotationAngle(A.R, B.R));
    }
    const PoseErrors ed = poseErrors(td, d.goal2), ef = poseErrors(tf, f.goal2);
    const double e_d[4] = {ed.e1p, ed.e1a, ed.e2p, ed.e2a}, e_f[4] = {ef.e1p, ef.e1a, ef.e2p, ef.e2a};
    for (int j = 0; j < 4; ++j) {
      max_de[j] = std::max(max_de[j], std::abs(e_f[j] - e_d[j]));
      max_e[j] = std::max(max_e[j], e_d[j]);
    }
  }
  const double rms = std::sqrt(sum_sq / (12.0 * static_cast<double>(d.ticks.size())));
  std::cout << "[ info ] main job, " << lawName(law) << ", float controller in the loop over " << d.ticks.size()
            << " ticks: max |dU| " << max_dU[0] << " N (E1500), " << max_dU[1] << " N (M600); rms " << rms
            << " N\n[ info ]   pose difference from the double run: plate 1 " << max_dp[0] << " m, " << max_da[0]
            << " rad; plate 2 " << max_dp[1] << " m, " << max_da[1] << " rad\n[ info ]   change of the errors: plate 1 "
            << max_de[0] << " m, " << max_de[1] << " rad (double's max " << max_e[0] << " m, " << max_e[1]
            << " rad); plate 2 " << max_de[2] << " m, " << max_de[3] << " rad (double's max " << max_e[2] << " m, "
            << max_e[3] << " rad)\n";
  // Float resolves a coordinate near 2.4 m to its ulp, 2.4e-7 m, so the
  // float step cannot hold plate 2 closer than that to where double holds it
  // (measured: 3.5e-7 m, paper's law; 2.4e-7 m, computed torque). Bounds:
  // 1e-6 m (about 4 ulps) and 1e-7 rad on either plate; leg forces within
  // 0.2 N, 2e-4 of the largest (~1200 N), the open-loop relative bound
  // (measured 0.03 N).
  for (int s = 0; s < 2; ++s) {
    EXPECT_LT(max_dp[s], 1e-6) << "plate " << s + 1;
    EXPECT_LT(max_da[s], 1e-7) << "plate " << s + 1;
  }
  EXPECT_LT(std::max(max_dU[0], max_dU[1]), 0.2);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, MainJob, ::testing::Values(ControlLaw::paper_pd, ControlLaw::computed_torque),
                         [](const auto& info) {
                           return std::string(info.param == ControlLaw::paper_pd ? "paper_pd" : "computed_torque");
                         });

}  // namespace
}  // namespace gsp::test
