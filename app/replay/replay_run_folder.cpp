#include "replay_run_folder.h"

#include "named_model.h"
#include "scenario_file.h"
#include "simulate_motion.h"
#include "simulate_options.h"

#include "gsp/dual_stage.h"
#include "gsp/robot_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace gsp::replay {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr std::uintmax_t kMaxJsonBytes = 16u << 20;

std::string read_small_file(const fs::path& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw ReplayInputError(path.string() + ": cannot read it: " + ec.message());
  if (size > kMaxJsonBytes) throw ReplayInputError(path.string() + ": larger than 16 MiB: not gsp's provenance");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw ReplayInputError(path.string() + ": cannot read it");
  return text.str();
}

// A key of provenance.json by its dotted path, of the type asked.
class Provenance {
 public:
  explicit Provenance(const fs::path& path) : path_(path.string()) {
    try {
      json_ = Json::parse(read_small_file(path));
    } catch (const Json::parse_error& e) {
      throw ReplayInputError(path_ + ": not JSON (" + e.what() + ")");
    }
  }
  const Json* find(const std::string& key) const {
    const Json* j = &json_;
    std::string_view rest = key;
    while (!rest.empty()) {
      const size_t dot = rest.find('.');
      const std::string part(rest.substr(0, dot));
      if (!j->is_object() || !j->contains(part)) return nullptr;
      j = &(*j)[part];
      rest = dot == std::string_view::npos ? std::string_view{} : rest.substr(dot + 1);
    }
    return j;
  }
  const Json& at(const std::string& key) const {
    const Json* j = find(key);
    if (!j) throw ReplayInputError(path_ + ": no key " + key + " (not a provenance.json of gsp simulate)");
    return *j;
  }
  std::string text(const std::string& key) const {
    const Json& j = at(key);
    if (!j.is_string()) throw ReplayInputError(path_ + ": " + key + " is not a string");
    return j.get<std::string>();
  }
  double number(const std::string& key) const {
    const Json& j = at(key);
    if (!j.is_number()) throw ReplayInputError(path_ + ": " + key + " is not a number");
    return j.get<double>();
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  Json json_;
};

// The robot as the scenario names it now against the one the run had.
void check_unchanged(const Provenance& p, const std::string& key, const RobotDescription& now) {
  const std::string content = p.text("robots." + key + ".content");
  if (content != now.text_sha256)
    throw ReplayInputError(fmt::format(
        "{}: changed since the run: its content hash is not {}'s robots.{}.content ({} now, {} then), so the page "
        "would draw other robots than the run's; rerun gsp simulate with it",
        now.source, p.path(), key, now.text_sha256.substr(0, 12), content.substr(0, 12)));
}

ReplaySea sea_of(const Provenance& p, const studies::SimulateOptions& o) {
  ReplaySea sea;
  if (p.text("motion.kind") == "recorded") {
    sea.generated = false;
    sea.record = fs::path(o.motion_file).filename().string();
    return sea;
  }
  sea.sea_state = static_cast<int>(p.number("motion.sea_state"));
  sea.hs = p.number("motion.significant_height_m");
  sea.tp = p.number("motion.peak_period_s");
  sea.heading_deg = p.number("motion.heading_deg");
  return sea;
}

std::optional<ReplayShip> ship_of(const Provenance& p) {
  if (!p.find("motion.ship")) return std::nullopt;
  return ReplayShip{p.number("motion.ship.length_m"), p.number("motion.ship.beam_m"), p.number("motion.ship.depth_m"),
                    p.number("motion.ship.draft_m")};
}

// "workable", or "not workable: <cause> at t = <time> s", from metrics.json when it is there.
std::string outcome_of(const fs::path& metrics) {
  std::error_code ec;
  if (!fs::is_regular_file(metrics, ec)) return "";
  Json j;
  try {
    j = Json::parse(read_small_file(metrics));
  } catch (const Json::parse_error& e) {
    throw ReplayInputError(metrics.string() + ": not JSON (" + e.what() + ")");
  }
  if (!j.contains("status") || !j["status"].is_string()) return "";
  if (j["status"] == "workable" || !j.contains("limit")) return j["status"].get<std::string>();
  const Json& limit = j["limit"];
  if (!limit.contains("cause") || !limit["cause"].is_string() || !limit.contains("time_s") ||
      !limit["time_s"].is_number())
    return j["status"].get<std::string>();
  return fmt::format("not workable: {} at t = {:.3f} s", limit["cause"].get<std::string>(),
                     limit["time_s"].get<double>());
}

// time_series.csv, read by its columns' names; every stride-th row kept, and the last.
class TimeSeries {
 public:
  TimeSeries(const fs::path& path, std::vector<std::string>& warnings) : path_(path.string()), warnings_(warnings) {}

