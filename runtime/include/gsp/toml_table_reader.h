// The one reader of TOML tables behind robot files (robot_file.cpp) and
// the studies' option files (studies/option_file.h): type, size and
// finiteness checks, and every problem reported as
// "file:line:column: dotted.key: problem". Every key read is marked, so that
// the keys left over are reported as unknown. Installed with the runtime;
// whoever includes it needs toml++ (Debian's libtomlplusplus-dev).
#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gsp {

// A problem with a TOML file; each kind of file rethrows it as its own
// error (RobotFileError, ScenarioFileError).
class TomlInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses `text`; a syntax error is a TomlInputError at its place.
toml::table parseToml(std::string_view text, const std::string& source_name);

class TomlTableReader {
 public:
  // `path` is the table's dotted key ("" at the top). With `locations`, the
  // place of every value found ("file:line:column" of its key) is recorded
  // by dotted key, so later checks can point at the line that set it.
  TomlTableReader(const toml::table& table, std::string file, std::string path = "",
                  std::map<std::string, std::string>* locations = nullptr);

  // At the node, or at the table when null.
  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& problem) const;
  // At the key's own place (its line and first column), or at the table.
  [[noreturn]] void failAtKey(const std::string& key, const std::string& problem) const;

  const toml::node* find(const std::string& key);     // null when absent
  const toml::node& require(const std::string& key);  // "missing" when absent

  // A finite number; an integer is taken as one.
  double number(const toml::node& node, const std::string& key) const;
  double number(const std::string& key);
  double numberOr(const std::string& key, double fallback);
  // An array of numbers of one of the allowed sizes.
  std::vector<double> numbers(const toml::node& node, const std::string& key,
                              std::initializer_list<size_t> sizes) const;
  Eigen::Vector3d vector3(const toml::node& node, const std::string& key) const;
  // An integer, a boolean, a string at a node (the option files' rows read each value so).
  std::int64_t integer(const toml::node& node, const std::string& key) const;
  bool boolean(const toml::node& node, const std::string& key) const;
  std::string string(const toml::node& node, const std::string& key) const;
  // An integer in lo..hi.
  std::int64_t integerOr(const std::string& key, std::int64_t lo, std::int64_t hi, std::int64_t fallback);
  bool booleanOr(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::vector<std::string> stringsOr(const std::string& key, const std::vector<std::string>& fallback);

  TomlTableReader table(const std::string& key);
  std::optional<TomlTableReader> optionalTable(const std::string& key);

  // Every key of the table must have been read; the first other is reported at its key.
  void noUnknownKeys() const;

 private:
  [[noreturn]] void failAt(const toml::source_region& region, const std::string& key, const std::string& problem) const;
  std::string dotted(const std::string& key) const;
  TomlTableReader table(const toml::node& node, const std::string& key);

  const toml::table& table_;
  std::string file_, path_;
  std::map<std::string, std::string>* locations_;
  std::set<std::string> used_;
};

// Parses `text` and reads its top table with `read(TomlTableReader&)`; a
// problem in either is thrown as Error, the kind of file's own error type.
template <class Error, class Read>
void readTomlText(std::string_view text, const std::string& source_name, Read&& read,
                  std::map<std::string, std::string>* locations = nullptr) {
  try {
    const toml::table root = parseToml(text, source_name);
    TomlTableReader top(root, source_name, "", locations);
    read(top);
  } catch (const TomlInputError& e) {
    throw Error(e.what());
  }
}

}  // namespace gsp
