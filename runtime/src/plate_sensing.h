// The simulation's measurement path (internal to simulation.cpp): what the
// controller sees at each tick, from the truth the plant records.
//   exact:     the plates' world poses and rates, `delay` s old (between two
//              ticks by cubic Hermite on the poses with their rates), plus
//              white noise;
//   estimated: each leg's length `latency` s old (the same interpolation),
//              rounded to its encoder's count with white noise, forward
//              kinematics warm-started from the last estimate; on the deck
//              the motion reference unit's outputs (SensorModel::mru) its
//              own latency old; the estimator, and its prediction over the
//              latencies.
#pragma once

#include "gsp/simulation.h"

#include <random>
#include <vector>

namespace gsp {

class PlateSensing {
 public:
  using State = Eigen::Matrix<double, 24, 1>;

  // `x0` is the plant's state at t = 0.
  PlateSensing(const DualStageModel& m, const SimulationOptions& o, const State& x0);

  // The truth at the tick: the plant's state, what it measures exactly
  // (measurePlates, and on the deck the deck's acceleration in p1dd), and
  // its legs and leg rates (12 each; zero for stage 1 on the deck).
  void record(const State& x, const PlateMeasurement& world, const Vector12d& legs, const Vector12d& leg_rates);

  // What the controller sees now, in plate coordinates. Fails (naming the
  // stage) when forward kinematics cannot place a plate from the measured
  // legs; the estimator then only predicts.
  Status measure(PlateState& seen);

  // On estimated state: the estimate against the truth recorded last.
  void compareWithTruth(SimulationSample& row) const;

 private:
  struct Record {
    State x;
    PlateMeasurement world;
    Vector12d legs, leg_rates;
    // On the deck, the unit's outputs before their white noise: its
    // integrated surge, sway, heave and true angles, their rates, and its
    // accelerometers (noise included: the integration carries it).
    Vector6d mru_pose, mru_rate, mru_accel;
  };
  // The unit's integration of its accelerometers up to this tick.
  void integrate_heave(Record& r);
  // The record `age` s before the last one (the first one before it).
  Record delayed(double age) const;
  void add_noise(PlateMeasurement& m);

  const DualStageModel& m_;
  const SimulationOptions& o_;
  double period_;
  std::vector<Record> ring_;
  Record first_;    // the machine at rest where it starts, for times before t = 0
  long count_ = 0;  // records so far
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  core::EstimatorTuning<double> tuning_;
  core::PlateEstimator<double> estimator_;
  Eigen::Vector3d heave_ = Eigen::Vector3d::Zero(), heave_rate_ = Eigen::Vector3d::Zero(),
                  heave_accel_ = Eigen::Vector3d::Zero();  // the unit's state, at the last record
  Eigen::Vector3d angle_error_ = Eigen::Vector3d::Zero();  // its angles' error, at the last measurement
  Vector12d estimate_p_ = Vector12d::Zero(), estimate_pd_ = Vector12d::Zero();
  double estimate_P_[12][6] = {};
};

}  // namespace gsp
