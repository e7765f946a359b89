#include "gsp/simulation.h"

#include "gsp/scenario.h"

#include "plate_sensing.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gsp {

namespace {

// A pose's deviation from the goal in the goal's axes: the translation and
// the rotation vector of R_goal^T R (m, rad).
Vector6d goalFrameDeviation(const Transform& goal, const Transform& pose) {
  Vector6d d;
  d.head<3>() = goal.R.transpose() * (pose.t - goal.t);
  const Eigen::AngleAxisd turn(goal.R.transpose() * pose.R);
  d.tail<3>() = turn.angle() * turn.axis();
  return d;
}

using State = Eigen::Matrix<double, 24, 1>;  // p (12), p' (12)

int whole_ratio(double a, double b, const char* what) {
  const double r = a / b;
  const long n = std::lround(r);
  if (!(b > 0) || n < 1 || std::abs(r - static_cast<double>(n)) > 1e-9 * r)
    throw std::invalid_argument(std::string(what) + " must be a whole positive multiple");
  return static_cast<int>(n);
}

// A second-order Butterworth high-pass per leg (bilinear, prewarped): the
// part of the leg forces above the sea's band, whose rms is the force noise.
class ForceNoise {
 public:
  ForceNoise(double corner_hz, double period, const Vector12d& u0) {
    const double k = std::tan(M_PI * corner_hz * period), k2 = k * k, n = 1 / (1 + std::sqrt(2.0) * k + k2);
    b0_ = n;
    b1_ = -2 * n;
    a1_ = 2 * (k2 - 1) * n;
    a2_ = (1 - std::sqrt(2.0) * k + k2) * n;
    x1_ = x2_ = u0;  // a constant input passes nothing: start there
    y1_ = y2_ = Vector12d::Zero();
  }
  void add(const Vector12d& u) {
    const Vector12d y = b0_ * u + b1_ * x1_ + b0_ * x2_ - a1_ * y1_ - a2_ * y2_;
    x2_ = x1_;
    x1_ = u;
    y2_ = y1_;
    y1_ = y;
    sum_sq_ += y.cwiseProduct(y);
    ++n_;
  }
  // The largest rms over the stage's six legs.
  double rms(int stage) const {
    return n_ ? std::sqrt(sum_sq_.segment<6>(6 * stage).maxCoeff() / static_cast<double>(n_)) : 0.0;
  }

 private:
  double b0_, b1_, a1_, a2_;
  Vector12d x1_, x2_, y1_, y2_, sum_sq_ = Vector12d::Zero();
  long n_ = 0;
};

// Above every sea's band (the Bretschneider spectrum holds no energy worth
// the name past 1 Hz at the sea states gsp generates).
constexpr double kForceNoiseCornerHz = 2.0;

struct Accumulator {
  double sum_p = 0, sum_a = 0;
  void add(StageMetrics& s, double ep, double ea) {
    sum_p += ep;
    sum_a += ea;
    s.max_position_error = std::max(s.max_position_error, ep);
    s.max_angle_error = std::max(s.max_angle_error, ea);
  }
};

// The first recorded row with a leg force at its limit.
void note_saturation(SaturatedRow& first, const SimulationSample& row, const double limits[2]) {
  if (first.leg >= 0) return;
  for (int i = 0; i < 12; ++i)
    if (std::abs(row.U[i]) >= limits[i / 6]) {
      first = {row.t, i, row.U[i]};
      return;
    }
}

// One classical RK4 step of y' = f(t, y) from t0 over dt, with
// derivative(t, y, dy) returning its Status; y is left as it was on failure.
template <class Y, class Derivative>
Status rk4Step(const Derivative& derivative, double t0, double dt, Y& y) {
  Y k1, k2, k3, k4;
  Status s = derivative(t0, y, k1);
  if (s.ok()) s = derivative(t0 + 0.5 * dt, Y(y + 0.5 * dt * k1), k2);
  if (s.ok()) s = derivative(t0 + 0.5 * dt, Y(y + 0.5 * dt * k2), k3);
  if (s.ok()) s = derivative(t0 + dt, Y(y + dt * k3), k4);
  if (s.ok()) y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  return s;
}

// Computed torque's friction compensation: the model's friction at the
// legs' desired or measured rates, J_d at the measured pose (the law's).
void addFrictionCompensation(const LegDrives& model, const ControllerData& c, const PoseMotion& ref1,
                             FrictionCompensation which, Vector12d& U) {
  const bool desired = which == FrictionCompensation::desired;
  Vector12d rates;
  rates.head<6>().noalias() = c.dyn.model.Jd1 * (desired ? ref1.pd : Vector6d(c.pd.head<6>()));
  rates.tail<6>().noalias() = c.dyn.model.Jd2 * (desired ? c.goal2.pd : Vector6d(c.pd.tail<6>()));
  for (int i = 0; i < 12; ++i)
    U[i] += frictionForce(model.actuator(i), rates[i]);
}

}  // namespace

