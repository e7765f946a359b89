#include "identify_command.h"

#include "gnuplot_figures.h"
#include "identify_study.h"
#include "simulate_flags.h"
#include "study_command.h"

#include "gsp/printable_text.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace gsp::app {

using namespace gsp::studies;  // the study this file renders

namespace {

using Options = IdentifyOptions;

// One row per unknown: the base parameters, then each leg's Coulomb force.
std::string parameters_csv(const IdentifyResult& r) {
  std::string text = "index,parameter,nominal,identified,sigma,written\n";
  const IdentifiedStage& f = r.fit;
  for (Eigen::Index k = 0; k < f.estimate.size(); ++k)
    text += fmt::format("{},\"{}\",{},{},{},{}\n", k + 1, f.names[static_cast<size_t>(k)], f.nominal[k], f.estimate[k],
                        f.sigma[k], r.written_base[k]);
  return text;
}

std::string validation_csv(const IdentifyResult& r) {
  std::string text = "leg,nominal_rms_N,identified_rms_N,fit_residual_rms_N\n";
  for (int i = 0; i < 6; ++i)
    text += fmt::format("{},{},{},{}\n", i + 1, r.fit.validation_rms_nominal[i], r.fit.validation_rms_identified[i],
                        r.fit.residual_rms[i]);
  return text;
}

void print_report(const Options& o, const IdentifyResult& r) {
  const IdentifiedStage& f = r.fit;
  const int nb = f.base_count();
  fmt::print("{} ({}): {:.1f} s at {:.6g} Hz, lengths {}..{}, forces {}..{}{}\n", printable(o.record),
             o.stage == RecordedStage::lower ? "lower stage" : "upper stage", r.record_seconds, r.record_rate,
             printable(r.columns.lengths[0]), printable(r.columns.lengths[5]), printable(r.columns.forces[0]),
             printable(r.columns.forces[5]),
             r.columns.force_constant != 1 ? fmt::format(" x {:g} N per unit", r.columns.force_constant) : "");
  fmt::print(
      "nominal robot {}: {} base parameters{}; zero-phase low-pass at {:g} Hz, {} samples fitted at {:.4g} Hz, "
      "{} kept for validation; condition number {:.4g}\n\n",
      printable(r.nominal.name), nb,
      f.dry_friction_terms == 2   ? " and each leg's Coulomb force and Stribeck rise"
      : f.dry_friction_terms == 1 ? " and each leg's Coulomb force"
                                  : "",
      o.corner, f.fitted_samples, f.fit_rate, f.validation_samples, f.condition);
  // The plate's (with its payload) and the drives' terms: what a controller needs most.
  fmt::print("{:<58} {:>12} {:>24} {:>12}\n", "parameter", "nominal", "identified +- sigma", "written");
  for (int k = 0; k < static_cast<int>(f.estimate.size()); ++k) {
    const std::string& name = f.names[static_cast<size_t>(k)];
    const bool shown = name.rfind("plate ", 0) == 0 || name.find("Coulomb") != std::string::npos ||
                       name.find("Stribeck") != std::string::npos || name.find("reflected") != std::string::npos ||
                       name.find("viscous") != std::string::npos;
    if (!shown) continue;
    fmt::print("{:<58} {:>12.5g} {:>12.5g} +- {:<9.2g} {:>12.5g}\n", name.substr(0, 58), f.nominal[k], f.estimate[k],
               f.sigma[k], r.written_base[k]);
  }
  fmt::print("(all {} in parameters.csv)\n\n", f.estimate.size());
  fmt::print("force prediction on the validation part (the record's last {:g} %, not fitted), rms per leg (N):\n",
             100 * o.validation);
  fmt::print("  {:<12}", "leg");
  for (int i = 1; i <= 6; ++i)
    fmt::print(" {:>9}", i);
  fmt::print("\n  {:<12}", "nominal");
  for (int i = 0; i < 6; ++i)
    fmt::print(" {:>9.2f}", f.validation_rms_nominal[i]);
  fmt::print("\n  {:<12}", "identified");
  for (int i = 0; i < 6; ++i)
    fmt::print(" {:>9.2f}", f.validation_rms_identified[i]);
  fmt::print("\n  (the measured forces' rms there: {:.1f} N)\n", f.validation_force_rms);
  if (r.written.unmet.empty()) {
    fmt::print("\nthe robot file's bodies are physical and reproduce every base parameter\n");
  } else {
    fmt::print(
        "\nno physical bodies reproduce {} base parameter(s); the robot file keeps its bodies physical and "
        "misses:\n",
        r.written.unmet.size());
    for (const std::string& s : r.written.unmet)
      fmt::print("  {}\n", printable(s));
  }
}

void run(const Options& o) {
  prepareOutputDirectory(o.out);
  OutputManifest manifest(o.out, "identify", {"parameters.csv", "validation.csv"});
  const IdentifyResult r = runIdentify(o);  // everything checked before a file is written
  print_report(o, r);
  manifest.removeEarlierFiles();
  const std::string robot_file = fileNamePart(r.nominal.name) + "_identified.toml";  // "E1500_identified.toml"
  writeTextFiles(
      manifest, o.out,
      {{"parameters.csv", parameters_csv(r)}, {"validation.csv", validation_csv(r)}, {robot_file, r.robot_file_text}});
}

}  // namespace

void addIdentifyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "identify",
      "One stage's parameters from a recorded run on a still base (docs/model.md section 13): the\n"
      "plate's motion from the legs' lengths (forward kinematics, a zero-phase low-pass at --corner),\n"
      "the base parameters and each leg's Coulomb force by weighted least squares with their standard\n"
      "deviations, the force prediction on the record's last part before and after, and a robot file\n"
      "whose bodies are physical (gsp simulate --lower/--upper can use it). Writes\n"
      "parameters.csv, validation.csv and ROBOT_identified.toml under --out. Exit codes: 0 done, 2 bad\n"
      "input (the record refused with its line, or one that does not excite every parameter),\n"
      "3 an output cannot be written.");
  addStudyFlags(*cmd, identifyOptionTable(), findIdentifyProblem, "identify", run);
}

}  // namespace gsp::app
