// gsp: the command-line front end (dynamics, kinematics, ship motion and the
// paper's scenario). Run `gsp --help` for units and frames.
#include "dynamics_command.h"
#include "flag_checks.h"
#include "kinematics_commands.h"
#include "operability_command.h"
#include "robot_command.h"
#include "sensitivity_command.h"
#include "ship_motion_command.h"
#include "simulate_command.h"
#include "terminal_safe_output.h"
#include "version.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>
#include <string>

namespace {

bool isSubcommand(const CLI::App& app, const char* name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->check_name(name)) return true;
  return false;
}

std::string subcommandList(const CLI::App& app) {
  std::string list;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    list += (list.empty() ? "" : ", ") + sub->get_name();
  return list;
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "gsp: dynamics and control of a dual-stage Gough-Stewart platform (E1500 below, M600 above).\n"
      "Units are SI (m, kg, s, N, rad) unless a flag says deg. Frames: the world is inertial, z up,\n"
      "gravity (0, 0, -9.81); a plate pose is (x, y, z, alpha, beta, gamma) in its base frame with\n"
      "R = Rx(alpha) Ry(beta) Rz(gamma); stage 2's base is plate 1 (docs/model.md)."};
  app.set_version_flag("--version", gsp::studies::versionText());
  app.require_subcommand(0, 1);  // none given is answered below, with the list
  gsp::app::addSimulateCommand(app);
  gsp::app::addShipMotionCommand(app);
  gsp::app::addKinematicsCommands(app);
  gsp::app::addDynamicsCommand(app);
  gsp::app::addOperabilityCommand(app);
  gsp::app::addSensitivityCommand(app);
  gsp::app::addRobotCommand(app);
  gsp::app::checkNumericFlags(app);
  if (argc > 1 && argv[1][0] != '-' && !isSubcommand(app, argv[1])) {
    std::cerr << "gsp: unknown subcommand \"" << argv[1] << "\"; the subcommands are " << subcommandList(app)
              << " (gsp --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) {
      std::cerr << "gsp: a subcommand is required: " << subcommandList(app) << " (gsp --help)\n";
      return 2;
    }
  } catch (const CLI::ParseError& e) {
    // app.exit prints the message (help to stdout, errors to stderr). CLI11
    // numbers its flag errors 105 to 109; the subcommands document 2 for any
    // bad input, and their own 2 and 3 pass through.
    const int code = app.exit(e);
    return code == 0 || code == 2 || code == 3 ? code : 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "gsp: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    // A failure no subcommand words itself (a filesystem error while
    // writing, say): a message and exit 3, the documented code of a run that
    // failed, not abort().
    std::cerr << "gsp: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const gsp::app::TerminalSafeOutput terminal_safe;
    const int code = run(argc, argv);
    // What went to stdout is the result: a full disk or a closed pipe
    // under it is a failure, not exit 0 with half an answer.
    if (!std::cout.flush()) {
      std::cerr << "gsp: writing the output to stdout failed\n";
      return 3;
    }
    return code;
  } catch (...) {
    // Only setting up the command line can get here (out of memory):
    // run() answers everything else itself.
    return 3;
  }
}
