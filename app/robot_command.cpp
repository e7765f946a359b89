#include "robot_command.h"

#include "gsp/printable_text.h"
#include "gsp/leg_drives.h"
#include "gsp/robot_file.h"
#include "run_metrics.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace gsp::app {

namespace {

struct Check {
  std::vector<std::string> robots;
  bool strict_inertia = false;
};

// The robot's drives as the runs would simulate them (--actuators robot):
// the force a leg breaks loose at, and the longest RK4 step its friction
// band allows (gsp/leg_drives.h), standing on a still base.
void print_drives(const RobotDescription& r) {
  const DualStageModel alone = makeDeckModel(makeStageModel(r), Transform{});
  fmt::print("  drives (simulated with --actuators robot): {}\n", studies::describeDrive(alone.upper));
  const LegActuator& a = r.actuators[0];
  if (!a.hasFriction()) return;
  int leg = -1;
  const double stiffness = frictionStepLimit(alone, 1e-3, leg);
  fmt::print(
      "  a leg breaks loose at {:.4g} N (the friction law's peak; breakaway {:g} N); its friction band allows "
      "RK4 steps up to {:.3g} ms\n",
      breakawayForce(a), a.breakaway, 2.0 / stiffness);
}

// Each robot's findings; with --strict-inertia any finding is exit 2.
void run(const Check& c) {
  const std::vector<std::string> robots = c.robots.empty() ? shippedRobotNames() : c.robots;
  size_t findings = 0;
  for (const std::string& name : robots) {
    RobotDescription r;
    try {
      r = loadRobot(name);
    } catch (const RobotFileError& e) {
      std::cerr << "gsp robot check: " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(2);
    }
    fmt::print("{} ({}, {}): {}\n", printable(r.name), printable(r.source), r.text_sha256,
               r.warnings.empty() ? "no findings"
                                  : fmt::format("{} finding{}", r.warnings.size(), r.warnings.size() == 1 ? "" : "s"));
    for (const std::string& w : r.warnings)
      fmt::print("  - {}\n", printable(w));
    findings += r.warnings.size();
    if (r.has_actuators) print_drives(r);
  }
  if (c.strict_inertia && findings) {
    std::cerr << fmt::format("gsp robot check: {} finding{} (--strict-inertia)\n", findings, findings == 1 ? "" : "s");
    throw CLI::RuntimeError(2);
  }
}

}  // namespace

void addRobotCommand(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Robot files: check one, or the shipped robots.");
  robot->require_subcommand(1);
  auto c = std::make_shared<Check>();
  auto* check = robot->add_subcommand(
      "check",
      "A robot's findings: what its file states that no real body has (an inertia tensor that breaks the triangle\n"
      "inequality). The shipped robots' are the published data's, stated here and in docs/model.md rather than at\n"
      "every run; a robot file's are also warned by each command that loads it. Exit codes: 0 checked (whatever\n"
      "the findings), 2 a file that cannot be read or, with --strict-inertia, any finding.");
  check->add_option("robots", c->robots, "shipped robot names or robot files; default: every shipped robot");
  check->add_flag("--strict-inertia", c->strict_inertia, "exit 2 when a robot has a finding");
  check->callback([c] { run(*c); });
}

}  // namespace gsp::app