namespace {

// One RK4 step of the plant from t0 (in the control period) over dt, with
// accelerations(t, p, p', p'') the plant's right-hand side.
template <class Accelerations>
Status plantStepWith(const Accelerations& accelerations, double t0, double dt, State& x) {
  const auto derivative = [&](double t, const State& y, State& dy) {
    Vector12d a;
    const Status s = accelerations(t, y.head<12>(), y.tail<12>(), a);
    dy << y.tail<12>(), a;
    return s;
  };
  return rk4Step(derivative, t0, dt, x);
}

}  // namespace

Status plantStep(const DualStageModel& m, DualStageData& d, bool coupled, const Vector12d& U, double dt, State& x) {
  return plantStepWith(
      [&](double, const Vector12d& p, const Vector12d& pd, Vector12d& a) {
        return coupled ? coupledForwardDynamics(m, d, p, pd, U, a) : decoupledForwardDynamics(m, d, p, pd, U, a);
      },
      0.0, dt, x);
}

Status drivenPlantStep(const DualStageModel& m, DualStageData& d, bool coupled, const LegDrives& drives, double t0,
                       double dt, State& x) {
  const PlantEquations equations = coupled ? PlantEquations::coupled : PlantEquations::decoupled;
  return plantStepWith(
      [&](double t, const Vector12d& p, const Vector12d& pd, Vector12d& a) {
        return drivenAccelerations(m, d, equations, drives, p, pd, Vector6d::Zero(), drives.loopForce(t), a);
      },
      t0, dt, x);
}

PoseMotion interpolateMotion(const PoseMotion& a, const PoseMotion& b, double h, double t) {
  // p(t) = c0 + c1 t + ... + c5 t^5 meeting a's p, p', p'' at 0 and b's at h.
  const Vector6d dp = b.p - a.p - h * a.pd - 0.5 * h * h * a.pdd;
  const Vector6d dv = b.pd - a.pd - h * a.pdd;
  const Vector6d da = b.pdd - a.pdd;
  const double h2 = h * h, h3 = h2 * h;
  const Vector6d c3 = (10 * dp - 4 * h * dv + 0.5 * h2 * da) / h3;
  const Vector6d c4 = (-15 * dp + 7 * h * dv - h2 * da) / (h3 * h);
  const Vector6d c5 = (6 * dp - 3 * h * dv + 0.5 * h2 * da) / (h3 * h2);
  PoseMotion r;
  r.p = a.p + t * (a.pd + t * (0.5 * a.pdd + t * (c3 + t * (c4 + t * c5))));
  r.pd = a.pd + t * (a.pdd + t * (3 * c3 + t * (4 * c4 + t * 5 * c5)));
  r.pdd = a.pdd + t * (6 * c3 + t * (12 * c4 + t * 20 * c5));
  return r;
}

namespace {

// One RK4 step of the deck's plant (stage 2's rows of x) with
// accelerations(t, p, p', p1'', p'') its right-hand side, plate 1 on the
// quintic between the tick's motions.
template <class Accelerations>
Status deckStepWith(const Accelerations& accelerations, const PoseMotion& from, const PoseMotion& to, double h,
                    double t0, double dt, State& x) {
  using Half = Eigen::Matrix<double, 12, 1>;  // p2, p2'
  const auto derivative = [&](double t, const Half& y, Half& dy) {
    const PoseMotion base = interpolateMotion(from, to, h, t);
    Vector12d p, pd, a;
    p << base.p, y.head<6>();
    pd << base.pd, y.tail<6>();
    const Status s = accelerations(t, p, pd, base.pdd, a);
    dy << y.tail<6>(), a.tail<6>();
    return s;
  };
  Half y;
  y << x.segment<6>(6), x.tail<6>();
  if (Status s = rk4Step(derivative, t0, dt, y); !s.ok()) return s;
  const PoseMotion base = interpolateMotion(from, to, h, t0 + dt);
  x << base.p, y.head<6>(), base.pd, y.tail<6>();
  return Status::success();
}

}  // namespace

