// Recorded motion: the CSV round trip from the generator, every malformed
// input refused with its line, and the spline through the record (exact at
// the samples, continuous derivatives, the generator's derivatives back).
#include "test_robots.h"

#include "gsp/motion_csv.h"
#include "gsp/ship_motion.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace gsp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kHeader = "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n";

// 60 s of the paper's sea at 0.05 s, short-crested so every component moves.
MotionRecord generatedRecord(double step = 0.05, double duration = 60) {
  ShipMotionOptions o;
  o.crests = Crests::short_crested;
  o.heading = 3 * kPi / 4;
  const ShipMotion m(o);
  MotionRecord r;
  const int n = static_cast<int>(std::lround(duration / step));
  for (int i = 0; i <= n; ++i) {
    MotionSample s;
    r.time.push_back(i * step);
    m.sample(r.time.back(), s);
    r.pose.push_back(s.pose);
  }
  return r;
}

std::string message_of(const std::string& text) {
  try {
    parseMotionCsv(text, "ship.csv");
  } catch (const MotionFileError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MotionCsv, RoundTripReproducesTheSamplesBitForBit) {
  const MotionRecord r = generatedRecord();
  std::stringstream csv;
  writeMotionCsv(csv, r);
  const MotionRecord back = parseMotionCsv(csv.str(), "round trip");
  ASSERT_EQ(back.time.size(), r.time.size());
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    // Shortest round-trip printing: the same doubles.
    EXPECT_EQ(back.time[i], r.time[i]);
    EXPECT_TRUE(back.pose[i] == r.pose[i]) << "row " << i;
  }
  // In degrees, the conversion there and back costs a few ulps.
  std::stringstream deg;
  writeMotionCsv(deg, r, AngleUnit::deg);
  EXPECT_EQ(deg.str().rfind("time_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n", 0), 0u);
  const MotionRecord back_deg = parseMotionCsv(deg.str(), "round trip in degrees");
  for (std::size_t i = 0; i < r.time.size(); ++i)
    EXPECT_TRUE(CompareMatrices(back_deg.pose[i], r.pose[i], 1e-15));
}

TEST(MotionCsv, ReadsAFileFromDisk) {
  const std::string path = ::testing::TempDir() + "gsp_motion_csv_test.csv";
  const MotionRecord r = generatedRecord(0.5, 10);
  {
    std::ofstream out(path);
    writeMotionCsv(out, r);
  }
  const RecordedMotion m = readRecordedMotion(path);
  EXPECT_EQ(m.startTime(), 0.0);
  EXPECT_EQ(m.endTime(), 10.0);
  EXPECT_EQ(m.record().pose.size(), r.pose.size());
  std::remove(path.c_str());
  try {
    readMotionCsv(path);
    ADD_FAILURE() << "a missing file was read";
  } catch (const MotionFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": cannot read the motion file: No such file or directory"),
              std::string::npos)
        << e.what();
  }
}

TEST(MotionCsv, APathHoldingANulIsRefusedNotReadUpToTheNul) {
  // The OS takes a path up to its NUL: "sea.csv\0junk" (from a scenario's
  // TOML string) used to read sea.csv, a file the user never named.
  const std::string path = ::testing::TempDir() + "gsp_motion_csv_nul_test.csv";
  {
    std::ofstream out(path);
    writeMotionCsv(out, generatedRecord(0.5, 10));
  }
  const std::string named = path + '\0' + "junk";
  try {
    readMotionCsv(named);
    ADD_FAILURE() << "read " << path << " for a name holding a NUL";
  } catch (const MotionFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + "\\x00junk: cannot read the motion file: the path holds a NUL byte");
  }
  std::remove(path.c_str());
}

TEST(MotionCsv, AcceptsCommentsBlankLinesSpacesCrlfAndDegrees) {
  const std::string text =
      "\xEF\xBB\xBF# recorded on the trials\r\n"
      "\r\n"
      " time_s , x_m,y_m,z_m,roll_deg,pitch_rad,yaw_deg\r\n"
      "0, 1, -2.5, +3e-1, 90, 0.5, -180\r\n"
      "# a pause in the log\r\n"
      "0.5,0,0,0,0,0,0\r\n";
  const MotionRecord r = parseMotionCsv(text, "trials.csv");
  ASSERT_EQ(r.time.size(), 2u);
  EXPECT_EQ(r.time[1], 0.5);
  Vector6d expected;
  expected << 1, -2.5, 0.3, kPi / 2, 0.5, -kPi;
  EXPECT_TRUE(CompareMatrices(r.pose[0], expected, 1e-16));
}

