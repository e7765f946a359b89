// The manifest of a command's --out directory D: D/gsp-manifest.json lists
// the files the last gsp run there wrote (paths relative to D), with the
// command's name and the gsp version. A rerun removes exactly those files
// before it writes its own, so no figure or run folder of an earlier run
// is left beside the new ones looking current, and a user's own files in D
// are never touched.
//
// Use, in a command that writes under its --out (gsp simulate does):
//
//   prepareOutputDirectory(out);                        // D exists and is writable
//   OutputManifest manifest(out, "operability", {"table.csv", ...});
//                                                       // checks D: throws OutputManifestError (exit 2)
//   ... once the inputs are known to be good, before the first file:
//   manifest.removeEarlierFiles();
//   ... each file written (a path under D, as composed from it):
//   manifest.record(path);
//   manifest.write();   // now and then (after each run), and at the end,
//                       // also when the run failed: it lists what was written
//   for (const std::string& f : manifest.files()) ...  // the files to print
//
// Figures: GnuplotScript::draw's overload with a `written` list names the
// script and its log too. Paths are UTF-8 (gsp's own names are ASCII).
//
// The manifest (format 1):
//   {"format": 1, "command": "simulate", "gsp": "0.1.0",
//    "files": ["scenario.toml", "paper/time_series.csv", ..., "gsp-manifest.json"]}
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::app {

// D cannot be used as it is (exit 2, nothing removed): its manifest does not
// parse, is another command's or lists a path outside D, or D holds the
// command's outputs without a manifest. The message names the file and what
// to do. An std::invalid_argument, as the commands' other --out refusals.
class OutputManifestError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class OutputManifest {
 public:
  static constexpr const char* kFileName = "gsp-manifest.json";

  // Reads and checks `directory`'s manifest for `command` ("simulate"),
  // removing nothing. Without one, D holding a regular file at any of
  // `outputs` (paths relative to D the command writes, e.g.
  // "paper/time_series.csv") is refused: those are an older gsp's outputs
  // or the user's, and a run must neither mix with them nor remove them.
  // Throws OutputManifestError.
  OutputManifest(const std::string& directory, std::string command, const std::vector<std::string>& outputs);

  // Removes the files of the earlier manifest that are still regular files
  // inside D (a symbolic link, in the entry or in a directory above it, is
  // left alone with a warning on stderr), then the directories of those
  // entries left empty (never D). Call it once, before writing anything.
  void removeEarlierFiles();

  // A file this run wrote, as composed from D (D/sub/name); throws
  // std::logic_error for a path outside D or before removeEarlierFiles().
  void record(const std::string& path);

  // Writes D/gsp-manifest.json atomically, listing the files recorded and
  // itself. Before removeEarlierFiles() it does nothing: the earlier
  // manifest still describes D. Throws OutputFileError.
  void write();

  // The files recorded, as composed from D, and once written the manifest.
  std::vector<std::string> files() const;

  // D/gsp-manifest.json
  const std::string& path() const { return path_; }

 private:
  std::string directory_, command_, path_;
  std::vector<std::string> earlier_;  // the earlier manifest's entries, normalised and checked
  std::vector<std::string> written_;  // as recorded
  std::set<std::string> entries_;     // relative to D, one per file
  std::vector<std::string> entry_order_;
  bool started_ = false, manifest_written_ = false;
};

}  // namespace gsp::app
