#include "dynamics_command.h"

#include "dynamics_evaluation.h"
#include "json_input.h"
#include "gsp/printable_text.h"
#include "text_output.h"

#include "gsp/input_file.h"
#include "gsp/robot_file.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

namespace gsp::app {

using namespace gsp::studies;  // the words of poses and matrices

namespace {

RobotDescription load_robot(const std::string& key, const std::string& name) {
  // The file system would read the name only up to the NUL, another file's
  // name, and a message quoting it would end there.
  if (name.find('\0') != std::string::npos)
    throw InputError("\"" + key + "\": \"" + printable(name) + "\": the name holds a NUL byte");
  try {
    return loadRobot(name);
  } catch (const RobotFileError& e) {
    throw InputError("\"" + key + "\": " + e.what());
  }
}

std::string optionalString(const nlohmann::json& j, const std::string& key, const std::string& fallback) {
  return j.contains(key) ? requireString(j, key) : fallback;
}

struct Request {
  DynamicsMode mode = DynamicsMode::kForward;
  std::string given_key, answer_key;  // "U" and "pdd", in the mode's order
};

// The ranges the help states: beyond them no machine of this kind moves, and
// products of the model's terms could overflow double.
constexpr double kMaxPose = 100;          // m, rad
constexpr double kMaxRate = 100;          // m/s, rad/s
constexpr double kMaxAcceleration = 1e5;  // m/s^2, rad/s^2
constexpr double kMaxLegForce = 1e8;      // N

Eigen::VectorXd requireGiven(const nlohmann::json& j, const Request& q, int size) {
  return q.mode == DynamicsMode::kForward ? requireVector(j, "U", size, kMaxLegForce, "N")
                                          : requireVector(j, "pdd", size, kMaxAcceleration, "m/s^2, rad/s^2");
}

// Every number printed is finite: a NaN or Inf from inputs within their
// ranges (an extreme robot file) is a numerical failure (exit 3), not output.
void requireFinite(const DynamicsResult& r, const Request& q) {
  const auto fail = [&](const char* what) {
    throw WorkspaceError(std::string("the result ") + what +
                         " is not finite (NaN or Inf) for this \"p\", \"pd\" and \"" + q.given_key +
                         "\": the robot's numbers or the inputs are too large for double");
  };
  if (!r.answer.allFinite()) fail(q.answer_key == "U" ? "U" : "p''");
  if (!r.Mbar.allFinite()) fail("Mbar");
  if (!r.Jd.allFinite()) fail("J_d");
  if (!r.gravity_U.allFinite()) fail("gravity U");
}

Request parseMode(const nlohmann::json& j) {
  const std::string mode = requireString(j, "mode");
  if (mode != "forward" && mode != "inverse")
    throw InputError("\"mode\" must be \"forward\" or \"inverse\", got \"" + printable(mode) + "\"");
  Request r;
  r.mode = mode == "forward" ? DynamicsMode::kForward : DynamicsMode::kInverse;
  r.given_key = mode == "forward" ? "U" : "pdd";
  r.answer_key = mode == "forward" ? "pdd" : "U";
  return r;
}

// `legs`: the leg lengths' text, each stage beside its own stroke.
std::string resultText(const std::string& title, const Request& q, const Eigen::VectorXd& p, const DynamicsResult& r,
                       const std::string& legs) {
  std::string s = fmt::format("{} at p = {}\n", title, poseText(p));
  s += q.mode == DynamicsMode::kForward ? accelerationText("p''", r.answer) : legForceText("U", r.answer);
  s += legs;
  s += legForceText("gravity U (holds the pose still)", r.gravity_U);
  s += matrixText("J_d (dd/dp, m/m and m/rad)", r.Jd);
  s += matrixText("Mbar (kg, kg m, kg m^2)", r.Mbar);
  return s;
}

nlohmann::ordered_json resultJson(const std::string& system, const Request& q, const DynamicsResult& r) {
  nlohmann::ordered_json o;
  o["system"] = system;
  o[q.answer_key] = vectorJson(r.answer);
  o["legs"] = vectorJson(r.legs);
  o["Jd"] = matrixJson(r.Jd);
  o["Mbar"] = matrixJson(r.Mbar);
  o["gravity_U"] = vectorJson(r.gravity_U);
  return o;
}

std::string runStage(const nlohmann::json& j, const Request& q, const std::string& system, bool json) {
  rejectUnknownKeys(j, {"system", "mode", "p", "pd", q.given_key.c_str()});
  const StageModel m = makeStageModel(load_robot("system", system));
  const Vector6d p = requireVector(j, "p", 6, kMaxPose, "m, rad"),
                 pd = requireVector(j, "pd", 6, kMaxRate, "m/s, rad/s");
  const Vector6d given = requireGiven(j, q, 6);
  const DynamicsResult r = evaluateStage(m, q.mode, p, pd, given);
  requireFinite(r, q);
  if (json) return resultJson(m.robot.name, q, r).dump(2) + "\n";
  return resultText(m.robot.name + (q.mode == DynamicsMode::kForward ? " forward" : " inverse") + " dynamics", q, p, r,
                    legLengthText("legs", r.legs, m.leg_min, m.leg_max));
}

// The dual stage: p = (p1 in the world, p2 on plate 1), 12 entries each.
std::string runDual(const nlohmann::json& j, const Request& q, bool json) {
  rejectUnknownKeys(j, {"system", "lower", "upper", "model", "mode", "p", "pd", q.given_key.c_str()});
  const std::string model = optionalString(j, "model", "coupled");
  if (model != "coupled" && model != "decoupled")
    throw InputError("\"model\" must be \"coupled\" or \"decoupled\", got \"" + printable(model) + "\"");
  const StageModel lower = makeStageModel(load_robot("lower", optionalString(j, "lower", "E1500")));
  const StageModel upper = makeStageModel(load_robot("upper", optionalString(j, "upper", "M600")));
  DualStageModel m;
  try {
    m = makeDualStageModel(lower, upper);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("\"lower\" and \"upper\": ") + e.what());
  }
  const Vector12d p = requireVector(j, "p", 12, kMaxPose, "m, rad"),
                  pd = requireVector(j, "pd", 12, kMaxRate, "m/s, rad/s");
  const Vector12d given = requireGiven(j, q, 12);
  const DynamicsResult r = evaluateDualStage(m, model == "coupled", q.mode, p, pd, given);
  requireFinite(r, q);
  const std::string name = lower.robot.name + " + " + upper.robot.name;
  if (json) {
    nlohmann::ordered_json o = resultJson(name, q, r);
    o["model"] = model;
    return o.dump(2) + "\n";
  }
  return resultText(name + " " + model + (q.mode == DynamicsMode::kForward ? " forward" : " inverse") +
                        " dynamics (stage 1 first; p2 on plate 1)",
                    q, p, r,
                    legLengthText(lower.robot.name + " legs", r.legs.head(6), lower.leg_min, lower.leg_max) +
                        legLengthText(upper.robot.name + " legs", r.legs.tail(6), upper.leg_min, upper.leg_max));
}

}  // namespace