Status deckPlantStep(const DualStageModel& m, DualStageData& d, const Vector12d& U, const PoseMotion& from,
                     const PoseMotion& to, double h, double t0, double dt, State& x) {
  return deckStepWith([&](double, const Vector12d& p, const Vector12d& pd, const Vector6d& p1dd,
                          Vector12d& a) { return deckForwardDynamics(m, d, p, pd, p1dd, U, a); },
                      from, to, h, t0, dt, x);
}

Status drivenDeckPlantStep(const DualStageModel& m, DualStageData& d, const LegDrives& drives, const PoseMotion& from,
                           const PoseMotion& to, double h, double t0, double dt, State& x) {
  return deckStepWith(
      [&](double t, const Vector12d& p, const Vector12d& pd, const Vector6d& p1dd, Vector12d& a) {
        return drivenAccelerations(m, d, PlantEquations::deck, drives, p, pd, p1dd, drives.loopForce(t), a);
      },
      from, to, h, t0, dt, x);
}

Status simulate(const DualStageModel& m, const ReferenceAt& reference1, const Vector6d& home1,
                const SimulationOptions& o, SimulationResult& result, const SampleSink& sink,
                const std::function<void(double)>& progress) {
  const int steps_per_tick = whole_ratio(o.control_period, o.dt, "control_period / dt");
  const int ticks = whole_ratio(o.duration, o.control_period, "duration / control_period");
  const int ticks_per_output = whole_ratio(o.output_period, o.control_period, "output_period / control_period");
  if (!(o.delay >= 0) || !(o.sensors.latency >= 0)) throw std::invalid_argument("a delay must not be negative");
  const bool deck = m.mounting == Mounting::deck;
  // What the controllers believe; the plant below is `m`.
  const DualStageModel& nominal = o.controller_model ? *o.controller_model : m;
  if (nominal.mounting != m.mounting || !(nominal.mount.t == m.mount.t) || !(nominal.mount.R == m.mount.R))
    throw std::invalid_argument("the controllers' model must have the plant's mounting and mount");
  if (deck && !o.coupled_plant)
    throw std::invalid_argument("on the deck the plant is stage 2 on the moving ship: coupled_plant must be true");

  result = SimulationResult{};
  auto plant = std::make_unique<DualStageData>();
  auto ctrl = std::make_unique<ControllerData>();
  // The legs' drives; ideal ones take the paper's code path unchanged.
  LegDrives drives(m);
  if (!drives.ideal()) {
    int leg = -1;
    const double stiffness = frictionStepLimit(m, o.dt, leg);
    if (stiffness > 2) {
      const LegActuator& a = drives.actuator(leg);
      std::ostringstream os;
      os << std::setprecision(3) << "the friction of stage " << (leg < 6 ? 1 : 2) << "'s leg " << leg % 6 + 1
         << " is too steep for the " << o.dt * 1e3 << " ms step (its band's slope over the leg's mass times the step "
         << "is " << stiffness << ", RK4 needs at most 2): widen actuator.friction_band to at least "
         << a.friction_band * stiffness / 2 << " m/s or shorten the step";
      throw std::invalid_argument(os.str());
    }
  }
  // p'' at a recorded row, and what the legs' drives gave and friction took.
  const auto row_dynamics = [&](const State& x, const Vector6d& p1dd, const Vector12d& U, Vector12d& pdd,
                                Vector12d& drive_force, Vector12d& friction) {
    drive_force = U;
    friction.setZero();
    if (!drives.ideal()) {
      const PlantEquations equations = deck              ? PlantEquations::deck
                                       : o.coupled_plant ? PlantEquations::coupled
                                                         : PlantEquations::decoupled;
      Vector12d rates;
      const Status s = drivenAccelerations(m, *plant, equations, drives, x.head<12>(), x.tail<12>(), p1dd,
                                           drives.loopForce(0), pdd, &rates, &friction);
      drive_force = drives.legForces(drives.loopForce(0), rates) + friction;
      return s;
    }
    if (deck) return deckForwardDynamics(m, *plant, x.head<12>(), x.tail<12>(), p1dd, U, pdd);
    return o.coupled_plant ? coupledForwardDynamics(m, *plant, x.head<12>(), x.tail<12>(), U, pdd)
                           : decoupledForwardDynamics(m, *plant, x.head<12>(), x.tail<12>(), U, pdd);
  };

  // Start on the reference with stage 2 at its goal, or, for the paper's law
  // on the coupled plant, at that law's equilibrium below the reference (it
  // does not compensate the M600's weight), so the run has no start-up drop;
  // with integral action its integral is preloaded with that weight instead
  // (a bumpless start on the reference). On the deck plate 1 is the ship,
  // exactly on its motion.
  const bool integral_action = o.gains.ki1 > 0 || o.gains.ki2 > 0;
  const bool preload = o.law == ControlLaw::paper_pd && o.coupled_plant && integral_action;
  State x;
  PoseMotion r0;
  reference1(0, r0);
  PoseMotion start1 = r0;
  PoseMotion goal_rel;
  // Plate 2's desired motion in its base frame at time t, where it follows one.
  PoseMotion upper_goal;
  const auto sample_upper = [&](double t) {
    MotionSample u;
    o.upper_motion->sample(t, u);
    upper_goal = PoseMotion{Vector6d(m.upper.home + u.pose), u.rate, u.accel};
  };
  if (o.upper_motion) {
    if (!(o.upper_motion->startTime() <= 0 && o.upper_motion->endTime() >= o.duration))
      throw std::invalid_argument("plate 2's motion must cover the whole run (0 to the duration)");
    sample_upper(0);
    ctrl->relative_goal2 = &upper_goal;
  }
  for (int it = 0; it < 20; ++it) {
    const FrameMotion base0 = mountedMotion(frameMotion(start1), m.mount);
    goal_rel = o.upper_motion ? upper_goal : poseMotion(relativeMotion(base0, frameMotion(stillPose(o.plate2_goal))));
    x << start1.p, goal_rel.p, start1.pd, goal_rel.pd;
    if (o.law != ControlLaw::paper_pd || !o.coupled_plant || deck || preload) break;
    const Vector6d next = r0.p - paperLawSag(m, x.head<12>(), o.gains.kp1);
    const double change = (next - start1.p).norm();
    start1.p = next;
    if (change < 1e-13) break;
  }
  if (Status s = initController(nominal, *ctrl, x.head<12>()); !s.ok()) return result.status = s;
  if (preload)
    if (Status s = preloadIntegral(nominal, *ctrl, x.head<12>()); !s.ok()) return result.status = s;

  PlateSensing sensing(nominal, o, x);
  const LegDrives nominal_drives(nominal);
  const bool compensate_friction =
      o.friction_compensation != FrictionCompensation::none && o.law == ControlLaw::computed_torque;
  ForceNoise force_noise(kForceNoiseCornerHz, o.control_period, ctrl->last_output);
  const Transform goal = poseTransform(o.plate2_goal), home = poseTransform(home1);
  Accumulator acc1, acc2;
  double plate1_sq_p = 0, plate1_sq_a = 0, plate2_sq_p = 0, plate2_sq_a = 0;
  Vector6d plate2_sq = Vector6d::Zero(), uncompensated_sq = Vector6d::Zero();  // per axis of the goal frame
  const Transform home2 = poseTransform(m.upper.home);
  Vector12d U = ctrl->last_output, pdd;
  StageKinematics k1, k2;
  const double limits[2] = {o.limit_forces ? m.lower.force_limit : INFINITY,
                            o.limit_forces ? m.upper.force_limit : INFINITY};
  long ticks_measured = 0;
  Vector12d drive_sq = Vector12d::Zero();  // each leg's drive force squared, summed over the ticks
  // The means and the compensation rates over the ticks measured so far: at
  // the end, or where the run fails.
  const auto finish = [&](Status s) {
    const double n = std::max(1L, ticks_measured);
    for (int stage = 0; stage < 2; ++stage) {
      const Accumulator& a = stage == 0 ? acc1 : acc2;
      result.stage[stage].mean_position_error = a.sum_p / n;
      result.stage[stage].mean_angle_error = a.sum_a / n;
      result.stage[stage].leg_force_noise = force_noise.rms(stage);
      for (int i = 6 * stage; i < 6 * stage + 6; ++i)
        if (std::isfinite(drives.actuator(i).rated_force))
          result.stage[stage].rated_force_use = std::max(result.stage[stage].rated_force_use,
                                                         std::sqrt(drive_sq[i] / n) / drives.actuator(i).rated_force);
    }
    result.compensation_position = plate1_sq_p > 0 ? 1 - std::sqrt(plate2_sq_p / plate1_sq_p) : 0;
    result.compensation_angle = plate1_sq_a > 0 ? 1 - std::sqrt(plate2_sq_a / plate1_sq_a) : 0;
    result.plate2_rms = (plate2_sq / n).cwiseSqrt();
    result.uncompensated_rms = (uncompensated_sq / n).cwiseSqrt();
    return result.status = s;
  };
  PoseMotion ref, next = r0;

  for (int k = 0; k <= ticks; ++k) {
    const double t = k * o.control_period;
    ref = next;
    if (o.upper_motion) sample_upper(t);
    PlateMeasurement truth = measurePlates(m, x);
    if (deck) truth.p1dd = ref.pdd;  // what the deck's motion sensor gives
    // The plant's legs must stay inside their strokes (on the deck only
    // stage 2 has legs).
    Status s = Status::success();
    if (!deck) s = inverseKinematics(m.lower, truth.p1, truth.p1d, k1);
    if (s.ok() && !deck) s = checkLegStrokes(m.lower, k1.lengths);
    if (!s.ok()) s.stage = 1;
    if (s.ok()) s = inverseKinematics(m.upper, x.segment<6>(6), x.tail<6>(), k2);
    if (s.ok()) s = checkLegStrokes(m.upper, k2.lengths);
    if (!s.ok()) {
      if (s.stage == 0) s.stage = 2;
      result.failure_time = t;
      return finish(s);
    }

    // Errors against the references.
    const Transform T1 = poseTransform(truth.p1), T2 = poseTransform(truth.p2_world);
    const Transform R1 = poseTransform(ref.p);
    const double e1p = (R1.t - T1.t).norm(), e1a = rotationAngle(R1.R, T1.R);
    // Plate 2 against its world goal, or against its motion on plate 1 as plate 1 is.
    const Transform goal_now = o.upper_motion ? compose(compose(T1, m.mount), poseTransform(upper_goal.p)) : goal;
    const double e2p = (goal_now.t - T2.t).norm(), e2a = rotationAngle(goal_now.R, T2.R);
    acc1.add(result.stage[0], e1p, e1a);
    acc2.add(result.stage[1], e2p, e2a);
    const double d1p = (T1.t - home.t).norm(), d1a = rotationAngle(home.R, T1.R);
    plate1_sq_p += d1p * d1p;
    plate1_sq_a += d1a * d1a;
    plate2_sq_p += e2p * e2p;
    plate2_sq_a += e2a * e2a;
    // Per axis, against where plate 2 would be with stage 2 held at its home on the moving base.
    const Transform held = compose(compose(T1, m.mount), home2);
    plate2_sq += goalFrameDeviation(goal, T2).cwiseAbs2();
    uncompensated_sq += goalFrameDeviation(goal, held).cwiseAbs2();
    ++ticks_measured;

    // The controller sees what the sensors give (or the exact state, noisy
    // and delayed); a measurement that cannot be made is a fault, U held.
    Vector12d legs, leg_rates;
    legs << k1.lengths, k2.lengths;
    leg_rates << k1.qd.head<6>(), k2.qd.head<6>();
    sensing.record(x, truth, legs - o.encoder_offset, leg_rates);
    PlateState seen;
    if (!sensing.measure(seen).ok() ||
        !controllerStep(nominal, o.law, o.gains, *ctrl, seen, ref, o.plate2_goal, U).ok()) {
      ++result.controller_faults;
    } else {
      if (compensate_friction) addFrictionCompensation(nominal_drives, *ctrl, ref, o.friction_compensation, U);
      if (integral_action) integrateErrors(nominal, o.gains, *ctrl, ref, o.control_period);
    }
    for (int i = 0; i < 12; ++i) {
      const double limit = limits[i / 6];
      if (std::abs(U[i]) > limit) {
        U[i] = std::copysign(limit, U[i]);
        ++result.saturated_commands;
      }
    }
    for (int stage = 0; stage < 2; ++stage)
      result.stage[stage].max_leg_force =
          std::max(result.stage[stage].max_leg_force, U.segment<6>(6 * stage).cwiseAbs().maxCoeff());
    force_noise.add(U);
    drives.command(U);
    drive_sq += drives.loopForce(0).cwiseAbs2();

    if (k % ticks_per_output == 0) {
      Vector12d drive_force, friction;
      if (Status fs = row_dynamics(x, deck ? Vector6d(ref.pdd) : Vector6d::Zero(), U, pdd, drive_force, friction);
          !fs.ok()) {
        result.failure_time = t;
        return finish(fs);
      }
      SimulationSample row;
      row.t = t;
      row.p1 = truth.p1;
      row.p1_ref = ref.p;
      row.p2_world = truth.p2_world;
      row.legs = legs;
      row.leg_rates = leg_rates;
      Vector18d q1dd = Vector18d::Zero(), q2dd;
      if (!deck) jointAccelerations(k1, pdd.head<6>(), q1dd);
      jointAccelerations(k2, pdd.tail<6>(), q2dd);
      row.leg_accelerations << q1dd.head<6>(), q2dd.head<6>();
      row.U = U;
      row.drive_force = drive_force;
      row.friction = friction;
      row.error1_position = e1p;
      row.error1_angle = e1a;
      row.error2_position = e2p;
      row.error2_angle = e2a;
      sensing.compareWithTruth(row);
      note_saturation(result.first_saturated_row, row, limits);
      if (sink) sink(row);
    }
    // Each percent, and at least every 1000 ticks: a caller polls for Ctrl-C here.
    if (progress && (k % std::clamp(ticks / 100, 1, 1000) == 0)) progress(static_cast<double>(k) / ticks);
    if (k == ticks) break;

    // Fixed-step RK4 with the leg forces held over the control period.
    reference1(k + 1, next);
    for (int step = 0; step < steps_per_tick; ++step) {
      const double from = step * o.dt;
      Status ds;
      if (drives.ideal())
        ds = deck ? deckPlantStep(m, *plant, U, ref, next, o.control_period, from, o.dt, x)
                  : plantStep(m, *plant, o.coupled_plant, U, o.dt, x);
      else
        ds = deck ? drivenDeckPlantStep(m, *plant, drives, ref, next, o.control_period, from, o.dt, x)
                  : drivenPlantStep(m, *plant, o.coupled_plant, drives, from, o.dt, x);
      if (!ds.ok()) {
        result.failure_time = t + from;
        return finish(ds);
      }
    }
    drives.advance(o.control_period);
  }
  if (progress) progress(1.0);
  return finish(Status::success());
}

