// gsp: the command-line front end (dynamics, kinematics, ship motion and the
// paper's scenario). Run `gsp --help` for units and frames.
#include "dynamics_command.h"
#include "excite_command.h"
#include "flag_checks.h"
#include "identify_command.h"
#include "kinematics_commands.h"
#include "operability_command.h"
#include "replay_command.h"
#include "robot_command.h"
#include "robustness_command.h"
#include "sensitivity_command.h"
#include "ship_motion_command.h"
#include "simulate_command.h"
#include "terminal_safe_output.h"
#include "version.h"

#include "gsp/closest_names.h"
#include "gsp/printable_text.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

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

// The long flags of one command, as typed ("--duration").
std::vector<std::string> long_flags(const CLI::App& command) {
  std::vector<std::string> flags;
  for (const CLI::Option* option : command.get_options())
    for (const std::string& name : option->get_lnames())
      flags.push_back("--" + name);
  return flags;
}

// "-x", "--name" or "--name=value"; not "-5" (a negative number) nor "-".
bool looks_like_a_flag(const std::string& arg) {
  return arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])) && arg[1] != '.';
}

// The command whose arguments CLI11 left over: the top level's are checked
// first, then the subcommand's (CLI11's own order); null when none has any.
const CLI::App* command_with_extras(const CLI::App& app) {
  if (!app.remaining().empty()) return &app;
  for (const CLI::App* sub : app.get_subcommands())
    if (!sub->remaining().empty()) return sub;
  return nullptr;
}

// What is wrong with one leftover flag of `command`: the closest valid long
// flags, or, before the subcommand, that it is the subcommand's.
std::string unknown_flag(const std::string& arg, const CLI::App& app, const CLI::App& command) {
  const std::string name = arg.substr(0, arg.find('='));  // --name=value: the name is what was mistyped
  std::string problem = "unknown flag " + gsp::printable(name);
  if (&command == &app)
    for (const CLI::App* sub : app.get_subcommands())
      for (const std::string& flag : long_flags(*sub))
        if (flag == name)
          return problem + " (a flag of gsp " + sub->get_name() + ": give it after " + sub->get_name() + ")";
  return problem + gsp::suggestion(name, long_flags(command));
}

// CLI11's bare "The following arguments were not expected: ..." in the
// user's terms: each unknown flag with the closest valid ones of the
// command being parsed, each stray word quoted. Words after an unknown flag
// are taken as its values (a flag such as --goal takes several), not named.
std::string extras_message(const CLI::App& app, const CLI::App& command) {
  const std::string name = &command == &app ? "gsp" : "gsp " + command.get_name();
  std::string problems;
  bool after_unknown_flag = false;
  for (const std::string& arg : command.remaining()) {
    std::string problem;
    if (looks_like_a_flag(arg)) {
      problem = unknown_flag(arg, app, command);
      after_unknown_flag = true;
    } else if (!after_unknown_flag) {
      problem = "unexpected argument \"" + gsp::printable(arg) + "\"";
    }
    if (!problem.empty()) problems += (problems.empty() ? "" : ", ") + problem;
  }
  return name + ": " + problems + "; " + name + " --help lists " +
         (&command == &app ? "the flags and the subcommands" : "the flags");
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
  gsp::app::addReplayCommand(app);
  gsp::app::addOperabilityCommand(app);
  gsp::app::addSensitivityCommand(app);
  gsp::app::addRobustnessCommand(app);
  gsp::app::addRobotCommand(app);
  gsp::app::addExciteCommand(app);
  gsp::app::addIdentifyCommand(app);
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
  } catch (const CLI::ExtrasError& e) {
    if (const CLI::App* command = command_with_extras(app)) {
      std::cerr << extras_message(app, *command) << "\n";
      return 2;
    }
    app.exit(e);
    return 2;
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
