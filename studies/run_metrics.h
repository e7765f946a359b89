// A `gsp simulate` run's metrics as metrics.json holds them: its status
// ("workable", or "not workable" with the first limit it reached: time,
// cause, code, stage, leg, value, limit), each stage's tracking errors and
// leg forces (on the deck stage 2's only), the compensation rates, the
// saturated commands and the controller's faults. The CLI writes it; the
// Python module hands the same object to Python.
#pragma once

#include "gsp/simulation.h"

#include <nlohmann/json.hpp>

namespace gsp::studies {

nlohmann::ordered_json metricsJson(const SimulationResult& r, bool on_deck);

}  // namespace gsp::studies
