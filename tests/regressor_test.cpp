// The generated regressor of a stage on a fixed base (task_regressor,
// docs/model.md section 11): Y(p, p', p'') theta against the reduced model
// task_space computes with the same parameters, and the drives' columns
// against the reflected inertia and viscous friction in closed form.
#include "test_robots.h"

#include "gsp/regressor.h"
#include "gsp/robot_file.h"

#include <gsp_kernels.h>

#include <iostream>

namespace gsp::test {
namespace {

namespace L = gen::layout;
constexpr int kColumns = kStandardParameters;
static_assert(gen::task_regressor_info::Y_size == 6 * kColumns);

// Other parameters each time (the regressor must not depend on them): every
// inertial entry scaled by a factor in [0.5, 1.5], the drive terms drawn.
void perturb(Rng& rng, std::vector<double>& param, Vector6d& reflected, Vector6d& viscous) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 30; ++j)
      param[L::param_leg + i * L::kLegStride + L::leg_cross + j] *= uniform(rng, 0.5, 1.5);
  for (int j = 0; j < 10; ++j)
    param[L::param_plate + j] *= uniform(rng, 0.5, 1.5);
  for (int i = 0; i < 6; ++i) {
    reflected[i] = uniform(rng, 0, 300);
    viscous[i] = uniform(rng, 0, 5000);
  }
}

// s_d = d'' - J_d p'' from the kinematics kernel (its bias s, d rows first),
// not from the model kernel's own leg_bias.
Vector6d legBias(const std::vector<double>& param, const Vector6d& p, const Vector6d& pd) {
  double lengths[6], trig[24], qd[18], H[108], s[18];
  gen::task_kinematics(p.data(), pd.data(), param.data(), lengths, trig, qd, H, s);
  return Eigen::Map<const Vector6d>(s);
}

// J_d^T U as the reduced model has it, with the drives' reflected mass and
// viscous friction: Mbar p'' + Cbar p' + Pbar + J_d^T (m_r (J_d p'' + s_d)
// + c_v J_d p').
Vector6d taskForce(const std::vector<double>& param, const Vector6d& p, const Vector6d& pd, const Vector6d& pdd,
                   const Vector6d& reflected, const Vector6d& viscous) {
  RowMatrix6d Jd;
  double mbar[21];
  Vector6d cbar, pbar, model_bias;
  gen::task_space(p.data(), pd.data(), param.data(), Jd.data(), mbar, cbar.data(), pbar.data(), model_bias.data());
  Matrix6d M;
  for (int k = 0; k < 21; ++k) {
    const int r = gen::task_space_info::Mbar_row[k], c = gen::task_space_info::Mbar_col[k];
    M(r, c) = M(c, r) = mbar[k];
  }
  const Vector6d legs_acc = Jd * pdd + legBias(param, p, pd), legs_rate = Jd * pd;
  return M * pdd + cbar + pbar + Jd.transpose() * (reflected.cwiseProduct(legs_acc) + viscous.cwiseProduct(legs_rate));
}

