#include "vessel_rao_table.h"

#include "gsp/ship_motion.h"
#include "gsp/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gsp::detail {

namespace {

constexpr double kHeadingTolerance = 1e-9;  // deg: headings closer than this are one heading
// The long-wave check's reach: waves of 40 s and more are 2.5 km long, so
// any hull rides them (heave 1, surge the orbit, pitch the slope).
constexpr double kLongWavePeriod = 40;                      // s
constexpr double kHeadSeasWindow = 15;                      // deg around 180
constexpr double kMinLongHeave = 0.7, kMaxLongHeave = 1.4;  // m/m
constexpr double kMinSlopeRatio = 0.3, kMaxSlopeRatio = 3;  // pitch over the wave slope k

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& field,
                       const std::string& problem) {
  throw VesselFileError(fmt::format("{}:{}: {}: {}", file, line, field, problem));
}

double normalised_deg(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0) d += 360;
  return d >= 360 - kHeadingTolerance ? 0.0 : d;
}

// x_O = x_R - theta x r: the translations at the origin from those at r.
void move_to_origin(VesselResponse& h, const std::array<double, 3>& r) {
  const std::complex<double> tx = h[3], ty = h[4], tz = h[5];
  h[0] -= ty * r[2] - tz * r[1];
  h[1] -= tz * r[0] - tx * r[2];
  h[2] -= tx * r[1] - ty * r[0];
}

std::string period_text(const RaoBlock& b) {
  return b.period > 0 ? fmt::format("period {:g} s", b.period) : fmt::format("frequency {:g} rad/s", b.frequency);
}

// The grid's frequency groups: [begin, end) of each, checked against the first.
std::vector<std::size_t> group_starts(const std::vector<RaoBlock>& blocks, const std::string& file) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 1; i < blocks.size(); ++i)
    if (blocks[i].frequency != blocks[i - 1].frequency) starts.push_back(i);
  const std::size_t headings = (starts.size() > 1 ? starts[1] : blocks.size());
  for (std::size_t k = 1; k < headings; ++k)
    if (!(blocks[k].heading_deg > blocks[k - 1].heading_deg))
      fail(file, blocks[k].line, "heading",
           fmt::format("{:g} deg after {:g} deg: the headings must increase", blocks[k].heading_deg,
                       blocks[k - 1].heading_deg));
  for (std::size_t g = 0; g < starts.size(); ++g) {
    const std::size_t begin = starts[g], end = g + 1 < starts.size() ? starts[g + 1] : blocks.size();
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t k = i - begin;
      if (k >= headings)
        fail(file, blocks[i].line, "heading",
             fmt::format("{:g} deg at {} is one heading more than the first block's {}", blocks[i].heading_deg,
                         period_text(blocks[i]), headings));
      if (blocks[i].heading_deg != blocks[k].heading_deg) {
        const bool repeated = k > 0 && blocks[i].heading_deg == blocks[i - 1].heading_deg;
        fail(file, blocks[i].line, "heading",
             repeated ? fmt::format("{:g} deg repeats at {}", blocks[i].heading_deg, period_text(blocks[i]))
                      : fmt::format("{:g} deg at {} where the first block has {:g} deg (every period must list the "
                                    "same headings in the same order)",
                                    blocks[i].heading_deg, period_text(blocks[i]), blocks[k].heading_deg));
      }
    }
    if (end - begin < headings)
      fail(file, blocks[end - 1].line, "heading",
           fmt::format("{} lists {} headings, the first block {}: {:g} deg is missing", period_text(blocks[begin]),
                       end - begin, headings, blocks[end - begin].heading_deg));
  }
  if (starts.size() > 1) {
    const bool increasing = blocks[starts[1]].frequency > blocks[0].frequency;
    for (std::size_t g = 1; g < starts.size(); ++g) {
      const RaoBlock& a = blocks[starts[g - 1]];
      const RaoBlock& b = blocks[starts[g]];
      if ((b.frequency > a.frequency) != increasing)
        fail(file, b.line, b.period > 0 ? "period" : "frequency",
             fmt::format("{} after {} is out of order (the table's first two are {})", period_text(b), period_text(a),
                         increasing ? "in increasing frequency" : "in decreasing frequency"));
    }
    // A repeated frequency further down shows as a non-monotone step above,
    // so each frequency is now once in the table.
  }
  return starts;
}

