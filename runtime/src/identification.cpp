#include "gsp/identification.h"

#include "gsp/core/reflected_inertia.h"
#include "gsp/kinematics.h"
#include "gsp/leg_drives.h"
#include "gsp/stage_dynamics.h"
#include "gsp/status.h"
#include "gsp/zero_phase_filter.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace gsp {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

double sample_rate(const std::vector<double>& t) {
  if (t.size() < 3) throw IdentificationError("the record has " + std::to_string(t.size()) + " samples: too few");
  const double h = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(h > 0)) throw IdentificationError("the record's times do not increase");
  for (size_t k = 1; k < t.size(); ++k)
    if (!(std::abs(t[k] - t[k - 1] - h) <= 1e-2 * h))  // as the record reader allows
      throw IdentificationError("the record is not uniformly sampled: " + fixed(t[k] - t[k - 1], 6) +
                                " s between samples " + std::to_string(k) + " and " + std::to_string(k + 1) +
                                " against " + fixed(h, 6) + " s on average");
  return 1 / h;
}

// "leg 2 piston I_xy (kg m^2) + 0.31 leg 2 cylinder I_xy ...": a base
// parameter named by its standard column and its largest dependent terms.
std::string base_name(const BaseParameters& b, int r) {
  std::string s = standardParameterName(b.base[r]);
  std::vector<int> order(b.dependent.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return std::abs(b.K(r, x)) > std::abs(b.K(r, y)); });
  int shown = 0;
  for (int d : order) {
    if (!(std::abs(b.K(r, d)) > 1e-9) || shown == 2) break;
    s += (b.K(r, d) > 0 ? " + " : " - ") + fixed(std::abs(b.K(r, d)), 3) + " " + standardParameterName(b.dependent[d]);
    ++shown;
  }
  return s;
}

// Each leg's Coulomb shape: the friction law's regularisation, from the
// nominal robot's band (1 mm/s when it has no drives).
double band_of(const StageModel& m, int leg) {
  return m.robot.has_actuators ? m.robot.actuators[leg].friction_band : 1e-3;
}

// Each leg's rms of a residual stacked by sample (6 rows each) over n samples, over `dof` of them.
Vector6d per_leg_rms(const Eigen::VectorXd& residual, size_t n, double dof) {
  Vector6d sum = Vector6d::Zero();
  for (size_t s = 0; s < n; ++s)
    sum += residual.segment<6>(static_cast<Eigen::Index>(6 * s)).cwiseAbs2();
  return (sum / std::max(1.0, dof)).cwiseSqrt();
}

}  // namespace

bool identificationRows(const StageModel& m, const BaseParameters& basis, int dry, const Vector6d& p,
                        const Vector6d& pd, const Vector6d& pdd, const Vector6d& rates,
                        Eigen::Ref<Eigen::MatrixXd> rows) {
  RegressorMatrix Y;
  RowMatrix6d Jd;
  stageRegressor(m, p, pd, pdd, Y, &Jd);
  const Eigen::PartialPivLU<Matrix6d> lu(Jd.transpose());
  if (!(std::abs(lu.determinant()) > 0)) return false;
  const int nb = static_cast<int>(basis.base.size());
  Eigen::Matrix<double, 6, Eigen::Dynamic> Yb(6, nb);
  for (int b = 0; b < nb; ++b)
    Yb.col(b) = Y.col(basis.base[b]);
  rows.leftCols(nb) = lu.solve(Yb);
  if (dry > 0) {
    rows.rightCols(6 * dry).setZero();
    for (int i = 0; i < 6; ++i) {
      const double shape = std::tanh(rates[i] / band_of(m, i));
      rows(i, nb + i) = shape;
      if (dry == 2) {
        const double r = rates[i] / m.robot.actuators[i].stribeck_speed;
        rows(i, nb + 6 + i) = shape * std::exp(-r * r);
      }
    }
  }
  return true;
}

int dryFrictionTerms(const StageModel& m, bool coulomb) {
  if (!coulomb) return 0;
  bool stribeck = m.robot.has_actuators;
  for (int i = 0; stribeck && i < 6; ++i)
    stribeck = m.robot.actuators[i].stribeck_speed > 0 && m.robot.actuators[i].breakaway > m.robot.actuators[i].coulomb;
  return stribeck ? 2 : 1;
}

