#include "gsp/zero_phase_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gsp {

namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;
};

// One section of the Butterworth: its pole pair's quality factor q.
Biquad low_pass(double k, double q) {
  const double norm = 1 / (1 + k / q + k * k);
  const double b0 = k * k * norm;
  return {b0, 2 * b0, b0, 2 * (k * k - 1) * norm, (1 - k / q + k * k) * norm};
}

// Transposed direct form II from the steady state of x[0] (unit DC gain).
void run(const Biquad& f, std::vector<double>& x) {
  double z1 = (1 - f.b0) * x[0], z2 = (f.b2 - f.a2) * x[0];
  for (double& v : x) {
    const double y = f.b0 * v + z1;
    z1 = f.b1 * v - f.a1 * y + z2;
    z2 = f.b2 * v - f.a2 * y;
    v = y;
  }
}

}  // namespace

void zeroPhaseLowPass(std::vector<double>& x, double rate, double corner) {
  if (x.size() < 2) throw std::invalid_argument("the zero-phase filter needs at least two samples");
  if (!(rate > 0) || !(corner > 0) || !(corner < rate / 2))
    throw std::invalid_argument("the zero-phase filter's corner must lie in (0, rate / 2)");
  const double pi = 3.14159265358979323846;
  const double k = std::tan(pi * corner / rate);
  const Biquad sections[2] = {low_pass(k, 1 / (2 * std::cos(pi / 8))), low_pass(k, 1 / (2 * std::cos(3 * pi / 8)))};
  const long n = static_cast<long>(x.size());
  const long pad = std::min(n - 1, static_cast<long>(std::ceil(6 * rate / corner)));
  // Odd reflection about each end keeps the signal's value and slope there.
  std::vector<double> y(static_cast<size_t>(n + 2 * pad));
  for (long i = 0; i < pad; ++i) {
    y[static_cast<size_t>(i)] = 2 * x.front() - x[static_cast<size_t>(pad - i)];
    y[static_cast<size_t>(n + pad + i)] = 2 * x.back() - x[static_cast<size_t>(n - 2 - i)];
  }
  std::copy(x.begin(), x.end(), y.begin() + pad);
  for (int pass = 0; pass < 2; ++pass) {
    for (const Biquad& s : sections)
      run(s, y);
    std::reverse(y.begin(), y.end());
  }
  std::copy(y.begin() + pad, y.begin() + pad + n, x.begin());
}

}  // namespace gsp