TEST(Regressor, TimesTheStandardParametersIsTheReducedModel) {
  Rng rng(27);
  for (const StageModel* stage : {&e1500(), &m600()}) {
    std::vector<double> param(stage->param.begin(), stage->param.end());
    double worst = 0;
    for (int n = 0; n < 50; ++n) {
      Vector6d reflected, viscous;
      perturb(rng, param, reflected, viscous);
      const Vector6d p = randomPose(*stage, rng), pd = randomVector6(rng, 0.5), pdd = randomVector6(rng, 3.0);
      RowMatrix6d Jd;
      Eigen::VectorXd Y(6 * kColumns);
      gen::task_regressor(p.data(), pd.data(), pdd.data(), param.data(), Jd.data(), Y.data());
      const Eigen::Map<const Eigen::Matrix<double, 6, kColumns>> Ymat(Y.data());
      const Vector6d predicted = Ymat * standardParameters(param.data(), reflected, viscous);
      const Vector6d expected = taskForce(param, p, pd, pdd, reflected, viscous);
      worst = std::max(worst, (predicted - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
    }
    std::cout << "[ info ] " << stage->robot.name << ": Y theta against the reduced model, worst relative " << worst
              << "\n";
    EXPECT_LT(worst, 1e-12);
  }
}

// On a moving base: the plate rows of moving_task_space's model over (base
// twist, p), Mbar [twist' ; p''] + Cbar_pd + Pbar, with the drives' terms
// (stage 2's legs depend on p alone).
TEST(Regressor, OnAMovingBaseTimesTheStandardParametersIsTheReducedModel) {
  Rng rng(29);
  const StageModel& stage = m600();
  std::vector<double> param(stage.param.begin(), stage.param.end());
  double worst = 0;
  for (int n = 0; n < 50; ++n) {
    Vector6d reflected, viscous;
    perturb(rng, param, reflected, viscous);
    const Vector6d p = randomPose(stage, rng), pd = randomVector6(rng, 0.5), pdd = randomVector6(rng, 3.0);
    const Vector6d twist = randomVector6(rng, 0.5), twist_dot = randomVector6(rng, 3.0);
    RowMatrix6d Jd, Jd_model;
    Eigen::VectorXd Y(6 * kColumns);
    gen::moving_task_regressor(p.data(), pd.data(), pdd.data(), twist.data(), twist_dot.data(), param.data(), Jd.data(),
                               Y.data());
    const Eigen::Map<const Eigen::Matrix<double, 6, kColumns>> Ymat(Y.data());
    const Vector6d predicted = Ymat * standardParameters(param.data(), reflected, viscous);

    double mbar[78];
    Vector12d cbar, pbar, acc;
    Vector6d model_bias;
    gen::moving_task_space(p.data(), pd.data(), twist.data(), param.data(), Jd_model.data(), mbar, cbar.data(),
                           pbar.data(), model_bias.data());
    Eigen::Matrix<double, 12, 12> M;
    for (int k = 0; k < 78; ++k) {
      const int r = gen::moving_task_space_info::Mbar_row[k], c = gen::moving_task_space_info::Mbar_col[k];
      M(r, c) = M(c, r) = mbar[k];
    }
    acc << twist_dot, pdd;
    const Vector6d bias = legBias(param, p, pd);
    const Vector6d expected =
        (M * acc + cbar + pbar).tail<6>() +
        Jd.transpose() * (reflected.cwiseProduct(Jd * pdd + bias) + viscous.cwiseProduct(Jd * pd));
    worst = std::max(worst, (predicted - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
    ASSERT_LT((Jd - Jd_model).cwiseAbs().maxCoeff(), 1e-14);
  }
  std::cout << "[ info ] M600 on a moving base: Y theta against the reduced model, worst relative " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
}

// The regressor's J_d output is the task_jacobian kernel's.
TEST(Regressor, ItsJacobianIsTheKinematicsKernels) {
  Rng rng(28);
  const StageModel& m = e1500();
  const Vector6d p = randomPose(m, rng), pd = randomVector6(rng, 0.5), pdd = randomVector6(rng, 3.0);
  RowMatrix6d Jd, expected;
  Eigen::VectorXd Y(6 * kColumns);
  Vector6d lengths;
  gen::task_regressor(p.data(), pd.data(), pdd.data(), m.param.data(), Jd.data(), Y.data());
  gen::task_jacobian(p.data(), m.param.data(), lengths.data(), expected.data());
  EXPECT_LT((Jd - expected).cwiseAbs().maxCoeff(), 1e-14);
}

// The base parameters predict what the standard ones do on states they
// were not found from, the same basis comes out of other samples, and the
// no-effect columns are zero everywhere.
TEST(BaseParameters, PredictTheForcesOfTheStandardParameters) {
  for (const char* name : {"E1500", "M600"}) {
    const StageModel m = makeStageModel(loadRobot(name));
    const BaseParameters b = baseParameters(m);
    const BaseParameters other = baseParameters(m, 200, 99);
    EXPECT_EQ(b.base.size(), other.base.size()) << name;
    std::cout << "[ info ] " << name << ": " << b.base.size() << " base parameters of " << kStandardParameters << ", "
              << b.no_effect.size() << " standard ones with no effect on the leg forces, condition " << b.condition
              << "\n";
    const StandardParameters theta = standardParameters(m);
    const Eigen::VectorXd beta = b.combine(theta);
    Rng rng(31);
    double worst = 0;
    for (int n = 0; n < 20; ++n) {
      const Vector6d p = randomPose(m, rng, 0.5), pd = randomVector6(rng, 0.3), pdd = randomVector6(rng, 3.0);
      RegressorMatrix Y;
      stageRegressor(m, p, pd, pdd, Y);
      Vector6d base_force = Vector6d::Zero();
      for (size_t k = 0; k < b.base.size(); ++k)
        base_force += Y.col(b.base[k]) * beta[static_cast<Eigen::Index>(k)];
      const Vector6d full = Y * theta;
      worst = std::max(worst, (base_force - full).cwiseAbs().maxCoeff() / full.cwiseAbs().maxCoeff());
      for (int j : b.no_effect)
        EXPECT_EQ(Y.col(j).cwiseAbs().maxCoeff(), 0) << standardParameterName(j);
    }
    EXPECT_LT(worst, 1e-9) << name;
  }
}

}  // namespace
}  // namespace gsp::test
