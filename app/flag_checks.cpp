#include "flag_checks.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace gsp::app {

namespace {

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && !std::isfinite(v)) return "must be a finite number, got " + text;
        return "";  // anything else is the conversion's to judge
      },
      "", "finite number");
}

CLI::Validator nonNegativeInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::size_t first = text.find_first_not_of(" \t");
        if (first != std::string::npos && text[first] == '-') return "must be an integer >= 0, got " + text;
        return "";
      },
      "", "non-negative integer");
}

}  // namespace

void checkNumericFlags(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type == "FLOAT") option->check(finiteNumber());
    if (type == "UINT") option->check(nonNegativeInteger());
  }
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    checkNumericFlags(*sub);
}

}  // namespace gsp::app
