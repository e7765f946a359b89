// The vessel readers: WAMIT's .4, the CSV RAO table and the vessel file
// (TOML) that names either (vessel_rao.h).
#include "csv_fields.h"
#include "vessel_rao_table.h"

#include "gsp/content_hash.h"
#include "gsp/input_file.h"
#include "gsp/printable_text.h"
#include "gsp/toml_table_reader.h"
#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

namespace gsp {

namespace {

namespace fs = std::filesystem;
using detail::RaoBlock;
using detail::RaoTableSource;

constexpr const char* kModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
constexpr double kMaxPhaseDeg = 360;
// Re and Im against |X| and the phase, both printed to 7 digits by WAMIT:
// a relative part for the rounding and an absolute floor for the modes
// that are zero but for noise (WAMIT prints their phase as +-90 deg).
constexpr double kReImRelative = 2e-4, kReImFloor = 1e-10;

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
      ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// Lines with their numbers, 1-based.
template <class Visit>
void for_each_line(std::string_view text, Visit&& visit) {
  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    ++line_no;
    visit(text.substr(0, nl), line_no);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
  }
}

class LineError {
 public:
  LineError(const std::string& file, std::size_t line) : file_(file), line_(line) {}
  [[noreturn]] void operator()(const std::string& field, const std::string& problem) const {
    throw VesselFileError(fmt::format("{}:{}: {}: {}", file_, line_, field, problem));
  }

 private:
  const std::string& file_;
  std::size_t line_;
};

double field_number(std::string_view text, const std::string& field, const LineError& fail) {
  const auto v = csv::finiteNumber(text);
  if (!v) fail(field, fmt::format("\"{}\" is not a finite number", printable(text)));
  return *v;
}

void check_phase(double phase_deg, const std::string& field, const LineError& fail) {
  if (std::abs(phase_deg) > kMaxPhaseDeg) fail(field, fmt::format("{:g} deg is outside +-360 deg", phase_deg));
}

void check_amplitude(double amplitude, const std::string& field, const LineError& fail) {
  if (amplitude < 0) fail(field, fmt::format("{:g} is negative: an amplitude is >= 0", amplitude));
}

}  // namespace

VesselRaos parseWamit4(std::string_view text, const std::string& source_name, double length_scale,
                       const RaoTableDescription& description) {
  if (!(std::isfinite(length_scale) && length_scale > 0))
    throw VesselFileError(fmt::format("{}: length_scale must be a finite number > 0 (m, WAMIT's ULEN), got {}",
                                      source_name, length_scale));
  std::vector<RaoBlock> blocks;
  int next_mode = 1;
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    const std::vector<std::string_view> w = words(line);
    if (w.empty()) return;
    const LineError fail(source_name, line_no);
    if (w.size() != 7)
      fail("fields",
           fmt::format("{} fields where a WAMIT .4 row has 7 (period, heading, mode, |X|, phase, Re, Im)", w.size()));
    const double period = field_number(w[0], "period", fail), heading = field_number(w[1], "heading", fail);
    const double mode_value = field_number(w[2], "mode", fail);
    const double amplitude = field_number(w[3], "|X|", fail), phase = field_number(w[4], "phase", fail);
    const double re = field_number(w[5], "Re", fail), im = field_number(w[6], "Im", fail);
    if (period <= 0)
      fail("period", fmt::format("{:g} s: WAMIT's zero- and infinite-frequency rows (period <= 0) carry no wave "
                                 "response; remove them",
                                 period));
    if (mode_value != std::floor(mode_value) || mode_value < 1 || mode_value > 6)
      fail("mode", fmt::format("{} is not a mode 1..6", printable(w[2])));
    const int mode = static_cast<int>(mode_value);
    check_amplitude(amplitude, "|X|", fail);
    check_phase(phase, "phase", fail);
    const std::complex<double> x(re, im), from_polar = std::polar(amplitude, phase * kDegToRad);
    if (std::abs(x - from_polar) > kReImRelative * amplitude + kReImFloor)
      fail("Re, Im", fmt::format("({:g}, {:g}) disagree with |X| {:g} at phase {:g} deg", re, im, amplitude, phase));
    const bool new_block =
        blocks.empty() || next_mode == 1 || period != blocks.back().period || heading != blocks.back().heading_deg;
    if (new_block && next_mode != 1)
      fail("mode", fmt::format("mode {} ({}) of period {:g} s, heading {:g} deg is missing: every block lists modes 1 "
                               "to 6",
                               next_mode, kModes[next_mode - 1], blocks.back().period, blocks.back().heading_deg));
    if (mode != next_mode)
      fail("mode", fmt::format("mode {} where mode {} ({}) comes next: every block lists modes 1 to 6 in order", mode,
                               next_mode, kModes[next_mode - 1]));
    if (new_block) {
      RaoBlock b;
      b.period = period;
      b.frequency = 2 * kPi / period;
      b.heading_deg = heading;
      b.line = line_no;
      blocks.push_back(b);
    }
    blocks.back().rao[mode - 1] = mode > 3 ? x / length_scale : x;
    next_mode = mode == 6 ? 1 : mode + 1;
  });
  if (next_mode != 1)
    throw VesselFileError(fmt::format("{}: mode {} ({}) of the last block is missing: the file is cut short",
                                      source_name, next_mode, kModes[next_mode - 1]));
  RaoTableSource s;
  s.file = source_name;
  s.description = description;
  s.description.phase = PhaseConvention::lead;  // WAMIT's own
  s.description.heading = HeadingConvention::towards;
  return detail::assembleVesselRaos(blocks, s);
}