TEST(MotionCsv, EachMalformedInputNamesItsLine) {
  const std::string row1 = "0,0,0,0,0,0,0\n", row2 = "0.1,0,0,0,0,0,0\n";
  struct Case {
    std::string what, text, location, problem;
  };
  const std::vector<Case> cases = {
      {"empty file", "", "ship.csv:1:", "no header"},
      {"only comments", "# nothing\n\n", "ship.csv:2:", "no header"},
      {"bad column name", "time,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n" + row1 + row2,
       "ship.csv:1:", "header column 1 is \"time\", expected time_s"},
      {"bad angle unit", "time_s,x_m,y_m,z_m,roll_grad,pitch_rad,yaw_rad\n" + row1 + row2,
       "ship.csv:1:", "expected roll_rad or roll_deg"},
      {"columns out of order", "time_s,y_m,x_m,z_m,roll_rad,pitch_rad,yaw_rad\n" + row1 + row2,
       "ship.csv:1:", "header column 2"},
      {"short header", "time_s,x_m,y_m,z_m,roll_rad,pitch_rad\n" + row1, "ship.csv:1:", "has 6 columns"},
      {"header only", kHeader, "ship.csv:1:", "no data rows"},
      {"short row", kHeader + row1 + "0.1,0,0,0,0,0\n", "ship.csv:3:", "expected 7 columns, got 6"},
      {"long row", kHeader + row1 + "0.1,0,0,0,0,0,0,0\n", "ship.csv:3:", "expected 7 columns, got 8"},
      {"trailing comma", kHeader + row1 + "0.1,0,0,0,0,0,0,\n", "ship.csv:3:", "got 8"},
      {"text in a number", kHeader + row1 + "0.1,0,abc,0,0,0,0\n",
       "ship.csv:3:", "column 3 (y_m): \"abc\" is not a number"},
      {"number with a suffix", kHeader + row1 + "0.1,0,0,1.5m,0,0,0\n",
       "ship.csv:3:", "column 4 (z_m): \"1.5m\" is not a number"},
      {"decimal comma", kHeader + row1 + "0.1,0,0,0,0,0,\"0,5\"\n", "ship.csv:3:", "expected 7 columns"},
      {"empty field", kHeader + row1 + "0.1,0,,0,0,0,0\n", "ship.csv:3:", "column 3 (y_m) is empty"},
      {"NaN", kHeader + row1 + "0.1,0,0,0,nan,0,0\n", "ship.csv:3:", "column 5 (roll_rad): \"nan\" is not finite"},
      {"Inf", kHeader + row1 + "0.1,0,0,0,0,-inf,0\n", "ship.csv:3:", "\"-inf\" is not finite"},
      {"overflow", kHeader + row1 + "0.1,1e999,0,0,0,0,0\n", "ship.csv:3:", "\"1e999\" is out of range"},
      {"repeated time", kHeader + row1 + row2 + "0.1,0,0,0,0,0,0\n",
       "ship.csv:4:", "time 0.1 s is not after the previous row's 0.1 s (line 3)"},
      {"time going back", kHeader + row1 + row2 + "# gap\n0.05,0,0,0,0,0,0\n",
       "ship.csv:5:", "not after the previous row's 0.1 s (line 3)"},
      {"single row", kHeader + row1, "ship.csv:2:", "only one data row"},
  };
  for (const Case& c : cases) {
    const std::string m = message_of(c.text);
    EXPECT_EQ(m.rfind(c.location, 0), 0u) << c.what << ": " << m;
    EXPECT_NE(m.find(c.problem), std::string::npos) << c.what << ": " << m;
  }
}

