// Rows that several studies' tables share (simulate, operability,
// sensitivity): a robot, the crests of the sea, the mounting, the lever arm
// and a set scale, each one definition of its words, unit and range.
#pragma once

#include "option_rows.h"
#include "simulate_options.h"

#include "gsp/robot_file.h"
#include "gsp/ship_motion.h"

#include <filesystem>
#include <string>

namespace gsp::studies {

// A written file reads the same from anywhere: the files it names as absolute paths.
inline std::string absolutePath(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

// A robot: a shipped name, or a file relative to the file that names it.
template <class O>
OptionRow<O> robotRow(std::string key, std::string flag, std::string O::*field, std::string help) {
  OptionRow<O> row = textRow<O>(
      std::move(key), std::move(flag), field, std::move(help),
      [](const std::string& directory, const std::string& text) { return pathFromInputFile(directory, text, true); });
  row.format = [field](const O& o) {
    return std::vector<std::string>{namesARobotFile(o.*field) ? absolutePath(o.*field) : o.*field};
  };
  return row;
}

// An input file, relative to the file that names it and written back as an
// absolute path; empty (not written) when not given.
template <class O>
OptionRow<O> inputFileRow(std::string key, std::string flag, std::string O::*field, std::string help) {
  OptionRow<O> row = textRow<O>(
      std::move(key), std::move(flag), field, std::move(help),
      [](const std::string& directory, const std::string& text) { return pathFromInputFile(directory, text, false); },
      true);
  row.format = [field](const O& o) {
    return (o.*field).empty() ? std::vector<std::string>{} : std::vector<std::string>{absolutePath(o.*field)};
  };
  return row;
}

// The spreading exponent s of cos^(2s) (gsp/ship_motion.h), short-crested only.
template <class O>
OptionRow<O> spreadingRow(std::string key, double O::*field) {
  return numberRow<O>(std::move(key), "--spreading", field, openLow(0, ShipOptionRanges::kMaxSpreading), "",
                      "spreading exponent s of cos^(2s), short-crested only");
}

// A vessel's RAO table instead of the closed-form frigate (gsp/vessel_rao.h).
template <class O>
OptionRow<O> vesselRow(std::string key, std::string O::*field) {
  return inputFileRow<O>(std::move(key), "--vessel", field,
                         "the ship's responses from a vessel's RAO table instead of the closed-form frigate: a vessel "
                         "file (TOML naming a WAMIT .4 or a CSV table) or a CSV RAO table (vessels/README.md; zero "
                         "speed)");
}

// Integral action's gains (gsp/controller.h, integrateErrors): the paper's
// law's, per stage (N/(m s)), and computed torque's, both stages (1/s^3).
template <class O>
OptionRow<O> paperIntegralRow(std::string key, std::string flag, double O::*field, int stage) {
  return numberRow<O>(std::move(key), std::move(flag), field, closed(0, 1e8), "N/(m s)",
                      stage == 1 ? "paper's law integral gain K_I, stage 1 (and N m/(rad s)); 0: none. On the "
                                   "coupled plant its integral starts with the M600's weight, which the law's "
                                   "gravity term leaves out"
                                 : "paper's law integral gain K_I, stage 2; 0: none");
}

template <class O>
OptionRow<O> computedTorqueIntegralRow(std::string key, double O::*field) {
  return numberRow<O>(std::move(key), "--ct-ki", field, closed(0, 1e9), "1/s^3",
                      "computed-torque integral gain K_I, both stages, below K_P K_D (where the error's loop "
                      "e''' + K_D e'' + K_P e' + K_I e = 0 is stable); 0: none");
}

// Routh-Hurwitz on computed torque's error polynomial s^3 + K_D s^2 + K_P s
// + K_I (its loop on its own model): what is wrong with K_I, or empty.
inline std::string computedTorqueIntegralProblem(double kp, double kd, double ki) {
  if (ki == 0 || ki < kp * kd) return "";
  return "K_I = " + numberWords(ki) +
         " 1/s^3 makes computed torque's loop unstable: it must be below K_P K_D = " + numberWords(kp * kd) + " 1/s^3";
}

// Computed torque's friction compensation, --friction-compensation.
template <class O>
OptionRow<O> frictionCompensationRow(std::string key, FrictionCompensation O::*field) {
  return choiceRow<O, FrictionCompensation>(
      std::move(key), "--friction-compensation", field,
      {{"none", FrictionCompensation::none},
       {"desired", FrictionCompensation::desired},
       {"measured", FrictionCompensation::measured}},
      "computed torque adds its robots' drive friction (--actuators robot) at the legs' desired rates "
      "(feedforward), at their measured rates, or none");
}

// --out, a study's output directory: any text; whether it can be one is the
// study's to say when it writes (its path and the system's reason).
template <class O>
OptionRow<O> outDirectoryRow(std::string O::*field) {
  OptionRow<O> row = textRow<O>("", "--out", field, "output directory");
  row.parse = [field](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 1, "one directory");
    o.*field = t[0];
  };
  return row;
}

// --strict-inertia: an inertia tensor that breaks the triangle inequality
// (the shipped robots' known findings among them) is an error.
template <class O>
OptionRow<O> strictInertiaRow(std::string key, bool O::*field) {
  return flagRow<O>(std::move(key), "--strict-inertia", field,
                    "refuse a robot whose inertia tensor breaks the triangle inequality (no real body has it; the "
                    "shipped robots' published data do: gsp robot check) instead of warning about a robot file's");
}

// What the controllers are fed, --state: "estimated" or "exact".
template <class O>
OptionRow<O> stateRow(std::string key, StateSource O::*field, std::string help) {
  return choiceRow<O, StateSource>(std::move(key), "--state", field,
                                   {{"estimated", StateSource::estimated}, {"exact", StateSource::exact}},
                                   std::move(help));
}

// The legs' drives, --actuators: "none" or "robot".
template <class O>
OptionRow<O> actuatorsRow(std::string key, Actuators O::*field) {
  return choiceRow<O, Actuators>(
      std::move(key), "--actuators", field, {{"none", Actuators::none}, {"robot", Actuators::robot}},
      "the legs' drives: none (ideal force sources, the paper's legs) or robot (each robot file's [actuator] table: "
      "reflected inertia, friction, force loop and torque-speed curve; the shipped robots' values are assumed, "
      "docs/model.md section 5)");
}

// The simulated plant's robot where it is not the controllers': empty (not
// written) when it is.
template <class O>
OptionRow<O> plantRobotRow(std::string key, std::string flag, std::string O::*field, std::string help) {
  OptionRow<O> row = robotRow<O>(std::move(key), std::move(flag), field, std::move(help));
  row.default_words = "the controllers' robot";
  const auto written = row.format;
  row.format = [field, written](const O& o) { return (o.*field).empty() ? std::vector<std::string>{} : written(o); };
  return row;
}

// The crests ("long", "short"), --short-crested.
template <class O>
OptionRow<O> crestsRow(std::string key, Crests O::*field, std::string help) {
  OptionRow<O> row =
      choiceRow<O, Crests>(std::move(key), "--short-crested", field,
                           {{"long", Crests::long_crested}, {"short", Crests::short_crested}}, std::move(help));
  row.switch_on = "short";
  row.switch_off = "long";
  return row;
}

// lab or deck, --mounting.
template <class O>
OptionRow<O> mountingRow(std::string key, Mounting O::*field, std::string help) {
  return choiceRow<O, Mounting>(std::move(key), "--mounting", field, mountingWords(), std::move(help));
}

// The deck's lever arm, x,y,z (m), --lever-arm.
template <class O>
OptionRow<O> leverArmRow(std::string key, std::vector<double> O::*field) {
  using L = SimulateLimits;
  return numbersRow<O>(std::move(key), "--lever-arm", field, 3, false, closed(-L::kMaxLeverArm, L::kMaxLeverArm), "m",
                       "3 numbers, x,y,z (m)",
                       "deck: the upper stage's base in the ship frame, x,y,z (m; x forward, y to port, z up, from "
                       "midships at the waterline)");
}

// A set scale of the ship's motion in plate 1's reference: one number for
// both, or translations and rotations; a study of cases at a set scale
// refuses "auto" in words.
template <class O>
OptionRow<O> setScaleRow(std::string key, double O::*translations, double O::*rotations, std::string help) {
  OptionRow<O> row;
  row.key = std::move(key);
  row.flag = "--scale";
  row.type = ValueType::number_or_text;
  row.max_tokens = 2;
  const Range r = closed(0, SimulateLimits::kMaxScale);
  row.range = r.words();
  row.help = std::move(help);
  row.parse = [=](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 2, "a number, or translations,rotations");
    for (const std::string& token : t)
      if (token == "auto") throw OptionValueError("these cases run at a set scale (a number, or two), not auto");
    o.*translations = parseNumberIn(t[0], r, "");
    o.*rotations = parseNumberIn(t.back(), r, "");
  };
  row.format = [=](const O& o) {
    if (o.*translations == o.*rotations) return std::vector<std::string>{exactNumber(o.*translations)};
    return std::vector<std::string>{exactNumber(o.*translations), exactNumber(o.*rotations)};
  };
  row.copy = [=](const O& from, O& to) {
    to.*translations = from.*translations;
    to.*rotations = from.*rotations;
  };
  return row;
}

}  // namespace gsp::studies
