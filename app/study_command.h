// The command line's ends of a study that writes a table and a figure
// (gsp sensitivity, gsp robustness): the options given checked against its
// table and each error's exit code, and its files recorded in --out's
// manifest even when a later one fails.
#pragma once

#include "atomic_file.h"
#include "option_flags.h"
#include "option_merge.h"
#include "output_manifest.h"

#include "gsp/printable_text.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gsp::app {

// The study's flags from its table; its callback checks them (`find_problem`)
// and runs `run`: a bad option or input is exit 2, an output that cannot be
// written exit 3, each said as "gsp <name>: ...".
template <class Options, class FindProblem, class Run>
void addStudyFlags(CLI::App& cmd, const studies::OptionTable<Options>& table, FindProblem find_problem,
                   const std::string& name, Run run) {
  auto flags = std::make_shared<OptionFlags<Options>>(cmd, table);
  const studies::OptionTable<Options>* rows = &table;  // a static table: it outlives the command
  cmd.callback([flags, rows, find_problem, name, run] {
    try {
      const Options& o = flags->values();
      studies::checkGivenOptions(*rows, o, flags->template given<studies::GivenRow<Options>>(), find_problem);
      run(o);
    } catch (const CLI::Error&) {
      throw;
    } catch (const studies::OptionError& e) {
      throw CLI::ValidationError(e.source(), e.problem());
    } catch (const OutputFileError& e) {
      std::cerr << "gsp " << name << ": " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(3);
    } catch (const std::exception& e) {
      std::cerr << "gsp " << name << ": " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

// write(written) writes the study's files, each path into `written`; every
// one written goes into the manifest, also when a later one throws. Then a
// figure's problem (`problem`) is warned and the files are listed.
inline void writeRecorded(OutputManifest& manifest,
                          const std::function<void(std::vector<std::string>& written, std::string& problem)>& write) {
  std::vector<std::string> written;
  std::string problem;
  const auto record = [&] {
    for (const std::string& f : written)
      manifest.record(f);
    manifest.write();
  };
  try {
    write(written, problem);
  } catch (...) {
    record();
    throw;
  }
  record();
  if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
  fmt::print("\nfiles:\n");
  for (const std::string& f : manifest.files())
    fmt::print("  {}\n", printable(f));
}

// Texts as files under `directory` (name, text), each written atomically
// and recorded as writeRecorded records them.
inline void writeTextFiles(OutputManifest& manifest, const std::string& directory,
                           const std::vector<std::pair<std::string, std::string>>& files) {
  writeRecorded(manifest, [&](std::vector<std::string>& written, std::string&) {
    for (const auto& [name, text] : files) {
      const std::string path = (std::filesystem::path(directory) / name).string();
      writeFileAtomically(path, text);
      written.push_back(path);
    }
  });
}

}  // namespace gsp::app
