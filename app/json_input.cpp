#include "json_input.h"

#include <cmath>
#include <set>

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

}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& source) {
  try {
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

Eigen::VectorXd requireVector(const nlohmann::json& j, const std::string& key, int size) {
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
  }
  return v;
}

void rejectUnknownKeys(const nlohmann::json& j, std::initializer_list<const char*> allowed) {
  const std::set<std::string> ok(allowed.begin(), allowed.end());
  for (const auto& item : j.items())
    if (!ok.count(item.key())) throw InputError("unknown key \"" + item.key() + "\"");
}

}  // namespace gsp::app
