// Operability (gsp/operability.h, gsp/scatter_diagram.h): the Tp / Tz
// factor against the spectrum gsp generates, workability against a hand
// count, and a case's outcome for each kind of limit.
#include "test_robots.h"

#include "operability_case.h"

#include "gsp/operability.h"
#include "gsp/scatter_diagram.h"
#include "gsp/ship_motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gsp::test {
namespace {

// Tz = 2 pi sqrt(m0 / m2) of the Bretschneider spectrum, integrated
// numerically, against the closed form behind tpPerTz().
TEST(ScatterDiagram, TheTpPerTzFactorIsTheGeneratedSpectrums) {
  const double hs = 3, tp = 9;
  double m0 = 0, m2 = 0;
  const double dw = 1e-4, end = 40;
  for (double w = dw / 2; w < end; w += dw) {
    const double s = bretschneiderSpectrum(w, hs, tp);
    m0 += s * dw;
    m2 += w * w * s * dw;
  }
  // Past `end` the spectrum is A w^-5 to 1e-7 relative: its tails in closed form.
  const double wp = 2 * M_PI / tp, a = 5.0 / 16 * hs * hs * std::pow(wp, 4);
  m0 += a / (4 * std::pow(end, 4));
  m2 += a / (2 * end * end);
  const double tz = 2 * M_PI * std::sqrt(m0 / m2);
  EXPECT_NEAR(tp / tz, tpPerTz(), 1e-6);
  EXPECT_NEAR(tpPerTz(), 1.4077, 1e-4);
  EXPECT_NEAR(m0, hs * hs / 16, 1e-4) << "the spectrum's Hs = 4 sqrt(m0)";
}

const char* kSmall =
    "# a hand-made diagram\n"
    "hs_m/tp_s, 8, 12\n"
    "1, 10, 20\n"
    "3, 30, 40\n";

TEST(ScatterDiagram, WorkabilityCountsEachBinAtTheNextHigherCase) {
  const ScatterDiagram d = parseScatterDiagram(kSmall, "small.csv");
  EXPECT_EQ(d.source, "a hand-made diagram");
  EXPECT_FALSE(d.zero_crossing);
  EXPECT_DOUBLE_EQ(d.total(), 100);
  // At Tp 8 a 2 m sea works and a 4 m one does not; nothing works at Tp 12.
  const std::vector<GridPoint> grid{{2, 8, true}, {4, 8, false}, {2, 12, false}, {4, 12, false}};
  const Workability w = workability(d, grid);
  EXPECT_DOUBLE_EQ(w.percent, 10);  // only the 1 m bin at Tp 8
  EXPECT_DOUBLE_EQ(w.beyond_grid_percent, 0);
  // A grid up to 2 m leaves the 3 m bins beyond it (not workable); the
  // bins' periods take the nearest case's (Tp 9 and 13 here).
  const Workability low = workability(d, {{2, 9, true}, {2, 13, true}});
  EXPECT_DOUBLE_EQ(low.percent, 30);
  EXPECT_DOUBLE_EQ(low.beyond_grid_percent, 70);
}

TEST(ScatterDiagram, TheShippedNorthAtlanticSumsTo100000) {
  const ScatterDiagram d = readScatterDiagram(std::string(GSP_SOURCE_DIR) + "/scatter/north_atlantic_iacs34.csv");
  EXPECT_TRUE(d.zero_crossing);
  EXPECT_EQ(d.hs.size(), 17u);
  EXPECT_EQ(d.period.size(), 18u);
  EXPECT_NEAR(d.total(), 100000, 1e-6);
  EXPECT_NE(d.source.find("IACS Recommendation No. 34"), std::string::npos);
}

TEST(ScatterDiagram, BadFilesNameTheLineAndTheProblem) {
  const auto error = [](const char* text) {
    try {
      parseScatterDiagram(text, "s.csv");
    } catch (const ScatterFileError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(error("hs,8\n1,2\n"),
            "s.csv:1: the header must start with hs_m/tz_s or hs_m/tp_s (the period's kind), "
            "got \"hs\"");
  EXPECT_EQ(error("hs_m/tp_s,8,12\n1,2\n"), "s.csv:2: expected 3 cells (Hs and one per period), got 2");
  EXPECT_EQ(error("hs_m/tp_s,8\n1,-2\n"), "s.csv:2: column 2: an occurrence must be a number >= 0");
  EXPECT_EQ(error("hs_m/tp_s,8\n1,nan\n"), "s.csv:2: column 2: an occurrence must be a number >= 0");
  EXPECT_EQ(error("hs_m/tp_s,8,6\n"), "s.csv:1: the periods must increase");
  EXPECT_EQ(error("hs_m/tp_s,8\n1,0\n"), "s.csv:0: every occurrence is zero");
}

// The sweep's defaults (the shipped E1500 under the M600, computed torque), 2 s cases.
studies::OperabilityOptions short_setup() {
  studies::OperabilityOptions s;
  s.duration = 2;
  return s;
}

TEST(Operability, ACalmSeaIsWorkableForTheWholeRun) {
  const CaseOutcome o = studies::runOperabilityCase(short_setup(), {0.2, 8, 180, 1});
  EXPECT_TRUE(o.workable()) << o.cause;
  EXPECT_DOUBLE_EQ(o.simulated, 2.0);
  EXPECT_GT(o.max_leg_speed, 0);
  EXPECT_GT(o.max_leg_force, 100);  // at least the M600's weight shared over six legs
  EXPECT_GT(o.max_stroke_use, 0);
  EXPECT_LT(o.max_stroke_use, 1);
  EXPECT_LT(o.max_position_error, 1e-5);
}

TEST(Operability, EachLimitEndsTheCaseWithItsValueBoundStageAndLeg) {
  studies::OperabilityOptions s = short_setup();
  s.max_leg_speed = 1e-3;
  const CaseOutcome speed = studies::runOperabilityCase(s, {1, 8, 180, 1});
  EXPECT_EQ(speed.limit, OperabilityLimit::leg_speed);
  EXPECT_GT(speed.value, speed.bound);
  EXPECT_EQ(speed.bound, 1e-3);
  EXPECT_GE(speed.stage, 1);
  EXPECT_GE(speed.leg, 1);
  EXPECT_LE(speed.leg, 6);
  EXPECT_LT(speed.time, 2);
  EXPECT_NE(speed.cause.find("moves at"), std::string::npos) << speed.cause;

  s = short_setup();
  s.max_position_error = 1e-12;
  const CaseOutcome position = studies::runOperabilityCase(s, {1, 8, 180, 1});
  EXPECT_EQ(position.limit, OperabilityLimit::plate2_position) << position.cause;
  EXPECT_EQ(position.stage, 2);

  s = short_setup();
  s.max_leg_force = 50;
  const CaseOutcome force = studies::runOperabilityCase(s, {1, 8, 180, 1});
  EXPECT_EQ(force.limit, OperabilityLimit::leg_force) << force.cause;
  EXPECT_DOUBLE_EQ(force.time, 0);  // the legs carry more than 50 N from the start

  // Sea state 6 at full scale is past the E1500's stroke: the reference
  // itself, before any law runs.
  const CaseOutcome reference = studies::runOperabilityCase(short_setup(), {5, 11, 180, 1});
  EXPECT_EQ(reference.limit, OperabilityLimit::reference) << reference.cause;
  EXPECT_EQ(reference.stage, 1);
  EXPECT_NE(reference.cause.find("the commanded motion: stage 1 leg"), std::string::npos) << reference.cause;
  EXPECT_DOUBLE_EQ(reference.simulated, 0);
}

}  // namespace
}  // namespace gsp::test