  void read(ReplayScene& scene) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw ReplayInputError(path_ + ": cannot be opened");
    std::string line;
    if (!std::getline(in, line) || in.eof())
      throw ReplayInputError(path_ + ": line 1: no header line (the file is empty or cut short)");
    columns(line);
    long row = 0, line_number = 1;
    std::string last;
    bool last_kept = false;
    while (std::getline(in, line)) {
      ++line_number;
      if (in.eof()) {  // no newline: the run was cut off while writing this row
        warnings_.push_back(
            fmt::format("{}: line {}: cut short (no end of line): the rows before it are drawn", path_, line_number));
        break;
      }
      if (count_fields(line) != width_)
        throw ReplayInputError(fmt::format("{}: line {}: {} fields where the header has {}: the file is malformed",
                                           path_, line_number, count_fields(line), width_));
      last_kept = row % scene.stride == 0;
      if (last_kept) scene.samples.push_back(parse(line, line_number));
      last = line;
      last_line_ = line_number;
      ++row;
    }
    if (row == 0) throw ReplayInputError(path_ + ": no rows: the run wrote none");
    if (!last_kept) scene.samples.push_back(parse(last, last_line_));
    for (size_t k = 1; k < scene.samples.size(); ++k)
      if (!(scene.samples[k].t > scene.samples[k - 1].t))
        throw ReplayInputError(fmt::format("{}: t_s is not increasing (at t = {} s): not one run's time series", path_,
                                           scene.samples[k].t));
  }

 private:
  static size_t count_fields(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  }

  void columns(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::unordered_map<std::string, size_t> index;
    size_t start = 0;
    for (size_t i = 0;; ++i) {
      const size_t comma = line.find(',', start);
      index.emplace(line.substr(start, comma - start), i);
      width_ = i + 1;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const auto need = [&](const std::string& name) {
      const auto it = index.find(name);
      if (it == index.end())
        throw ReplayInputError(
            fmt::format("{}: line 1: no column {} (not the time series of gsp simulate)", path_, name));
      wanted_.push_back(it->second);
      names_.push_back(name);
    };
    static const char* const pose[6] = {"x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"};
    need("t_s");
    for (const char* prefix : {"p1_", "p1_ref_", "p2_world_"})
      for (const char* coordinate : pose)
        need(std::string(prefix) + coordinate);
    for (int stage = 1; stage <= 2; ++stage)
      for (int leg = 1; leg <= 6; ++leg)
        need(fmt::format("leg_force_{}_{}_N", stage, leg));
    need("error2_position_m");
    need("error2_angle_rad");
  }

  ReplaySample parse(std::string_view line, long line_number) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    fields_.clear();
    size_t start = 0;
    for (;;) {
      const size_t comma = line.find(',', start);
      fields_.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    double v[kNeeded];
    for (size_t k = 0; k < kNeeded; ++k) {
      const std::string_view f = fields_[wanted_[k]];
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), v[k]);
      if (error != std::errc() || end != f.data() + f.size())
        throw ReplayInputError(fmt::format("{}: line {}, column {} ({}): \"{}\" is not a number", path_, line_number,
                                           wanted_[k] + 1, names_[k], std::string(f.substr(0, 40))));
    }
    ReplaySample s;
    s.t = v[0];
    for (int i = 0; i < 6; ++i) {
      s.p1[i] = v[1 + i];
      s.p1_ref[i] = v[7 + i];
      s.p2_world[i] = v[13 + i];
    }
    for (int i = 0; i < 12; ++i)
      s.U[i] = v[19 + i];
    s.error2_position = v[31];
    s.error2_angle = v[32];
    return s;
  }

  static constexpr size_t kNeeded = 33;
  std::string path_;
  std::vector<std::string>& warnings_;
  size_t width_ = 0;
  long last_line_ = 0;
  std::vector<size_t> wanted_;
  std::vector<std::string> names_;
  std::vector<std::string_view> fields_;
};

}  // namespace