CommandResult runDynamics(const std::string& request, bool json) {
  CommandResult result;
  try {
    const nlohmann::json j = parseJson(request, "request");
    const Request q = parseMode(j);
    const std::string system = requireString(j, "system");
    result.out = system == "dual" ? runDual(j, q, json) : runStage(j, q, system, json);
  } catch (const InputError& e) {
    result.exit_code = 2;
    result.err = std::string("gsp dynamics: ") + e.what() + "\n";
  } catch (const WorkspaceError& e) {
    result.exit_code = 3;
    result.err = std::string("gsp dynamics: ") + e.what() + "\n";
  }
  // replace: a message may quote a robot file's bytes that are not UTF-8.
  if (result.exit_code && json)
    result.out =
        nlohmann::json{{"error", result.err}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  return result;
}

void addDynamicsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "dynamics",
      "Evaluate one stage's dynamics at a state read as JSON on stdin:\n"
      "  {\"system\": \"E1500\"|\"M600\"|<robot file>, \"mode\": \"forward\"|\"inverse\",\n"
      "   \"p\": [6], \"pd\": [6], \"U\": [6] (forward) or \"pdd\": [6] (inverse)}\n"
      "p = plate pose in the base frame: x, y, z (m), alpha, beta, gamma (rad), R = Rx Ry Rz;\n"
      "pd, pdd its first and second time derivatives; U = leg forces (N, + extends).\n"
      "Ranges: |p| <= 100, |pd| <= 100, |pdd| <= 1e5 (each entry, SI), |U| <= 1e8 N; every key once;\n"
      "at most 16 MiB on stdin.\n"
      "Prints p'' or U, the leg lengths (m), J_d, Mbar and the leg forces that hold p still.\n"
      "\"system\": \"dual\" evaluates the dual stage in 12 plate coordinates, stage 1 first:\n"
      "  p = (plate 1 in the world, plate 2 in its base frame on plate 1), and U, pd, pdd alike;\n"
      "  optional \"lower\" (default \"E1500\"), \"upper\" (default \"M600\"): robot names or files;\n"
      "  optional \"model\": \"coupled\" (default, docs/model.md section 6) or \"decoupled\" (paper eq. 31).\n"
      "Exit codes: 0 done, 2 bad input, 3 outside the workspace or a numerical failure.");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "print JSON instead of text");
  cmd->callback([json] {
    std::string problem;
    const std::optional<std::string> request = readBoundedStream(std::cin, kMaxTextFileBytes, problem);
    if (!request) {
      std::cerr << "gsp dynamics: the request on stdin: " << problem << "\n";
      throw CLI::RuntimeError(2);
    }
    const CommandResult r = runDynamics(*request, *json);
    std::cout << r.out;
    std::cerr << r.err;
    if (r.exit_code) throw CLI::RuntimeError(r.exit_code);
  });
}

}  // namespace gsp::app
