#include "option_keywords.h"

#include "gsp/closest_names.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::python {

namespace {

bool isSequence(py::handle value) {
  return !py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value) && py::isinstance<py::sequence>(value);
}

bool isNumber(py::handle v) {
  return !py::isinstance<py::bool_>(v) && (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v));
}

[[noreturn]] void wrongType(const std::string& function, const std::string& keyword, const std::string& expected,
                            py::handle value) {
  throw py::type_error(fmt::format("{}(): {} must be {}, not {}", function, keyword, expected,
                                   py::str(py::type::of(value).attr("__name__")).cast<std::string>()));
}

// repr() of a float is its shortest exact text: the CLI's parse of it is the same double.
std::string numberToken(py::handle v) { return py::repr(v).cast<std::string>(); }

}  // namespace

std::vector<std::string> keywordTokens(const std::string& function, const std::string& keyword, studies::ValueType type,
                                       bool a_switch, py::handle value) {
  using T = studies::ValueType;
  if (a_switch) {
    if (!py::isinstance<py::bool_>(value)) wrongType(function, keyword, "True or False", value);
    return {value.cast<bool>() ? "true" : "false"};
  }
  const auto one = [&](py::handle v, T t) -> std::string {
    switch (t) {
      case T::number:
      case T::numbers:
        if (!isNumber(v)) wrongType(function, keyword, "a number", v);
        return numberToken(v);
      case T::integer:
        if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v)) wrongType(function, keyword, "an int", v);
        return numberToken(v);
      case T::number_or_text:
        if (py::isinstance<py::str>(v)) return v.cast<std::string>();
        if (!isNumber(v)) wrongType(function, keyword, "a number or \"auto\"", v);
        return numberToken(v);
      case T::text:
      case T::texts:
        if (!py::isinstance<py::str>(v) && !py::isinstance(v, py::module_::import("os").attr("PathLike")))
          wrongType(function, keyword, "a str", v);
        return py::str(py::module_::import("os").attr("fspath")(v)).cast<std::string>();
      case T::flag:
        if (!py::isinstance<py::bool_>(v)) wrongType(function, keyword, "True or False", v);
        return v.cast<bool>() ? "true" : "false";
    }
    return "";
  };
  const bool list = type == T::numbers || type == T::texts || type == T::number_or_text;
  if (list && isSequence(value)) {
    std::vector<std::string> tokens;
    for (py::handle item : py::reinterpret_borrow<py::sequence>(value))
      tokens.push_back(one(item, type));
    return tokens;
  }
  if (type == T::texts && !py::isinstance<py::str>(value)) wrongType(function, keyword, "a list of str", value);
  return {one(value, type)};
}

void unknownKeyword(const std::string& function, const std::string& keyword, const std::vector<std::string>& keywords) {
  throw py::type_error(function + "() got an unexpected keyword argument '" + keyword + "'" +
                       suggestion(keyword, keywords));
}

py::object keywordDefault(studies::ValueType type, const std::string& switch_on, bool list,
                          const std::vector<std::string>& default_tokens, bool unset) {
  using T = studies::ValueType;
  if (unset) return py::none();
  if (!switch_on.empty()) return py::bool_(default_tokens[0] == switch_on);
  const auto one = [&](const std::string& t) -> py::object {
    if (type == T::integer) return py::int_(std::stoll(t));
    if (type == T::number || type == T::numbers || (type == T::number_or_text && t != "auto"))
      return py::float_(std::stod(t));
    return py::str(t);
  };
  if (!list || (type == T::number_or_text && default_tokens.size() == 1)) return one(default_tokens[0]);
  py::list values;
  for (const std::string& t : default_tokens)
    values.append(one(t));
  return py::tuple(values);
}

std::string keywordLine(const std::string& keyword, const std::string& help, const std::string& unit,
                        const std::string& range, const std::string& default_text) {
  std::string in = range;
  if (!unit.empty()) in += (in.empty() ? "" : " ") + unit;
  std::string line = "  " + keyword + ": " + help;
  if (!in.empty()) line += " (" + in + ")";
  if (!default_text.empty()) line += " (default " + default_text + ")";
  return line + "\n";
}

std::string popPathKeyword(py::kwargs& kwargs, const char* keyword) {
  if (!kwargs.contains(keyword)) return "";
  const py::object file = kwargs.attr("pop")(keyword);
  if (file.is_none()) return "";
  return py::str(py::module_::import("os").attr("fspath")(file)).cast<std::string>();
}

py::object withSignature(py::object function, const std::string& name, const std::vector<std::string>& names,
                         const std::vector<py::object>& defaults, const std::string& doc, std::size_t positional) {
  const py::module_ inspect = py::module_::import("inspect");
  const py::object parameter = inspect.attr("Parameter");
  py::list parameters;
  for (size_t k = 0; k < names.size(); ++k)
    parameters.append(parameter(names[k], parameter.attr(k < positional ? "POSITIONAL_OR_KEYWORD" : "KEYWORD_ONLY"),
                                py::arg("default") = defaults[k]));
  py::dict scope;
  scope["_call"] = function;
  std::string leading, passed;
  for (size_t k = 0; k < positional; ++k) {
    scope[fmt::format("_default{}", k).c_str()] = defaults[k];
    leading += fmt::format("{}=_default{}, ", names[k], k);
    passed += names[k] + ", ";
  }
  py::exec(fmt::format("def {0}({1}**keywords):\n    return _call({2}**keywords)\n", name, leading, passed), scope);
  py::object wrapper = scope[name.c_str()];
  wrapper.attr("__module__") = "gsp";
  wrapper.attr("__signature__") = inspect.attr("Signature")(parameters);
  wrapper.attr("__doc__") = doc;
  return wrapper;
}

}  // namespace gsp::python
