// Writes the generated sources: one header with every kernel's declaration,
// argument layout and metadata, one source file per kernel, and a manifest.
#pragma once

#include "cpp_printer.h"
#include "kernel.h"

#include <string>
#include <vector>

namespace gsp::derive {

inline constexpr const char* kGeneratorName = "gsp-generator";
inline constexpr const char* kGeneratorVersion = "1.0.0";

// One function body: its printed statements and what it uses.
struct EmittedBody {
  OpCounts ops;
  std::string text;
  std::vector<bool> input_used;
};

struct EmittedKernel {
  Kernel kernel;
  EmittedBody main;
  EmittedBody leg;     // the leg helper's, when kernel.leg_helper is set
  OpCounts ops;        // per call, the helper counted once per leg
  double seconds = 0;  // time to build, lower and print it
};

// Lowers (CSE) and prints a kernel and its leg helper.
EmittedKernel emit_kernel(Kernel kernel);

struct GeneratedFile {
  std::string path;  // relative to the output directory
  std::string text;
};

// `input_hash` identifies the generator's inputs (its sources and GiNaC's version).
std::vector<GeneratedFile> generated_files(const std::vector<EmittedKernel>& kernels, const std::string& input_hash);

// Generation times, kept out of the reproducible files.
std::string timing_report(const std::vector<EmittedKernel>& kernels, double derive_seconds);

}  // namespace gsp::derive