Status simulate(const DualStageModel& m, const std::vector<PoseMotion>& reference1, const Vector6d& home1,
                const SimulationOptions& o, SimulationResult& result, const std::function<void(double)>& progress) {
  const int ticks = whole_ratio(o.duration, o.control_period, "duration / control_period");
  const int ticks_per_output = whole_ratio(o.output_period, o.control_period, "output_period / control_period");
  if (static_cast<int>(reference1.size()) < ticks + 1)
    throw std::invalid_argument("the plate 1 reference holds " + std::to_string(reference1.size()) +
                                " samples; the run needs " + std::to_string(ticks + 1));
  std::vector<SimulationSample> samples;
  samples.reserve(static_cast<size_t>(ticks / ticks_per_output) + 1);
  const Status s = simulate(
      m, [&](long k, PoseMotion& r) { r = reference1[static_cast<size_t>(k)]; }, home1, o, result,
      [&](const SimulationSample& row) { samples.push_back(row); }, progress);
  result.samples = std::move(samples);
  return s;
}

PlateMeasurement measurePlates(const DualStageModel& m, const State& x) {
  PlateMeasurement meas;
  meas.p1 = x.head<6>();
  meas.p1d = x.segment<6>(12);
  const FrameMotion base = mountedMotion(frameMotion(poseWithRate(meas.p1, meas.p1d)), m.mount);
  const PoseMotion w =
      poseMotion(composeMotion(base, frameMotion(poseWithRate(Vector6d(x.segment<6>(6)), Vector6d(x.tail<6>())))));
  meas.p2_world = w.p;
  meas.p2d_world = w.pd;
  return meas;
}

}  // namespace gsp
