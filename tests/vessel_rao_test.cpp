// Vessel RAOs from files: the MSS semisubmersible's WAMIT .4 against values
// read off the file by hand and against the long-wave limits; the CSV table
// against the same data written in the other conventions; the
// interpolation's nodes, midpoints, mirror and long-wave end; the reference
// point's transfer; a sea through the table; every refusal naming the
// file, line and field.
#include "gsp/ship_motion.h"
#include "gsp/vessel_rao.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gsp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
const std::string kSemisub = std::string(GSP_SOURCE_DIR) + "/vessels/mss_semisub/semisub.toml";
const std::string kSemisub4 = std::string(GSP_SOURCE_DIR) + "/vessels/mss_semisub/semisub.4";

const VesselRaos& semisub() {
  static const VesselRaos v = readVessel(kSemisub);
  return v;
}

std::size_t frequency_index(const VesselRaos& v, double period) {
  for (std::size_t f = 0; f < v.frequencies.size(); ++f)
    if (std::abs(2 * kPi / v.frequencies[f] - period) < 1e-9) return f;
  ADD_FAILURE() << "no period " << period;
  return 0;
}

std::size_t heading_index(const VesselRaos& v, double deg) {
  for (std::size_t h = 0; h < v.headings.size(); ++h)
    if (std::abs(v.headings[h] - deg * kDeg) < 1e-9) return h;
  ADD_FAILURE() << "no heading " << deg;
  return 0;
}

void ExpectPolar(std::complex<double> c, double amplitude, double phase_deg, const std::string& what) {
  EXPECT_NEAR(std::abs(c), amplitude, 1e-6 * amplitude) << what;
  EXPECT_NEAR(std::remainder(std::arg(c) / kDeg - phase_deg, 360.0), 0.0, 1e-3) << what;
}