ReplayScene readRunFolder(const std::string& directory, std::vector<std::string>& warnings) {
  std::error_code ec;
  fs::path dir = fs::path(directory).lexically_normal();
  if (!dir.has_filename() && dir.has_parent_path()) dir = dir.parent_path();  // "run/": "run"
  if (!fs::is_directory(dir, ec)) throw ReplayInputError(directory + ": not a directory");
  for (const char* name : {"time_series.csv", "provenance.json"})
    if (!fs::is_regular_file(dir / name, ec))
      throw ReplayInputError(
          fmt::format("{}: not a run folder of gsp simulate: it has no {} (a run folder is OUT/<run>, e.g. "
                      "results/computed-torque)",
                      directory, name));
  // The folder above the run's, also for "." or "run/": OUT/scenario.toml.
  fs::path run = fs::absolute(dir, ec).lexically_normal();
  if (!run.has_filename()) run = run.parent_path();
  const fs::path scenario = run.parent_path() / "scenario.toml";
  if (!fs::is_regular_file(scenario, ec))
    throw ReplayInputError(
        fmt::format("{}: no scenario.toml beside the run folder {} (gsp simulate writes OUT/scenario.toml "
                    "and OUT/<run>/): its robots and goal are not known",
                    scenario.string(), directory));

  const Provenance provenance(dir / "provenance.json");
  studies::SimulateOptions o;
  try {
    o = studies::mergedOptions(scenario.string(), studies::SimulateOptions{}, {});
  } catch (const std::exception& e) {
    throw ReplayInputError(e.what());
  }
  const std::string mounting = provenance.text("robots.mounting");
  const bool deck = o.mounting == Mounting::deck;
  if (mounting != (deck ? "deck" : "lab"))
    throw ReplayInputError(
        fmt::format("{}: robots.mounting is {}, {} says {}: the run folder and the scenario beside "
                    "it are not one run",
                    provenance.path(), mounting, scenario.string(), deck ? "deck" : "lab"));
  DualStageModel model;
  try {
    std::vector<std::string> robot_warnings;  // said when the run was made
    model =
        studies::namedModel(o.mounting, o.lower, o.upper, o.lever_arm, o.strict_inertia, robot_warnings, o.actuators);
  } catch (const RobotFileError& e) {
    throw ReplayInputError(std::string(e.what()) + " (the robot of " + scenario.string() + ")");
  }
  if (!deck) check_unchanged(provenance, "lower", model.lower.robot);
  check_unchanged(provenance, "upper", model.upper.robot);

  ReplayScene scene = sceneOfRun(o, model, provenance.number("reference.translation_scale"),
                                 provenance.number("reference.rotation_scale"), sea_of(provenance, o),
                                 ship_of(provenance), provenance.text("run.label"), outcome_of(dir / "metrics.json"));
  if (deck && provenance.text("motion.kind") != "recorded") {
    std::string description;
    addSea(scene, *studies::makeMotion(o, description));  // the run's own sea, drawn again from its scenario
  }
  TimeSeries(dir / "time_series.csv", warnings).read(scene);
  return scene;
}

}  // namespace gsp::replay
