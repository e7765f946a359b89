// One declarative table per study: each row is one option, with its scenario
// key (the TOML path), its flag, unit, range, default and help, and the
// field it fills. The CLI's flags and --help, the scenario files' reader
// and writer, the range checks, the scenario echo and the Python keywords
// all follow from the rows (option_rows.h builds them); adding an option
// is one row plus the code that uses it.
//
// A value always travels as tokens of text, whoever gave it: a flag's
// arguments (commas and spaces both separate), a TOML value (numbers printed
// exactly, fmt's shortest round trip) or a Python object. Each row parses
// its tokens once, checks them against its range and says what is wrong in
// the user's terms ("must be in (0, 864000] s, got \"10s\""); the front end
// prefixes where the value came from (--duration, run.toml:3:1: time.duration,
// duration=).
#pragma once

#include "gsp/closest_names.h"

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gsp::studies {

using gsp::closestNames;
using gsp::suggestion;

// A value a row refuses: what() is the problem alone, without its source.
class OptionValueError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A value a front end gave, refused: what() is "<source>: <problem>", the
// source as the user wrote it (--duration, duration).
class OptionError : public std::invalid_argument {
 public:
  OptionError(const std::string& source, const std::string& problem)
      : std::invalid_argument(source + ": " + problem), source_(source), problem_(problem) {}
  const std::string& source() const { return source_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_, problem_;
};

// How a row's value is written in a scenario file, and so what a TOML node
// or a Python object must be.
enum class ValueType {
  number,         // a finite number (m, s, ...)
  integer,        // a whole number
  text,           // a string (a name, a path, one of a few words)
  flag,           // true or false: a flag without a value on the command line
  numbers,        // several numbers (a list)
  texts,          // several strings (a list)
  number_or_text  // numbers or words, one or several (a reference scale: 0.5, "auto", [0.2, "auto"])
};

// What a row's parse knows of where its tokens come from.
struct ParseContext {
  std::string directory;  // of the file that wrote them; relative paths are from there ("": the working directory)
};

template <class Options>
struct OptionRow {
  std::string key;   // the scenario file's dotted key: "measurement.mru_heave_period"; "": no file key
  std::string flag;  // "--mru-heave-period"; "": no flag
  std::vector<std::string> flag_aliases;  // other names of the flag ("--significant-height")
  ValueType type = ValueType::number;
  std::size_t min_tokens = 1, max_tokens = 1;
  std::string unit;   // "s", "deg", "" for none
  std::string range;  // in words, as the help says it: "(0, 864000]", "lab or deck"
  std::string help;
  // A default in words when the value itself does not say it ("the sea
  // state's"); empty: the default's tokens.
  std::string default_words;
  // A flag without a value on the command line (and a bool in Python):
  // present gives `switch_on`, "--flag=false" (False) `switch_off`.
  std::string switch_on, switch_off;
  // Parses the tokens into the options; throws OptionValueError.
  std::function<void(const std::vector<std::string>& tokens, Options& o, const ParseContext& at)> parse;
  // The value as tokens; empty when it is not set (nothing written).
  std::function<std::vector<std::string>(const Options& o)> format;
  // Whether the value means anything for these options (null: always); a
  // row that does not apply is not written (the sea under a recorded motion).
  std::function<bool(const Options& o)> applies;
  // Copies the row's field.
  std::function<void(const Options& from, Options& to)> copy;
  // When the other options make this one meaningless (noise of the exact
  // state on estimated state, the deck's unit in the lab): the key that
  // does and why; a value set other than its default is then refused, not
  // silently ignored (findUnusedValue). Null: it always means something.
  std::function<std::optional<std::pair<std::string, std::string>>(const Options& o)> unused_when;

  // The Python keyword: the flag without "--", dashes as underscores.
  std::string keyword() const;
  bool isSwitch() const { return !switch_on.empty(); }
};

template <class Options>
using OptionTable = std::vector<OptionRow<Options>>;

// Where each key of a merged set of options was set: "file:line:column",
// "--flag" or "keyword=" (Python), by scenario key.
using OptionSources = std::map<std::string, std::string>;

// A problem with a set of options: the keys involved (the first one is the
// key to blame when several could be) and what is wrong.
struct OptionProblem {
  std::vector<std::string> keys;
  std::string problem;
};

// "--duration" -> "duration", "--short-crested" -> "short_crested".
std::string keywordOfFlag(const std::string& flag);

// A number as a message shows it: six digits at most ("1e+308", "0.001").
std::string numberWords(double v);

// A number as a token: the shortest text that reads back as the same double.
std::string exactNumber(double v);

// One text of tokens split at commas and blanks ("0,0,2.4" and "0 0 2.4"
// alike); empty parts are dropped.
std::vector<std::string> splitList(const std::string& text);

// A mode's words: the text at the parse boundary, the enum below it.
template <class E>
using Words = std::vector<std::pair<std::string, E>>;

template <class E>
std::optional<E> valueOfWord(const Words<E>& words, const std::string& word) {
  for (const auto& [w, value] : words)
    if (w == word) return value;
  return std::nullopt;
}

template <class E>
const std::string& wordOf(const Words<E>& words, E value) {
  for (const auto& [w, v] : words)
    if (v == value) return w;
  static const std::string none = "?";
  return none;
}

template <class Options>
std::string OptionRow<Options>::keyword() const {
  return keywordOfFlag(flag);
}

// The row of `key`, or null.
template <class Options>
const OptionRow<Options>* findRow(const OptionTable<Options>& table, const std::string& key) {
  for (const OptionRow<Options>& r : table)
    if (r.key == key) return &r;
  return nullptr;
}

// Every row's value in its range again (options set in code, not parsed):
// the first key whose value its own row refuses, with the problem.
template <class Options>
std::optional<std::pair<std::string, std::string>> findRowProblem(const OptionTable<Options>& table, const Options& o) {
  for (const OptionRow<Options>& r : table) {
    const std::vector<std::string> tokens = r.format(o);
    if (tokens.empty()) continue;
    Options scratch = o;
    try {
      r.parse(tokens, scratch, {});
    } catch (const OptionValueError& e) {
      return std::pair{r.key.empty() ? r.flag : r.key, std::string(e.what())};
    }
  }
  return std::nullopt;
}

// The first row set other than its default whose value the other options
// make meaningless (its unused_when): its key, the other key, and why.
template <class Options>
std::optional<OptionProblem> findUnusedValue(const OptionTable<Options>& table, const Options& o) {
  const Options defaults;
  for (const OptionRow<Options>& r : table) {
    if (!r.unused_when || r.format(o) == r.format(defaults)) continue;
    if (const auto why = r.unused_when(o)) return OptionProblem{{r.key, why->first}, why->second};
  }
  return std::nullopt;
}

}  // namespace gsp::studies
