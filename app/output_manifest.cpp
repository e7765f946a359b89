#include "output_manifest.h"

#include "atomic_file.h"
#include "json_input.h"
#include "version.h"

#include "gsp/input_file.h"
#include "gsp/printable_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>
#include <system_error>
#include <utility>

namespace gsp::app {

namespace fs = std::filesystem;

namespace {

constexpr int kFormat = 1;

// What to do when D's manifest cannot be trusted; nothing was removed.
std::string remedy(const std::string& manifest) {
  return "nothing was removed: remove " + manifest +
         " and the earlier outputs it lists yourself, or give --out another directory";
}

// An entry of a manifest as a path inside D: normalised, relative, no "..";
// empty when it is none (absolute, outside D, D itself, a NUL byte).
fs::path entry_inside(const std::string& entry) {
  if (entry.empty() || entry.find('\0') != std::string::npos) return {};
  fs::path p = fs::path(entry).lexically_normal();
  if (p.empty() || p.has_root_path() || p == ".") return {};
  for (const fs::path& part : p)
    if (part == "..") return {};
  return p;
}

// `p` relative to `root`, both as composed (no file system access); empty
// when `p` is not strictly inside `root`.
fs::path relative_inside(const fs::path& p, const fs::path& root) {
  fs::path rel = p.lexically_normal().lexically_relative(root.lexically_normal());
  if (rel.empty() || rel == "." || *rel.begin() == "..") return {};
  return rel;
}

// A directory itself, not a link to one.
bool is_real_directory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(fs::symlink_status(p, ec));
}

}  // namespace

OutputManifest::OutputManifest(const std::string& directory, std::string command,
                               const std::vector<std::string>& outputs)
    : directory_(directory), command_(std::move(command)), path_((fs::path(directory) / kFileName).string()) {
  const std::string shown = printable(path_);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path_, ec);
  if (!fs::exists(st)) {
    // No manifest: a first run here, unless D holds what this command
    // writes (an older gsp's outputs, or the user's): refused rather than
    // mixed with, and never removed without a list.
    for (const std::string& output : outputs) {
      const fs::path p = fs::path(directory_) / output;
      const fs::file_status o = fs::symlink_status(p, ec);
      if (fs::is_regular_file(o) || fs::is_symlink(o))
        throw OutputManifestError("--out: " + printable(directory_) + " holds " + printable(p.string()) + " but no " +
                                  kFileName + " (the list of the files a gsp run wrote there, which a rerun " +
                                  "replaces), so gsp " + command_ + " would mix its outputs with files it did not " +
                                  "write: remove the earlier outputs, or give --out another directory");
    }
    return;
  }
  if (!fs::is_regular_file(st))
    throw OutputManifestError("--out: " + shown + " is " +
                              (fs::is_symlink(st) ? "a symbolic link" : "not a regular file") +
                              ", where gsp keeps the manifest of its outputs; " + remedy(shown));
  std::string problem;
  const std::optional<std::string> text = readInputFile(path_, kMaxTextFileBytes, problem);
  if (!text) throw OutputManifestError("--out: cannot read " + shown + ": " + problem + "; " + remedy(shown));
  nlohmann::json j;
  try {
    j = parseJson(*text, shown);
  } catch (const InputError& e) {
    throw OutputManifestError(std::string("--out: ") + e.what() + "; " + remedy(shown));
  }
  const auto not_a_manifest = [&](const std::string& what) {
    return OutputManifestError("--out: " + shown + " is not a gsp manifest this gsp (" + studies::gspVersion() +
                               ") reads: " + what + "; " + remedy(shown));
  };
  if (!j.contains("format") || !j["format"].is_number_integer() || j["format"].get<long long>() != kFormat)
    throw not_a_manifest("expected \"format\": " + std::to_string(kFormat));
  if (!j.contains("command") || !j["command"].is_string()) throw not_a_manifest("\"command\" must be a string");
  if (!j.contains("files") || !j["files"].is_array()) throw not_a_manifest("\"files\" must be an array of paths");
  const std::string other = j["command"].get<std::string>();
  if (other != command_)
    throw OutputManifestError("--out: " + shown + " lists the outputs of gsp " + printable(other) + ", not of gsp " +
                              command_ + ", which neither mixes with nor removes another command's outputs: " +
                              "give --out another directory (or remove those outputs and " + shown + " yourself)");
  for (const nlohmann::json& entry : j["files"]) {
    if (!entry.is_string()) throw not_a_manifest("\"files\" must be an array of paths");
    const std::string& name = entry.get_ref<const std::string&>();
    const fs::path p = entry_inside(name);
    // gsp writes only inside D: any other entry is not gsp's, and the whole
    // list is untrusted.
    if (p.empty())
      throw OutputManifestError("--out: " + shown + " lists \"" + printable(name) + "\", which is not a file inside " +
                                printable(directory_) + " (gsp writes only there); " + remedy(shown));
    if (p != kFileName) earlier_.push_back(p.string());
  }
}