namespace {

// The CSV table's "# key: value" lines.
struct CsvHeaderKeys {
  std::map<std::string, std::pair<std::string, std::size_t>> values;  // key -> (value, line)
};

bool is_key(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || c == '_')) return false;
  return true;
}

const std::vector<std::string>& known_csv_keys() {
  static const std::vector<std::string> keys{"name",
                                             "phase_convention",
                                             "heading_convention",
                                             "translation_unit",
                                             "rotation_unit",
                                             "reference_point",
                                             "symmetry",
                                             "short_waves",
                                             "length",
                                             "beam"};
  return keys;
}

// One of a few words, or `fail(key, problem)` (which does not return):
// the CSV's header and the vessel file read each key's words from one list.
template <class Enum, class Fail>
Enum choice(const std::string& value, const std::string& key, const std::vector<std::pair<std::string, Enum>>& words,
            const Fail& fail) {
  std::string list;
  for (const auto& [word, e] : words) {
    if (value == word) return e;
    list += (list.empty() ? "" : " or ") + word;
  }
  fail(key, fmt::format("\"{}\": use {}", printable(value), list));
  throw std::logic_error("choice: fail returned");  // unreachable: fail throws
}

std::array<double, 3> point_of(const std::string& value, const LineError& fail) {
  const std::vector<std::string_view> f = csv::fields(value);
  if (f.size() != 3) fail("reference_point", "three numbers x, y, z (m, in the ship frame)");
  std::array<double, 3> p{};
  for (int i = 0; i < 3; ++i)
    p[i] = field_number(f[i], "reference_point", fail);
  return p;
}

template <class Fail>
ShortWaves short_waves_of(const std::string& value, const Fail& fail) {
  return choice<ShortWaves>(value, "short_waves", {{"refuse", ShortWaves::refuse}, {"zero", ShortWaves::zero}}, fail);
}

template <class Fail>
bool symmetry_of(const std::string& value, const Fail& fail) {
  return choice<bool>(value, "symmetry", {{"port-starboard", true}, {"none", false}}, fail);
}

}  // namespace

