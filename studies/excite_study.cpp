#include "excite_study.h"

#include "option_rows.h"
#include "study_rows.h"

#include "gsp/motion_csv.h"
#include "gsp/robot_file.h"
#include "gsp/stage_model.h"

#include <fmt/format.h>

#include <sstream>

namespace gsp::studies {

namespace {

using O = ExciteOptions;

OptionTable<O> make_table() {
  OptionTable<O> table{
      recordedStageRow<O>(&O::stage, "the stage to excite, on a still base: lower (stage 1) or upper (stage 2)"),
      stageRobotRow<O>(&O::robot, "the nominal robot the design works on"),
      numberRow<O>("", "--period", &O::period, closed(1, 600), "s",
                   "the series' period: its lowest harmonic is 1/period (10 s: 0.1 to 0.5 Hz with 5 harmonics, the "
                   "band of a ship's motion, well below the estimator's 4 Hz corner and the force loops)"),
      integerRow<O, int>("", "--harmonics", &O::harmonics, 2, FourierExcitation::kMaxHarmonics,
                         "harmonics per plate coordinate"),
      integerRow<O, int>("", "--periods", &O::periods, 1, 1000, "periods in the motion file"),
      numberRow<O>("", "--rate", &O::rate, closed(10, 10000), "Hz", "the motion file's sample rate"),
      numberRow<O>("", "--margin", &O::margin, openHigh(0, 0.5), "", "of each leg's stroke kept free at both ends"),
      numberRow<O>("", "--speed", &O::speed, closed(0, 100), "m/s",
                   "the legs' largest rate; 0: 90 % of the drives' knee speed (0.4 m/s without drives)"),
      numberRow<O>("", "--force", &O::force, closed(0, 1e8), "N",
                   "the drives' largest force on the nominal robot; 0: 90 % of their peak force"),
      integerRow<O, int>("", "--evaluations", &O::evaluations, 0, 1000000, "of the search (0: the seeded start)"),
      integerRow<O, std::uint64_t>("", "--seed", &O::seed, 0, std::uint64_t{1} << 30, "random seed of the start"),
      strictInertiaRow<O>("", &O::strict_inertia),
      outDirectoryRow<O>(&O::out),
  };
  return table;
}

}  // namespace

const OptionTable<ExciteOptions>& exciteOptionTable() {
  static const OptionTable<ExciteOptions> table = make_table();
  return table;
}

std::optional<OptionProblem> findExciteProblem(const ExciteOptions& o) {
  if (auto p = findRowProblem(exciteOptionTable(), o)) return OptionProblem{{p->first}, p->second};
  return std::nullopt;
}

ExcitationDesignOptions designOptions(const ExciteOptions& o) {
  ExcitationDesignOptions d;
  d.period = o.period;
  d.harmonics = o.harmonics;
  d.evaluations = o.evaluations;
  d.seed = o.seed;
  d.limits.margin = o.margin;
  d.limits.speed = o.speed;
  d.limits.force = o.force;
  return d;
}

ExciteResult runExcite(const ExciteOptions& o) {
  ExciteResult out;
  RobotFileOptions robot_options;
  robot_options.strict_inertia = o.strict_inertia;
  out.robot =
      loadRobot(o.robot.empty() ? (o.stage == RecordedStage::lower ? "E1500" : "M600") : o.robot, robot_options);
  const StageModel m = makeStageModel(out.robot);
  out.design = designExcitation(m, designOptions(o));

  std::ostringstream motion;
  motion << "# gsp excite: " << (o.stage == RecordedStage::lower ? "the lower" : "the upper") << " stage ("
         << printable(out.robot.name) << "), its plate's pose about its home in its base frame\n"
         << "# (x, y, z, and alpha, beta, gamma as roll, pitch, yaw): " << o.periods << " periods of " << o.period
         << " s, " << o.harmonics << " harmonics, at rest at the home at each period's start\n";
  writeMotionCsvHeader(motion);
  const long n = std::lround(o.periods * o.period * o.rate);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / o.rate;
    Vector6d p, pd, pdd;
    out.design.excitation.sample(t, p, pd, pdd);
    writeMotionCsvRow(motion, t, p - m.home);
  }
  out.motion_csv = motion.str();
  std::string coefficients = "coordinate,harmonic,a,b\n";
  const char* names[6] = {"x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"};
  const FourierExcitation& x = out.design.excitation;
  for (int k = 0; k < 6; ++k) {
    double a1 = 0, b1 = 0;
    for (int l = 2; l <= x.harmonics; ++l) {
      a1 -= l * x.a[static_cast<size_t>(k)][static_cast<size_t>(l - 2)];
      b1 -= l * l * x.b[static_cast<size_t>(k)][static_cast<size_t>(l - 2)];
    }
    for (int l = 1; l <= x.harmonics; ++l)
      coefficients += fmt::format("{},{},{},{}\n", names[k], l,
                                  l == 1 ? a1 : x.a[static_cast<size_t>(k)][static_cast<size_t>(l - 2)],
                                  l == 1 ? b1 : x.b[static_cast<size_t>(k)][static_cast<size_t>(l - 2)]);
  }
  out.coefficients_csv = coefficients;
  return out;
}

}  // namespace gsp::studies
