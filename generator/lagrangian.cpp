#include "lagrangian.h"

namespace gsp::derive {

namespace {

struct Twist {
  Vec3 v, w;
};

// Spatial inertia of a body about its frame origin applied to a twist:
// [m v - h x w; h x v + I w].
Twist spatial_inertia_times(const InertialParameters& p, const Twist& t) {
  return {p.m * t.v - cross(p.h, t.w), cross(p.h, t.v) + mul(p.I, t.w)};
}

ex dot(const Twist& a, const Twist& b) { return derive::dot(a.v, b.v) + derive::dot(a.w, b.w); }

Twist partial_rate(const Twist& t, const Coordinate& q) {
  Twist r;
  for (int k = 0; k < 3; ++k) {
    r.v[k] = t.v[k].diff(q.rate);
    r.w[k] = t.w[k].diff(q.rate);
  }
  return r;
}

Twist bias_derivative(const Twist& t, const std::vector<const Coordinate*>& coords) {
  Twist r;
  for (int k = 0; k < 3; ++k) {
    r.v[k] = time_derivative(t.v[k], coords);
    r.w[k] = time_derivative(t.w[k], coords);
  }
  return r;
}

}  // namespace

GroupDynamics group_dynamics(const BodyGroup& group) {
  GroupDynamics d;
  d.coords = group.coords;
  const size_t n = group.coords.size();
  d.M.assign(n, std::vector<ex>(n, 0));
  d.h.assign(n, 0);
  d.P.assign(n, 0);
  d.T = 0;
  d.V = 0;
  for (const Body& body : group.bodies) {
    const Twist V{body.frame.v, body.frame.w};
    std::vector<Twist> J(n), MJ(n);
    for (size_t j = 0; j < n; ++j) {
      J[j] = partial_rate(V, *group.coords[j]);
      MJ[j] = spatial_inertia_times(body.inertia, J[j]);
    }
    for (size_t j = 0; j < n; ++j)
      for (size_t k = 0; k <= j; ++k)
        d.M[j][k] += dot(J[j], MJ[k]);

    // Kane's form of the velocity terms in body axes: the rate of change of
    // the body's momentum at zero generalized acceleration plus w x momentum.
    const Twist momentum = spatial_inertia_times(body.inertia, V);
    const Twist inertial = spatial_inertia_times(body.inertia, bias_derivative(V, group.coords));
    const Twist wrench{inertial.v + cross(V.w, momentum.v),
                       inertial.w + cross(V.w, momentum.w) + cross(V.v, momentum.v)};
    for (size_t j = 0; j < n; ++j)
      d.h[j] += dot(J[j], wrench);

    // Gravity in Kane's form, -J^T [m g; h x g] (equal to dV/dq for coordinates,
    // and also defined for speeds that are not coordinate rates).
    const Twist gravity{body.inertia.m * body.frame.g, cross(body.inertia.h, body.frame.g)};
    for (size_t j = 0; j < n; ++j)
      d.P[j] -= dot(J[j], gravity);
    d.T += kinetic_energy(body);
    d.V += potential_energy(body);
  }
  for (size_t j = 0; j < n; ++j)
    for (size_t k = j + 1; k < n; ++k)
      d.M[j][k] = d.M[k][j];
  return d;
}

ExMatrix christoffel_coriolis(const GroupDynamics& dyn) {
  const size_t n = dyn.coords.size();
  // dM[l][j][k] = d M_jk / d q_l
  std::vector<ExMatrix> dM(n, ExMatrix(n, std::vector<ex>(n, 0)));
  for (size_t l = 0; l < n; ++l)
    for (size_t j = 0; j < n; ++j)
      for (size_t k = 0; k <= j; ++k)
        dM[l][j][k] = dM[l][k][j] = partial(dyn.M[j][k], *dyn.coords[l]);
  ExMatrix C(n, std::vector<ex>(n, 0));
  for (size_t j = 0; j < n; ++j)
    for (size_t k = 0; k < n; ++k)
      for (size_t l = 0; l < n; ++l)
        C[j][k] += ex(1) / 2 * (dM[l][j][k] + dM[k][j][l] - dM[j][k][l]) * dyn.coords[l]->rate;
  return C;
}

}  // namespace gsp::derive