VesselRaos parseRaoCsv(std::string_view text, const std::string& source_name) {
  CsvHeaderKeys keys;
  std::vector<RaoBlock> blocks;
  std::map<std::string, std::size_t> column;
  bool frequency_column = false;
  double rotation_factor = 1;
  std::size_t header_line = 0;
  RaoTableSource s;
  s.file = source_name;
  const auto key_value = [&](const std::string& key) -> std::optional<std::string> {
    const auto it = keys.values.find(key);
    if (it == keys.values.end()) return std::nullopt;
    return it->second.first;
  };
  for_each_line(text, [&](std::string_view raw, std::size_t line_no) {
    const std::string_view line = csv::trimmed(raw);
    if (line.empty()) return;
    const LineError fail(source_name, line_no);
    if (line.front() == '#') {
      const std::string_view body = csv::trimmed(line.substr(1));
      const std::size_t colon = body.find(':');
      if (colon == std::string_view::npos) return;
      const std::string key(csv::trimmed(body.substr(0, colon)));
      if (!is_key(key)) return;  // a comment
      if (header_line) fail(key, "header keys go above the column header");
      if (std::find(known_csv_keys().begin(), known_csv_keys().end(), key) == known_csv_keys().end())
        fail(key, fmt::format("not a key of the RAO table (known: {})", fmt::join(known_csv_keys(), ", ")));
      if (keys.values.count(key)) fail(key, fmt::format("repeated (first on line {})", keys.values[key].second));
      keys.values[key] = {std::string(csv::trimmed(body.substr(colon + 1))), line_no};
      return;
    }
    const std::vector<std::string_view> f = csv::fields(line);
    if (!header_line) {
      header_line = line_no;
      for (std::size_t c = 0; c < f.size(); ++c) {
        if (column.count(std::string(f[c]))) fail("header", fmt::format("column {} repeats", printable(f[c])));
        column[std::string(f[c])] = c;
      }
      if (column.count("period_s") == column.count("frequency_rad_s"))
        fail("header", "the first column is period_s or frequency_rad_s (one of them)");
      frequency_column = column.count("frequency_rad_s") > 0;
      std::vector<std::string> needed{"heading_deg"};
      for (const char* m : kModes) {
        needed.push_back(std::string(m) + "_amp");
        needed.push_back(std::string(m) + "_phase_deg");
      }
      for (const std::string& n : needed)
        if (!column.count(n)) fail("header", fmt::format("column {} is missing (every mode's amplitude and phase)", n));
      if (column.size() != needed.size() + 1)
        fail("header",
             fmt::format("{} columns where the table has {}: a column is not known", column.size(), needed.size() + 1));
      // What the columns mean: stated, never guessed.
      const auto stated = [&](const std::string& key, const std::string& how) {
        const auto it = keys.values.find(key);
        if (it == keys.values.end()) fail(key, "not stated: add \"# " + key + ": " + how + "\" above the header");
        return it->second;
      };
      const auto at_line = [&](const std::pair<std::string, std::size_t>& v) {
        return LineError(source_name, v.second);
      };
      const auto phase = stated("phase_convention", "lead or lag");
      s.description.phase =
          choice<PhaseConvention>(phase.first, "phase_convention",
                                  {{"lead", PhaseConvention::lead}, {"lag", PhaseConvention::lag}}, at_line(phase));
      const auto heading = stated("heading_convention", "towards or from");
      s.description.heading = choice<HeadingConvention>(
          heading.first, "heading_convention",
          {{"towards", HeadingConvention::towards}, {"from", HeadingConvention::from}}, at_line(heading));
      const auto translation = stated("translation_unit", "m/m");
      choice<int>(translation.first, "translation_unit", {{"m/m", 0}}, at_line(translation));
      const auto rotation = stated("rotation_unit", "rad/m or deg/m");
      rotation_factor =
          choice<double>(rotation.first, "rotation_unit", {{"rad/m", 1.0}, {"deg/m", kDegToRad}}, at_line(rotation));
      const auto point = stated("reference_point", "x, y, z (m, in the ship frame)");
      s.description.reference_point = point_of(point.first, at_line(point));
      if (const auto it = keys.values.find("symmetry"); it != keys.values.end())
        s.description.port_starboard_symmetric = symmetry_of(it->second.first, at_line(it->second));
      if (const auto it = keys.values.find("short_waves"); it != keys.values.end())
        s.description.short_waves = short_waves_of(it->second.first, at_line(it->second));
      return;
    }
    if (f.size() != column.size())
      fail("fields", fmt::format("{} fields where the header has {}", f.size(), column.size()));
    const auto value = [&](const std::string& name) { return field_number(f[column[name]], name, fail); };
    RaoBlock b;
    b.line = line_no;
    if (frequency_column) {
      b.frequency = value("frequency_rad_s");
      if (!(b.frequency > 0)) fail("frequency_rad_s", fmt::format("{:g} rad/s: a wave frequency is > 0", b.frequency));
    } else {
      b.period = value("period_s");
      if (!(b.period > 0)) fail("period_s", fmt::format("{:g} s: a wave period is > 0", b.period));
      b.frequency = 2 * kPi / b.period;
    }
    b.heading_deg = value("heading_deg");
    for (int m = 0; m < 6; ++m) {
      const std::string amp = std::string(kModes[m]) + "_amp", phase = std::string(kModes[m]) + "_phase_deg";
      const double a = value(amp), p = value(phase);
      check_amplitude(a, amp, fail);
      check_phase(p, phase, fail);
      b.rao[m] = std::polar(a * (m > 2 ? rotation_factor : 1.0), p * kDegToRad);
    }
    blocks.push_back(b);
  });
  if (!header_line) throw VesselFileError(source_name + ": no column header (period_s,heading_deg,surge_amp,...)");
  VesselRaos v = detail::assembleVesselRaos(blocks, s);
  if (const auto name = key_value("name")) v.name = *name;
  const auto dimension = [&](const std::string& key, double& out) {
    const auto text_value = key_value(key);
    if (!text_value) return;
    const LineError fail(source_name, keys.values[key].second);
    out = field_number(*text_value, key, fail);
    if (!(out > 0)) fail(key, fmt::format("{:g} m: a hull dimension is > 0", out));
  };
  dimension("length", v.length);
  dimension("beam", v.beam);
  return v;
}