void predictedForces(const StageModel& m, const Vector6d& p, const Vector6d& pd, const Vector6d& pdd, Vector6d& U) {
  StageData data;
  if (Status s = inverseDynamics(m, data, p, pd, pdd, U); !s.ok())
    throw IdentificationError("the nominal robot's inverse dynamics fail at a recorded pose: " + describe(s));
  const RowMatrix6d& Jd = data.task.Jd;
  const Vector6d rates = Jd * pd, accelerations = Jd * pdd + data.task.leg_bias;
  for (int i = 0; i < 6; ++i) {
    U[i] += m.reflected_mass[i] * accelerations[i];
    if (m.robot.has_actuators) U[i] += frictionForce(m.robot.actuators[i], rates[i]);
  }
}

EstimatedMotion estimateMotion(const StageModel& m, const StageRecord& r, double corner) {
  const size_t n = r.time.size();
  if (r.lengths.size() != n || r.forces.size() != n)
    throw IdentificationError("the record's lengths, forces and times differ in count");
  EstimatedMotion e;
  e.rate = sample_rate(r.time);
  if (!(corner < e.rate / 4))
    throw IdentificationError("the filter's corner " + fixed(corner, 4) + " Hz must lie below a quarter of the " +
                              "record's sample rate (" + fixed(e.rate, 6) + " Hz)");
  e.time = r.time;
  e.p.resize(n);
  Vector6d seed = m.home;
  for (size_t k = 0; k < n; ++k) {
    ForwardKinematicsResult fk;
    if (Status s = forwardKinematics(m, r.lengths[k], seed, fk); !s.ok())
      throw IdentificationError("sample " + std::to_string(k + 1) + " (t = " + fixed(r.time[k], 9) +
                                " s): no plate pose has these leg lengths: " + describe(s));
    e.p[k] = seed = fk.p;
  }
  // Filter each coordinate of a series in place.
  const auto filter = [&](std::vector<Vector6d>& v, double at) {
    std::vector<double> x(n);
    for (int c = 0; c < 6; ++c) {
      for (size_t k = 0; k < n; ++k)
        x[k] = v[k][c];
      zeroPhaseLowPass(x, e.rate, at);
      for (size_t k = 0; k < n; ++k)
        v[k][c] = x[k];
    }
  };
  filter(e.p, corner);
  std::vector<Vector6d> lengths = r.lengths;
  filter(lengths, std::max(corner, std::min(kFrictionCorner, e.rate / 4.5)));
  e.leg_rates.assign(n, Vector6d::Zero());
  for (size_t k = 1; k + 1 < n; ++k)
    e.leg_rates[k] = (lengths[k + 1] - lengths[k - 1]) * (e.rate / 2);
  e.leg_rates.front() = e.leg_rates[1];
  e.leg_rates.back() = e.leg_rates[n - 2];
  e.pd.assign(n, Vector6d::Zero());
  e.pdd.assign(n, Vector6d::Zero());
  for (size_t k = 1; k + 1 < n; ++k) {
    e.pd[k] = (e.p[k + 1] - e.p[k - 1]) * (e.rate / 2);
    e.pdd[k] = (e.p[k + 1] - 2 * e.p[k] + e.p[k - 1]) * (e.rate * e.rate);
  }
  // The ends by one-sided differences of the neighbours (the fit leaves them out anyway).
  e.pd.front() = e.pd[1];
  e.pd.back() = e.pd[n - 2];
  e.pdd.front() = e.pdd[1];
  e.pdd.back() = e.pdd[n - 2];
  return e;
}

