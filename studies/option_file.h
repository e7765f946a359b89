// An option table's scenario file: every row with a key is read from its
// dotted TOML path and written back to it. A value of the wrong type, out of
// its range or a key no row knows is refused at its file, line and column,
// the key's closest known names suggested.
#pragma once

#include "option_table.h"

#include "gsp/toml_table_reader.h"

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace gsp::studies {

namespace detail {

// The TOML node as the row's tokens, its type checked against the row's.
inline std::vector<std::string> tokensOfNode(TomlTableReader& t, const toml::node& n, const std::string& leaf,
                                             ValueType type) {
  const auto one = [&](const toml::node& v, ValueType want) -> std::string {
    switch (want) {
      case ValueType::number:
      case ValueType::numbers: return exactNumber(t.number(v, leaf));
      case ValueType::integer: return std::to_string(t.integer(v, leaf));
      case ValueType::flag: return t.boolean(v, leaf) ? "true" : "false";
      case ValueType::number_or_text: return v.is_string() ? t.string(v, leaf) : exactNumber(t.number(v, leaf));
      case ValueType::text:
      case ValueType::texts: return t.string(v, leaf);
    }
    return "";
  };
  const bool list = type == ValueType::numbers || type == ValueType::texts || type == ValueType::number_or_text;
  if (const toml::array* a = n.as_array()) {
    if (!list) t.fail(&n, leaf, "expected one value, got an array");
    std::vector<std::string> tokens;
    for (std::size_t k = 0; k < a->size(); ++k)
      tokens.push_back(one(*a->get(k), type));
    return tokens;
  }
  if (type == ValueType::texts) t.fail(&n, leaf, "expected an array of strings");
  return {one(n, type)};
}

// The row's tokens as the TOML value it writes.
inline void putTokens(toml::table& table, const std::string& leaf, ValueType type,
                      const std::vector<std::string>& tokens) {
  const auto value = [&](const std::string& token, toml::array* into) {
    const auto put = [&](auto v) {
      if (into)
        into->push_back(v);
      else
        table.insert(leaf, v);
    };
    switch (type) {
      case ValueType::number:
      case ValueType::numbers: put(std::stod(token)); break;
      case ValueType::integer: put(static_cast<std::int64_t>(std::stoll(token))); break;
      case ValueType::flag: put(token == "true"); break;
      case ValueType::number_or_text:
        if (token == "auto")
          put(token);
        else
          put(std::stod(token));
        break;
      case ValueType::text:
      case ValueType::texts: put(token); break;
    }
  };
  const bool list = type == ValueType::numbers || type == ValueType::texts ||
                    (type == ValueType::number_or_text && tokens.size() > 1);
  if (!list) {
    value(tokens.front(), nullptr);
    return;
  }
  toml::array a;
  for (const std::string& token : tokens)
    value(token, &a);
  table.insert(leaf, a);
}

// The tables under `path` ("" at the top) that some row's key passes through.
template <class Options>
std::set<std::string> childTables(const OptionTable<Options>& rows, const std::string& path) {
  std::set<std::string> children;
  const std::string prefix = path.empty() ? "" : path + ".";
  for (const OptionRow<Options>& r : rows) {
    if (r.key.rfind(prefix, 0) != 0) continue;
    const std::string rest = r.key.substr(prefix.size());
    if (const std::size_t dot = rest.find('.'); dot != std::string::npos) children.insert(rest.substr(0, dot));
  }
  return children;
}

template <class Options>
void readTable(const OptionTable<Options>& rows, TomlTableReader& t, const std::string& path, const ParseContext& at,
               Options& o) {
  const std::string prefix = path.empty() ? "" : path + ".";
  for (const OptionRow<Options>& r : rows) {
    if (r.key.empty() || r.key.rfind(prefix, 0) != 0) continue;
    const std::string leaf = r.key.substr(prefix.size());
    if (leaf.find('.') != std::string::npos) continue;
    const toml::node* n = t.find(leaf);
    if (!n) continue;
    try {
      r.parse(tokensOfNode(t, *n, leaf, r.type), o, at);
    } catch (const OptionValueError& e) {
      t.failAtKey(leaf, e.what());
    }
  }
  for (const std::string& child : childTables(rows, path))
    if (auto sub = t.optionalTable(child)) readTable(rows, *sub, prefix + child, at, o);
  t.noUnknownKeys();
}

}  // namespace detail

// Reads every key of the file's top table that the rows know into `o`;
// throws TomlInputError (the caller's error type through readTomlText).
template <class Options>
void readOptionFile(const OptionTable<Options>& rows, TomlTableReader& top, const ParseContext& at, Options& o) {
  detail::readTable(rows, top, "", at, o);
}

// Every row's value at its key; a row whose format is empty is left out.
template <class Options>
toml::table optionFileTable(const OptionTable<Options>& rows, const Options& o) {
  toml::table top;
  for (const OptionRow<Options>& r : rows) {
    if (r.key.empty() || (r.applies && !r.applies(o))) continue;
    const std::vector<std::string> tokens = r.format(o);
    if (tokens.empty()) continue;
    toml::table* table = &top;
    std::string rest = r.key;
    for (std::size_t dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      const std::string name = rest.substr(0, dot);
      if (!table->contains(name)) table->insert(name, toml::table{});
      table = table->get_as<toml::table>(name);
      rest = rest.substr(dot + 1);
    }
    detail::putTokens(*table, rest, r.type, tokens);
  }
  return top;
}

}  // namespace gsp::studies