void OutputManifest::removeEarlierFiles() {
  if (started_) return;
  started_ = true;
  const fs::path root(directory_);
  std::set<fs::path> directories;  // the entries' directories inside D, checked to be directories
  std::set<fs::path> links;        // directory links already warned of
  for (const std::string& entry : earlier_) {
    const fs::path rel(entry);
    fs::path at = root, inside;
    bool reachable = true;
    // Each directory on the way must be one, not a link to elsewhere.
    for (auto part = rel.begin(); reachable && std::next(part) != rel.end(); ++part) {
      at /= *part;
      inside /= *part;
      std::error_code ec;
      const fs::file_status st = fs::symlink_status(at, ec);
      if (fs::is_symlink(st) && links.insert(at).second)
        std::cerr << "warning: " << printable(at.string()) << " is a symbolic link, not a directory gsp made ("
                  << printable(path_) << " lists " << printable(entry) << " under it): left alone\n";
      reachable = !fs::is_symlink(st) && fs::is_directory(st);
      if (reachable) directories.insert(inside);
    }
    if (!reachable) continue;
    at /= rel.filename();
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(at, ec);
    if (fs::is_symlink(st)) {
      std::cerr << "warning: " << printable(at.string()) << " is a symbolic link now, not the file gsp wrote ("
                << printable(path_) << " lists it): left alone\n";
    } else if (fs::is_regular_file(st) && !fs::remove(at, ec) && ec) {
      std::cerr << "warning: cannot remove " << printable(at.string()) << " of the earlier run: " << ec.message()
                << "\n";
    }
  }
  // The deepest first, so that a run folder's sub-folders go before it.
  std::vector<fs::path> deepest_first(directories.begin(), directories.end());
  std::stable_sort(deepest_first.begin(), deepest_first.end(), [](const fs::path& a, const fs::path& b) {
    return std::distance(a.begin(), a.end()) > std::distance(b.begin(), b.end());
  });
  for (const fs::path& d : deepest_first) {
    const fs::path at = root / d;
    std::error_code ec;
    if (is_real_directory(at) && fs::is_empty(at, ec)) fs::remove(at, ec);
  }
  earlier_.clear();
}

void OutputManifest::record(const std::string& path) {
  if (!started_) throw std::logic_error("OutputManifest::record(" + path + ") before removeEarlierFiles()");
  const fs::path rel = relative_inside(path, directory_);
  if (rel.empty()) throw std::logic_error("OutputManifest::record(" + path + "): not inside " + directory_);
  if (rel == kFileName) return;
  if (entries_.insert(rel.string()).second) {
    entry_order_.push_back(rel.string());
    written_.push_back(path);
  }
}

void OutputManifest::write() {
  if (!started_) return;
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["command"] = command_;
  j["gsp"] = studies::gspVersion();
  nlohmann::ordered_json files = entry_order_;
  files.push_back(kFileName);
  j["files"] = std::move(files);
  writeFileAtomically(path_, j.dump(2) + "\n");
  manifest_written_ = true;
}

std::vector<std::string> OutputManifest::files() const {
  std::vector<std::string> files = written_;
  if (manifest_written_) files.push_back(path_);
  return files;
}

}  // namespace gsp::app
