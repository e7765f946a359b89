#include "gsp/toml_table_reader.h"

#include "gsp/closest_names.h"

#include <cmath>
#include <sstream>

namespace gsp {

namespace {

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

std::string sizes_text(std::initializer_list<size_t> sizes) {
  std::string s;
  size_t i = 0;
  for (size_t v : sizes)
    s += (i++ ? " or " : "") + std::to_string(v);
  return s;
}

std::string indexed(const std::string& key, size_t i) { return key + "[" + std::to_string(i) + "]"; }

// "file:line:column", or "file" for a region without a line.
std::string location(const std::string& file, const toml::source_region& region) {
  std::ostringstream os;
  os << file;
  if (region.begin.line) os << ":" << region.begin.line << ":" << region.begin.column;
  return os.str();
}

}  // namespace

toml::table parseToml(std::string_view text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw TomlInputError(location(source_name, e.source()) + ": " + std::string(e.description()));
  }
}

TomlTableReader::TomlTableReader(const toml::table& table, std::string file, std::string path,
                                 std::map<std::string, std::string>* locations)
    : table_(table), file_(std::move(file)), path_(std::move(path)), locations_(locations) {}

void TomlTableReader::fail(const toml::node* node, const std::string& key, const std::string& problem) const {
  failAt(node ? node->source() : table_.source(), key, problem);
}

void TomlTableReader::failAt(const toml::source_region& region, const std::string& key,
                             const std::string& problem) const {
  throw TomlInputError(location(file_, region) + ": " + dotted(key) + ": " + problem);
}

void TomlTableReader::failAtKey(const std::string& key, const std::string& problem) const {
  const auto it = table_.find(key);
  failAt(it == table_.end() ? table_.source() : it->first.source(), key, problem);
}

const toml::node* TomlTableReader::find(const std::string& key) {
  used_.insert(key);
  const auto it = table_.find(key);
  if (it == table_.end()) return nullptr;
  // A table is not a value to blame.
  if (locations_ && !it->second.is_table()) (*locations_)[dotted(key)] = location(file_, it->first.source());
  return &it->second;
}

const toml::node& TomlTableReader::require(const std::string& key) {
  const toml::node* n = find(key);
  if (!n) fail(nullptr, key, "missing");
  return *n;
}

double TomlTableReader::number(const toml::node& node, const std::string& key) const {
  if (!node.is_number()) fail(&node, key, std::string("expected a number, got ") + type_name(node));
  const double v = node.is_integer() ? static_cast<double>(*node.value<std::int64_t>()) : *node.value<double>();
  if (!std::isfinite(v)) fail(&node, key, "must be finite");
  return v;
}

double TomlTableReader::number(const std::string& key) { return number(require(key), key); }

double TomlTableReader::numberOr(const std::string& key, double fallback) {
  const toml::node* n = find(key);
  return n ? number(*n, key) : fallback;
}

std::vector<double> TomlTableReader::numbers(const toml::node& node, const std::string& key,
                                             std::initializer_list<size_t> sizes) const {
  const toml::array* a = node.as_array();
  if (!a) fail(&node, key, "expected an array of " + sizes_text(sizes) + " numbers, got " + type_name(node));
  bool size_ok = false;
  for (size_t s : sizes)
    size_ok |= a->size() == s;
  if (!size_ok) fail(&node, key, "expected " + sizes_text(sizes) + " numbers, got " + std::to_string(a->size()));
  std::vector<double> v;
  for (size_t i = 0; i < a->size(); ++i)
    v.push_back(number(*a->get(i), indexed(key, i)));
  return v;
}

Eigen::Vector3d TomlTableReader::vector3(const toml::node& node, const std::string& key) const {
  const std::vector<double> v = numbers(node, key, {3});
  return {v[0], v[1], v[2]};
}

std::int64_t TomlTableReader::integer(const toml::node& node, const std::string& key) const {
  if (!node.is_integer()) fail(&node, key, std::string("expected an integer, got ") + type_name(node));
  return *node.value<std::int64_t>();
}

bool TomlTableReader::boolean(const toml::node& node, const std::string& key) const {
  if (!node.is_boolean()) fail(&node, key, std::string("expected true or false, got ") + type_name(node));
  return *node.value<bool>();
}

std::int64_t TomlTableReader::integerOr(const std::string& key, std::int64_t lo, std::int64_t hi,
                                        std::int64_t fallback) {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const std::int64_t v = integer(*n, key);
  if (v < lo || v > hi)
    fail(n, key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::to_string(v));
  return v;
}

bool TomlTableReader::booleanOr(const std::string& key, bool fallback) {
  const toml::node* n = find(key);
  if (!n) return fallback;
  return boolean(*n, key);
}

std::string TomlTableReader::string(const toml::node& node, const std::string& key) const {
  if (!node.is_string()) fail(&node, key, std::string("expected a string, got ") + type_name(node));
  return *node.value<std::string>();
}

std::string TomlTableReader::string(const std::string& key) { return string(require(key), key); }

std::vector<std::string> TomlTableReader::stringsOr(const std::string& key, const std::vector<std::string>& fallback) {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a) fail(n, key, std::string("expected an array of strings, got ") + type_name(*n));
  std::vector<std::string> v;
  for (size_t i = 0; i < a->size(); ++i)
    v.push_back(string(*a->get(i), indexed(key, i)));
  return v;
}

TomlTableReader TomlTableReader::table(const toml::node& node, const std::string& key) {
  if (!node.is_table()) fail(&node, key, std::string("expected a table, got ") + type_name(node));
  return TomlTableReader(*node.as_table(), file_, dotted(key), locations_);
}

TomlTableReader TomlTableReader::table(const std::string& key) { return table(require(key), key); }

std::optional<TomlTableReader> TomlTableReader::optionalTable(const std::string& key) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  return table(*n, key);
}

void TomlTableReader::noUnknownKeys() const {
  // The keys looked up are the ones the table knows: the closest are suggested.
  const std::vector<std::string> known(used_.begin(), used_.end());
  for (auto&& [k, v] : table_)
    if (!used_.count(std::string(k.str())))
      failAt(k.source(), std::string(k.str()), "unknown key" + suggestion(std::string(k.str()), known));
}

std::string TomlTableReader::dotted(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

}  // namespace gsp
