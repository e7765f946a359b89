#include "stage_kernels.h"

#include "cpp_printer.h"
#include "program.h"
#include "task_space.h"

namespace gsp::derive {

namespace L = layout;

namespace {

using Coords = std::vector<const Coordinate*>;

Coords stage_coords(const StageSymbols& s) {
  Coords c;
  for (const Coordinate& q : s.X)
    c.push_back(&q);
  return c;
}

Coords moving_coords(const StageSymbols& s) {
  Coords c;
  for (const Coordinate& q : s.base)
    c.push_back(&q);
  for (const Coordinate& q : s.X)
    c.push_back(&q);
  return c;
}

int index_of(const Coords& all, const Coordinate* q) {
  for (size_t k = 0; k < all.size(); ++k)
    if (all[k] == q) return static_cast<int>(k);
  throw std::logic_error("coordinate " + q->name + " is not in the kernel's coordinate set");
}

std::vector<std::string> names_of(const Coords& c, const std::string& suffix) {
  std::vector<std::string> n;
  for (const Coordinate* q : c)
    n.push_back(q->name + suffix + " (" + q->unit + (suffix.empty() ? "" : "/s") + ")");
  return n;
}

KernelInput coordinate_input(const std::string& name, const std::string& doc, const Coords& c) {
  KernelInput in{name, doc, {}, names_of(c, "")};
  for (const Coordinate* q : c)
    in.symbols.push_back(q->value);
  return in;
}

KernelInput rate_input(const std::string& name, const std::string& doc, const Coords& c) {
  KernelInput in{name, doc, {}, names_of(c, "_dot")};
  for (const Coordinate* q : c)
    in.symbols.push_back(q->rate);
  return in;
}

KernelInput param_input(const StageSymbols& s) {
  KernelInput in{"param", "stage parameters (layout below)", {}, L::param_names()};
  for (const symbol& p : s.param)
    in.symbols.push_back(p);
  return in;
}

// Each angle's sine and cosine, computed once from the input.
void bind_trig(Kernel& k, const Coords& c) {
  for (const Coordinate* q : c)
    if (q->is_angle) {
      k.bindings.push_back({q->sin_value, sin(q->value), q->sin_value.get_name()});
      k.bindings.push_back({q->cos_value, cos(q->value), q->cos_value.get_name()});
    }
}

// A kernel of the stage coordinates (x, and xd when it needs rates).
Kernel coordinate_kernel(const std::string& name, const std::string& doc, const StageSymbols& s, const Coords& c,
                         bool with_rates) {
  Kernel k;
  k.name = name;
  k.doc = doc;
  const std::string what = c.size() == L::kX ? "stage coordinates X" : "base pose, then stage coordinates X";
  k.inputs.push_back(coordinate_input("x", what, c));
  if (with_rates) k.inputs.push_back(rate_input("xd", "their rates", c));
  k.inputs.push_back(param_input(s));
  bind_trig(k, c);
  return k;
}

struct Assembled {
  ExMatrix M;
  std::vector<ex> h, P;
  ex T = 0, V = 0;
};

std::vector<const GroupDynamics*> groups(const StageDerivation& d, bool moving) {
  std::vector<const GroupDynamics*> g;
  g.reserve(L::kLegs + 1);
  for (int i = 0; i < L::kLegs; ++i)
    g.push_back(moving ? &d.moving_leg[i] : &d.leg[i]);
  g.push_back(moving ? &d.moving_plate : &d.plate);
  return g;
}

Assembled assemble(const StageDerivation& d, bool moving) {
  const Coords all = moving ? moving_coords(d.s) : stage_coords(d.s);
  const size_t n = all.size();
  Assembled a;
  a.M.assign(n, std::vector<ex>(n, 0));
  a.h.assign(n, 0);
  a.P.assign(n, 0);
  for (const GroupDynamics* g : groups(d, moving)) {
    for (size_t j = 0; j < g->coords.size(); ++j) {
      const int J = index_of(all, g->coords[j]);
      for (size_t k = 0; k < g->coords.size(); ++k)
        a.M[J][index_of(all, g->coords[k])] += g->M[j][k];
      a.h[J] += g->h[j];
      a.P[J] += g->P[j];
    }
    a.T += g->T;
    a.V += g->V;
  }
  return a;
}

ExMatrix assemble_coriolis(const StageDerivation& d) {
  const Coords all = stage_coords(d.s);
  ExMatrix C(all.size(), std::vector<ex>(all.size(), 0));
  for (const GroupDynamics* g : groups(d, false)) {
    const ExMatrix Cg = christoffel_coriolis(*g);
    for (size_t j = 0; j < g->coords.size(); ++j)
      for (size_t k = 0; k < g->coords.size(); ++k)
        C[index_of(all, g->coords[j])][index_of(all, g->coords[k])] += Cg[j][k];
  }
  return C;
}

std::vector<ex> closure_vector(const StageDerivation& d) {
  std::vector<ex> f;
  for (int i = 0; i < L::kLegs; ++i)
    for (int r = 0; r < 3; ++r)
      f.push_back(d.fixed.closure[i][r]);
  return f;
}

Kernel constraints(const StageDerivation& d) {
  Kernel k = coordinate_kernel(
      "stage_constraints", "Loop closure f(X) = b_i + d_i u_i - (t + R a_i), 3 rows per leg (docs/model.md eq. 5-7).",
      d.s, stage_coords(d.s), false);
  k.outputs.push_back(dense_vector("f", "residual of each leg's loop (m)", closure_vector(d)));
  return k;
}

ExMatrix constraint_jacobian_matrix(const StageDerivation& d) {
  const Coords all = stage_coords(d.s);
  ExMatrix G(L::kQ, std::vector<ex>(L::kX, 0));
  for (int i = 0; i < L::kLegs; ++i)
    for (int r = 0; r < 3; ++r)
      for (const Coordinate* q : d.fixed.closure_coords[i])
        G[3 * i + r][index_of(all, q)] = partial(d.fixed.closure[i][r], *q);
  return G;
}

Kernel constraint_jacobian(const StageDerivation& d) {
  Kernel k = coordinate_kernel("stage_constraint_jacobian", "G = df/dX (18 x 24).", d.s, stage_coords(d.s), false);
  k.outputs.push_back(sparse_matrix("G", "nonzeros of G, row-major", constraint_jacobian_matrix(d)));
  return k;
}

Kernel constraint_bias(const StageDerivation& d) {
  Kernel k =
      coordinate_kernel("stage_constraint_bias", "gamma = -G' X', so that G X'' = gamma on the constraint manifold.",
                        d.s, stage_coords(d.s), true);
  std::vector<ex> gamma;
  for (int i = 0; i < L::kLegs; ++i)
    for (int r = 0; r < 3; ++r) {
      const ex& f = d.fixed.closure[i][r];
      const Coords& c = d.fixed.closure_coords[i];
      gamma.push_back(-time_derivative(time_derivative(f, c), c));
    }
  k.outputs.push_back(dense_vector("gamma", "constraint acceleration bias (m/s^2)", gamma));
  return k;
}

Kernel mass_matrix(const StageDerivation& d, bool moving) {
  const Coords c = moving ? moving_coords(d.s) : stage_coords(d.s);
  Kernel k =
      coordinate_kernel(moving ? "moving_mass_matrix" : "stage_mass_matrix",
                        "Mass matrix M(X), sum of J^T M_body J over the bodies (docs/model.md eq. 16).", d.s, c, false);
  k.outputs.push_back(
      symmetric_matrix("M", "nonzeros of the lower triangle of M, row-major", assemble(d, moving).M, true));
  return k;
}

Kernel coriolis_matrix(const StageDerivation& d) {
  Kernel k = coordinate_kernel("stage_coriolis_matrix",
                               "Coriolis matrix C(X, X') from the Christoffel symbols of M; M' - 2C is skew.", d.s,
                               stage_coords(d.s), true);
  k.outputs.push_back(sparse_matrix("C", "nonzeros of C, row-major", assemble_coriolis(d)));
  return k;
}

Kernel coriolis_force(const StageDerivation& d, bool moving) {
  const Coords c = moving ? moving_coords(d.s) : stage_coords(d.s);
  Kernel k = coordinate_kernel(moving ? "moving_coriolis_force" : "stage_coriolis_force",
                               "Velocity terms h = C(X, X') X', derived body by body (Kane's form).", d.s, c, true);
  k.outputs.push_back(dense_vector("h", "generalized velocity forces", assemble(d, moving).h));
  return k;
}

Kernel gravity_force(const StageDerivation& d, bool moving) {
  const Coords c = moving ? moving_coords(d.s) : stage_coords(d.s);
  Kernel k = coordinate_kernel(moving ? "moving_gravity_force" : "stage_gravity_force",
                               "P = (dV/dX)^T (docs/model.md eq. 19).", d.s, c, false);
  k.outputs.push_back(dense_vector("P", "generalized gravity forces", assemble(d, moving).P));
  return k;
}

Kernel energy(const StageDerivation& d, bool moving) {
  const Coords c = moving ? moving_coords(d.s) : stage_coords(d.s);
  Kernel k = coordinate_kernel(
      moving ? "moving_energy" : "stage_energy",
      moving ? "Kinetic and potential energy, absolute velocities, world gravity." : "Kinetic and potential energy.",
      d.s, c, true);
  const Assembled a = assemble(d, moving);
  k.outputs.push_back(dense_vector("E", "T (J), V (J)", {a.T, a.V}));
  return k;
}

// Operations of `values` after the lowering's CSE, every symbol an input.
long cse_operations(const StageSymbols& s, const std::vector<ex>& values) {
  Kernel k;
  k.name = "cost";
  KernelInput all{"all", ""};
  for (const symbol& p : s.param)
    all.symbols.push_back(p);
  for (const std::vector<Coordinate>* group : {&s.base, &s.twist, &s.X, &s.joint_twist})
    for (const Coordinate& q : *group) {
      all.symbols.insert(all.symbols.end(), {q.value, q.rate});
      if (q.is_angle) all.symbols.insert(all.symbols.end(), {q.sin_value, q.cos_value});
    }
  for (const symbol& g : s.joint_gravity)
    all.symbols.push_back(g);
  k.inputs.push_back(all);
  k.outputs.push_back(dense_vector("v", "", values));
  OpCounts c;
  print_body(lower(k), c);
  return c.total();
}

// Replaces `values` by their reduce_trig forms when those cost less after CSE.
void reduce_if_cheaper(const StageSymbols& s, const Coords& coords, bool rates_first, const std::vector<ex*>& values) {
  std::vector<ex> before, after;
  for (const ex* v : values) {
    before.push_back(*v);
    after.push_back(reduce_trig(*v, coords, rates_first));
  }
  if (cse_operations(s, after) >= cse_operations(s, before)) return;
  for (size_t k = 0; k < values.size(); ++k)
    *values[k] = after[k];
}

// A single body's terms carry R^T R = E unexpanded (m |R^T v|^2 and the like):
// applies sin^2 + cos^2 = 1 to M, h, P and the energies of a group, each where
// that makes it cheaper.
void reduce_trig(const StageSymbols& s, GroupDynamics& g) {
  const size_t n = g.coords.size();
  std::vector<ex*> M, h, P;
  for (size_t j = 0; j < n; ++j) {
    for (size_t k = 0; k <= j; ++k)
      M.push_back(&g.M[j][k]);
    h.push_back(&g.h[j]);
    P.push_back(&g.P[j]);
  }
  reduce_if_cheaper(s, g.coords, false, M);
  reduce_if_cheaper(s, g.coords, true, h);
  reduce_if_cheaper(s, g.coords, false, P);
  reduce_if_cheaper(s, g.coords, true, {&g.T, &g.V});
  for (size_t j = 0; j < n; ++j)
    for (size_t k = j + 1; k < n; ++k)
      g.M[j][k] = g.M[k][j];
}

}  // namespace

std::unique_ptr<StageDerivation> derive_stage() {
  auto d = std::make_unique<StageDerivation>();
  d->s = make_stage_symbols();
  d->fixed = build_stage(d->s, BaseMotion::fixed);
  d->moving = build_stage(d->s, BaseMotion::pose);
  d->twist = build_stage(d->s, BaseMotion::twist);
  for (int i = 0; i < L::kLegs; ++i) {
    d->leg[i] = group_dynamics(d->fixed.legs[i]);
    d->moving_leg[i] = group_dynamics(d->moving.legs[i]);
  }
  d->plate = group_dynamics(d->fixed.plate);
  d->moving_plate = group_dynamics(d->moving.plate);
  d->twist_leg = group_dynamics(d->twist.legs[0]);
  d->twist_plate = group_dynamics(d->twist.plate);
  d->joint_twist_leg = group_dynamics(joint_frame_leg(d->s));
  // The pose-based moving groups stay as derived: their expansion through the
  // base angles and the mount matrix is too large.
  for (GroupDynamics& g : d->leg)
    reduce_trig(d->s, g);
  for (GroupDynamics* g : {&d->plate, &d->twist_leg, &d->twist_plate, &d->joint_twist_leg})
    reduce_trig(d->s, *g);
  return d;
}

const std::vector<KernelRecipe>& kernel_recipes() {
  static const std::vector<KernelRecipe> r = {
      {"stage_constraints", constraints},
      {"stage_constraint_jacobian", constraint_jacobian},
      {"stage_constraint_bias", constraint_bias},
      {"stage_mass_matrix", [](const StageDerivation& d) { return mass_matrix(d, false); }},
      {"stage_coriolis_matrix", coriolis_matrix},
      {"stage_coriolis_force", [](const StageDerivation& d) { return coriolis_force(d, false); }},
      {"stage_gravity_force", [](const StageDerivation& d) { return gravity_force(d, false); }},
      {"stage_energy", [](const StageDerivation& d) { return energy(d, false); }},
      {"moving_mass_matrix", [](const StageDerivation& d) { return mass_matrix(d, true); }},
      {"moving_coriolis_force", [](const StageDerivation& d) { return coriolis_force(d, true); }},
      {"moving_gravity_force", [](const StageDerivation& d) { return gravity_force(d, true); }},
      {"moving_energy", [](const StageDerivation& d) { return energy(d, true); }},
      {"base_twist", base_twist_kernel},
      {"task_kinematics", task_kinematics_kernel},
      {"task_jacobian", task_jacobian_kernel},
      {"task_gravity", task_gravity_kernel},
      {"task_space", task_space_kernel},
      {"task_regressor", task_regressor_kernel},
      {"moving_task_space", moving_task_space_kernel},
      {"moving_task_regressor", moving_task_regressor_kernel},
  };
  return r;
}

}  // namespace gsp::derive
