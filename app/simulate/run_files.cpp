#include "run_files.h"

#include "gsp/printable_text.h"
#include "run_metrics.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <iterator>
#include <system_error>

namespace gsp::app {

using namespace gsp::studies;  // the studies this file renders

namespace {

constexpr const char* kPose[6] = {"x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"};

void add_block(std::string& h, const std::string& prefix, int n, const char* const* names = nullptr,
               const char* unit = "") {
  for (int i = 0; i < n; ++i)
    h += "," + prefix + (names ? std::string(names[i]) : std::to_string(i % 6 + 1) + unit);
}

// Column names of the time series, in order (units in the names).
std::string time_series_header(bool drives) {
  std::string h = "t_s";
  add_block(h, "p1_", 6, kPose);
  add_block(h, "p1_ref_", 6, kPose);
  add_block(h, "p2_world_", 6, kPose);
  h += ",error1_position_m,error1_angle_rad,error2_position_m,error2_angle_rad";
  const auto legs = [&](const char* what, const char* unit) {
    for (int stage = 1; stage <= 2; ++stage)
      for (int i = 1; i <= 6; ++i)
        h += fmt::format(",{}{}_{}{}", what, stage, i, unit);
  };
  legs("leg_length_", "_m");
  legs("leg_rate_", "_m_s");
  legs("leg_accel_", "_m_s2");
  legs("leg_force_", "_N");  // the controller's command
  if (drives) {
    legs("drive_force_", "_N");
    legs("friction_", "_N");
  }
  return h;
}

std::string make_directory(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw OutputFileError("cannot create the directory " + directory + ": " + error.message());
  return directory;
}

}  // namespace

RunFiles::RunFiles(const std::string& directory, bool drives)
    : directory_(make_directory(directory)),
      csv_path_((std::filesystem::path(directory) / "time_series.csv").string()),
      csv_(csv_path_),
      drives_(drives) {
  csv_.write(time_series_header(drives) + "\n");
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
  const auto legs = [&](const Vector12d& v) {
    for (int k = 0; k < 12; ++k)
      fmt::format_to(out, ",{:.9g}", v[k]);
  };
  for (const Vector12d* v : {&s.legs, &s.leg_rates, &s.leg_accelerations, &s.U})
    legs(*v);
  if (drives_) {
    legs(s.drive_force);
    legs(s.friction);
  }
  row_ += '\n';
  csv_.write(row_);
  ++rows_;
}

void RunFiles::finish(const SimulationResult& r, const RunPlotContext& figures, bool plots) {
  namespace fs = std::filesystem;
  csv_.commit();
  written_.push_back(csv_path_);
  const std::string metrics = (fs::path(directory_) / "metrics.json").string();
  writeFileAtomically(metrics, metricsJson(r, figures.on_deck).dump(2) + "\n");
  written_.push_back(metrics);
  if (plots && rows_ > 0) {
    std::string problem;
    plotRun(directory_, figures, written_, problem);
    if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
  }
}

}  // namespace gsp::app
