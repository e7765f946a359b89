// Extreme values of a run: the largest of each of several windows fitted
// with a Gumbel distribution (the limit law of maxima of many weakly
// dependent samples), and the most probable largest over a longer span.
// Method of moments: beta = s sqrt(6) / pi, mu = mean - gamma beta (gamma
// Euler's constant) from the windows' maxima (sample standard deviation s);
// the largest of n windows is then Gumbel with the same beta and mode
// mu + beta ln n, so the most probable largest over a span T of windows of
// length w is mu + beta ln(T / w) (Gumbel 1958, Statistics of Extremes).
#pragma once

#include <vector>

namespace gsp {

struct GumbelFit {
  double mu = 0, beta = 0;  // mode and scale of one window's largest
  // The mode of the largest over `windows` windows (>= 1).
  double mostProbableMaximum(double windows) const;
};

// At least two maxima; throws std::invalid_argument otherwise.
GumbelFit fitGumbel(const std::vector<double>& maxima);

}  // namespace gsp
