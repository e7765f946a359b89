// The kinds of rows an option table is made of: a number in a range, a
// whole number, a word of a few, a list of numbers, a path, a flag. Each
// builder fills an OptionRow's parse, format and copy from one field of the
// options, so that a table reads as a list of declarations.
#pragma once

#include "option_table.h"
#include "gsp/printable_text.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <system_error>
#include <utility>

namespace gsp::studies {

// lo <= v <= hi, either end open; its words "(0, 864000]".
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  bool holds(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string words() const { return fmt::format("{}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]"); }
};
inline Range closed(double lo, double hi) { return {lo, hi}; }
inline Range openLow(double lo, double hi) { return {lo, hi, true, false}; }
inline Range openHigh(double lo, double hi) { return {lo, hi, false, true}; }

// The range in the unit: "(0, 864000] s".
inline std::string rangeWithUnit(const Range& r, const std::string& unit) {
  return r.words() + (unit.empty() ? "" : " " + unit);
}

// "\"10s\"", control bytes visible.
inline std::string quotedToken(const std::string& token) { return "\"" + printable(token) + "\""; }

// A finite number, the whole token; OptionValueError naming the range otherwise.
inline double parseNumber(const std::string& token, const std::string& expected) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = token.empty() ? NAN : std::strtod(begin, &end);
  const bool whole = !token.empty() && end == begin + token.size() && token.find('\0') == std::string::npos;
  if (!whole) throw OptionValueError("must be " + expected + ", got " + quotedToken(token) + ": not a number");
  if (!std::isfinite(v)) throw OptionValueError("must be " + expected + ", got " + quotedToken(token));
  return v;
}

// A whole number in lo..hi.
template <class Int>
Int parseInteger(const std::string& token, Int lo, Int hi) {
  const std::string expected = fmt::format("a whole number in {}..{}", lo, hi);
  const bool digits = !token.empty() && token.find_first_not_of("+-0123456789") == std::string::npos;
  if (!digits) throw OptionValueError("must be " + expected + ", got " + quotedToken(token));
  errno = 0;
  char* end = nullptr;
  if (token[0] == '-') {
    const long long v = std::strtoll(token.c_str(), &end, 10);
    if (errno || end != token.c_str() + token.size() || lo > 0 || v < static_cast<long long>(lo))
      throw OptionValueError("must be " + expected + ", got " + printable(token));
    return static_cast<Int>(v);
  }
  const unsigned long long v = std::strtoull(token.c_str(), &end, 10);
  if (errno || end != token.c_str() + token.size() || v > static_cast<unsigned long long>(hi) ||
      (lo > 0 && v < static_cast<unsigned long long>(lo)))
    throw OptionValueError("must be " + expected + ", got " + printable(token));
  return static_cast<Int>(v);
}

// A number of a range in a unit: "must be in (0, 864000] s, got -5".
inline double parseNumberIn(const std::string& token, const Range& r, const std::string& unit) {
  const double v = parseNumber(token, "a number in " + rangeWithUnit(r, unit));
  if (!r.holds(v)) throw OptionValueError("must be in " + rangeWithUnit(r, unit) + ", got " + numberWords(v));
  return v;
}

inline void expectTokens(const std::vector<std::string>& tokens, std::size_t lo, std::size_t hi,
                         const std::string& what) {
  if (tokens.size() >= lo && tokens.size() <= hi) return;
  throw OptionValueError(
      fmt::format("expected {}, got {} value{}", what, tokens.size(), tokens.size() == 1 ? "" : "s"));
}

template <class O, class T>
std::function<void(const O&, O&)> copyOf(T O::*field) {
  return [field](const O& from, O& to) { to.*field = from.*field; };
}

// A number in a range.
template <class O>
OptionRow<O> numberRow(std::string key, std::string flag, double O::*field, Range r, std::string unit,
                       std::string help) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = std::move(flag);
  row.type = ValueType::number;
  row.unit = std::move(unit);
  row.range = r.words();
  row.help = std::move(help);
  const std::string u = row.unit;
  row.parse = [field, r, u](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 1, "one number");
    o.*field = parseNumberIn(t[0], r, u);
  };
  row.format = [field](const O& o) { return std::vector<std::string>{exactNumber(o.*field)}; };
  row.copy = copyOf(field);
  return row;
}

