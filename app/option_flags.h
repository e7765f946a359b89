// An option table's rows as a command's flags: one flag per row with a
// flag, its help line with the unit, range and default, its value parsed by
// the row as it is read (a list by commas or spaces, "--goal 0,0,2.4,0,0,0"
// or "--goal 0 0 2.4 0 0 0"), a refusal naming the flag and the range in
// its unit. After the parse, the rows given, for studies' merge.
#pragma once

#include "option_table.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <deque>
#include <string>
#include <vector>

namespace gsp::app {

template <class Options>
class OptionFlags {
 public:
  // Adds every row of `table` that has a flag to `command`.
  OptionFlags(CLI::App& command, const studies::OptionTable<Options>& table) {
    const Options defaults;
    for (const studies::OptionRow<Options>& row : table)
      if (!row.flag.empty()) add(command, row, defaults);
  }
  OptionFlags(const OptionFlags&) = delete;
  OptionFlags& operator=(const OptionFlags&) = delete;

  // The flags' values (the defaults where not given).
  const Options& values() {
    for (Flag& f : flags_)
      if (f.row->isSwitch() && f.option->count())
        f.row->parse({f.on ? f.row->switch_on : f.row->switch_off}, values_, {});
    return values_;
  }
  // The rows given on the command line, in the table's order, with their flag.
  template <class Given>
  std::vector<Given> given() const {
    std::vector<Given> rows;
    for (const Flag& f : flags_)
      if (f.option->count()) rows.push_back({f.row, f.row->flag});
    return rows;
  }

 private:
  struct Flag {
    const studies::OptionRow<Options>* row;
    CLI::Option* option = nullptr;
    bool on = false;
  };

  static std::string help_of(const studies::OptionRow<Options>& row) {
    std::string help = row.help;
    std::string range = row.range;
    if (!row.unit.empty()) range += (range.empty() ? "" : " ") + row.unit;
    if (!range.empty() && !row.isSwitch()) help += " (" + range + ")";
    return help;
  }

  void add(CLI::App& command, const studies::OptionRow<Options>& row, const Options& defaults) {
    Flag& f = flags_.emplace_back();
    f.row = &row;
    std::string names = row.flag;
    for (const std::string& alias : row.flag_aliases)
      names += "," + alias;
    if (row.isSwitch()) {
      f.option = command.add_flag(names, f.on, help_of(row));
      return;
    }
    const bool list = row.max_tokens > 1;
    f.option = command.add_option_function<std::vector<std::string>>(
        names,
        [this, &row, list](const std::vector<std::string>& args) {
          std::vector<std::string> tokens;
          for (const std::string& a : args)
            if (list) {
              for (std::string& part : studies::splitList(a))
                tokens.push_back(std::move(part));
            } else {
              tokens.push_back(a);
            }
          try {
            row.parse(tokens, values_, {});
          } catch (const studies::OptionValueError& e) {
            throw CLI::ValidationError(row.flag, e.what());
          }
        },
        help_of(row));
    f.option->expected(1, list ? static_cast<int>(row.max_tokens) : 1);
    f.option->type_name(list ? "LIST" : row.type == studies::ValueType::text ? "TEXT" : "NUMBER");
    const std::vector<std::string> tokens = row.format(defaults);
    f.option->default_str(!row.default_words.empty() ? row.default_words : fmt::format("{}", fmt::join(tokens, ",")));
  }

  Options values_;
  std::deque<Flag> flags_;  // stable addresses: CLI11 holds `on`
};

}  // namespace gsp::app