IdentifiedStage identifyStage(const StageModel& m, const StageRecord& r, const IdentificationOptions& o) {
  if (!(o.validation_fraction >= 0 && o.validation_fraction < 0.9))
    throw IdentificationError("the validation fraction must lie in [0, 0.9)");
  const EstimatedMotion e = estimateMotion(m, r, o.corner);
  IdentifiedStage out;
  out.basis = baseParameters(m);
  const BaseParameters& basis = out.basis;
  out.dry_friction_terms = dryFrictionTerms(m, o.coulomb);
  const int dry = out.dry_friction_terms;
  const int nb = out.base_count(), nu = nb + 6 * dry;

  // The parallel filter: a Blackman-windowed sinc of corner `corner`,
  // +-2 corner periods long, unit DC gain; thinned to twice the corner.
  const int stride = std::max(1, static_cast<int>(std::floor(e.rate / (2 * o.corner))));
  const int half = static_cast<int>(std::ceil(2 * e.rate / o.corner));
  std::vector<double> taps(static_cast<size_t>(2 * half + 1));
  {
    const double pi = 3.14159265358979323846, wc = 2 * pi * o.corner / e.rate;
    double sum = 0;
    for (int j = -half; j <= half; ++j) {
      const double x = pi * (j + half) / half;  // 0 .. 2 pi over the window
      const double window = 0.42 - 0.5 * std::cos(x) + 0.08 * std::cos(2 * x);
      const double sinc = j == 0 ? wc / pi : std::sin(wc * j) / (pi * j);
      sum += taps[static_cast<size_t>(j) + static_cast<size_t>(half)] = window * sinc;
    }
    for (double& h : taps)
      h /= sum;
  }
  out.fit_rate = e.rate / stride;
  const long n_all = static_cast<long>(e.time.size());
  const long first = std::max<long>(half, std::lround(o.edge * e.rate)), last = n_all - 1 - first;
  std::vector<long> kept;
  for (long k = first; k <= last; k += stride)
    kept.push_back(k);
  const size_t n_fit =
      static_cast<size_t>(std::llround((1 - o.validation_fraction) * static_cast<double>(kept.size())));
  out.fitted_samples = static_cast<int>(n_fit);
  out.validation_samples = static_cast<int>(kept.size() - n_fit);
  if (6 * static_cast<int>(n_fit) < 2 * nu)
    throw IdentificationError(
        "the record leaves " + std::to_string(n_fit) + " samples to fit at " + fixed(out.fit_rate, 4) +
        " Hz, too few for " + std::to_string(nu) + " unknowns: record longer (at least " +
        fixed((2 * nu / 6.0 / out.fit_rate + 2.0 * first / e.rate) / (1 - o.validation_fraction), 3) + " s)");

  // Every sample's rows, forces and the nominal robot's prediction, each
  // added into the kept samples whose window covers it.
  const Eigen::Index rows_all = static_cast<Eigen::Index>(6 * kept.size());
  Eigen::MatrixXd A_all = Eigen::MatrixXd::Zero(rows_all, nu);
  Eigen::VectorXd y_all = Eigen::VectorXd::Zero(rows_all), nominal_all = Eigen::VectorXd::Zero(rows_all);
  Eigen::Matrix<double, 6, Eigen::Dynamic> rows(6, nu);
  for (long n = kept.front() - half; n <= kept.back() + half; ++n) {
    const size_t k = static_cast<size_t>(n);
    if (!identificationRows(m, basis, dry, e.p[k], e.pd[k], e.pdd[k], e.leg_rates[k], rows))
      throw IdentificationError("sample " + std::to_string(k + 1) + " (t = " + fixed(e.time[k], 9) +
                                " s) is at a singular pose");
    Vector6d U_nominal;
    predictedForces(m, e.p[k], e.pd[k], e.pdd[k], U_nominal);
    // Kept samples s with |n - kept[s]| <= half.
    const long s_lo = std::max<long>(0, (n - half - kept.front() + stride - 1) / stride);
    for (long s = s_lo; s < static_cast<long>(kept.size()) && kept[static_cast<size_t>(s)] - n <= half; ++s) {
      const double h = taps[static_cast<size_t>(n - kept[static_cast<size_t>(s)] + half)];
      const Eigen::Index row = 6 * s;
      A_all.middleRows(row, 6).noalias() += h * rows;
      y_all.segment<6>(row) += h * r.forces[k];
      nominal_all.segment<6>(row) += h * U_nominal;
    }
  }
  const Eigen::Index rows_fit = static_cast<Eigen::Index>(6 * n_fit);
  const Eigen::MatrixXd A = A_all.topRows(rows_fit);
  const Eigen::VectorXd y = y_all.head(rows_fit);

  // Unit-norm columns: the condition then says what the data excite.
  Eigen::VectorXd scale(nu);
  for (int j = 0; j < nu; ++j) {
    const double norm = A.col(j).norm();
    scale[j] = norm > 0 ? 1 / norm : 1;
  }
  const auto solve = [&](const Eigen::VectorXd& row_weight, Eigen::VectorXd& x, Eigen::MatrixXd* covariance) {
    Eigen::MatrixXd Aw = row_weight.asDiagonal() * A * scale.asDiagonal();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Aw);
    const Eigen::VectorXd xs = qr.solve(row_weight.cwiseProduct(y));
    x = scale.cwiseProduct(xs);
    if (covariance) {
      const Eigen::MatrixXd R = qr.matrixQR().topRows(nu).triangularView<Eigen::Upper>();
      const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(nu, nu));
      *covariance = scale.asDiagonal() * (Rinv * Rinv.transpose()) * scale.asDiagonal();
    }
    return Aw;
  };

  // First pass unweighted: each leg's residual deviation.
  Eigen::VectorXd x;
  solve(Eigen::VectorXd::Ones(A.rows()), x, nullptr);
  Eigen::VectorXd residual = y - A * x;
  const Vector6d sigma_leg = per_leg_rms(residual, n_fit, static_cast<double>(n_fit) - static_cast<double>(nu) / 6);
  const double least = 1e-9 * std::max(1.0, y.cwiseAbs().maxCoeff());
  Eigen::VectorXd weight(A.rows());
  for (Eigen::Index row = 0; row < A.rows(); ++row)
    weight[row] = 1 / std::max(sigma_leg[row % 6], least);

  Eigen::MatrixXd covariance;
  Eigen::MatrixXd Aw = solve(weight, x, &covariance);
  for (int j = 0; j < nu; ++j)
    if (const double norm = Aw.col(j).norm(); norm > 0) Aw.col(j) /= norm;
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(Aw, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  out.condition = sv[0] / sv[nu - 1];
  out.names.clear();
  for (int b = 0; b < nb; ++b)
    out.names.push_back(base_name(basis, b));
  for (int i = 0; dry >= 1 && i < 6; ++i)
    out.names.push_back("leg " + std::to_string(i + 1) + " Coulomb friction (N)");
  for (int i = 0; dry == 2 && i < 6; ++i)
    out.names.push_back("leg " + std::to_string(i + 1) + " Stribeck rise (N)");
  if (!(out.condition <= o.max_condition)) {
    // The least excited directions, each by its largest components.
    std::string what;
    for (int d = 0; d < std::min(3, nu); ++d) {
      const Eigen::VectorXd v = svd.matrixV().col(nu - 1 - d);
      std::vector<int> order(static_cast<size_t>(nu));
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](int a, int c) { return std::abs(v[a]) > std::abs(v[c]); });
      what += "\n  singular value " + fixed(sv[nu - 1 - d] / sv[0], 3) + " of the largest:";
      for (int k = 0; k < 3; ++k)
        what += (k ? "," : "") + std::string(" ") + fixed(v[order[k]], 2) + " x " +
                out.names[static_cast<size_t>(order[k])];
    }
    throw IdentificationError("the record does not excite every base parameter: the condition number of its " +
                              std::string("column-scaled regressor is ") + fixed(out.condition, 4) + " (at most " +
                              fixed(o.max_condition, 4) + "); the least excited directions:" + what +
                              "\n  excite the stage on all six axes (gsp excite) and record longer");
  }
  out.estimate = x;
  out.sigma = covariance.diagonal().cwiseSqrt();
  out.covariance = std::move(covariance);
  out.residual_rms = per_leg_rms(y - A * x, n_fit, static_cast<double>(n_fit));
  out.nominal.resize(nu);
  out.nominal.head(nb) = basis.combine(standardParameters(m));
  for (int i = 0; i < 6; ++i) {
    const LegActuator& a = m.robot.actuators[i];
    if (dry >= 1) out.nominal[nb + i] = m.robot.has_actuators ? a.coulomb : 0.0;
    if (dry == 2) out.nominal[nb + 6 + i] = a.breakaway - a.coulomb;
  }

  // Validation: the nominal robot's prediction (its whole friction law) and the identified one.
  if (out.validation_samples > 0) {
    const Eigen::Index rows_v = rows_all - rows_fit;
    const Eigen::VectorXd yv = y_all.tail(rows_v);
    const Eigen::VectorXd after = yv - A_all.bottomRows(rows_v) * x, before = yv - nominal_all.tail(rows_v);
    Vector6d sum_before = Vector6d::Zero(), sum_after = Vector6d::Zero();
    for (Eigen::Index row = 0; row < rows_v; ++row) {
      sum_before[row % 6] += before[row] * before[row];
      sum_after[row % 6] += after[row] * after[row];
    }
    const double nv = out.validation_samples;
    out.validation_rms_nominal = (sum_before / nv).cwiseSqrt();
    out.validation_rms_identified = (sum_after / nv).cwiseSqrt();
    out.validation_force_rms = std::sqrt(yv.squaredNorm() / static_cast<double>(rows_v));
  }
  return out;
}

}  // namespace gsp