// A number that may be left unset (NaN: `unset_words` decides it).
template <class O>
OptionRow<O> optionalNumberRow(std::string key, std::string flag, double O::*field, Range r, std::string unit,
                               std::string help, std::string unset_words) {
  OptionRow<O> row = numberRow(std::move(key), std::move(flag), field, r, std::move(unit), std::move(help));
  row.default_words = std::move(unset_words);
  row.format = [field](const O& o) {
    return std::isnan(o.*field) ? std::vector<std::string>{} : std::vector<std::string>{exactNumber(o.*field)};
  };
  return row;
}

// A whole number in lo..hi.
template <class O, class Int>
OptionRow<O> integerRow(std::string key, std::string flag, Int O::*field, Int lo, Int hi, std::string help) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = std::move(flag);
  row.type = ValueType::integer;
  row.range = fmt::format("{}..{}", lo, hi);
  row.help = std::move(help);
  row.parse = [field, lo, hi](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 1, "one whole number");
    o.*field = parseInteger<Int>(t[0], lo, hi);
  };
  row.format = [field](const O& o) { return std::vector<std::string>{fmt::format("{}", o.*field)}; };
  row.copy = copyOf(field);
  return row;
}

// A few numbers (`count`, or 1 standing for all when `one_for_all`), each in a range.
template <class O>
OptionRow<O> numbersRow(std::string key, std::string flag, std::vector<double> O::*field, std::size_t count,
                        bool one_for_all, Range r, std::string unit, std::string what, std::string help) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = std::move(flag);
  row.type = ValueType::numbers;
  row.min_tokens = one_for_all ? 1 : count;
  row.max_tokens = count;
  row.unit = std::move(unit);
  row.range = r.words();
  row.help = std::move(help);
  const std::string u = row.unit;
  row.parse = [=](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, one_for_all ? 1 : count, count, what);
    std::vector<double> v;
    for (const std::string& token : t)
      v.push_back(parseNumberIn(token, r, u));
    if (v.size() == 1 && count > 1) v.assign(count, v[0]);
    o.*field = v;
  };
  row.format = [field](const O& o) {
    std::vector<std::string> t;
    for (double v : o.*field)
      t.push_back(exactNumber(v));
    return t;
  };
  row.copy = copyOf(field);
  return row;
}

// A list of 1 to `max_count` numbers, each in a range (a grid's values).
template <class O>
OptionRow<O> numberListRow(std::string key, std::string flag, std::vector<double> O::*field, std::size_t max_count,
                           Range r, std::string unit, std::string help) {
  OptionRow<O> row =
      numbersRow<O>(std::move(key), std::move(flag), field, max_count, false, r, std::move(unit), "", std::move(help));
  row.min_tokens = 1;
  const std::string u = row.unit;
  row.parse = [=](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, max_count, fmt::format("1 to {} numbers", max_count));
    std::vector<double> v;
    for (const std::string& token : t)
      v.push_back(parseNumberIn(token, r, u));
    o.*field = v;
  };
  return row;
}

// One of a few words, held as an enum.
template <class O, class E>
OptionRow<O> choiceRow(std::string key, std::string flag, E O::*field, std::vector<std::pair<std::string, E>> words,
                       std::string help) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = std::move(flag);
  row.type = ValueType::text;
  std::vector<std::string> names;
  std::string quoted;
  for (size_t k = 0; k < words.size(); ++k) {
    names.push_back(words[k].first);
    quoted += (k == 0 ? "" : k + 1 == words.size() ? " or " : ", ") + quotedToken(words[k].first);
  }
  row.range = fmt::format("{}", fmt::join(names, ", "));
  row.help = std::move(help);
  row.parse = [field, words, names, quoted](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 1, "one of " + quoted);
    for (const auto& [name, value] : words)
      if (t[0] == name) {
        o.*field = value;
        return;
      }
    throw OptionValueError("expected " + quoted + ", got " + quotedToken(t[0]) + suggestion(t[0], names));
  };
  row.format = [field, words](const O& o) {
    for (const auto& [name, value] : words)
      if (o.*field == value) return std::vector<std::string>{name};
    return std::vector<std::string>{};
  };
  row.copy = copyOf(field);
  return row;
}

