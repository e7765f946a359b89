#include "scenario_writer.h"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace gsp::app {

namespace {

// A shipped robot's name stays a name; a file becomes an absolute path, so
// the scenario reads the same from wherever it is written.
std::string robot_entry(const std::string& name_or_path) {
  return namesARobotFile(name_or_path) ? std::filesystem::absolute(name_or_path).lexically_normal().string()
                                       : name_or_path;
}

toml::array numbers(const std::vector<double>& v) {
  toml::array a;
  for (double x : v)
    a.push_back(x);
  return a;
}

void put_scale(toml::table& motion, double translations, double rotations) {
  const auto one = [](toml::array& a, double v) {
    if (std::isnan(v))
      a.push_back("auto");
    else
      a.push_back(v);
  };
  if (std::isnan(translations) && std::isnan(rotations)) {
    motion.insert("scale", "auto");
  } else if (translations == rotations) {
    motion.insert("scale", translations);
  } else {
    toml::array a;
    one(a, translations);
    one(a, rotations);
    motion.insert("scale", a);
  }
}

toml::table scenario_table(const SimulateOptions& o) {
  toml::table top;
  top.insert("robots", toml::table{{"lower", robot_entry(o.lower)},
                                   {"upper", robot_entry(o.upper)},
                                   {"mounting", o.mounting},
                                   {"lever_arm", numbers(o.lever_arm)}});
  toml::table motion;
  if (o.motion_file.empty()) {
    toml::table sea{
        {"sea_state", o.sea_state}, {"heading", o.heading_deg},   {"crests", o.short_crested ? "short" : "long"},
        {"spreading", o.spreading}, {"components", o.components}, {"seed", static_cast<std::int64_t>(o.seed)}};
    if (!std::isnan(o.hs)) sea.insert("significant_height", o.hs);
    if (!std::isnan(o.tp)) sea.insert("peak_period", o.tp);
    top.insert("sea", sea);
  } else {
    motion.insert("file", std::filesystem::absolute(o.motion_file).lexically_normal().string());
  }
  put_scale(motion, o.translation_scale, o.rotation_scale);
  motion.insert("margin", o.margin);
  top.insert("motion", motion);
  top.insert("goal", toml::table{{"plate2", numbers(o.goal)}});
  toml::array runs;
  for (const std::string& r : o.runs)
    runs.push_back(r);
  top.insert("control",
             toml::table{{"runs", runs},
                         {"rate", o.control_rate},
                         {"paper", toml::table{{"kp1", o.kp1}, {"kd1", o.kd1}, {"kp2", o.kp2}, {"kd2", o.kd2}}},
                         {"computed_torque", toml::table{{"kp", o.ct_kp}, {"kd", o.ct_kd}}}});
  top.insert("measurement", toml::table{{"state", o.state},
                                        {"encoder_resolution", numbers(o.encoder_resolution)},
                                        {"encoder_noise", numbers(o.encoder_noise)},
                                        {"latency", o.latency},
                                        {"estimator_corner", o.estimator_corner},
                                        {"mru_angle_noise", o.mru_angle_noise_deg},
                                        {"mru_angle_noise_time", o.mru_angle_noise_time},
                                        {"mru_rate_noise", o.mru_rate_noise_deg},
                                        {"mru_rate_bias", o.mru_rate_bias_deg},
                                        {"mru_acceleration_noise", o.mru_acceleration_noise},
                                        {"mru_heave_period", o.mru_heave_period},
                                        {"mru_latency", o.mru_latency},
                                        {"deck_estimator_corner", o.deck_estimator_corner},
                                        {"noise_position", o.noise_position},
                                        {"noise_angle", o.noise_angle_deg},
                                        {"noise_velocity", o.noise_velocity},
                                        {"noise_rate", o.noise_rate_deg},
                                        {"delay", o.delay}});
  top.insert("limits", toml::table{{"force_limits", o.force_limits}, {"max_condition", o.max_condition}});
  top.insert("time", toml::table{{"duration", o.duration}, {"dt", o.dt}, {"output_period", o.output_period}});
  return top;
}

}  // namespace

std::string scenarioText(const SimulateOptions& o, const std::string& header) {
  std::ostringstream os;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);)
    os << "# " << line << "\n";
  if (!header.empty()) os << "\n";
  os << toml::toml_formatter(scenario_table(o), toml::format_flags::none) << "\n";
  return os.str();
}

std::string scenarioJson(const SimulateOptions& o) {
  std::ostringstream os;
  os << toml::json_formatter(scenario_table(o));
  return os.str();
}

}  // namespace gsp::app
