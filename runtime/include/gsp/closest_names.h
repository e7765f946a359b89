// The valid names closest to a mistyped one, for "did you mean" in the
// messages of every input: flags, keys of a file, robot names.
#pragma once

#include <string>
#include <vector>

namespace gsp {

// The words of `candidates` closest to `word` (a few edits, a case slip or a
// shared prefix), best first, at most three; empty when none is close.
std::vector<std::string> closestNames(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean --duration?)", or "" when none is close.
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace gsp
