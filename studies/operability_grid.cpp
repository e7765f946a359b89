#include "operability_grid.h"

#include "option_file.h"

#include "gsp/input_file.h"
#include "gsp/printable_text.h"

#include <filesystem>
#include <optional>

namespace gsp::studies {

OperabilityOptions mergedOperabilityOptions(const std::string& grid_path, const OperabilityOptions& given,
                                            const std::vector<GivenOperabilityOption>& given_rows) {
  OperabilityOptions o;
  OptionSources file;
  if (!grid_path.empty()) {
    std::string problem;
    const std::optional<std::string> text = readInputFile(grid_path, kMaxTextFileBytes, problem);
    if (!text) throw GridFileError(printable(grid_path) + ": cannot read the grid file: " + problem);
    const ParseContext at{std::filesystem::path(grid_path).parent_path().string()};
    readTomlText<GridFileError>(
        *text, printable(grid_path),
        [&](TomlTableReader& top) { readOptionFile(operabilityOptionTable(), top, at, o); }, &file);
  }
  OptionSources sources, set = file;
  applyGiven(given, given_rows, o, sources, set);
  if (const std::optional<OptionProblem> p = findOperabilityProblem(o))
    blameProblem<GridFileError>(*p, sources, file, grid_path);
  return o;
}

}  // namespace gsp::studies
