#include "operability_grid.h"

#include "scenario_file.h"
#include "gsp/toml_table_reader.h"

#include "gsp/input_file.h"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

namespace gsp::studies {

namespace {

std::vector<double> list(TomlTableReader& t, const std::string& key, const std::vector<double>& fallback) {
  const toml::node* n = t.find(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a || a->empty()) t.fail(n, key, "expected a non-empty array of numbers");
  std::vector<double> v;
  for (size_t k = 0; k < a->size(); ++k)
    v.push_back(t.number(*a->get(k), key));
  return v;
}

void read(TomlTableReader& top, const std::string& directory, OperabilityOptions& o) {
  if (auto t = top.optionalTable("grid")) {
    o.hs = list(*t, "hs", o.hs);
    o.tp = list(*t, "tp", o.tp);
    o.headings = list(*t, "headings", o.headings);
    o.seeds = static_cast<int>(t->integerOr("seeds", 1, 1000, o.seeds));
    o.duration = t->numberOr("duration", o.duration);
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("case")) {
    if (const toml::node* n = t->find("mounting")) {
      const std::string mounting = t->string("mounting");
      const std::optional<Mounting> where = mountingOfName(mounting);
      if (!where) t->fail(n, "mounting", "expected \"lab\" or \"deck\", got \"" + mounting + "\"");
      o.mounting = *where;
    }
    if (const toml::node* n = t->find("lever_arm")) o.lever_arm = t->numbers(*n, "lever_arm", {3});
    if (const toml::node* n = t->find("law")) {
      const std::string law = t->string("law");
      const std::optional<RunKind> run = runOfKey(law);
      if (!run)
        t->fail(n, "law", "expected \"computed-torque\", \"paper\" or \"paper-decoupled\", got \"" + law + "\"");
      o.law = *run;
    }
    if (const toml::node* n = t->find("scale")) {
      if (n->is_number())
        o.scale = fmt::format("{}", t->number(*n, "scale"));
      else if (const std::vector<double> v = t->numbers(*n, "scale", {2}); v.size() == 2)
        o.scale = fmt::format("{},{}", v[0], v[1]);
    }
    if (t->find("lower")) o.lower = pathFromInputFile(directory, t->string("lower"), true);
    if (t->find("upper")) o.upper = pathFromInputFile(directory, t->string("upper"), true);
    if (const toml::node* n = t->find("crests")) {
      const std::string crests = t->string("crests");
      if (crests != "long" && crests != "short")
        t->fail(n, "crests", "expected \"long\" or \"short\", got \"" + crests + "\"");
      o.short_crested = crests == "short";
    }
    o.components = static_cast<int>(t->integerOr("components", 1, 100000, o.components));
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("limits")) {
    o.limits.stroke_margin = t->numberOr("stroke_margin", o.limits.stroke_margin);
    o.limits.leg_speed = t->numberOr("leg_speed", o.limits.leg_speed);
    o.limits.leg_force = t->numberOr("leg_force", o.limits.leg_force);
    o.limits.condition = t->numberOr("condition", o.limits.condition);
    o.limits.position_error = t->numberOr("position_error", o.limits.position_error);
    o.angle_error_deg = t->numberOr("angle_error", o.angle_error_deg);
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("workability")) {
    if (t->find("scatter")) o.scatter = pathFromInputFile(directory, t->string("scatter"), false);
    t->noUnknownKeys();
  }
  top.noUnknownKeys();
}

}  // namespace

OperabilityOptions readGridFile(const std::string& path, const OperabilityOptions& base) {
  std::string problem;
  const std::optional<std::string> text = readInputFile(path, kMaxTextFileBytes, problem);
  if (!text) throw GridFileError(path + ": cannot read the grid file: " + problem);
  OperabilityOptions o = base;
  const std::string directory = std::filesystem::path(path).parent_path().string();
  readTomlText<GridFileError>(*text, path, [&](TomlTableReader& top) { read(top, directory, o); });
  return o;
}

}  // namespace gsp::studies
