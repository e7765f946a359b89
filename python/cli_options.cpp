#include "cli_options.h"

#include "errors.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>

namespace gsp::python {

namespace {

// duration -> --duration, short_crested -> --short-crested.
std::string flagName(const std::string& keyword) {
  std::string flag = "--" + keyword;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

// --short-crested -> short_crested.
std::string keywordName(const std::string& flag) {
  std::string keyword = flag.substr(flag.rfind("--", 0) == 0 ? 2 : 0);
  std::replace(keyword.begin(), keyword.end(), '-', '_');
  return keyword;
}

bool isRefused(const CLI::Option* option, const std::vector<std::string>& refused) {
  return std::any_of(refused.begin(), refused.end(),
                     [&](const std::string& keyword) { return option->check_name(flagName(keyword)); });
}

// One value as the command line writes it: str() of a number is the
// shortest text that reads back as the same double.
std::string token(py::handle value) { return py::str(value).cast<std::string>(); }

// One of several values, each its own argument: -inf would read as a flag
// there, so a value that is not finite is refused here in the CLI's words.
std::string listedToken(py::handle value, const std::string& flag) {
  if (py::isinstance<py::float_>(value) && !std::isfinite(value.cast<double>()))
    throw InputError(flag + ": must be a finite number, got " + token(value));
  return token(value);
}

bool isSequence(py::handle value) {
  return !py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value) && py::isinstance<py::sequence>(value);
}

// The arguments `--flag value...` for one keyword.
void appendArguments(const CLI::Option* option, const std::string& flag, py::handle value,
                     std::vector<std::string>& args) {
  if (option->get_items_expected_max() == 0) {  // a flag: present, or =false
    if (!py::isinstance<py::bool_>(value)) throw py::type_error(flag + " is a flag: give True or False");
    args.push_back(value.cast<bool>() ? flag : flag + "=false");
    return;
  }
  if (!isSequence(value)) {
    args.push_back(flag + "=" + token(value));  // "=": a value such as -1 is not read as a flag
    return;
  }
  const py::sequence items = py::reinterpret_borrow<py::sequence>(value);
  if (option->get_items_expected_max() == 1) {  // one value, such as --scale 0.5,auto
    std::string joined;
    for (py::handle item : items)
      joined += (joined.empty() ? "" : ",") + token(item);
    args.push_back(flag + "=" + joined);
    return;
  }
  args.push_back(flag);
  for (py::handle item : items)
    args.push_back(listedToken(item, flag));
}

}  // namespace

void parseKeywordsAsFlags(CLI::App& command, const py::kwargs& kwargs, const std::string& function,
                          const std::vector<std::string>& refused) {
  std::vector<std::string> args;
  for (const auto& [key, value] : kwargs) {
    const std::string keyword = py::str(key).cast<std::string>();
    const std::string flag = flagName(keyword);
    const CLI::Option* option = command.get_option_no_throw(flag);
    if (!option || isRefused(option, refused))
      throw py::type_error(function + "() got an unexpected keyword argument '" + keyword + "'");
    if (!value.is_none()) appendArguments(option, flag, value, args);
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    command.parse(args);
  } catch (const CLI::ParseError& e) {
    throw InputError(e.what());
  }
}

std::string keywordDocumentation(CLI::App& command, const std::vector<std::string>& refused) {
  std::string doc;
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_lnames().empty() || isRefused(option, refused)) continue;
    std::string line = "  " + keywordName(option->get_lnames().front());
    line += ": " + option->get_description();
    if (!option->get_default_str().empty()) line += " (default " + option->get_default_str() + ")";
    doc += line + "\n";
  }
  return doc;
}

}  // namespace gsp::python