TEST(MotionCsv, ControlBytesInAFieldAreEscapedNotCut) {
  // A NUL used to end the message there (what() is a C string): the user saw
  // `column 2 (x_m): "0` and nothing after.
  const std::string row1 = "0,0,0,0,0,0,0\n";
  EXPECT_EQ(message_of(kHeader + row1 + "0.1,0" + '\0' + "5,0,0,0,0,0\n"),
            "ship.csv:3: column 2 (x_m): \"0\\x005\" is not a number");
  EXPECT_EQ(message_of(kHeader + row1 + "0.1,0,0,0,0,0,1\x1b[31m\n"),
            "ship.csv:3: column 7 (yaw_rad): \"1\\x1b[31m\" is not a number");
  EXPECT_EQ(message_of(kHeader + row1 +
                       "0.1,0,0,0,\xc2\x9b"
                       "1,0,0\n"),
            "ship.csv:3: column 5 (roll_rad): \"\\xc2\\x9b1\" is not a number");
  EXPECT_EQ(message_of(std::string("time_s,x_m") + '\0' + ",y_m,z_m,roll_rad,pitch_rad,yaw_rad\n" + row1),
            "ship.csv:1: header column 2 is \"x_m\\x00\", expected x_m (the header is "
            "time_s,x_m,y_m,z_m,roll_rad|roll_deg,pitch_rad|pitch_deg,yaw_rad|yaw_deg)");
}

TEST(MotionCsv, ValuesBeyondAPhysicalBoundNameTheColumnUnitAndBound) {
  const std::string row1 = "0,0,0,0,0,0,0\n", row2 = "0.1,0,0,0,0,0,0\n";
  const std::string deg_header = "time_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n";
  struct Case {
    std::string what, text, message;
  };
  const std::vector<Case> cases = {
      // Used to pass the reader and be blamed later on plate 2's goal.
      {"x of 1e308", kHeader + row1 + row2 + "0.2,1e308,0,0,0,0,0\n",
       "ship.csv:4: column 2 (x_m): 1e+308 is outside -1000..1000 m"},
      {"z below", kHeader + row1 + "0.1,0,0,-1000.5,0,0,0\n",
       "ship.csv:3: column 4 (z_m): -1000.5 is outside -1000..1000 m"},
      {"roll in rad", kHeader + row1 + "0.1,0,0,0,7,0,0\n",
       "ship.csv:3: column 5 (roll_rad): 7 is outside -2 pi..2 pi rad"},
      {"yaw in deg", deg_header + row1 + "0.1,0,0,0,0,0,-400\n",
       "ship.csv:3: column 7 (yaw_deg): -400 is outside -360..360 deg"},
      {"pitch of 1e300 deg", deg_header + row1 + "0.1,0,0,0,0,1e300,0\n",
       "ship.csv:3: column 6 (pitch_deg): 1e+300 is outside -360..360 deg"},
      {"time", kHeader + row1 + "2e10,0,0,0,0,0,0\n",
       "ship.csv:3: column 1 (time_s): 2e+10 is outside -1e+10..1e+10 s"},
      {"time before", kHeader + "-1e300,0,0,0,0,0,0\n" + row1,
       "ship.csv:2: column 1 (time_s): -1e+300 is outside -1e+10..1e+10 s"},
  };
  for (const Case& c : cases)
    EXPECT_EQ(message_of(c.text), c.message) << c.what;
  // The bounds themselves are in range, and so are Unix-time stamps.
  const MotionRecord r = parseMotionCsv(
      kHeader + "1.7e9,1000,-1000,1000,6.283185307179586,-6.283185307179586,0\n" + "1700000000.1,0,0,0,0,0,0\n",
      "edges.csv");
  EXPECT_EQ(r.pose[0][0], 1000);
  const MotionRecord d =
      parseMotionCsv(deg_header + "0,0,0,0,360,-360,359.9\n1e10,0,0,0,0,0,0\n", "edges in degrees.csv");
  EXPECT_NEAR(d.pose[0][3], 2 * kPi, 1e-15);
}

TEST(RecordedMotion, InterpolationHitsTheSamplesExactly) {
  const MotionRecord r = generatedRecord();
  const RecordedMotion m(r);
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    MotionSample s;
    m.sample(r.time[i], s);
    EXPECT_TRUE(s.pose == r.pose[i]) << "sample " << i;
  }
}

