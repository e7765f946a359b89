// Figures drawn by gnuplot from a script gsp writes: the script names files
// relative to its directory (gnuplot's working directory), so no path the
// user gave reaches it; gnuplot runs from an argument vector (no shell);
// each PNG is drawn under a temporary name and renamed once gnuplot
// succeeded, so a figure listed as written is whole.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gsp::app {

// A gnuplot string literal that gnuplot takes as text only: single-quoted
// (no backquote or macro substitution there; '' is the quote itself),
// control characters as visible \xNN so a newline cannot end the command.
std::string gnuplotString(std::string_view text);

// `name` as part of a file name: letters, digits, '.', '-' and '_' kept, any
// other byte '_' (a robot name must not add a directory or a control byte).
std::string fileNamePart(std::string_view name);

// A script under construction: figure() adds one PNG.
class GnuplotScript {
 public:
  explicit GnuplotScript(std::string preamble) : text_(std::move(preamble)) {}
  // `body` draws the figure `name`.png (commands ending in newlines).
  void figure(const std::string& name, const std::string& body);
  // Writes `directory`/`script_name` (atomically), runs gnuplot on it in
  // `directory` (its output in `script_name`.log) and renames the PNGs.
  // Appends each file to `written` as it is (the script, the log, each PNG),
  // so the list holds what was written even when a later file throws
  // OutputFileError. When gnuplot is missing or fails, no PNG and a message
  // in `problem`.
  void draw(const std::string& directory, const std::string& script_name, std::vector<std::string>& written,
            std::string& problem);
  // The same, returning the PNGs alone (the script and its log unlisted).
  std::vector<std::string> draw(const std::string& directory, const std::string& script_name, std::string& problem);

 private:
  struct Figure {
    std::string name, temporary;
  };
  std::string text_;
  std::vector<Figure> figures_;
};

}  // namespace gsp::app
