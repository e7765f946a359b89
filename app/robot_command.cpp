#include "robot_command.h"

#include "gsp/printable_text.h"
#include "gsp/robot_file.h"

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