TEST(RecordedMotion, DerivativesAreContinuousAtTheKnots) {
  // An uneven grid, so no symmetry hides a jump.
  Rng rng(61);
  MotionRecord r;
  double t = 0;
  for (int i = 0; i < 40; ++i) {
    r.time.push_back(t);
    r.pose.push_back(randomVector6(rng, 1.0));
    t += uniform(rng, 0.05, 0.3);
  }
  const RecordedMotion m(r);
  double rate_scale = 0, accel_scale = 0;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    MotionSample s;
    m.sample(r.time[i], s);
    rate_scale = std::max(rate_scale, s.rate.cwiseAbs().maxCoeff());
    accel_scale = std::max(accel_scale, s.accel.cwiseAbs().maxCoeff());
  }
  for (std::size_t i = 1; i + 1 < r.time.size(); ++i) {
    // Either side of the knot, 1e-9 s away: a continuous rate moves by
    // ~2e-9 |accel| (1e-7 of the rate scale for this jagged record) and a
    // continuous accel by ~2e-9 |jerk| (2e-8 of its scale); a jump would be
    // of order 1 of the scale.
    MotionSample left, right;
    m.sample(r.time[i] - 1e-9, left);
    m.sample(r.time[i] + 1e-9, right);
    EXPECT_LT((left.pose - right.pose).cwiseAbs().maxCoeff(), 1e-6 * rate_scale) << "pose at knot " << i;
    EXPECT_LT((left.rate - right.rate).cwiseAbs().maxCoeff(), 1e-6 * rate_scale) << "rate at knot " << i;
    EXPECT_LT((left.accel - right.accel).cwiseAbs().maxCoeff(), 1e-6 * accel_scale) << "accel at knot " << i;
  }
  // The natural end condition.
  MotionSample s;
  m.sample(r.time.front(), s);
  EXPECT_TRUE(s.accel.isZero(0));
  m.sample(r.time.back(), s);
  EXPECT_LT(s.accel.cwiseAbs().maxCoeff(), 1e-12 * accel_scale);
}

TEST(RecordedMotion, RatesAndAccelerationsAreThePosesDerivatives) {
  const RecordedMotion m(generatedRecord(0.3, 30));
  // Central differences of the spline itself with h = 1e-4 s at the middle
  // of its 0.3 s intervals, so each difference sees one cubic: the rate's
  // truncation is h^2/6 |jerk| ~ 1e-8 and the second difference of a cubic
  // is exact; what remains is rounding, eps |t| rate / h^2 ~ 3e-7 at t = 30 s.
  const double h = 1e-4;
  for (double t = 0.15; t < 29.9; t += 0.6) {
    MotionSample s0, sp, sm;
    m.sample(t, s0);
    m.sample(t + h, sp);
    m.sample(t - h, sm);
    EXPECT_TRUE(CompareToScale(s0.rate, (sp.pose - sm.pose) / (2 * h), 1e-6, "rate"));
    EXPECT_TRUE(CompareToScale(s0.accel, (sp.pose - 2 * s0.pose + sm.pose) / (h * h), 1e-6, "accel"));
  }
}

