#include "operability_sizing.h"

#include "operability_screening.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gsp::studies {

namespace {

// The curve's strokes: from half today's to a quarter past the largest
// finite stroke any heading needs (at least twice today's, at most 50
// times), in kFactors steps.
constexpr int kFactors = 100;
constexpr double kFirstFactor = 0.5, kMinLastFactor = 2, kMaxLastFactor = 50;
constexpr int kLeverPoints = 11;  // along the ship, stern to bow
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Bin {
  double weight = 0, factor = kInfinity;  // its occurrence; the smallest stroke multiple that works it
};

// Each bin's smallest workable stroke multiple at one heading.
std::vector<Bin> bins_at(const OperabilityOptions& o, const LinearLegModel& lin, const ScatterDiagram& d,
                         double heading_deg) {
  OperabilityOptions one = o;
  one.linear_legs = std::make_shared<const LinearLegModel>(lin);
  one.screening_moments = nullptr;  // the sweep's are for its own lever arm; each period is screened once here
  std::vector<Bin> bins;
  for (std::size_t t = 0; t < d.period.size(); ++t) {
    OperabilityCase c;
    c.tp = d.peakPeriod(t);
    c.heading_deg = heading_deg;
    c.hs = 1;
    const LegScreening unit = screenedLegs(one, c);  // at Hs 1 m; the MPMs scale with Hs
    for (std::size_t i = 0; i < d.hs.size(); ++i) {
      Bin b;
      b.weight = d.occurrence[i][t];
      if (b.weight <= 0) continue;
      const double hs = d.hs[i];
      double f = 0;
      for (int leg = lin.deck ? 6 : 0; leg < 12; ++leg) {
        const double mpm = unit.excursion_mpm[leg] * hs, speed = unit.speed_mpm[leg] * hs;
        if (speed > o.max_leg_speed) f = kInfinity;
        if (leg < 6) {  // the lower stage keeps its stroke
          if (mpm > lin.room[leg]) f = kInfinity;
          continue;
        }
        const double offset = std::abs(lin.home[leg] - lin.mid[leg]);
        f = std::max(f, (mpm + offset) / (lin.half[leg] * (1 - 2 * o.stroke_margin)));
      }
      b.factor = f;
      bins.push_back(b);
    }
  }
  return bins;
}

double workable_percent(const std::vector<Bin>& bins, double factor, double total) {
  double w = 0;
  for (const Bin& b : bins)
    if (b.factor <= factor) w += b.weight;
  return 100 * w / total;
}

// The smallest multiple whose workability reaches the target: the bins
// in the order of their multiple, accumulated.
double needed(std::vector<Bin> bins, double target, double total) {
  std::sort(bins.begin(), bins.end(), [](const Bin& a, const Bin& b) { return a.factor < b.factor; });
  double w = 0;
  for (const Bin& b : bins) {
    w += b.weight;
    if (100 * w / total >= target - 1e-9) return b.factor;
  }
  return kInfinity;
}

}  // namespace

StrokeSizing sizeUpperStroke(const OperabilityOptions& o, const ScatterDiagram& d) {
  StrokeSizing s;
  s.target = o.target;
  const std::shared_ptr<const LinearLegModel> lin = o.linear_legs ? o.linear_legs : sweepLinearLegs(o);
  s.stroke = 2 * lin->half[6];
  const double total = d.total();
  std::vector<std::vector<Bin>> by_heading;
  double last = kMinLastFactor;
  for (double heading : o.headings) {
    by_heading.push_back(bins_at(o, *lin, d, heading));
    s.needed_factor.push_back(needed(by_heading.back(), o.target, total));
    s.any_stroke.push_back(workable_percent(by_heading.back(), std::numeric_limits<double>::max(), total));
    if (std::isfinite(s.needed_factor.back())) last = std::max(last, 1.25 * s.needed_factor.back());
  }
  last = std::min(last, kMaxLastFactor);
  for (int k = 0; k < kFactors; ++k)
    s.factors.push_back(kFirstFactor + (last - kFirstFactor) * k / (kFactors - 1));
  for (const std::vector<Bin>& bins : by_heading) {
    std::vector<double> row;
    for (double f : s.factors)
      row.push_back(workable_percent(bins, f, total));
    s.workable.push_back(row);
  }
  s.today.clear();
  for (const std::vector<Bin>& bins : by_heading)
    s.today.push_back(workable_percent(bins, 1.0, total));
  if (o.mounting != Mounting::deck) return s;
  const double length = o.vessel_raos && o.vessel_raos->length > 0 ? o.vessel_raos->length : ShipParticulars{}.length;
  for (int k = 0; k < kLeverPoints; ++k)
    s.lever_x.push_back(-0.5 * length + length * k / (kLeverPoints - 1));
  s.workable_along.assign(o.headings.size(), {});
  for (double x : s.lever_x) {
    OperabilityOptions at = o;
    at.lever_arm[0] = x;
    const std::shared_ptr<const LinearLegModel> lx = sweepLinearLegs(at);
    for (std::size_t h = 0; h < o.headings.size(); ++h)
      s.workable_along[h].push_back(workable_percent(bins_at(at, *lx, d, o.headings[h]), 1.0, total));
  }
  return s;
}

}  // namespace gsp::studies
