// Options from a study's file (a scenario, a grid) under options a front end
// gave (flags, keywords), merged row by row, and a problem found once
// merged blamed on whoever set the value: the flag or keyword as the user
// wrote it, else the file's line.
#pragma once

#include "option_table.h"

#include <optional>
#include <string>
#include <vector>

namespace gsp::studies {

// One option a front end gave: its row, and how the user named it
// ("--duration", "duration").
template <class Options>
struct GivenRow {
  const OptionRow<Options>* row;
  std::string source;
};

// Copies each given row's field from `given` into `o`; `given_sources` and
// `set` (every key set, the file's already in it) get its key's source.
template <class Options>
void applyGiven(const Options& given, const std::vector<GivenRow<Options>>& rows, Options& o,
                OptionSources& given_sources, OptionSources& set) {
  for (const GivenRow<Options>& g : rows) {
    g.row->copy(given, o);
    if (g.row->key.empty()) continue;
    given_sources[g.row->key] = set[g.row->key] = g.source;
  }
}

// The message for a problem, blamed on the first of its keys that was set:
// by a front end (`given`: an OptionError naming its flag or keyword), else
// by a file line (`file`: a FileError "file:line:column: key: problem");
// the defaults are valid, so an unset key is blamed on `fallback_file`, or
// on the key alone when there is no file.
template <class FileError>
[[noreturn]] void blameProblem(const OptionProblem& p, const OptionSources& given, const OptionSources& file,
                               const std::string& fallback_file) {
  for (const std::string& key : p.keys) {
    if (const auto g = given.find(key); g != given.end()) throw OptionError(g->second, p.problem);
    if (const auto f = file.find(key); f != file.end()) throw FileError(f->second + ": " + key + ": " + p.problem);
  }
  if (fallback_file.empty()) throw OptionError(p.keys.front(), p.problem);
  throw FileError(fallback_file + ": " + p.keys.front() + ": " + p.problem);
}

// A study without a file: the given options over the defaults (the front
// end's values), checked by `find_problem`; a problem blamed on the flag or
// keyword that set one of its keys, else on the first key's flag (a
// default that only the others make wrong). Throws OptionError.
template <class Options, class FindProblem>
void checkGivenOptions(const OptionTable<Options>& table, const Options& o, const std::vector<GivenRow<Options>>& rows,
                       FindProblem find_problem) {
  const std::optional<OptionProblem> p = find_problem(o);
  if (!p) return;
  for (const std::string& key : p->keys)
    for (const GivenRow<Options>& g : rows)
      if (g.row->key == key) throw OptionError(g.source, p->problem);
  const OptionRow<Options>* row = findRow(table, p->keys.front());
  throw OptionError(row && !row->flag.empty() ? row->flag : p->keys.front(), p->problem);
}

}  // namespace gsp::studies