TEST(RecordedMotion, ReproducesTheGeneratorsDerivativesFromItsCsv) {
  // The whole path: generator -> CSV at 20 Hz -> spline. Away from the ends
  // (the natural end condition's error decays within a few samples) the
  // spline's errors are ~(w h)^4/384 in pose, (w h)^3/24 in rate and
  // (w h)^2/12 in accel for the dominant w h ~ 0.03: 2e-9, 1e-6 and 8e-5;
  // measured up to 7e-9, 8e-7 and 2e-4 of each component's peak, bounded
  // here at about 5x that.
  ShipMotionOptions o;
  o.crests = Crests::short_crested;
  o.heading = 3 * kPi / 4;
  const ShipMotion gen(o);
  std::stringstream csv;
  writeMotionCsv(csv, generatedRecord(0.05, 60));
  const RecordedMotion rec(parseMotionCsv(csv.str(), "generated"));
  Vector6d peak_pose = Vector6d::Zero(), peak_rate = Vector6d::Zero(), peak_accel = Vector6d::Zero();
  Vector6d err_pose = Vector6d::Zero(), err_rate = Vector6d::Zero(), err_accel = Vector6d::Zero();
  for (double t = 5; t <= 55; t += 0.0123) {
    MotionSample a, b;
    gen.sample(t, a);
    rec.sample(t, b);
    peak_pose = peak_pose.cwiseMax(a.pose.cwiseAbs());
    peak_rate = peak_rate.cwiseMax(a.rate.cwiseAbs());
    peak_accel = peak_accel.cwiseMax(a.accel.cwiseAbs());
    err_pose = err_pose.cwiseMax((a.pose - b.pose).cwiseAbs());
    err_rate = err_rate.cwiseMax((a.rate - b.rate).cwiseAbs());
    err_accel = err_accel.cwiseMax((a.accel - b.accel).cwiseAbs());
  }
  for (int j = 0; j < 6; ++j) {
    EXPECT_LT(err_pose[j], 5e-8 * peak_pose[j]) << "pose " << j;
    EXPECT_LT(err_rate[j], 5e-6 * peak_rate[j]) << "rate " << j;
    EXPECT_LT(err_accel[j], 1e-3 * peak_accel[j]) << "accel " << j;
  }
}

TEST(RecordedMotion, StraightLinesStayStraight) {
  // A natural spline reproduces linear motion exactly (its M are all 0).
  MotionRecord r;
  Vector6d v;
  v << 0.1, -0.2, 0.3, 0.01, -0.02, 0.03;
  for (int i = 0; i < 10; ++i) {
    r.time.push_back(0.5 * i * i);  // uneven
    r.pose.push_back(v * r.time.back());
  }
  const RecordedMotion m(r);
  for (double t : {0.0, 0.3, 7.7, 40.5}) {
    MotionSample s;
    m.sample(t, s);
    EXPECT_TRUE(CompareMatrices(s.pose, v * t, 1e-14, "pose"));
    EXPECT_TRUE(CompareMatrices(s.rate, v, 1e-14, "rate"));
    EXPECT_LT(s.accel.cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(RecordedMotion, TimesOutsideTheRecordThrow) {
  const RecordedMotion m(generatedRecord(0.5, 10), "sea.csv");
  MotionSample s;
  EXPECT_NO_THROW(m.sample(0.0, s));
  EXPECT_NO_THROW(m.sample(10.0, s));
  EXPECT_THROW(m.sample(-1e-9, s), std::out_of_range);
  EXPECT_THROW(m.sample(std::nan(""), s), std::out_of_range);
  try {
    m.sample(10.5, s);
    ADD_FAILURE() << "accepted a time after the record";
  } catch (const std::out_of_range& e) {
    EXPECT_EQ(std::string(e.what()), "time 10.5 s is outside sea.csv, which spans [0, 10] s");
  }
}

TEST(RecordedMotion, RefusesRecordsItCannotInterpolate) {
  MotionRecord one;
  one.time = {0.0};
  one.pose = {Vector6d::Zero()};
  EXPECT_THROW(RecordedMotion{one}, std::invalid_argument);
  MotionRecord mismatched;
  mismatched.time = {0.0, 1.0};
  mismatched.pose = {Vector6d::Zero()};
  EXPECT_THROW(RecordedMotion{mismatched}, std::invalid_argument);
  MotionRecord backwards;
  backwards.time = {1.0, 0.0};
  backwards.pose = {Vector6d::Zero(), Vector6d::Zero()};
  EXPECT_THROW(RecordedMotion{backwards}, std::invalid_argument);
}

TEST(MotionSource, EitherSourceDrivesThePlate) {
  const ShipMotion gen;
  const RecordedMotion rec(generatedRecord(0.5, 10));
  for (const MotionSource* s : {static_cast<const MotionSource*>(&gen), static_cast<const MotionSource*>(&rec)}) {
    EXPECT_LE(s->startTime(), 0.0);
    EXPECT_GE(s->endTime(), 10.0);
    MotionSample x;
    s->sample(5.0, x);
    EXPECT_TRUE(x.pose.allFinite() && x.rate.allFinite() && x.accel.allFinite());
  }
}

}  // namespace
}  // namespace gsp::test