std::string temp_file(const std::string& name, const std::string& text) {
  std::string path = (std::filesystem::temp_directory_path() / ("gsp_vessel_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const VesselFileError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(VesselRaos, WamitReaderGivesTheFilesOwnValues) {
  const VesselRaos& v = semisub();
  EXPECT_EQ(v.name, "MSS semisubmersible");
  EXPECT_EQ(v.length, 115.0);
  EXPECT_EQ(v.frequencies.size(), 29u);
  EXPECT_EQ(v.headings.size(), 19u);
  EXPECT_TRUE(v.port_starboard_symmetric);
  for (std::size_t f = 1; f < v.frequencies.size(); ++f)
    EXPECT_GT(v.frequencies[f], v.frequencies[f - 1]);
  // Read off semisub.4 by hand (lines 1, 3, 8 and the last block):
  //   4.5 s, 0 deg, mode 1: 5.239398E-02 at -9.186398E+01 deg
  //   4.5 s, 0 deg, mode 3: 1.292467E-02 at 1.085456E+02 deg
  //   4.5 s, 10 deg, mode 2: 1.021846E-02 at -1.440837E+02 deg
  //   100 s, 180 deg, mode 1: 9.938653E-01 at 9.000000E+01 deg
  //   100 s, 180 deg, mode 5: 4.170105E-04 at -9.000000E+01 deg
  const std::size_t f45 = frequency_index(v, 4.5), f100 = frequency_index(v, 100);
  ExpectPolar(v.at(f45, heading_index(v, 0))[0], 5.239398E-02, -91.86398, "surge 4.5 s 0 deg");
  ExpectPolar(v.at(f45, heading_index(v, 0))[2], 1.292467E-02, 108.5456, "heave 4.5 s 0 deg");
  ExpectPolar(v.at(f45, heading_index(v, 10))[1], 1.021846E-02, -144.0837, "sway 4.5 s 10 deg");
  ExpectPolar(v.at(f100, heading_index(v, 180))[0], 9.938653E-01, 90, "surge 100 s 180 deg");
  ExpectPolar(v.at(f100, heading_index(v, 180))[4], 4.170105E-04, -90, "pitch 100 s 180 deg");
}

TEST(VesselRaos, LongWavesRideTheWater) {
  // At 100 s (a 15.6 km wave) the hull rides the water: heave 1 at 0 deg,
  // surge the orbit (+90 deg in head seas, -90 in following), pitch the
  // slope k (rad/m, bow down > 0: -90 deg in head seas).
  const VesselRaos& v = semisub();
  const std::size_t f = frequency_index(v, 100);
  const double k = std::pow(2 * kPi / 100, 2) / kShipGravity;
  for (double heading : {0.0, 90.0, 180.0}) {
    const VesselResponse& h = v.at(f, heading_index(v, heading));
    EXPECT_NEAR(std::abs(h[2]), 1.0, 2e-4) << heading;
    EXPECT_NEAR(std::arg(h[2]), 0.0, 1e-3) << heading;
  }
  const VesselResponse &head = v.at(f, heading_index(v, 180)), &follow = v.at(f, heading_index(v, 0));
  EXPECT_NEAR(std::abs(head[0]), 1.0, 0.01);
  EXPECT_NEAR(std::arg(head[0]) / kDeg, 90, 0.01);
  EXPECT_NEAR(std::arg(follow[0]) / kDeg, -90, 0.01);
  EXPECT_NEAR(std::abs(head[4]) / k, 1.0, 0.05);
  EXPECT_NEAR(std::arg(head[4]) / kDeg, -90, 0.01);
  // Below the table: towards longWaveLimit at w = 0, linear in w.
  VesselRange range;
  const double w100 = 2 * kPi / 100;
  const VesselResponse half = vesselResponse(v, w100 / 2, kPi, range);
  EXPECT_EQ(range, VesselRange::inside);
  EXPECT_NEAR(std::abs(half[2]), 0.5 * (1 + std::abs(head[2])), 1e-12);
  EXPECT_NEAR(std::abs(half[4]), 0.5 * std::abs(head[4]), 1e-15);
  const VesselResponse limit = longWaveLimit(kPi);
  EXPECT_EQ(limit[0], std::complex<double>(0, 1));
  EXPECT_EQ(limit[1], std::complex<double>(0, 0));
  EXPECT_EQ(limit[2], std::complex<double>(1, 0));
}

TEST(VesselRaos, InterpolatesAmplitudeAndPhase) {
  const VesselRaos& v = semisub();
  VesselRange range;
  // A node is the node.
  const std::size_t f = frequency_index(v, 10), h = heading_index(v, 150);
  const VesselResponse node = vesselResponse(v, v.frequencies[f], 150 * kDeg, range);
  for (int j = 0; j < 6; ++j)
    EXPECT_LT(std::abs(node[j] - v.at(f, h)[j]), 1e-15 + 1e-14 * std::abs(v.at(f, h)[j])) << j;
  // Midway in frequency: the mean amplitude, the mean phase the short way.
  const double w = 0.5 * (v.frequencies[f] + v.frequencies[f + 1]);
  const VesselResponse mid = vesselResponse(v, w, 150 * kDeg, range);
  for (int j = 0; j < 6; ++j) {
    const auto a = v.at(f, h)[j], b = v.at(f + 1, h)[j];
    EXPECT_NEAR(std::abs(mid[j]), 0.5 * (std::abs(a) + std::abs(b)), 1e-14) << j;
    if (std::abs(a) > 0 && std::abs(b) > 0) {
      EXPECT_NEAR(std::remainder(std::arg(mid[j]) - std::arg(a) - 0.5 * std::arg(b / a), 2 * kPi), 0.0, 1e-12) << j;
    }
  }
  // The mirror of a symmetric hull: 190 deg is 170 deg with sway, roll and
  // yaw turned round; -90 deg (= 270) is 90 deg so.
  const VesselResponse a = vesselResponse(v, 0.7, 170 * kDeg, range), b = vesselResponse(v, 0.7, 190 * kDeg, range);
  const VesselResponse c = vesselResponse(v, 0.7, -170 * kDeg, range);
  for (int j = 0; j < 6; ++j) {
    const double sign = (j == 1 || j == 3 || j == 5) ? -1 : 1;
    EXPECT_LT(std::abs(b[j] - sign * a[j]), 1e-15) << j;
    EXPECT_LT(std::abs(c[j] - b[j]), 1e-15) << j;
  }
  // Waves shorter than the table: refused with the range, zero response.
  const VesselResponse s = vesselResponse(v, 2 * kPi / 4.0, kPi, range);
  EXPECT_EQ(range, VesselRange::too_short);
  EXPECT_EQ(s[2], std::complex<double>(0, 0));
}

// The .4's rows written as a CSV table in the other conventions: phase lag,
// headings the waves come from (0 = head seas), rotations in deg/m, given
// about a point 2 m forward, 1 m to port, 3 m up (so their translations
// there are x_O + theta x r). Read back, the table must be the .4's.
std::string semisub_as_lag_csv(const VesselRaos& v, const std::array<double, 3>& r) {
  std::string t =
      "# name: semisub in other conventions\n# phase_convention: lag\n# heading_convention: from\n"
      "# translation_unit: m/m\n# rotation_unit: deg/m\n# reference_point: 2, 1, 3\n"
      "# symmetry: port-starboard\n# short_waves: zero\n"
      "frequency_rad_s,heading_deg,surge_amp,surge_phase_deg,sway_amp,sway_phase_deg,heave_amp,heave_phase_deg,"
      "roll_amp,roll_phase_deg,pitch_amp,pitch_phase_deg,yaw_amp,yaw_phase_deg\n";
  char buf[64];
  for (std::size_t f = v.frequencies.size(); f-- > 0;)   // decreasing frequency, as the .4's periods increase
    for (std::size_t h = v.headings.size(); h-- > 0;) {  // "from" 180 - beta increases
      // "from" beta + 180 lies in [180, 360]: written as its mirror image,
      // from 180 - beta, with sway, roll and yaw turned round (at the
      // origin, on the hull's plane of symmetry), then moved to r.
      VesselResponse x = v.at(f, h);
      const bool mirrored = h > 0 && h + 1 < v.headings.size();  // 0 and 180 deg are their own mirrors
      for (int j : {1, 3, 5})
        if (mirrored) x[j] = -x[j];
      const auto tx = x[3], ty = x[4], tz = x[5];
      x[0] += ty * r[2] - tz * r[1];
      x[1] += tz * r[0] - tx * r[2];
      x[2] += tx * r[1] - ty * r[0];
      const double from = 180 - v.headings[h] / kDeg;
      std::snprintf(buf, sizeof buf, "%.17g,%.17g", v.frequencies[f], from);
      t += buf;
      for (int j = 0; j < 6; ++j) {
        const std::complex<double> c = std::conj(x[j]) * (j > 2 ? 1 / kDeg : 1.0);
        std::snprintf(buf, sizeof buf, ",%.17g,%.17g", std::abs(c), std::arg(c) / kDeg);
        t += buf;
      }
      t += "\n";
    }
  return t;
}

TEST(VesselRaos, CsvTableInOtherConventionsReadsAsTheWamitOne) {
  const VesselRaos& v = semisub();
  const std::string path = temp_file("lag.csv", semisub_as_lag_csv(v, {2, 1, 3}));
  const VesselRaos c = readVessel(path);
  EXPECT_EQ(c.name, "semisub in other conventions");
  ASSERT_EQ(c.frequencies.size(), v.frequencies.size());
  ASSERT_EQ(c.headings.size(), v.headings.size());
  for (std::size_t h = 0; h < v.headings.size(); ++h)
    EXPECT_NEAR(c.headings[h], v.headings[h], 1e-12);
  double worst = 0;
  for (std::size_t f = 0; f < v.frequencies.size(); ++f)
    for (std::size_t h = 0; h < v.headings.size(); ++h)
      for (int j = 0; j < 6; ++j)
        worst = std::max(worst, std::abs(c.at(f, h)[j] - v.at(f, h)[j]));
  EXPECT_LT(worst, 1e-13);
}

TEST(VesselRaos, ASeaThroughTheTable) {
  // Each component's response is the table's at its own frequency and
  // heading; the share of the energy above the table is 1 - F(w_max)
  // within one component's share.
  ShipMotionOptions o;
  o.vessel = std::make_shared<VesselRaos>(semisub());
  o.significant_height = 3;
  o.peak_period = 9;
  o.crests = Crests::short_crested;
  o.heading = 150 * kDeg;
  const ShipMotion m(o);
  VesselRange range;
  for (const WaveComponent& c : m.components()) {
    const VesselResponse h = vesselResponse(*o.vessel, c.frequency, c.heading, range);
    EXPECT_EQ(c.encounter_frequency, c.frequency);
    for (int j = 0; j < 6; ++j)
      EXPECT_LT(std::abs(c.response[j] - h[j] * c.elevation), 1e-15);
  }
  const double beyond = 1 - bretschneiderEnergyFraction(o.vessel->frequencies.back(), 9);
  EXPECT_NEAR(m.energyBeyondRaos(), beyond, 1.0 / o.components);
  EXPECT_GT(m.energyBeyondRaos(), 0.05);
  // Zero speed only; a table that refuses short waves refuses this sea.
  o.ship.speed = 2;
  EXPECT_THROW(ShipMotion{o}, InvalidShipOption);
  o.ship.speed = 0;
  auto strict = std::make_shared<VesselRaos>(semisub());
  strict->short_waves = ShortWaves::refuse;
  o.vessel = strict;
  try {
    const ShipMotion refused(o);
    ADD_FAILURE() << "accepted " << refused.components().size() << " components";
  } catch (const InvalidShipOption& e) {
    EXPECT_EQ(e.option, "vessel");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("4.5 s"));
  }
}

// Each bad table refused at its file, line and field.
TEST(VesselRaos, BadTablesAreRefusedWithFileLineAndField) {
  const std::string wamit = file_text(kSemisub4);
  std::vector<std::string> lines;
  {
    std::istringstream in(wamit);
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
  }
  const auto join = [](const std::vector<std::string>& ls) {
    std::string t;
    for (const std::string& l : ls)
      t += l + "\n";
    return t;
  };
  const auto parse4 = [](const std::string& text) {
    RaoTableDescription d;
    d.port_starboard_symmetric = true;
    return parseWamit4(text, "x.4", 1.0, d);
  };
  {  // a missing mode (line 3, heave of the first block)
    std::vector<std::string> l = lines;
    l.erase(l.begin() + 2);
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::StartsWith("x.4:3: mode: mode 4 where mode 3 (heave)"));
  }
  {  // headings out of order: the blocks of 10 and 20 deg swapped
    std::vector<std::string> l = lines;
    std::swap_ranges(l.begin() + 6, l.begin() + 12, l.begin() + 12);
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::StartsWith("x.4:13: heading: 10 deg after 20 deg"));
  }
  {  // a heading repeated
    std::vector<std::string> l = lines;
    for (int k = 0; k < 6; ++k)
      l[12 + k] = l[6 + k];
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::StartsWith("x.4:13: heading: 10 deg after 10 deg"));
  }
  {  // a period out of order: the 4.8 s block moved after 5 s
    std::vector<std::string> l(lines.begin(), lines.begin() + 114 * 3);
    std::swap_ranges(l.begin() + 114, l.begin() + 228, l.begin() + 228);
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::StartsWith("x.4:229: period: period 4.8 s after"));
  }
  {  // NaN
    std::vector<std::string> l = lines;
    l[4] = "  0.450000E+01  0.000000E+00     5  nan  8.057040E+01  7.304060E-06  4.397920E-05";
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::StartsWith("x.4:5: |X|: \"nan\" is not a finite"));
  }
  {  // a phase outside +-360 deg
    std::vector<std::string> l = lines;
    l[0] = "  0.450000E+01  0.000000E+00     1  5.239398E-02 -4.518640E+02 -1.704207E-03 -5.236626E-02";
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::StartsWith("x.4:1: phase: -451.864 deg is outside"));
  }
  {  // Re and Im not what |X| and the phase say
    std::vector<std::string> l = lines;
    l[0] = "  0.450000E+01  0.000000E+00     1  5.239398E-02  9.186398E+01 -1.704207E-03 -5.236626E-02";
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::StartsWith("x.4:1: Re, Im: "));
  }
  {  // cut short
    std::vector<std::string> l(lines.begin(), lines.end() - 2);
    EXPECT_THAT(refusal([&] { parse4(join(l)); }), ::testing::HasSubstr("mode 5 (pitch) of the last block is missing"));
  }
  {  // the conjugate of WAMIT's convention: detectable at the long-wave end
    std::string conj;
    for (const std::string& row : lines) {
      std::istringstream in(row);
      double p, b, mode, a, ph, re, im;
      in >> p >> b >> mode >> a >> ph >> re >> im;
      char buf[200];
      std::snprintf(buf, sizeof buf, "%g %g %g %.9g %.9g %.9g %.9g\n", p, b, mode, a, -ph, re, -im);
      conj += buf;
    }
    EXPECT_THAT(refusal([&] { parse4(conj); }),
                ::testing::AllOf(::testing::StartsWith("x.4:3301: surge phase: -90.0 deg"),
                                 ::testing::HasSubstr("looks like the lag convention")));
  }
  // Rotations in deg/m declared as rad/m, or a WAMIT length scale missed.
  EXPECT_THAT(refusal([&] {
                RaoTableDescription d;
                d.port_starboard_symmetric = true;
                parseWamit4(wamit, "x.4", 0.01, d);
              }),
              ::testing::AllOf(::testing::StartsWith("x.4:3301: pitch amplitude: "),
                               ::testing::HasSubstr("times the wave slope")));

  // The CSV's header keys.
  const std::string csv = semisub_as_lag_csv(semisub(), {2, 1, 3});
  const auto without = [&](const std::string& key) {
    const std::size_t at = csv.find("# " + key);
    return csv.substr(0, at) + csv.substr(csv.find('\n', at) + 1);
  };
  EXPECT_THAT(refusal([&] { parseRaoCsv(without("rotation_unit"), "t.csv"); }),
              ::testing::StartsWith("t.csv:8: rotation_unit: not stated"));
  EXPECT_THAT(refusal([&] { parseRaoCsv(without("reference_point"), "t.csv"); }),
              ::testing::StartsWith("t.csv:8: reference_point: not stated"));
  EXPECT_THAT(refusal([&] { parseRaoCsv(without("phase_convention"), "t.csv"); }),
              ::testing::StartsWith("t.csv:8: phase_convention: not stated"));
  std::string typo = csv;
  typo.replace(typo.find("# symmetry"), 10, "# symetry");
  EXPECT_THAT(refusal([&] { parseRaoCsv(typo, "t.csv"); }), ::testing::StartsWith("t.csv:7: symetry: not a key"));
  std::string no_mode = csv;
  no_mode.replace(no_mode.find("yaw_amp"), 7, "yaw_amx");
  EXPECT_THAT(refusal([&] { parseRaoCsv(no_mode, "t.csv"); }),
              ::testing::StartsWith("t.csv:9: header: column yaw_amp is missing"));
  // A .4 alone does not say enough; a vessel file's keys are checked.
  EXPECT_THAT(refusal([&] { readVessel(kSemisub4); }), ::testing::HasSubstr("does not say its length scale"));
  std::string toml = file_text(kSemisub);
  toml.replace(toml.find("reference_point = [0, 0, 0]"), 27, "");
  const std::string dir = std::filesystem::path(kSemisub).parent_path().string();
  const std::string bad = temp_file("no_point.toml", toml);
  EXPECT_THAT(refusal([&] { readVessel(bad); }), ::testing::HasSubstr("raos.reference_point"));
  (void)dir;
}

}  // namespace
}  // namespace gsp::test
