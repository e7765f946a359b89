// The system a call is about, as Python passes it: a gsp.Stage, a
// gsp.DualStage, or a name as the CLI's "system" key takes it ("E1500",
// "M600", a robot file, or "dual": the E1500 below the M600).
#pragma once

#include "gsp/dual_stage.h"

#include <pybind11/pybind11.h>

#include <memory>

namespace gsp::python {

namespace py = pybind11;

class System {
 public:
  // Throws TypeError for anything else; a bad robot name or file is ValueError.
  explicit System(py::handle value);
  const StageModel* stage() const { return stage_; }    // null for the dual stage
  const DualStageModel* dual() const { return dual_; }  // null for one stage

 private:
  std::unique_ptr<StageModel> own_stage_;  // made from a name
  std::unique_ptr<DualStageModel> own_dual_;
  const StageModel* stage_ = nullptr;
  const DualStageModel* dual_ = nullptr;
};

// A gsp.Stage, or one made from a gsp.Robot or a robot's name or file.
StageModel stageOf(py::handle value);

}  // namespace gsp::python
