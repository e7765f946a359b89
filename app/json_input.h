// Reading the JSON requests of the gsp command, with errors that name the key.
#pragma once

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <stdexcept>
#include <string>

namespace gsp::app {

// Bad input from the user: the command prints the message and exits with 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An object; a syntax error, a number beyond double's range or a key given
// twice in one object (nlohmann keeps the last silently) is an InputError.
nlohmann::json parseJson(const std::string& text, const std::string& source);

std::string requireString(const nlohmann::json& j, const std::string& key);

// A numeric array of exactly `size` finite entries, each within
// +-`max_abs` (in `unit`, for the message).
Eigen::VectorXd requireVector(const nlohmann::json& j, const std::string& key, int size, double max_abs,
                              const char* unit);

// Fails when the object has keys other than `allowed`.
void rejectUnknownKeys(const nlohmann::json& j, std::initializer_list<const char*> allowed);

}  // namespace gsp::app
