// What the legs' drives do to the plant besides their reflected inertia
// (which is in the model, gsp/core/reflected_inertia.h): docs/model.md
// section 5, "Leg drives".
//
// - The force loop: the drive's force follows the controller's command U,
//   held over a control period, with a first-order lag of corner f_c,
//   solved exactly between ticks: F(s) = U + (F_k - U) exp(-s / tau),
//   tau = 1 / (2 pi f_c), s the time since the tick.
// - The torque-speed curve: driving the leg (F v > 0) it gives at most the
//   peak force up to the knee speed, falling linearly to zero at the
//   no-load speed; braking, the peak force.
// - Friction on the leg's length rate v, opposing it:
//     f(v) = (F_c + (F_s - F_c) exp(-(v / v_s)^2)) tanh(v / v_b) + c_v v,
//   regularised over the band v_b, so that the plant stays an ODE the
//   fixed-step RK4 integrates (a stick-slip switch would need events or an
//   LCP per step). Below breakaway a leg creeps at about v_b atanh(F / F_s);
//   frictionStepLimit says how narrow a band the step allows.
#pragma once

#include "gsp/dual_stage.h"
#include "gsp/robot_description.h"

namespace gsp {

// The friction f(v) of one drive (N, with v's sign).
double frictionForce(const LegActuator& a, double v);
// The largest friction the law gives at any rate: the force that breaks a
// leg loose (at most the breakaway force, the band taking a little off).
double breakawayForce(const LegActuator& a);
// `force` limited by the torque-speed curve at leg rate v.
double availableForce(const LegActuator& a, double v, double force);

// The legs' drives of a plant: six per stage (stage 1's unused on the deck).
class LegDrives {
 public:
  explicit LegDrives(const DualStageModel& plant);

  // No friction, no force loop, no torque-speed curve anywhere: the legs
  // get the command as it is, the ideal legs' code path bit for bit.
  bool ideal() const { return ideal_; }

  // At a control tick: the command held until the next one (the first call
  // starts the force loop there, in its steady state).
  void command(const Vector12d& U);
  // The force loop's output s seconds after the tick.
  Vector12d loopForce(double s) const;
  // To the next tick, h after this one.
  void advance(double h);

  // The force each leg puts on the plate at the loop's force and the legs'
  // rates: the torque-speed limit applied, the friction taken off (into
  // `friction` when given).
  Vector12d legForces(const Vector12d& loop_force, const Vector12d& leg_rates, Vector12d* friction = nullptr) const;

  const LegActuator& actuator(int leg) const { return drive_[leg]; }

 private:
  LegActuator drive_[12];
  double time_constant_[12] = {};  // s; 0: no lag
  bool stage_[2] = {false, false};
  bool ideal_ = true;
  bool started_ = false;
  Vector12d command_ = Vector12d::Zero(), state_ = Vector12d::Zero();  // U and F_k
};

// The narrowest friction band the RK4 step dt allows on this plant: the
// regularised law's steepest slope F_s / v_b (plus viscous) over the
// smallest mass a leg's length sees at the home pose must keep dt inside
// RK4's stability interval (|lambda dt| <= 2.78, taken as 2). Zero when no
// leg has friction.
double frictionStepLimit(const DualStageModel& plant, double dt, int& leg);

enum class PlantEquations { coupled, decoupled, deck };

// p'' of the plant with its drives: the model at (p, p'), the legs' rates
// d' = J_d p', their forces from the loop's output `loop_force`, and on the
// deck plate 1's prescribed acceleration p1dd. With `leg_rates` and
// `friction`, what the legs did (for the energy balance).
Status drivenAccelerations(const DualStageModel& m, DualStageData& d, PlantEquations equations, const LegDrives& drives,
                           const Vector12d& p, const Vector12d& pd, const Vector6d& p1dd, const Vector12d& loop_force,
                           Vector12d& pdd, Vector12d* leg_rates = nullptr, Vector12d* friction = nullptr);

}  // namespace gsp
