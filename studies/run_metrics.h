// A `gsp simulate` run's metrics as metrics.json holds them: its status
// ("workable", or "not workable" with the first limit it reached: time,
// cause, code, stage, leg, value, limit), each stage's tracking errors and
// leg forces (on the deck stage 2's only), the compensation rates (overall,
// and per axis of plate 2's goal frame against its motion uncompensated:
// compensation_per_axis.x.motion_ratio below 1 is compensation, above 1
// amplification), the saturated commands and the controller's faults. The CLI writes it; the
// Python module hands the same object to Python.
#pragma once

#include "gsp/dual_stage.h"
#include "gsp/simulation.h"

#include <nlohmann/json.hpp>

#include <string>

namespace gsp::studies {

// The axes of plate 2's goal frame, as metrics.json and the report name them.
inline constexpr const char* kGoalAxisNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

nlohmann::ordered_json metricsJson(const SimulationResult& r, bool on_deck);

// How much of the motion plate 2 would have had is left: "99.9998 %"
// compensated, or "amplified 1.97 times" where plate 2 moves more than that
// (a ratio of rms above 1), with both levels in `unit` when one is given (an
// axis the base hardly moves along is amplified by noise alone); "no
// motion" where there was none to compensate.
std::string compensationWords(double rms, double uncompensated_rms, const char* unit = "");

// The plant's legs in words: "ideal force sources" or each robot's drive
// (reflected mass, friction, force loop, torque-speed curve), leg 1's when
// the legs differ.
std::string describeDrives(const DualStageModel& plant);
// One stage's: "246.7 kg reflected on each leg, friction ...".
std::string describeDrive(const StageModel& stage);

}  // namespace gsp::studies
