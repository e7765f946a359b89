#include "json_input.h"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace gsp::app {

namespace {

// The parser's message quotes the bytes it last read, which may be invalid
// UTF-8; the command then puts the message in a JSON answer, whose dump()
// throws on invalid UTF-8 (found by fuzz_dynamics_json). Bytes outside
// printable ASCII are written as \xNN.
std::string printable(const std::string& s) {
  static const char* const hex = "0123456789abcdef";
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// A SAX pass that only tracks each open object's keys: the DOM parser keeps
// the last of two equal keys without a word.
class DuplicateKeyFinder : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string duplicate;  // the first key seen twice in one object

  bool start_object(std::size_t) override {
    keys_.emplace_back();
    return true;
  }
  bool end_object() override {
    keys_.pop_back();
    return true;
  }
  bool key(string_t& k) override {
    if (!keys_.back().insert(k).second) {
      duplicate = k;
      return false;  // stops the pass
    }
    return true;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  std::vector<std::set<std::string>> keys_;
};

}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& source) {
  try {
    DuplicateKeyFinder finder;
    nlohmann::json::sax_parse(text, &finder);
    if (!finder.duplicate.empty())
      throw InputError(source + ": the key \"" + printable(finder.duplicate) + "\" is given twice in one object");
    nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object()) throw InputError(source + ": expected a JSON object");
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source + ": not valid JSON (" + printable(e.what()) + ")");
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond double's range (1e400): the parser throws this, not a
    // parse_error; uncaught it ended gsp dynamics with abort() (found by
    // fuzz_dynamics_json).
    throw InputError(source + ": a number is out of range (" + printable(e.what()) + ")");
  }
}

std::string requireString(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key)) throw InputError("missing key \"" + key + "\"");
  if (!j[key].is_string()) throw InputError("\"" + key + "\" must be a string");
  return j[key].get<std::string>();
}

Eigen::VectorXd requireVector(const nlohmann::json& j, const std::string& key, int size, double max_abs,
                              const char* unit) {
  if (!j.contains(key))
    throw InputError("missing key \"" + key + "\" (an array of " + std::to_string(size) + " numbers)");
  const nlohmann::json& a = j[key];
  if (!a.is_array()) throw InputError("\"" + key + "\" must be an array of " + std::to_string(size) + " numbers");
  if (static_cast<int>(a.size()) != size)
    throw InputError("\"" + key + "\" has " + std::to_string(a.size()) + " entries, expected " + std::to_string(size));
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) {
    if (!a[k].is_number()) throw InputError("\"" + key + "\"[" + std::to_string(k) + "] is not a number");
    v[k] = a[k].get<double>();
    if (!std::isfinite(v[k])) throw InputError("\"" + key + "\"[" + std::to_string(k) + "] is not finite");
    if (!(std::abs(v[k]) <= max_abs))
      throw InputError(fmt::format("\"{}\"[{}] = {:g} is outside +-{:g} ({})", key, k, v[k], max_abs, unit));
  }
  return v;
}

void rejectUnknownKeys(const nlohmann::json& j, std::initializer_list<const char*> allowed) {
  const std::set<std::string> ok(allowed.begin(), allowed.end());
  for (const auto& item : j.items())
    if (!ok.count(item.key())) throw InputError("unknown key \"" + printable(item.key()) + "\"");
}

}  // namespace gsp::app
