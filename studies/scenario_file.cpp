#include "scenario_file.h"

#include "option_file.h"
#include "option_merge.h"

#include "gsp/input_file.h"
#include "gsp/printable_text.h"

#include <filesystem>
#include <optional>
#include <sstream>

namespace gsp::studies {

namespace {

// A recorded motion replaces the generated sea: a file giving both is
// refused at its motion.file.
void refuse_sea_with_a_record(const OptionSources& where) {
  const auto file = where.find("motion.file");
  if (file == where.end()) return;
  for (const auto& [key, place] : where)
    if (key.rfind("sea.", 0) == 0)
      throw ScenarioFileError(file->second +
                              ": motion.file: a recorded motion replaces the generated sea: give [sea] or "
                              "motion.file, not both");
}

}  // namespace

Scenario parseScenarioText(std::string_view text, const std::string& source_name, const SimulateOptions& base,
                           const std::string& base_directory) {
  Scenario s;
  s.options = base;
  readTomlText<ScenarioFileError>(
      text, source_name,
      [&](TomlTableReader& top) { readOptionFile(simulateOptionTable(), top, {base_directory}, s.options); }, &s.where);
  refuse_sea_with_a_record(s.where);
  applyMountingDefaults(s.options, s.where);
  if (const std::optional<OptionProblem> p = findOptionProblem(s.options))
    blameProblem<ScenarioFileError>(*p, {}, s.where, source_name);
  return s;
}

Scenario readScenarioFile(const std::string& path) {
  std::string problem;
  const std::optional<std::string> text = readInputFile(path, kMaxTextFileBytes, problem);
  if (!text) throw ScenarioFileError(printable(path) + ": cannot read the scenario file: " + problem);
  return parseScenarioText(*text, printable(path), {}, std::filesystem::path(path).parent_path().string());
}

SimulateOptions mergedOptions(const std::string& scenario_path, const SimulateOptions& given,
                              const std::vector<GivenOption>& given_rows) {
  SimulateOptions o;
  OptionSources file;
  if (!scenario_path.empty()) {
    Scenario s = readScenarioFile(scenario_path);
    o = std::move(s.options);
    file = std::move(s.where);
  }
  OptionSources sources, set = file;  // who gave each key, and every key set
  applyGiven(given, given_rows, o, sources, set);
  applyMountingDefaults(o, set);
  if (const std::optional<OptionProblem> p = findOptionProblem(o))
    blameProblem<ScenarioFileError>(*p, sources, file, "");
  return o;
}

std::string scenarioText(const SimulateOptions& o, const std::string& header) {
  std::ostringstream os;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);)
    os << "# " << line << "\n";
  if (!header.empty()) os << "\n";
  os << toml::toml_formatter(optionFileTable(simulateOptionTable(), o), toml::format_flags::none) << "\n";
  return os.str();
}

std::string scenarioJson(const SimulateOptions& o) {
  std::ostringstream os;
  os << toml::json_formatter(optionFileTable(simulateOptionTable(), o));
  return os.str();
}

}  // namespace gsp::studies
