// The deck's job for the firmware's deck cases (GSP_MOUNTING_DECK): the
// M600 alone on the aft deck (deck_swell.h) of a swell of 3 cm heave and
// 0.5 deg roll at 1 rad/s, plate 2 held at its deck goal, stage 2's plant
// integrated as simulate() integrates it on the deck, every controller tick
// recorded; the measurement carries plate 1's (the deck's) acceleration.
#pragma once

#include "deck_swell.h"
#include "main_job_recording.h"
#include "test_robots.h"

#include <cmath>

namespace gsp::test {

inline const DualStageModel& deckJobModel() {
  static const DualStageModel m = makeDeckModel(m600(), aftDeck());
  return m;
}

inline constexpr Swell kDeckJobSwell{0.03, 0.5 * M_PI / 180, 1.0};

// The deck's job under `law` for `duration` s, with the runtime's
// controllerStep in the loop.
inline MainJobRecording recordDeckJob(ControlLaw law, double duration) {
  const DualStageModel& m = deckJobModel();
  MainJobRecording r;
  r.law = law;
  r.gains = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  r.goal2 = deckGoal(m);
  r.home1.setZero();
  const long ticks = std::lround(duration / 1e-3);
  for (long k = 0; k <= ticks; ++k)
    r.reference1.push_back(kDeckJobSwell.at(static_cast<double>(k) * 1e-3));
  // Plate 2 starts on its goal, moving with the deck as the goal asks.
  const PoseMotion& deck0 = r.reference1[0];
  const FrameMotion base0 = mountedMotion(frameMotion(deck0), m.mount);
  const PoseMotion goal_rel = poseMotion(relativeMotion(base0, frameMotion(stillPose(r.goal2))));
  r.x0 << deck0.p, goal_rel.p, deck0.pd, goal_rel.pd;
  r.hold = r.x0.head<12>();
  r.start = measurePlates(m, r.x0);
  r.start.p1dd = deck0.pdd;
  runWithRuntimeController(m, r);
  return r;
}

}  // namespace gsp::test
