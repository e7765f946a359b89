// Scenario files (gsp::studies::parseScenarioText): any text is a scenario or a
// ScenarioFileError. What it accepts must pass the checks it promises.
#include "scenario_file.h"
#include "toml_known_issues.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (hitsKnownTomlIssue(text)) return 0;
  try {
    const gsp::studies::Scenario s = gsp::studies::parseScenarioText(text, "fuzz.toml");
    if (gsp::studies::findOptionProblem(s.options)) std::abort();  // accepted options must be valid
  } catch (const gsp::studies::ScenarioFileError&) {
  }
  return 0;
}
