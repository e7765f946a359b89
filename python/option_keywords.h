// An option table's rows as Python keywords: each row with a flag is the
// keyword of the same name (--control-rate: control_rate), its Python value
// checked for its type (TypeError naming the keyword) and parsed by the row
// as the CLI's text would be (ValueError "simulate(): duration: must be in
// (0, 864000] s, got -5"). The signature (inspect.signature) and the
// keywords' lines of the docstring come from the same rows.
#pragma once

#include "option_table.h"

#include <pybind11/eval.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <string>
#include <vector>

namespace gsp::python {

namespace py = pybind11;

// The tokens of one keyword's value; TypeError when its type is not the
// row's.
std::vector<std::string> keywordTokens(const std::string& function, const std::string& keyword, studies::ValueType type,
                                       bool a_switch, py::handle value);

// Takes `keyword` (a file: str or os.PathLike) out of `kwargs`: its path,
// or "" when absent or None (scenario=, grid=).
std::string popPathKeyword(py::kwargs& kwargs, const char* keyword);

// TypeError for a keyword no row has, with the closest ones.
[[noreturn]] void unknownKeyword(const std::string& function, const std::string& keyword,
                                 const std::vector<std::string>& keywords);

// A row's default as a Python value: None where it is decided later.
py::object keywordDefault(studies::ValueType type, const std::string& switch_on, bool list,
                          const std::vector<std::string>& default_tokens, bool unset);

// "  name: help (unit, range; default ...)" for a docstring.
std::string keywordLine(const std::string& keyword, const std::string& help, const std::string& unit,
                        const std::string& range, const std::string& default_text);

// `function` wrapped in a Python function of parameters `names` with
// `defaults` (the first `positional` of them positional or keyword, the
// rest keyword-only), its __doc__ `doc` and its __signature__ real.
py::object withSignature(py::object function, const std::string& name, const std::vector<std::string>& names,
                         const std::vector<py::object>& defaults, const std::string& doc, std::size_t positional = 0);

// The rows that are keywords: those with a flag, but for `refused` (the CLI's own).
template <class Options>
std::vector<const studies::OptionRow<Options>*> keywordRows(const studies::OptionTable<Options>& table,
                                                            const std::vector<std::string>& refused) {
  std::vector<const studies::OptionRow<Options>*> rows;
  for (const auto& row : table)
    if (!row.flag.empty() && std::find(refused.begin(), refused.end(), row.keyword()) == refused.end())
      rows.push_back(&row);
  return rows;
}

// Reads `kwargs` through the keyword rows of `table` into `values`; `given`
// gets each row set with its keyword.
template <class Options, class Given>
void readKeywords(const std::string& function, const studies::OptionTable<Options>& table, const py::kwargs& kwargs,
                  const std::vector<std::string>& refused, Options& values, std::vector<Given>& given) {
  const std::vector<const studies::OptionRow<Options>*> rows = keywordRows(table, refused);
  for (const auto& [key, value] : kwargs) {
    const std::string keyword = py::str(key).cast<std::string>();
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto* r) { return r->keyword() == keyword; });
    if (row == rows.end()) {
      std::vector<std::string> keywords;
      for (const auto* r : rows)
        keywords.push_back(r->keyword());
      unknownKeyword(function, keyword, keywords);
    }
    if (value.is_none()) continue;
    const studies::OptionRow<Options>& r = **row;
    const std::vector<std::string> tokens = keywordTokens(function, keyword, r.type, r.isSwitch(), value);
    try {
      r.parse(r.isSwitch() ? std::vector<std::string>{tokens[0] == "true" ? r.switch_on : r.switch_off} : tokens,
              values, {});
    } catch (const studies::OptionValueError& e) {
      throw studies::OptionError(function + "(): " + keyword, e.what());
    }
    given.push_back({&r, keyword});  // a problem found once merged: simulateRuns names the function
  }
}

// The signature's names and defaults, and the docstring's lines, of a table.
template <class Options>
void keywordsOf(const studies::OptionTable<Options>& table, const std::vector<std::string>& refused,
                std::vector<std::string>& names, std::vector<py::object>& defaults, std::string& doc) {
  const Options o;
  for (const auto* row : keywordRows(table, refused)) {
    const std::vector<std::string> tokens = row->format(o);
    names.push_back(row->keyword());
    defaults.push_back(keywordDefault(row->type, row->switch_on, row->max_tokens > 1, tokens, tokens.empty()));
    std::string shown = row->default_words;
    if (shown.empty())
      for (const std::string& t : tokens)
        shown += (shown.empty() ? "" : ", ") + t;
    doc += keywordLine(row->keyword(), row->help, row->unit, row->range, shown);
  }
}

}  // namespace gsp::python