// Where the table reaches long waves in head seas, what the declared
// conventions give must hold: a lag table read as lead shows its surge
// phase at -90 deg, deg/m read as rad/m (or WAMIT rotations without their
// length scale) a pitch many times the wave slope.
void check_long_waves(const VesselRaos& v, const std::vector<std::size_t>& lines, const RaoTableSource& s) {
  const double w = v.frequencies.front();
  if (2 * kPi / w < kLongWavePeriod) return;
  std::size_t h_best = v.headings.size();
  double best = kHeadSeasWindow;
  for (std::size_t h = 0; h < v.headings.size(); ++h) {
    const double off = std::abs(v.headings[h] * kRadToDeg - 180);
    if (off <= best) best = off, h_best = h;
  }
  if (h_best == v.headings.size()) return;
  const VesselResponse& r = v.at(0, h_best);
  const std::size_t line = lines[h_best];  // the longest period's block of that heading
  const double period = 2 * kPi / w, heading = v.headings[h_best] * kRadToDeg;
  const double heave = std::abs(r[2]);
  if (heave < kMinLongHeave || heave > kMaxLongHeave)
    fail(s.file, line, "heave amplitude",
         fmt::format("{:.4g} m/m at {:g} s and {:g} deg, where waves this long lift any hull by their own amplitude "
                     "(1): is the table per metre of wave amplitude?",
                     heave, period, heading));
  if (std::abs(r[0]) > 0.5 && !(std::arg(r[0]) > 0))
    fail(s.file, line, "surge phase",
         fmt::format("{:.1f} deg at {:g} s and {:g} deg as read (phase_convention {}), where the water's orbit gives "
                     "+90 deg in long head seas: the table looks like the {} convention",
                     std::arg(r[0]) * kRadToDeg, period, heading,
                     s.description.phase == PhaseConvention::lead ? "lead" : "lag",
                     s.description.phase == PhaseConvention::lead ? "lag" : "lead"));
  const double slope = w * w / kShipGravity * std::abs(std::cos(v.headings[h_best]));
  const double ratio = std::abs(r[4]) / slope;
  if (ratio < kMinSlopeRatio || ratio > kMaxSlopeRatio)
    fail(s.file, line, "pitch amplitude",
         fmt::format("{:.4g} rad/m at {:g} s and {:g} deg is {:.3g} times the wave slope k = {:.4g} rad/m that "
                     "long waves give: are the rotations in the declared unit (and a WAMIT file's length scale "
                     "right)?",
                     std::abs(r[4]), period, heading, ratio, slope));
}

}  // namespace

VesselRaos assembleVesselRaos(const std::vector<RaoBlock>& blocks, const RaoTableSource& s) {
  if (blocks.empty()) throw VesselFileError(s.file + ": the table has no rows");
  const std::vector<std::size_t> starts = group_starts(blocks, s.file);
  const std::size_t n_heading = starts.size() > 1 ? starts[1] : blocks.size();

  // The headings in this project's convention, sorted, mirrored for a
  // symmetric hull: order[k] is the file's heading index of sorted heading k.
  std::vector<double> deg(n_heading);
  std::vector<bool> mirrored(n_heading, false);
  for (std::size_t k = 0; k < n_heading; ++k) {
    deg[k] = normalised_deg(blocks[k].heading_deg + (s.description.heading == HeadingConvention::from ? 180 : 0));
    if (s.description.port_starboard_symmetric && deg[k] > 180 + kHeadingTolerance)
      deg[k] = 360 - deg[k], mirrored[k] = true;
  }
  std::vector<std::size_t> order(n_heading);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return deg[a] < deg[b]; });
  for (std::size_t k = 1; k < n_heading; ++k)
    if (deg[order[k]] - deg[order[k - 1]] < kHeadingTolerance)
      fail(s.file, blocks[std::max(order[k], order[k - 1])].line, "heading",
           fmt::format(
               "{:g} deg is the same heading as {:g} deg{}", blocks[std::max(order[k], order[k - 1])].heading_deg,
               blocks[std::min(order[k], order[k - 1])].heading_deg,
               s.description.port_starboard_symmetric ? " (the symmetry port-starboard mirrors headings beyond 180 deg)"
                                                      : ""));
  if (s.description.port_starboard_symmetric &&
      (deg[order.front()] > kHeadingTolerance || deg[order.back()] < 180 - kHeadingTolerance))
    fail(s.file, blocks[0].line, "heading",
         fmt::format("symmetry port-starboard needs the headings from 0 to 180 deg (towards), the table has {:g} to "
                     "{:g} deg",
                     deg[order.front()], deg[order.back()]));

  VesselRaos v;
  v.source = s.file;
  v.port_starboard_symmetric = s.description.port_starboard_symmetric;
  v.short_waves = s.description.short_waves;
  for (std::size_t k : order)
    v.headings.push_back(deg[k] * kDegToRad);
  // Frequencies increasing: the groups in the file's order or reversed.
  std::vector<std::size_t> groups(starts.size());
  std::iota(groups.begin(), groups.end(), 0);
  if (starts.size() > 1 && blocks[starts[1]].frequency < blocks[0].frequency)
    std::reverse(groups.begin(), groups.end());
  v.raos.reserve(blocks.size());
  std::vector<std::size_t> lines;  // of each entry, as v.raos
  lines.reserve(blocks.size());
  for (std::size_t g : groups) {
    v.frequencies.push_back(blocks[starts[g]].frequency);
    for (std::size_t k : order) {
      VesselResponse h = blocks[starts[g] + k].rao;
      if (s.description.phase == PhaseConvention::lag)
        for (auto& c : h)
          c = std::conj(c);
      move_to_origin(h, s.description.reference_point);
      if (mirrored[k]) mirrorPortStarboard(h);
      v.raos.push_back(h);
      lines.push_back(blocks[starts[g] + k].line);
    }
  }
  check_long_waves(v, lines, s);
  return v;
}

}  // namespace gsp::detail
