// Generalized coordinates as GiNaC symbols. An angle enters every expression
// only through its own sine and cosine symbols, so that each kernel computes
// sin/cos once per call (or derives them algebraically, as the task-space
// kernels do) and derivatives follow the chain rule below.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace gsp::derive {

using GiNaC::ex;
using GiNaC::symbol;

struct Coordinate {
  std::string name;  // e.g. "theta3"
  std::string unit;  // "m" or "rad"
  bool is_angle = false;
  symbol value;      // the coordinate itself (used directly only by lengths)
  symbol rate;       // its time derivative
  symbol sin_value;  // sin(value), angles only
  symbol cos_value;  // cos(value), angles only
};

// Creates the symbols of one coordinate; call in a fixed order (GiNaC's term
// order follows symbol creation order, and the output must be reproducible).
Coordinate make_length(const std::string& name);
Coordinate make_angle(const std::string& name);
// A generalized speed that is not the rate of a coordinate (a quasi-velocity,
// such as a component of a body twist): its value symbol never appears, so it
// has partial velocities but no partial derivatives.
Coordinate make_speed(const std::string& name, const std::string& unit);

// d e / d q for expressions written in q, sin q and cos q.
ex partial(const ex& e, const Coordinate& q);

// d e / dt along the coordinates' rates, with second derivatives set to zero
// (the "bias" part of a time derivative).
ex time_derivative(const ex& e, const std::vector<const Coordinate*>& coords);

// e with sin^2 + cos^2 = 1 applied for the angles among `coords`: expanded,
// every power of a sine above the first replaced by one of 1 - cos^2, then
// collected recursively in the rates (when `rates_first`) and the sines and
// cosines, in the order of `coords`. The products of rotation matrices in a
// body's terms (R^T R = E hidden in |R^T v|^2) then cancel. The caller
// compares the emitted costs (the reduced form is not always cheaper).
ex reduce_trig(const ex& e, const std::vector<const Coordinate*>& coords, bool rates_first = false);

// d e / d q' (the rate symbol).
inline ex partial_rate(const ex& e, const Coordinate& q) { return e.diff(q.rate); }

}  // namespace gsp::derive
