// Ctrl-C in a long call that runs without the GIL (a simulation, a sweep):
// the call polls for it between its steps and stops with KeyboardInterrupt.
#pragma once

namespace gsp::python {

// Takes the GIL for a moment and throws py::error_already_set when a signal
// handler raised (KeyboardInterrupt on Ctrl-C); only the main thread sees
// signals, on other threads it returns.
void stopOnInterrupt();

}  // namespace gsp::python