namespace {

std::string read_text(const std::string& path, const std::string& what) {
  std::string problem;
  const auto text = readInputFile(path, kMaxTextFileBytes, problem);
  if (!text) throw VesselFileError(fmt::format("{}: {}: {}", path, what, problem));
  return *text;
}

VesselRaos read_vessel_toml(const std::string& path) {
  const std::string text = read_text(path, "the vessel file");
  VesselRaos v;
  readTomlText<VesselFileError>(text, path, [&](TomlTableReader& top) {
    std::string name;
    double length = 0, beam = 0;
    if (auto vessel = top.optionalTable("vessel")) {
      if (vessel->find("name")) name = vessel->string("name");
      length = vessel->numberOr("length", 0);
      beam = vessel->numberOr("beam", 0);
      if (length < 0 || beam < 0) vessel->failAtKey(length < 0 ? "length" : "beam", "a hull dimension is > 0 (m)");
      vessel->noUnknownKeys();
    }
    TomlTableReader raos = top.table("raos");
    const std::string file = raos.string("file");
    const std::string format = raos.string("format");
    const std::string raos_path = (fs::path(path).parent_path() / file).lexically_normal().string();
    if (format == "wamit-4") {
      const double length_scale = raos.number("length_scale");
      if (!(length_scale > 0)) raos.failAtKey("length_scale", "must be > 0 (m, WAMIT's ULEN in its .out)");
      RaoTableDescription c;  // WAMIT's own phase and heading conventions
      const Eigen::Vector3d r = raos.vector3(raos.require("reference_point"), "reference_point");
      c.reference_point = {r.x(), r.y(), r.z()};
      const auto at_key = [&raos](const std::string& key, const std::string& problem) { raos.failAtKey(key, problem); };
      c.port_starboard_symmetric = symmetry_of(raos.string("symmetry"), at_key);
      if (raos.find("short_waves")) c.short_waves = short_waves_of(raos.string("short_waves"), at_key);
      raos.noUnknownKeys();
      const std::string table = read_text(raos_path, "raos.file");
      v = parseWamit4(table, raos_path, length_scale, c);
      v.content_sha256 = sha256Text(text + table);
    } else if (format == "csv") {
      raos.noUnknownKeys();
      const std::string table = read_text(raos_path, "raos.file");
      v = parseRaoCsv(table, raos_path);
      v.content_sha256 = sha256Text(text + table);
    } else {
      raos.failAtKey("format", "\"" + printable(format) + "\": use wamit-4 or csv");
    }
    top.noUnknownKeys();
    if (!name.empty()) v.name = name;
    if (length > 0) v.length = length;
    if (beam > 0) v.beam = beam;
  });
  if (v.name.empty()) v.name = fs::path(path).stem().string();
  return v;
}

}  // namespace

VesselRaos readVessel(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".toml") return read_vessel_toml(path);
  if (ext == ".csv") {
    const std::string table = read_text(path, "the RAO table");
    VesselRaos v = parseRaoCsv(table, path);
    v.content_sha256 = sha256Text(table);
    if (v.name.empty()) v.name = fs::path(path).stem().string();
    return v;
  }
  if (ext == ".4")
    throw VesselFileError(path +
                          ": a WAMIT .4 does not say its length scale, reference point or symmetry: name it in a "
                          "vessel file (TOML, [raos] file = ..., format = \"wamit-4\"; see vessels/README.md)");
  throw VesselFileError(path + ": a vessel is a vessel file (.toml) or a CSV RAO table (.csv)");
}

}  // namespace gsp
