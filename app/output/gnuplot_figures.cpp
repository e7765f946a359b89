#include "gnuplot_figures.h"

#include "atomic_file.h"
#include "external_program.h"
#include "gsp/printable_text.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace gsp::app {

std::string gnuplotString(std::string_view text) {
  std::string q = "'";
  for (const char c : printable(text))
    q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string fileNamePart(std::string_view name) {
  std::string s;
  for (const char c : name) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    s += keep ? c : '_';
  }
  // "." and ".." are directories, not names.
  if (s.find_first_not_of('.') == std::string::npos) s = "_" + s;
  return s;
}

void GnuplotScript::figure(const std::string& name, const std::string& body) {
  const Figure f{name + ".png", "." + name + ".png.part"};
  text_ += fmt::format("set output {}\n{}", gnuplotString(f.temporary), body);
  figures_.push_back(f);
}

void GnuplotScript::draw(const std::string& directory, const std::string& script_name,
                         std::vector<std::string>& written, std::string& problem) {
  namespace fs = std::filesystem;
  const auto remove_from = [&](size_t first) {
    for (size_t i = first; i < figures_.size(); ++i)
      std::remove((fs::path(directory) / figures_[i].temporary).c_str());
  };
  const std::string script = (fs::path(directory) / script_name).string();
  writeFileAtomically(script, text_);
  written.push_back(script);
  const std::string log = (fs::path(directory) / (fs::path(script_name).stem().string() + ".log")).string();
  const ProgramOutcome run = runProgram({"gnuplot", script_name}, directory, log);
  // The child opens the log before it runs gnuplot: there unless that failed.
  std::error_code ec;
  if (fs::is_regular_file(fs::symlink_status(log, ec))) written.push_back(log);
  if (!run.started || run.exit_code != 0) {
    remove_from(0);
    problem =
        run.started
            ? fmt::format("gnuplot failed (exit {}; see {}); the CSV holds the data", run.exit_code, printable(log))
            : fmt::format("gnuplot could not run ({}; apt-get install gnuplot-nox); the CSV holds the data",
                          run.problem);
    return;
  }
  for (size_t i = 0; i < figures_.size(); ++i) {
    const fs::path from = fs::path(directory) / figures_[i].temporary, to = fs::path(directory) / figures_[i].name;
    if (std::rename(from.c_str(), to.c_str()) != 0) {
      const int error = errno;
      remove_from(i);
      throw outputFileError(to.string(), error);
    }
    written.push_back(to.string());
  }
}

std::vector<std::string> GnuplotScript::draw(const std::string& directory, const std::string& script_name,
                                             std::string& problem) {
  std::vector<std::string> written;
  draw(directory, script_name, written, problem);
  // The PNGs come last, every one of them when gnuplot succeeded.
  const size_t pngs = problem.empty() ? figures_.size() : 0;
  return {written.end() - static_cast<std::ptrdiff_t>(pngs), written.end()};
}

}  // namespace gsp::app
