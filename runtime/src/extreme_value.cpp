#include "gsp/extreme_value.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gsp {

namespace {
constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double GumbelFit::mostProbableMaximum(double windows) const { return mu + beta * std::log(std::max(1.0, windows)); }

GumbelFit fitGumbel(const std::vector<double>& maxima) {
  if (maxima.size() < 2) throw std::invalid_argument("a Gumbel fit needs the maxima of at least two windows");
  double mean = 0;
  for (double x : maxima)
    mean += x;
  mean /= static_cast<double>(maxima.size());
  double ss = 0;
  for (double x : maxima)
    ss += (x - mean) * (x - mean);
  const double s = std::sqrt(ss / static_cast<double>(maxima.size() - 1));
  GumbelFit g;
  g.beta = s * std::sqrt(6.0) / kPi;
  g.mu = mean - kEulerGamma * g.beta;
  return g;
}

}  // namespace gsp
