#include "gsp/excitation_design.h"

#include "gsp/identification.h"
#include "gsp/kinematics.h"
#include "gsp/regressor.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <nlopt.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

namespace gsp {

namespace {

struct Context {
  const StageModel* m;
  const ExcitationDesignOptions* o;
  BaseParameters basis;
  int dry;  // the dry friction terms gsp identify fits on this robot
  double speed_limit, force_limit;
  FourierExcitation x;
  // The search's limits are this much inside the true ones: its optimum
  // sits on a limit, and must still be inside when checked on them.
  double design_margin = 1;
};

double default_speed(const StageModel& m) {
  if (m.robot.has_actuators && std::isfinite(m.robot.actuators[0].knee_speed) && m.robot.actuators[0].knee_speed > 0)
    return 0.9 * m.robot.actuators[0].knee_speed;
  return 0.4;
}

double default_force(const StageModel& m) {
  if (m.robot.has_actuators && std::isfinite(m.robot.actuators[0].peak_force))
    return 0.9 * m.robot.actuators[0].peak_force;
  return std::isfinite(m.force_limit) ? m.force_limit : INFINITY;
}

// The figures of one excitation and its penalty (0 inside every limit).
double evaluate(const Context& c, const FourierExcitation& x, ExcitationDesign* out) {
  const StageModel& m = *c.m;
  const int nb = static_cast<int>(c.basis.base.size()), nu = nb + 6 * c.dry;
  const double usable = (m.leg_max - m.leg_min) * (1 - 2 * c.o->limits.margin) * c.design_margin;
  const double centre = 0.5 * (m.leg_min + m.leg_max);
  Eigen::MatrixXd A(6 * c.o->samples, nu);
  double excess = 0, stroke_use = 0, speed = 0, force = 0;
  for (int n = 0; n < c.o->samples; ++n) {
    const double t = x.period * (n + 0.5) / c.o->samples;
    Vector6d p, pd, pdd;
    x.sample(t, p, pd, pdd);
    StageKinematics k;
    if (!inverseKinematics(m, p, pd, k).ok() || !(conditionNumber(k.Jd) <= m.max_condition)) {
      excess += 10;
      A.middleRows(6 * n, 6).setZero();
      continue;
    }
    for (int i = 0; i < 6; ++i) {
      const double use = std::abs(k.lengths[i] - centre) / (0.5 * usable);
      stroke_use = std::max(stroke_use, use);
      excess += std::max(0.0, use - 1);
      speed = std::max(speed, std::abs(k.Jd.row(i).dot(pd)));
    }
    Vector6d U;
    try {
      predictedForces(m, p, pd, pdd, U);
    } catch (const IdentificationError&) {
      excess += 10;
      continue;
    }
    force = std::max(force, U.cwiseAbs().maxCoeff());
    if (!identificationRows(m, c.basis, c.dry, p, pd, pdd, k.Jd * pd, A.middleRows(6 * n, 6))) {
      excess += 10;
      A.middleRows(6 * n, 6).setZero();
    }
  }
  excess += std::max(0.0, speed / (c.design_margin * c.speed_limit) - 1) +
            std::max(0.0, force / (c.design_margin * c.force_limit) - 1);
  for (int j = 0; j < nu; ++j)
    if (const double norm = A.col(j).norm(); norm > 0) A.col(j) /= norm;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A.transpose() * A, Eigen::EigenvaluesOnly);
  const double lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[nu - 1];
  const double condition = lo > 0 ? std::sqrt(hi / lo) : INFINITY;
  if (out) {
    out->condition = condition;
    out->stroke_use = stroke_use;
    out->max_speed = speed;
    out->max_force = force;
    out->speed_limit = c.speed_limit;
    out->force_limit = c.force_limit;
    out->within_limits = excess == 0;
  }
  // log(cond) to search on (an unexcited direction counts as 1e12), each
  // limit's relative excess at a steep, linear price.
  return std::log(std::min(condition, 1e12)) + 100 * excess;
}

Context context(const StageModel& m, const ExcitationDesignOptions& o) {
  if (!(o.period > 0) || o.harmonics < 2 || o.harmonics > FourierExcitation::kMaxHarmonics || o.samples < 20 ||
      o.evaluations < 0 || !(o.limits.margin >= 0 && o.limits.margin < 0.5))
    throw std::invalid_argument("excitation design: options out of range");
  Context c{&m,
            &o,
            baseParameters(m),
            dryFrictionTerms(m, true),
            o.limits.speed > 0 ? o.limits.speed : default_speed(m),
            o.limits.force > 0 ? o.limits.force : default_force(m),
            FourierExcitation{}};
  c.x.period = o.period;
  c.x.harmonics = o.harmonics;
  c.x.centre = m.home;
  return c;
}

}  // namespace

ExcitationDesign assessExcitation(const StageModel& m, const FourierExcitation& x, const ExcitationDesignOptions& o) {
  const Context c = context(m, o);
  ExcitationDesign d;
  d.excitation = x;
  evaluate(c, x, &d);
  d.start_condition = d.condition;
  return d;
}

ExcitationDesign designExcitation(const StageModel& m, const ExcitationDesignOptions& o) {
  Context c = context(m, o);
  const int n = c.x.freeCoefficients();
  // The start: seeded coefficients falling with the harmonic (l^-2 for
  // the amplitude), shrunk until the limits hold.
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<double> x0(static_cast<size_t>(n));
  const int per = o.harmonics - 1;
  for (int k = 0; k < 6; ++k)
    for (int l = 0; l < per; ++l) {
      // 5 cm and 0.05 rad at the second harmonic, falling as l^-2.
      const double harmonic = l + 2, size = 0.05 / (harmonic * harmonic);
      x0[static_cast<size_t>(2 * per * k) + static_cast<size_t>(l)] = size * unit(rng);
      x0[static_cast<size_t>(2 * per * k) + static_cast<size_t>(per + l)] = size * unit(rng);
    }
  FourierExcitation trial = c.x;
  ExcitationDesign start;
  for (int shrink = 0; shrink < 30; ++shrink) {
    trial.setFree(x0.data());
    evaluate(c, trial, &start);
    if (start.within_limits) break;
    for (double& v : x0)
      v *= 0.7;
  }
  struct Search {
    Context* c;
    int calls = 0;
  } search{&c};
  const auto objective = [](unsigned, const double* x, double*, void* data) {
    Search& s = *static_cast<Search*>(data);
    ++s.calls;
    FourierExcitation e = s.c->x;
    e.setFree(x);
    return evaluate(*s.c, e, nullptr);
  };
  std::vector<double> x = x0;
  c.design_margin = 0.98;
  if (o.evaluations > 0) {
    nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(n));
    opt.set_min_objective(objective, &search);
    opt.set_maxeval(o.evaluations);
    opt.set_initial_step(std::vector<double>(static_cast<size_t>(n), 0.01));
    opt.set_ftol_abs(1e-6);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const std::runtime_error&) {
      // Subplex's own stop (round-off or a failed step): x is its best point.
    }
  }
  c.design_margin = 1;
  ExcitationDesign d;
  d.excitation = c.x;
  d.excitation.setFree(x.data());
  evaluate(c, d.excitation, &d);
  if (!d.within_limits) {  // the search's best broke a limit: keep the start
    d.excitation.setFree(x0.data());
    evaluate(c, d.excitation, &d);
  }
  d.start_condition = start.condition;
  d.evaluations = search.calls;
  return d;
}

}  // namespace gsp
