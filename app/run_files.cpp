#include "run_files.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace gsp::app {

namespace {

constexpr const char* kPose[6] = {"x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"};

// 1-based CSV columns, matching time_series_header().
constexpr int kColP1 = 2, kColRef = 8, kColP2 = 14, kColErr = 20, kColLegs = 24, kColRates = 36, kColAcc = 48,
              kColU = 60;

void add_block(std::string& h, const std::string& prefix, int n, const char* const* names = nullptr,
               const char* unit = "") {
  for (int i = 0; i < n; ++i)
    h += "," + prefix + (names ? std::string(names[i]) : std::to_string(i % 6 + 1) + unit);
}

// A gnuplot double-quoted string.
std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s)
    q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

// Six legs of one stage as gnuplot curves from `first` (1-based).
std::string leg_curves(const std::string& csv, int first, const char* scale = "") {
  std::string s;
  for (int i = 0; i < 6; ++i)
    s += fmt::format("{}{} using 1:(${}{}) with lines title 'leg {}'", i ? ", " : "", i ? "''" : quote(csv), first + i,
                     scale, i + 1);
  return s;
}

std::string pose_curves(const std::string& csv, int first, bool angles, int reference = 0) {
  const char* const names[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
  std::string s;
  for (int i = 0; i < 3; ++i) {
    const int c = first + (angles ? 3 : 0) + i;
    const char* scale = angles ? "*180/pi" : "";
    s += fmt::format("{}{} using 1:(${}{}) with lines lw 1.5 title '{}'", i ? ", " : "", i ? "''" : quote(csv), c,
                     scale, names[(angles ? 3 : 0) + i]);
    if (reference)
      s += fmt::format(", '' using 1:(${}{}) with lines dt 2 title '{} ref'", reference + (angles ? 3 : 0) + i, scale,
                       names[(angles ? 3 : 0) + i]);
  }
  return s;
}

// Column names of the time series, in order (units in the names).
std::string time_series_header() {
  std::string h = "t_s";
  add_block(h, "p1_", 6, kPose);
  add_block(h, "p1_ref_", 6, kPose);
  add_block(h, "p2_world_", 6, kPose);
  h += ",error1_position_m,error1_angle_rad,error2_position_m,error2_angle_rad";
  for (const char* what : {"leg_length_", "leg_rate_", "leg_accel_", "leg_force_"}) {
    const char* unit = what[4] == 'l' ? "_m" : what[4] == 'r' ? "_m_s" : what[4] == 'a' ? "_m_s2" : "_N";
    for (int stage = 1; stage <= 2; ++stage)
      for (int i = 1; i <= 6; ++i)
        h += fmt::format(",{}{}_{}{}", what, stage, i, unit);
  }
  return h;
}

void write_time_series(const std::string& path, const SimulationResult& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << time_series_header() << "\n";
  for (const SimulationSample& s : r.samples) {
    std::string row = fmt::format("{:.6f}", s.t);
    for (const Vector6d* v : {&s.p1, &s.p1_ref, &s.p2_world})
      for (int k = 0; k < 6; ++k)
        row += fmt::format(",{:.10g}", (*v)[k]);
    row += fmt::format(",{:.6g},{:.6g},{:.6g},{:.6g}", s.error1_position, s.error1_angle, s.error2_position,
                       s.error2_angle);
    for (const Vector12d* v : {&s.legs, &s.leg_rates, &s.leg_accelerations, &s.U})
      for (int k = 0; k < 12; ++k)
        row += fmt::format(",{:.9g}", (*v)[k]);
    out << row << "\n";
  }
  if (!out) throw std::runtime_error("failed writing " + path);
}

nlohmann::ordered_json metrics_json(const SimulationResult& r) {
  nlohmann::ordered_json j;
  const char* const names[2] = {"stage1", "stage2"};
  for (int s = 0; s < 2; ++s) {
    const StageMetrics& m = r.stage[s];
    j[names[s]] = {{"mean_position_error_m", m.mean_position_error},
                   {"mean_orientation_error_rad", m.mean_angle_error},
                   {"max_position_error_m", m.max_position_error},
                   {"max_orientation_error_rad", m.max_angle_error},
                   {"max_leg_force_N", m.max_leg_force}};
  }
  j["compensation_rate_position"] = r.compensation_position;
  j["compensation_rate_orientation"] = r.compensation_angle;
  j["saturated_commands"] = r.saturated_commands;
  j["controller_faults"] = r.controller_faults;
  return j;
}

// Draws the paper's figures for one run from its CSV: plate motion, errors,
// and leg lengths, velocities, accelerations and forces, for each stage.
// Returns the PNG files written, empty (with a message in `problem`) when
// gnuplot is missing or fails.
std::vector<std::string> plot_run(const std::string& csv, const std::string& directory, const std::string& title,
                                  const std::string& lower_name, const std::string& upper_name, std::string& problem) {
  namespace fs = std::filesystem;
  const std::string script_path = (fs::path(directory) / "plots.gp").string();
  std::vector<std::string> pngs;
  std::string gp =
      "set datafile separator ','\nset terminal pngcairo size 1200,800 font ',10'\nset grid\n"
      "set key outside right\nset xlabel 't (s)'\n";
  const auto figure = [&](const std::string& name, const std::string& body) {
    const std::string png = (fs::path(directory) / (name + ".png")).string();
    gp += fmt::format("set output {}\n{}unset multiplot\n", quote(png), body);
    pngs.push_back(png);
  };
  const struct {
    std::string name;
    int stage, plate_col, ref_col;
  } stages[2] = {{lower_name, 1, kColP1, kColRef}, {upper_name, 2, kColP2, 0}};
  for (const auto& st : stages) {
    const std::string prefix = fmt::format("stage{}_{}", st.stage, st.name);
    const std::string plate = st.stage == 1 ? "plate 1 (world)" : "plate 2 (world)";
    figure(prefix + "_plate",
           fmt::format("set multiplot layout 2,1 title {}\nset ylabel 'position (m)'\nplot {}\n"
                       "set ylabel 'angle (deg)'\nplot {}\n",
                       quote(title + ": " + st.name + " " + plate), pose_curves(csv, st.plate_col, false, st.ref_col),
                       pose_curves(csv, st.plate_col, true, st.ref_col)));
    const int err = kColErr + 2 * (st.stage - 1);
    figure(prefix + "_errors",
           fmt::format("set multiplot layout 2,1 title {}\nset ylabel 'position error (cm)'\n"
                       "plot {} using 1:(${}*100) with lines title '|e_p|'\n"
                       "set ylabel 'orientation error (deg)'\nplot '' using 1:(${}*180/pi) with lines title "
                       "'angle of R_d^T R'\n",
                       quote(title + ": " + st.name + " errors"), quote(csv), err, err + 1));
    const int offset = 6 * (st.stage - 1);
    figure(prefix + "_legs",
           fmt::format("set multiplot layout 2,2 title {}\nset ylabel 'length (m)'\nplot {}\n"
                       "set ylabel 'velocity (m/s)'\nplot {}\nset ylabel 'acceleration (m/s^2)'\nplot {}\n"
                       "set ylabel 'force (N)'\nplot {}\n",
                       quote(title + ": " + st.name + " legs"), leg_curves(csv, kColLegs + offset),
                       leg_curves(csv, kColRates + offset), leg_curves(csv, kColAcc + offset),
                       leg_curves(csv, kColU + offset)));
  }
  {
    std::ofstream out(script_path);
    out << gp;
  }
  const std::string log = (fs::path(directory) / "plots.log").string();
  const int rc = std::system(fmt::format("gnuplot {} > {} 2>&1", quote(script_path), quote(log)).c_str());
  if (rc != 0) {
    problem = "gnuplot failed or is not installed (apt-get install gnuplot-nox); the CSV holds the data";
    return {};
  }
  return pngs;
}

}  // namespace

std::vector<std::string> writeRunFiles(const std::string& directory, const SimulationResult& r,
                                       const std::string& title, const std::string& lower_name,
                                       const std::string& upper_name, bool plots) {
  namespace fs = std::filesystem;
  const fs::path dir(directory);
  fs::create_directories(dir);
  const std::string csv = (dir / "time_series.csv").string(), metrics = (dir / "metrics.json").string();
  write_time_series(csv, r);
  std::ofstream(metrics) << metrics_json(r).dump(2) << "\n";
  std::vector<std::string> files{csv, metrics};
  if (plots && !r.samples.empty()) {
    std::string problem;
    const auto pngs = plot_run(csv, directory, title, lower_name, upper_name, problem);
    if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
    files.insert(files.end(), pngs.begin(), pngs.end());
  }
  return files;
}

}  // namespace gsp::app
