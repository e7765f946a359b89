#include "run_files.h"

#include "printable_text.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <iterator>
#include <system_error>

namespace gsp::app {

namespace {

constexpr const char* kPose[6] = {"x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"};

void add_block(std::string& h, const std::string& prefix, int n, const char* const* names = nullptr,
               const char* unit = "") {
  for (int i = 0; i < n; ++i)
    h += "," + prefix + (names ? std::string(names[i]) : std::to_string(i % 6 + 1) + unit);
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

// On the deck there is no stage 1: its metrics are left out.
nlohmann::ordered_json metrics_json(const SimulationResult& r, bool on_deck) {
  nlohmann::ordered_json j;
  // A run that reached a limit is a result: "not workable", with the first
  // limit it reached (the means and maxima cover the ticks before it).
  j["status"] = r.status.ok() ? "workable" : "not workable";
  if (!r.status.ok()) {
    const Status& s = r.status;
    nlohmann::ordered_json limit = {{"time_s", r.failure_time}, {"cause", describe(s)}, {"code", toString(s.code)}};
    if (s.stage > 0) limit["stage"] = s.stage;
    if (s.leg >= 0) limit["leg"] = s.leg + 1;
    if (s.value != 0 || s.limit != 0) {
      limit["value"] = s.value;
      limit["limit"] = s.limit;
    }
    j["limit"] = limit;
  }
  const char* const names[2] = {"stage1", "stage2"};
  for (int s = on_deck ? 1 : 0; s < 2; ++s) {
    const StageMetrics& m = r.stage[s];
    j[names[s]] = {{"mean_position_error_m", m.mean_position_error},
                   {"mean_orientation_error_rad", m.mean_angle_error},
                   {"max_position_error_m", m.max_position_error},
                   {"max_orientation_error_rad", m.max_angle_error},
                   {"max_leg_force_N", m.max_leg_force},
                   {"leg_force_noise_N", m.leg_force_noise}};
  }
  j["compensation_rate_position"] = r.compensation_position;
  j["compensation_rate_orientation"] = r.compensation_angle;
  j["saturated_commands"] = r.saturated_commands;
  j["controller_faults"] = r.controller_faults;
  return j;
}

std::string make_directory(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw OutputFileError("cannot create the directory " + directory + ": " + error.message());
  return directory;
}

}  // namespace

RunFiles::RunFiles(const std::string& directory)
    : directory_(make_directory(directory)),
      csv_path_((std::filesystem::path(directory) / "time_series.csv").string()),
      csv_(csv_path_) {
  csv_.write(time_series_header() + "\n");
}

void RunFiles::add(const SimulationSample& s) {
  row_.clear();
  auto out = std::back_inserter(row_);
  fmt::format_to(out, "{:.6f}", s.t);
  for (const Vector6d* v : {&s.p1, &s.p1_ref, &s.p2_world})
    for (int k = 0; k < 6; ++k)
      fmt::format_to(out, ",{:.10g}", (*v)[k]);
  fmt::format_to(out, ",{:.6g},{:.6g},{:.6g},{:.6g}", s.error1_position, s.error1_angle, s.error2_position,
                 s.error2_angle);
  for (const Vector12d* v : {&s.legs, &s.leg_rates, &s.leg_accelerations, &s.U})
    for (int k = 0; k < 12; ++k)
      fmt::format_to(out, ",{:.9g}", (*v)[k]);
  row_ += '\n';
  csv_.write(row_);
  ++rows_;
}

std::vector<std::string> RunFiles::finish(const SimulationResult& r, const RunPlotContext& figures, bool plots) {
  namespace fs = std::filesystem;
  csv_.commit();
  std::vector<std::string> files{csv_path_};
  const std::string metrics = (fs::path(directory_) / "metrics.json").string();
  writeFileAtomically(metrics, metrics_json(r, figures.on_deck).dump(2) + "\n");
  files.push_back(metrics);
  if (plots && rows_ > 0) {
    std::string problem;
    const auto pngs = plotRun(directory_, figures, problem);
    if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
    files.insert(files.end(), pngs.begin(), pngs.end());
  }
  return files;
}

}  // namespace gsp::app
