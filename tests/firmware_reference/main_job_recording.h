// The main job's closed loop (README: 60 s of sea state 6 in head seas, plate
// 2 held at (0, 0, 2.403 m, 0, 0, 0), coupled plant, no noise or delay),
// run as simulate() runs it, with every controller tick recorded: what the
// controller saw and what it returned. The float-against-double figures and
// the firmware's reference cases are drawn from it; runMainJob also takes
// another controller (the single-precision C ABI) in the same loop.
#pragma once

#include "gsp/scenario.h"
#include "gsp/ship_motion.h"
#include "gsp/simulation.h"

#include <functional>
#include <memory>
#include <vector>

namespace gsp::test {

struct ControllerTick {
  PlateMeasurement measurement;
  PoseMotion reference1;
  Vector12d U;  // what the controller returned (the runtime's controllerStep in recordMainJob)
  Status status;
};

struct MainJobRecording {
  ControlLaw law;
  ControllerGains gains;
  Vector6d goal2;
  Vector12d hold;          // plate coordinates the controller was initialised with
  PlateMeasurement start;  // the plates' world poses and rates at t = 0
  std::vector<PoseMotion> reference1;
  Vector6d home1;
  Eigen::Matrix<double, 24, 1> x0;    // the plant's state (p, p') at t = 0
  std::vector<ControllerTick> ticks;  // at t = k * 1 ms
};

// Plate 1's reference for the main job's sea, at a fixed scale (the
// translations x 0.01, the rotations 1:1): the paper's law on the coupled
// plant sags 12 cm (it does not compensate the M600's weight), and at this
// scale the M600 keeps room for it, so both laws run the whole minute.
inline PlateReference mainJobReference(const DualStageModel& m, double duration) {
  ReferencePlan plan;
  plan.duration = duration;
  plan.translation_scale = 0.01;
  plan.rotation_scale = 1.0;
  PlateReference reference;
  double failure_time = 0;
  const Status s = planPlateReference(m, ShipMotion(ShipMotionOptions{}), plan, reference, failure_time);
  if (!s.ok()) reference.samples.clear();
  return reference;
}

// The start of simulate()'s run: plate 1 on its reference (for the paper's
// law, offset by the sag its gravity error leaves), plate 2 on its goal;
// everything of the recording but the ticks.
inline MainJobRecording mainJobStart(const DualStageModel& m, const PlateReference& reference, ControlLaw law,
                                     double duration) {
  MainJobRecording r;
  r.law = law;
  r.gains = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  r.goal2 = SimulationOptions{}.plate2_goal;
  r.home1 = reference.home1;
  const int ticks = static_cast<int>(std::lround(duration / 1e-3));
  r.reference1.assign(reference.samples.begin(), reference.samples.begin() + ticks + 1);

  Eigen::Matrix<double, 24, 1>& x = r.x0;
  const PoseMotion& r0 = r.reference1[0];
  PoseMotion start1 = r0;
  for (int it = 0; it < 20; ++it) {
    const FrameMotion base0 = mountedMotion(frameMotion(start1), m.mount);
    const PoseMotion goal_rel = poseMotion(relativeMotion(base0, frameMotion(stillPose(r.goal2))));
    x << start1.p, goal_rel.p, start1.pd, goal_rel.pd;
    if (law != ControlLaw::paper_pd) break;
    const Vector6d next = r0.p - paperLawSag(m, x.head<12>(), r.gains.kp1);
    const double change = (next - start1.p).norm();
    start1.p = next;
    if (change < 1e-13) break;
  }
  r.hold = x.head<12>();
  r.start = measurePlates(m, x);
  return r;
}

// One controller tick: the world measurement and plate 1's reference in
// (plate 2's goal is r.goal2), the twelve leg forces out.
using MainJobController = std::function<Status(const PlateMeasurement&, const PoseMotion&, Vector12d&)>;

// The closed loop of simulate() (RK4 at 1 ms, the controller every 1 ms,
// the leg forces held in between) from r.x0, recording every tick in r.ticks.
// On the deck r.reference1 is the deck's motion: plate 1 moves so, its
// acceleration is measured with the poses, and only stage 2 is integrated.
inline void runMainJob(const DualStageModel& m, MainJobRecording& r, const MainJobController& controller) {
  auto plant = std::make_unique<DualStageData>();
  Eigen::Matrix<double, 24, 1> x = r.x0;
  const size_t ticks = r.reference1.size() - 1;
  const bool deck = m.mounting == Mounting::deck;
  r.ticks.clear();
  r.ticks.reserve(ticks + 1);
  for (size_t k = 0; k <= ticks; ++k) {
    ControllerTick t;
    t.measurement = measurePlates(m, x);
    if (deck) t.measurement.p1dd = r.reference1[k].pdd;
    t.reference1 = r.reference1[k];
    t.status = controller(t.measurement, t.reference1, t.U);
    r.ticks.push_back(t);
    if (k == ticks) break;
    const Status s = deck ? deckPlantStep(m, *plant, t.U, r.reference1[k], r.reference1[k + 1], 1e-3, 0, 1e-3, x)
                          : plantStep(m, *plant, true, t.U, 1e-3, x);
    if (!s.ok()) break;
  }
}

// r's closed loop with the runtime's controllerStep, initialised on r.hold.
inline void runWithRuntimeController(const DualStageModel& m, MainJobRecording& r) {
  auto ctrl = std::make_unique<ControllerData>();
  if (!initController(m, *ctrl, r.hold).ok()) return;
  runMainJob(m, r, [&](const PlateMeasurement& meas, const PoseMotion& ref1, Vector12d& U) {
    return controllerStep(m, r.law, r.gains, *ctrl, meas, ref1, r.goal2, U);
  });
}

// The main job with the runtime's controllerStep, as simulate() runs it.
inline MainJobRecording recordMainJob(const DualStageModel& m, const PlateReference& reference, ControlLaw law,
                                      double duration) {
  MainJobRecording r = mainJobStart(m, reference, law, duration);
  runWithRuntimeController(m, r);
  return r;
}

}  // namespace gsp::test