// Several of a few words, each once, at least one.
template <class O, class E>
OptionRow<O> choicesRow(std::string key, std::string flag, std::vector<E> O::*field,
                        std::vector<std::pair<std::string, E>> words, std::string help) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = std::move(flag);
  row.type = ValueType::texts;
  row.max_tokens = words.size();
  std::vector<std::string> names;
  for (const auto& w : words)
    names.push_back(w.first);
  row.range = fmt::format("{}", fmt::join(names, ", "));
  row.help = std::move(help);
  row.parse = [field, words, names](const std::vector<std::string>& t, O& o, const ParseContext&) {
    if (t.empty()) throw OptionValueError("must name at least one of " + fmt::format("{}", fmt::join(names, ", ")));
    std::vector<E> v;
    std::set<std::string> seen;
    for (const std::string& token : t) {
      const auto w = std::find_if(words.begin(), words.end(), [&](const auto& p) { return p.first == token; });
      if (w == words.end())
        throw OptionValueError("unknown " + quotedToken(token) + " (expected " +
                               fmt::format("{}", fmt::join(names, ", ")) + ")" + suggestion(token, names));
      if (!seen.insert(token).second) throw OptionValueError(quotedToken(token) + " is listed twice");
      v.push_back(w->second);
    }
    o.*field = v;
  };
  row.format = [field, words](const O& o) {
    std::vector<std::string> t;
    for (E e : o.*field)
      for (const auto& [name, value] : words)
        if (e == value) t.push_back(name);
    return t;
  };
  row.copy = copyOf(field);
  return row;
}

// True or false: a flag without a value on the command line.
template <class O>
OptionRow<O> flagRow(std::string key, std::string flag, bool O::*field, std::string help) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = std::move(flag);
  row.type = ValueType::flag;
  row.switch_on = "true";
  row.switch_off = "false";
  row.help = std::move(help);
  row.parse = [field](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 1, "true or false");
    if (t[0] != "true" && t[0] != "false") throw OptionValueError("expected true or false, got " + quotedToken(t[0]));
    o.*field = t[0] == "true";
  };
  row.format = [field](const O& o) { return std::vector<std::string>{o.*field ? "true" : "false"}; };
  row.copy = copyOf(field);
  return row;
}

// A name or a path, not empty and without a NUL byte. `resolve` (when set)
// turns the text as written into the value from the writing file's
// directory (a relative path in a scenario file is the file's); with
// `must_exist` the value must name a regular file.
template <class O>
OptionRow<O> textRow(std::string key, std::string flag, std::string O::*field, std::string help,
                     std::function<std::string(const std::string& directory, const std::string& text)> resolve = {},
                     bool must_exist = false) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = std::move(flag);
  row.type = ValueType::text;
  row.help = std::move(help);
  row.parse = [=](const std::vector<std::string>& t, O& o, const ParseContext& at) {
    expectTokens(t, 1, 1, "one name");
    const std::string& text = t[0];
    if (text.empty()) throw OptionValueError("must not be empty");
    if (text.find('\0') != std::string::npos) throw OptionValueError(quotedToken(text) + ": the name holds a NUL byte");
    const std::string value = resolve ? resolve(at.directory, text) : text;
    // What exists but is no regular file (a FIFO) is the reader's to refuse.
    // The error-code form: a name the system cannot look up (too long, a
    // component not a folder) is a refusal with its reason, not an exception.
    std::error_code looked_up;
    if (must_exist && !std::filesystem::exists(value, looked_up))
      throw OptionValueError((looked_up ? "cannot look up " : "no such file: ") + printable(value) +
                             (looked_up ? " (" + looked_up.message() + ")" : ""));
    o.*field = value;
  };
  row.format = [field](const O& o) {
    return (o.*field).empty() ? std::vector<std::string>{} : std::vector<std::string>{o.*field};
  };
  row.copy = copyOf(field);
  return row;
}

}  // namespace gsp::studies
