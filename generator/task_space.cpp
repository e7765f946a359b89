#include "task_space.h"

#include "stage_kernels.h"

#include <functional>
#include <stdexcept>

namespace gsp::derive {

namespace L = layout;

namespace {

using Coords = std::vector<const Coordinate*>;

ExMatrix zeros(size_t rows, size_t cols) { return ExMatrix(rows, std::vector<ex>(cols, 0)); }

ex bind_local(Kernel& k, const std::string& name, const ex& value) {
  symbol s(name);
  k.bindings.push_back({s, value, name});
  return s;
}

void bind_to(Kernel& k, const symbol& s, const ex& value, const std::string& name) {
  k.bindings.push_back({s, value, name});
}

// Binds the values to locals, an entry equal to an earlier one or to its
// negation as that local (M's rows of theta and of the joint frame's w_x
// coincide): the algebra that follows then sees the structure.
class Binder {
 public:
  Binder(Kernel& k, std::string name) : k_(k), name_(std::move(name)) {}
  ex operator()(const std::string& suffix, const ex& value) {
    if (value.is_zero()) return 0;
    for (const auto& [v, sym] : bound_) {
      if ((value - v).expand().is_zero()) return sym;
      if ((value + v).expand().is_zero()) return -sym;
    }
    ex sym = bind_local(k_, name_ + "_" + suffix, value);
    bound_.emplace_back(value, sym);
    return sym;
  }

 private:
  Kernel& k_;
  std::string name_;
  std::vector<std::pair<ex, ex>> bound_;
};

ExMatrix bind_matrix(Kernel& k, const std::string& name, const ExMatrix& m, bool symmetric) {
  Binder bind(k, name);
  ExMatrix b = zeros(m.size(), m.empty() ? 0 : m[0].size());
  for (size_t r = 0; r < m.size(); ++r)
    for (size_t c = 0; c < (symmetric ? r + 1 : m[r].size()); ++c)
      b[r][c] = bind(std::to_string(r) + "_" + std::to_string(c), m[r][c]);
  if (symmetric)
    for (size_t r = 0; r < m.size(); ++r)
      for (size_t c = r + 1; c < m.size(); ++c)
        b[r][c] = b[c][r];
  return b;
}

std::vector<ex> bind_vector(Kernel& k, const std::string& name, const std::vector<ex>& v) {
  Binder bind(k, name);
  std::vector<ex> b;
  for (size_t r = 0; r < v.size(); ++r)
    b.push_back(bind(std::to_string(r), v[r]));
  return b;
}

Coords plate_coords(const StageSymbols& s) {
  Coords c;
  for (int k = 0; k < 6; ++k)
    c.push_back(&s.plate(k));
  return c;
}

// The plate's orientation, handed from the plate-level part to the leg
// helper so that no leg expands it: R, the axes e_k of its angles (dR/dq_k =
// [e_k]x R, so d(R a)/dq_k = e_k x R a) and, with rates, its angular
// velocity w = E q' in base axes and w' at zero angular accelerations. A leg
// then needs only these and its a_i: (R a)' = w x R a and, at zero
// accelerations, (R a)'' = w' x R a + w x (w x R a).
constexpr int kFrameSize = 9 + 9 + 3 + 3;
constexpr int kFrameStaticSize = 9 + 9;  // without rates: R and E

const std::vector<symbol>& frame_symbols() {
  static const std::vector<symbol> f = [] {
    std::vector<symbol> v;
    v.reserve(kFrameSize);
    for (int k = 0; k < kFrameSize; ++k)
      v.emplace_back("frame" + std::to_string(k));
    return v;
  }();
  return f;
}

Coords plate_angles(const StageSymbols& s) { return {&s.plate(3), &s.plate(4), &s.plate(5)}; }

Mat3 transposed(const Mat3& m) {
  Mat3 t;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      t[r][c] = m[c][r];
  return t;
}

bool reduces_to_zero(const ex& e, const Coords& angles) { return reduce_trig(e, angles, true).is_zero(); }

// The axis of each plate angle in base axes, columns of E, from dR/dq_k R^T
// = [e_k]x. Checks dR/dq_k = [e_k]x R and, for w = E q', the second time
// derivative of R at zero accelerations, [w']x R + [w]x [w]x R.
Mat3 plate_axes(const StageDerivation& d) {
  const Mat3& R = d.fixed.plate_R;
  const Coords angles = plate_angles(d.s);
  Mat3 E;
  for (int k = 0; k < 3; ++k) {
    Mat3 dR;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        dR[r][c] = partial(R[r][c], *angles[k]);
    const Mat3 skew = mul(dR, transposed(R));
    const Vec3 e = {reduce_trig(skew[2][1], angles), reduce_trig(skew[0][2], angles), reduce_trig(skew[1][0], angles)};
    for (int c = 0; c < 3; ++c) {
      E[c][k] = e[c];
      const Vec3 column = {R[0][c], R[1][c], R[2][c]};
      const Vec3 rotated = cross(e, column);
      for (int r = 0; r < 3; ++r)
        if (!reduces_to_zero(dR[r][c] - rotated[r], angles)) throw std::logic_error("plate_axes: dR/dq is not [e]x R");
    }
  }
  Vec3 w = zero3(), w_dot;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k)
      w[r] += E[r][k] * angles[k]->rate;
    w_dot[r] = time_derivative(w[r], angles);
  }
  for (int c = 0; c < 3; ++c) {
    const Vec3 column = {R[0][c], R[1][c], R[2][c]};
    const Vec3 second = cross(w_dot, column) + cross(w, cross(w, column));
    for (int r = 0; r < 3; ++r)
      if (!reduces_to_zero(time_derivative(time_derivative(R[r][c], angles), angles) - second[r], angles))
        throw std::logic_error("plate_axes: R'' is not ([w']x + [w]x^2) R");
  }
  return E;
}

// The frame's entries as the plate part computes them: R and E = [e_1 e_2
// e_3] row-major, w, w'.
std::vector<ex> frame_values(const StageDerivation& d, bool with_rates) {
  const Mat3& R = d.fixed.plate_R;
  const Mat3 E = plate_axes(d);
  const Coords angles = plate_angles(d.s);
  std::vector<ex> v;
  for (const Mat3* m : {&R, &E})
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        v.push_back((*m)[r][c]);
  if (!with_rates) return v;
  std::vector<ex> w(3, 0);
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k)
      w[r] += E[r][k] * angles[k]->rate;
    v.push_back(w[r]);
  }
  for (int r = 0; r < 3; ++r)
    v.push_back(time_derivative(w[r], angles));
  return v;
}

// The leg's view of the frame: entry k is its symbol, or the plate's value
// where that is a number (E's zeros and ones).
ex frame_entry(const std::vector<ex>& values, size_t k) {
  return GiNaC::is_a<GiNaC::numeric>(values[k]) ? values[k] : ex(frame_symbols()[k]);
}

Mat3 frame_matrix(const std::vector<ex>& values, int m) {
  Mat3 M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      M[r][c] = frame_entry(values, 9 * m + 3 * r + c);
  return M;
}

Vec3 frame_vector(const std::vector<ex>& values, size_t first) {
  return {frame_entry(values, first), frame_entry(values, first + 1), frame_entry(values, first + 2)};
}

KernelInput values_input(const std::string& name, const std::string& doc, const Coords& c) {
  KernelInput in{name, doc, {}, {}};
  for (const Coordinate* q : c) {
    in.symbols.push_back(q->value);
    in.element_names.push_back(q->name + " (" + q->unit + ")");
  }
  return in;
}

KernelInput rates_input(const std::string& name, const std::string& doc, const Coords& c) {
  KernelInput in{name, doc, {}, {}};
  for (const Coordinate* q : c) {
    in.symbols.push_back(q->rate);
    in.element_names.push_back(q->name + "_dot (" + q->unit + "/s)");
  }
  return in;
}

KernelInput twist_input(const StageSymbols& s) {
  KernelInput in{"twist", "the base's twist (v, w) in base axes (m/s, rad/s), as base_twist gives it", {}, {}};
  for (const Coordinate& q : s.twist) {
    in.symbols.push_back(q.rate);
    in.element_names.push_back(q.name + " (" + q.unit + ")");
  }
  return in;
}

KernelInput param_input(const StageSymbols& s) {
  KernelInput in{"param", "stage parameters (layout above)", {}, L::param_names()};
  for (const symbol& p : s.param)
    in.symbols.push_back(p);
  return in;
}

void bind_trig(Kernel& k, const Coords& c) {
  for (const Coordinate* q : c)
    if (q->is_angle) {
      bind_to(k, q->sin_value, sin(q->value), q->sin_value.get_name());
      bind_to(k, q->cos_value, cos(q->value), q->cos_value.get_name());
    }
}

// The plate-level part: the pose inputs, the plate's sines and cosines
// (a local array handed to the leg helper) and the kernel's outputs.
Kernel plate_part(const std::string& name, const std::string& doc, const StageDerivation& d, bool with_rates,
                  bool with_twist) {
  Kernel k;
  k.name = name;
  k.doc = doc;
  k.inputs.push_back(values_input("p", "plate pose in the base frame", plate_coords(d.s)));
  if (with_rates) k.inputs.push_back(rates_input("pd", "its rates", plate_coords(d.s)));
  if (with_twist) k.inputs.push_back(twist_input(d.s));
  k.inputs.push_back(param_input(d.s));
  bind_trig(k, plate_coords(d.s));
  KernelOutput frame =
      dense_vector("frame", "R and the angles' axes E row-major, w and w' at zero angular accelerations",
                   frame_values(d, with_rates));
  frame.local = true;
  k.outputs.push_back(frame);
  return k;
}

// The leg helper of leg 1's symbols; called with each leg's parameter block.
Kernel leg_part(const std::string& name, const StageDerivation& d, bool with_rates, bool with_twist) {
  const StageSymbols& s = d.s;
  Kernel k;
  k.name = name + "_leg";
  k.doc = "one leg's share of " + name;
  k.inputs.push_back(values_input("p", "plate pose", plate_coords(s)));
  if (with_rates) k.inputs.push_back(rates_input("pd", "its rates", plate_coords(s)));
  const std::vector<symbol>& f = frame_symbols();
  KernelInput frame{"frame", "the plate's orientation (plate part)",
                    std::vector<ex>(f.begin(), f.begin() + (with_rates ? kFrameSize : kFrameStaticSize))};
  k.inputs.push_back(frame);
  if (with_twist) k.inputs.push_back(twist_input(s));
  KernelInput leg{kLegInput, "this leg's parameters", {}, {}};
  leg.call_argument = "param + layout::param_leg + i * layout::kLegStride";
  leg.per_leg = true;
  for (int j = 0; j < L::kLegStride; ++j)
    leg.symbols.push_back(s.leg_param(0, j));
  // Of the stage's parameters, a leg needs only its own and gravity; the
  // lowering refuses any other.
  KernelInput gravity{"gravity", "gravity in the base frame (m/s^2)", {}, {}};
  gravity.call_argument = "param + layout::param_gravity";
  for (int j = 0; j < 3; ++j)
    gravity.symbols.push_back(s.param[L::param_gravity + j]);
  k.inputs.push_back(leg);
  k.inputs.push_back(gravity);
  return k;
}

KernelOutput helper_output(KernelOutput o, int stride, bool accumulate) {
  o.leg_stride = stride;
  o.accumulate = accumulate;
  return o;
}

KernelOutput helper_filled(KernelOutput o) {
  o.filled_by_helper = true;
  return o;
}

// Closed-form inverse kinematics of leg 1 and its velocity map:
// q' = H p', q'' = H p'' + s, with H = K L: L = dl/dp (3 x 6) from the
// plate's frame, K = dq/dl (3 x 3) from the leg's joint angles.
struct LegKinematics {
  ExMatrix K;         // 3 x 3
  ExMatrix L;         // 3 x 6: [identity, e_alpha x r, e_beta x r, e_gamma x r], r = R a
  ExMatrix H;         // 3 x 6, rows d, theta, psi
  std::vector<ex> s;  // 3
};

// The leg's own part of the closure in its joint frame (b_i and phi_i
// taken out): the piston's origin d u(theta, psi).
Vec3 joint_frame_piston(const StageSymbols& s) {
  return RigidFrame()
      .rotated(Axis::x, s.theta(0))
      .rotated(Axis::y, s.psi(0))
      .translated({0, 0, s.d(0).value}, zero3())
      .o;
}

LegKinematics bind_leg_kinematics(Kernel& k, const StageDerivation& d) {
  const StageSymbols& s = d.s;
  const StageModel& m = d.fixed;
  const Coords plate = plate_coords(s);
  const Coordinate &dq = s.d(0), &theta = s.theta(0), &psi = s.psi(0);
  const std::vector<ex> frame = frame_values(d, true);

  // l = t + r - b with r = R a.
  const Vec3 r_value = mul(frame_matrix(frame, 0), s.vec(L::leg_a));
  const Vec3 r = {bind_local(k, "r_x", r_value[0]), bind_local(k, "r_y", r_value[1]), bind_local(k, "r_z", r_value[2])};
  const Vec3 l = m.plate_t + r - s.vec(L::leg_b);
  const Vec3 lb = {bind_local(k, "l_x", l[0]), bind_local(k, "l_y", l[1]), bind_local(k, "l_z", l[2])};
  bind_to(k, dq.value, sqrt(dot(lb, lb)), "d");
  // Reciprocals stay powers of the bound symbols, so GiNaC cancels d * d^-2.
  const ex inv_d = 1 / dq.value;
  const Vec3 u = {bind_local(k, "u_x", lb[0] * inv_d), bind_local(k, "u_y", lb[1] * inv_d),
                  bind_local(k, "u_z", lb[2] * inv_d)};
  // Leg axis in the joint frame: Rz(phi)^T u = (s_psi, -s_theta c_psi, c_theta c_psi).
  const ex cphi = s.leg_param(0, L::leg_cos_phi), sphi = s.leg_param(0, L::leg_sin_phi);
  const ex ux = cphi * u[0] + sphi * u[1], uy = -sphi * u[0] + cphi * u[1];
  const ex& uz = u[2];
  bind_to(k, psi.sin_value, ux, "s_psi");
  bind_to(k, psi.cos_value, sqrt(uy * uy + uz * uz), "c_psi");
  const ex inv_cpsi = 1 / psi.cos_value;
  bind_to(k, theta.sin_value, -uy * inv_cpsi, "s_theta");
  bind_to(k, theta.cos_value, uz * inv_cpsi, "c_theta");

  LegKinematics lk;
  // The partials of l by the plate's angles: e_k x r.
  const Mat3 E = frame_matrix(frame, 1);
  lk.L = zeros(3, 6);
  for (int row = 0; row < 3; ++row)
    lk.L[row][row] = 1;
  for (int angle = 0; angle < 3; ++angle) {
    const Vec3 column = cross({E[0][angle], E[1][angle], E[2][angle]}, r);
    for (int row = 0; row < 3; ++row)
      lk.L[row][3 + angle] =
          column[row].is_zero()
              ? ex(0)
              : bind_local(k, "L_" + std::to_string(row) + "_" + std::to_string(3 + angle), column[row]);
  }

  // The closure f = b + d u - l: G_q = df/dq = [u, d du/dtheta, d du/dpsi]
  // has orthogonal columns of lengths 1, d c_psi and d, so K = G_q^{-1} =
  // diag(1, 1/(d c_psi)^2, 1/d^2) G_q^T, and q' = K l'. Its first row is u.
  const Coords q = {&dq, &theta, &psi};
  const ex norm2[3] = {1, inv_d * inv_d * inv_cpsi * inv_cpsi, inv_d * inv_d};
  // Row 1 is d du/dtheta / (d c_psi)^2: a unit vector over d c_psi.
  const ex inv_dc = bind_local(k, "inv_d_c_psi", inv_d * inv_cpsi);
  ExMatrix K = zeros(3, 3);
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 3; ++c) {
      const ex g = partial(m.closure[0][c], *q[row]);
      K[row][c] = row == 0 ? u[c] : row == 1 ? (g * inv_d * inv_cpsi).expand() * inv_dc : (norm2[row] * g).expand();
    }
  lk.K = bind_matrix(k, "K", K, false);
  ExMatrix H = zeros(3, 6);
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 6; ++c)
      for (int j = 0; j < 3; ++j)
        H[row][c] += lk.K[row][j] * lk.L[j][c];
  lk.H = bind_matrix(k, "H", H, false);
  // l' = t' + w x r (the sum of L's columns times the rates).
  const Vec3 w = frame_vector(frame, 18), w_dot = frame_vector(frame, 21);
  const Vec3 r_rate_value = cross(w, r);
  const Vec3 r_rate = {bind_local(k, "r_dot_x", r_rate_value[0]), bind_local(k, "r_dot_y", r_rate_value[1]),
                       bind_local(k, "r_dot_z", r_rate_value[2])};
  std::vector<ex> l_rate(3, 0);
  for (int j = 0; j < 3; ++j)
    l_rate[j] = plate[j]->rate + r_rate[j];
  l_rate = bind_vector(k, "l_dot", l_rate);
  const char* const rate_names[3] = {"d_dot", "theta_dot", "psi_dot"};
  for (int row = 0; row < 3; ++row) {
    ex rate = 0;
    for (int j = 0; j < 3; ++j)
      rate += lk.K[row][j] * l_rate[j];
    bind_to(k, q[row]->rate, rate, rate_names[row]);
  }
  // f'' = 0 at zero accelerations: s = -K (f_q'' - R'' a), f_q the leg's own
  // part. K f_q'' is invariant under the joint frame's rotation Rz(phi), so
  // it is taken in that frame, where sin^2 + cos^2 = 1 reduces it to the
  // leg's centripetal and Coriolis terms.
  const Vec3 piston = joint_frame_piston(s);
  const Vec3 plate_bias = cross(w_dot, r) + cross(w, r_rate);
  std::vector<ex> bias(3, 0);
  for (int row = 0; row < 3; ++row) {
    ex own = 0;
    for (int j = 0; j < 3; ++j) {
      const ex g = row == 0 ? partial(piston[j], dq) : norm2[row] * partial(piston[j], *q[row]);
      own -= g * time_derivative(time_derivative(piston[j], q), q);
      bias[row] += lk.K[row][j] * plate_bias[j];
    }
    bias[row] += reduce_trig(own, {&theta, &psi});
  }
  lk.s = bind_vector(k, "s", bias);
  return lk;
}

// Adds H^T M H, H^T (M s + h) and H^T P of one body group to a reduced model.
struct Reduced {
  ExMatrix Mbar;
  std::vector<ex> Cbar, Pbar;
  explicit Reduced(size_t n) : Mbar(zeros(n, n)), Cbar(n, 0), Pbar(n, 0) {}
  void add(const ExMatrix& M, const std::vector<ex>& h, const std::vector<ex>& P, const ExMatrix& H,
           const std::vector<ex>& s) {
    const size_t n = M.size(), m = Mbar.size();
    ExMatrix MH = zeros(n, m);
    for (size_t r = 0; r < n; ++r)
      for (size_t c = 0; c < m; ++c)
        for (size_t j = 0; j < n; ++j)
          MH[r][c] += M[r][j] * H[j][c];
    for (size_t a = 0; a < m; ++a)
      for (size_t b = 0; b <= a; ++b)
        for (size_t r = 0; r < n; ++r)
          Mbar[a][b] += H[r][a] * MH[r][b];
    for (size_t r = 0; r < n; ++r) {
      ex bias = h[r];
      for (size_t j = 0; j < n; ++j)
        bias += M[r][j] * s[j];
      for (size_t a = 0; a < m; ++a) {
        Cbar[a] += H[r][a] * bias;
        Pbar[a] += H[r][a] * P[r];
      }
    }
  }
  void add_direct(const GroupDynamics& g) {
    ExMatrix E = zeros(Mbar.size(), Mbar.size());
    for (size_t c = 0; c < Mbar.size(); ++c)
      E[c][c] = 1;
    add(g.M, g.h, g.P, E, std::vector<ex>(Mbar.size(), 0));
  }
};

// Adds one leg's group of bodies through H = K L: its model is first taken
// to the leg vector's coordinates (K^T M K, K^T (M s + h), K^T P: as many
// rows as its own coordinates), then mapped by L, whose translation columns
// are the identity. Cheaper than forming H^T M H directly. K's leading
// `closed` rows and columns are a constant map (a moving base's joint
// twist): that block of K^T M K is formed in closed form and passed through
// `simplify`.
void add_leg(Reduced& reduced, Kernel& leg, const ExMatrix& M, const std::vector<ex>& h, const std::vector<ex>& P,
             const ExMatrix& K, const ExMatrix& L, const std::vector<ex>& s, size_t closed = 0,
             const std::function<ex(const ex&)>& simplify = {}) {
  const size_t n = M.size();
  ExMatrix MK = zeros(n, n), W = zeros(n, n);
  std::vector<ex> force(n, 0), gravity(n, 0);
  for (size_t r = 0; r < n; ++r)
    for (size_t c = closed; c < n; ++c)
      for (size_t j = 0; j < n; ++j)
        MK[r][c] += M[r][j] * K[j][c];
  MK = bind_matrix(leg, "MK", MK, false);
  for (size_t r = 0; r < n; ++r)
    for (size_t c = 0; c <= r; ++c) {
      if (r < closed) {
        for (size_t j = 0; j < closed; ++j)
          for (size_t i = 0; i < closed; ++i)
            W[r][c] += K[j][r] * M[j][i] * K[i][c];
        W[r][c] = simplify(W[r][c].expand());
      } else {
        for (size_t j = 0; j < n; ++j)
          W[r][c] += K[j][c] * MK[j][r];
      }
    }
  for (size_t r = 0; r < n; ++r) {
    ex bias = h[r];
    for (size_t j = 0; j < n; ++j)
      bias += M[r][j] * s[j];
    for (size_t c = 0; c < n; ++c) {
      force[c] += K[r][c] * bias;
      gravity[c] += K[r][c] * P[r];
    }
  }
  reduced.add(bind_matrix(leg, "W", W, true), bind_vector(leg, "f", force), bind_vector(leg, "g", gravity), L,
              std::vector<ex>(n, 0));
}

KernelOutput jd_row(const LegKinematics& lk) { return helper_output(dense_vector("Jd", "", lk.H[0]), 6, false); }

// Each leg length's acceleration at p'' = 0, s_d = d'' - J_d p'' (the d row
// of q'' = H p'' + s, which the leg's bias already holds): the drives'
// reflected inertia needs it (m_r J_d^T s_d in Cbar p'), and from here it
// costs a store, not the plate's orientation again.
KernelOutput leg_bias_row(const LegKinematics& lk) {
  return helper_output(dense_vector("leg_bias", "", {lk.s[0]}), 1, false);
}

KernelOutput leg_bias_output() {
  return helper_filled(dense_vector(
      "leg_bias", "d'' - J_d p'' per leg (m/s^2): the legs' length accelerations at p'' = 0", std::vector<ex>(6, 0)));
}

KernelOutput jd_output() {
  KernelOutput o = dense_matrix("Jd", "J_d = dd/dp (6 x 6), row-major", zeros(6, 6));
  return helper_filled(o);
}

void finish(Kernel& main, Kernel leg) { main.leg_helper = std::make_shared<const Kernel>(std::move(leg)); }

// The plate's accelerations p'': symbols of their own, made once (the
// regressor is the only kernel that takes them).
const std::vector<symbol>& plate_accelerations() {
  static const std::vector<symbol> a = [] {
    std::vector<symbol> v;
    for (const char* n : {"pdd_x", "pdd_y", "pdd_z", "pdd_alpha", "pdd_beta", "pdd_gamma"})
      v.emplace_back(n);
    return v;
  }();
  return a;
}

KernelInput accelerations_input(const StageSymbols& s) {
  KernelInput in{"pdd", "their accelerations", {}, {}};
  for (int k = 0; k < 6; ++k) {
    in.symbols.push_back(plate_accelerations()[k]);
    in.element_names.push_back(s.plate(k).name + "_ddot (" + s.plate(k).unit + "/s^2)");
  }
  return in;
}

// The base twist's rate (v', w' in base axes): symbols of their own, made
// once (the moving-base regressor is the only kernel that takes them).
const std::vector<symbol>& twist_rates() {
  static const std::vector<symbol> a = [] {
    std::vector<symbol> v;
    for (const char* n :
         {"twist_dot_vx", "twist_dot_vy", "twist_dot_vz", "twist_dot_wx", "twist_dot_wy", "twist_dot_wz"})
      v.emplace_back(n);
    return v;
  }();
  return a;
}

KernelInput twist_rate_input(const StageSymbols& s) {
  KernelInput in{
      "twist_dot", "its rate in base axes (m/s^2, rad/s^2), as base_twist's A base'' + bias gives it", {}, {}};
  for (int k = 0; k < 6; ++k) {
    in.symbols.push_back(twist_rates()[k]);
    in.element_names.push_back(s.twist[k].name + "_dot (" + s.twist[k].unit + "/s)");
  }
  return in;
}

// One group's task force H^T (M q'' + h + P) differentiated by one of its
// parameters: the dynamics are linear in them, so this is the parameter's
// column of the regressor.
std::vector<ex> regressor_column(const GroupDynamics& g, const symbol& theta, const ExMatrix& H,
                                 const std::vector<ex>& qdd) {
  const size_t n = g.coords.size(), m = H[0].size();
  std::vector<ex> force(n, 0), column(m, 0);
  for (size_t r = 0; r < n; ++r) {
    force[r] = g.h[r].diff(theta) + g.P[r].diff(theta);
    for (size_t c = 0; c < n; ++c)
      force[r] += g.M[r][c].diff(theta) * qdd[c];
  }
  for (size_t a = 0; a < m; ++a)
    for (size_t r = 0; r < n; ++r)
      column[a] += H[r][a] * force[r];
  return column;
}

}  // namespace

Kernel task_kinematics_kernel(const StageDerivation& d) {
  const std::string name = "task_kinematics";
  Kernel k = plate_part(name,
                        "Inverse kinematics in closed form: leg lengths, leg angle sines and cosines, "
                        "q' = H p' and q'' = H p'' + s (paper eq. 9, 12).",
                        d, true, false);
  Kernel leg = leg_part(name, d, true, false);
  const LegKinematics lk = bind_leg_kinematics(leg, d);
  const StageSymbols& s = d.s;
  const auto rows3 = [](int stride) { return std::vector<int>{0, 6 * stride, 12 * stride}; };
  KernelOutput lengths = helper_output(dense_vector("lengths", "", {s.d(0).value}), 1, false);
  KernelOutput trig =
      helper_output(dense_vector("leg_trig", "",
                                 {s.theta(0).sin_value, s.theta(0).cos_value, s.psi(0).sin_value, s.psi(0).cos_value}),
                    4, false);
  KernelOutput qd = helper_output(dense_vector("qd", "", {s.d(0).rate, s.theta(0).rate, s.psi(0).rate}), 1, false);
  qd.index = rows3(1);
  std::vector<ex> Hv;
  std::vector<int> Hi;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 6; ++c) {
      Hv.push_back(lk.H[r][c]);
      Hi.push_back(36 * r + c);
    }
  KernelOutput H = helper_output(dense_vector("H", "", Hv), 6, false);
  H.index = Hi;
  KernelOutput bias = helper_output(dense_vector("s", "", lk.s), 1, false);
  bias.index = rows3(1);
  leg.outputs = {lengths, trig, qd, H, bias};

  const std::vector<ex> none18(18, 0);
  k.outputs.push_back(helper_filled(dense_vector("lengths", "leg lengths d (m)", std::vector<ex>(6, 0))));
  k.outputs.push_back(helper_filled(
      dense_vector("leg_trig", "per leg: sin theta, cos theta, sin psi, cos psi", std::vector<ex>(24, 0))));
  k.outputs.push_back(helper_filled(dense_vector("qd", "joint rates q' in X order (d', theta', psi')", none18)));
  k.outputs.push_back(helper_filled(dense_matrix("H", "dq/dp (18 x 6), rows in X order, row-major", zeros(18, 6))));
  k.outputs.push_back(helper_filled(dense_vector("s", "q'' - H p'' (18), X order", none18)));
  finish(k, std::move(leg));
  return k;
}

Kernel task_jacobian_kernel(const StageDerivation& d) {
  const std::string name = "task_jacobian";
  Kernel k = plate_part(name, "Leg lengths d and J_d = dd/dp at a plate pose.", d, false, false);
  Kernel leg = leg_part(name, d, false, false);
  const LegKinematics lk = bind_leg_kinematics(leg, d);
  leg.outputs = {helper_output(dense_vector("lengths", "", {d.s.d(0).value}), 1, false), jd_row(lk)};
  k.outputs.push_back(helper_filled(dense_vector("lengths", "leg lengths d (m)", std::vector<ex>(6, 0))));
  k.outputs.push_back(jd_output());
  finish(k, std::move(leg));
  return k;
}

Kernel task_gravity_kernel(const StageDerivation& d) {
  const std::string name = "task_gravity";
  Kernel k = plate_part(name, "The paper's controller terms: J_d and Pbar = H^T P.", d, false, false);
  Kernel leg = leg_part(name, d, false, false);
  const LegKinematics lk = bind_leg_kinematics(leg, d);
  Reduced r(6);
  r.add(zeros(3, 3), std::vector<ex>(3, 0), d.leg[0].P, lk.H, std::vector<ex>(3, 0));
  leg.outputs = {jd_row(lk), helper_output(dense_vector("Pbar", "", r.Pbar), 0, true)};
  k.outputs.push_back(jd_output());
  k.outputs.push_back(dense_vector("Pbar", "task-space gravity H^T P", d.plate.P));
  finish(k, std::move(leg));
  return k;
}

Kernel task_space_kernel(const StageDerivation& d) {
  const std::string name = "task_space";
  Kernel k = plate_part(name, "Reduced model of a stage on a fixed base: Mbar p'' + Cbar p' + Pbar = J_d^T U + Qbar.",
                        d, true, false);
  Kernel leg = leg_part(name, d, true, false);
  const LegKinematics lk = bind_leg_kinematics(leg, d);
  const GroupDynamics& g = d.leg[0];
  Reduced legs(6);
  add_leg(legs, leg, bind_matrix(leg, "M", g.M, true), bind_vector(leg, "h", g.h), bind_vector(leg, "P", g.P), lk.K,
          lk.L, lk.s);
  leg.outputs = {jd_row(lk), helper_output(symmetric_matrix("Mbar", "", legs.Mbar, false), 0, true),
                 helper_output(dense_vector("Cbar_pd", "", legs.Cbar), 0, true),
                 helper_output(dense_vector("Pbar", "", legs.Pbar), 0, true), leg_bias_row(lk)};
  Reduced plate(6);
  plate.add_direct(d.plate);
  k.outputs.push_back(jd_output());
  k.outputs.push_back(symmetric_matrix("Mbar", "lower triangle of Mbar, row-major", plate.Mbar, false));
  k.outputs.push_back(dense_vector("Cbar_pd", "Cbar p' = H^T (M s + C X')", plate.Cbar));
  k.outputs.push_back(dense_vector("Pbar", "H^T P", plate.Pbar));
  k.outputs.push_back(leg_bias_output());
  finish(k, std::move(leg));
  return k;
}

Kernel moving_task_space_kernel(const StageDerivation& d) {
  const std::string name = "moving_task_space";
  Kernel k = plate_part(name,
                        "Reduced model of a stage on a moving base, over (base twist, plate pose), with absolute "
                        "velocities: Mbar [twist' ; p''] + Cbar_pd + Pbar = [base wrench ; J_d^T U + Qbar].",
                        d, true, true);
  Kernel leg = leg_part(name, d, true, true);
  const LegKinematics lk = bind_leg_kinematics(leg, d);
  // The leg's dynamics are taken in its joint frame (b, Rz(phi)), free of
  // b and phi: the joint frame's twist is A twist (A constant per leg), its
  // gravity Rz^T g. Then (joint twist, q)' = [A 0; 0 K] [E 0; 0 L] (twist, p)'
  // and the bias is [0; s].
  const StageSymbols& ss = d.s;
  const Vec3 v = {ss.twist[0].rate, ss.twist[1].rate, ss.twist[2].rate};
  const Vec3 w = {ss.twist[3].rate, ss.twist[4].rate, ss.twist[5].rate};
  const Mat3 Rz = rotation(Axis::z, ss.leg_param(0, L::leg_cos_phi), ss.leg_param(0, L::leg_sin_phi));
  const Vec3 joint_v = mul_transposed(Rz, v + cross(w, ss.vec(L::param_leg + L::leg_b)));
  const Vec3 joint_w = mul_transposed(Rz, w);
  const Vec3 joint_g =
      mul_transposed(Rz, {ss.param[L::param_gravity], ss.param[L::param_gravity + 1], ss.param[L::param_gravity + 2]});
  const std::vector<ex> joint_twist = {joint_v[0], joint_v[1], joint_v[2], joint_w[0], joint_w[1], joint_w[2]};
  for (int c = 0; c < 6; ++c)
    bind_to(leg, GiNaC::ex_to<symbol>(ss.joint_twist[c].rate), joint_twist[c], ss.joint_twist[c].name);
  for (int c = 0; c < 3; ++c)
    bind_to(leg, ss.joint_gravity[c], joint_g[c], ss.joint_gravity[c].get_name());
  ExMatrix K = zeros(9, 9), Lm = zeros(9, 12);
  std::vector<ex> s(9, 0);
  for (int row = 0; row < 6; ++row) {
    Lm[row][row] = 1;
    for (int c = 0; c < 6; ++c)
      K[row][c] = joint_twist[row].diff(ss.twist[c].rate);
  }
  for (int row = 0; row < 3; ++row) {
    for (int c = 0; c < 3; ++c)
      K[6 + row][6 + c] = lk.K[row][c];
    for (int c = 0; c < 6; ++c)
      Lm[6 + row][6 + c] = lk.L[row][c];
    s[6 + row] = lk.s[row];
  }
  const GroupDynamics& g = d.joint_twist_leg;
  Reduced legs(12);
  // K^T M K over the joint twist: c_phi^2 + s_phi^2 = 1 takes Rz(phi) out of
  // the translational block and halves the rest.
  const ex cphi = ss.leg_param(0, L::leg_cos_phi), sphi = ss.leg_param(0, L::leg_sin_phi);
  const auto unit_phi = [&](const ex& e) {
    ex x = e;
    for (;;) {
      ex y = x.subs(GiNaC::exmap{{pow(sphi, 2), 1 - pow(cphi, 2)}}, GiNaC::subs_options::algebraic).expand();
      if (y.is_equal(x)) return y;
      x = y;
    }
  };
  add_leg(legs, leg, bind_matrix(leg, "M", g.M, true), bind_vector(leg, "h", g.h), bind_vector(leg, "P", g.P), K, Lm, s,
          6, unit_phi);
  leg.outputs = {jd_row(lk), helper_output(symmetric_matrix("Mbar", "", legs.Mbar, false), 0, true),
                 helper_output(dense_vector("Cbar_pd", "", legs.Cbar), 0, true),
                 helper_output(dense_vector("Pbar", "", legs.Pbar), 0, true), leg_bias_row(lk)};
  Reduced plate(12);
  plate.add_direct(d.twist_plate);
  k.outputs.push_back(jd_output());
  k.outputs.push_back(symmetric_matrix("Mbar", "lower triangle of Mbar (12 x 12), row-major", plate.Mbar, false));
  k.outputs.push_back(dense_vector("Cbar_pd", "velocity terms over (twist, p)", plate.Cbar));
  k.outputs.push_back(dense_vector("Pbar", "gravity terms over (twist, p)", plate.Pbar));
  k.outputs.push_back(leg_bias_output());
  finish(k, std::move(leg));
  return k;
}

// Both regressors: on a fixed base over the leg coordinates q and the plate
// pose; on a moving base over (twist, q) and (twist, p) as
// moving_task_space, of whose rows only the plate's (J_d^T U) are kept.
Kernel regressor_kernel(const StageDerivation& d, const std::string& name, const std::string& doc,
                        const std::string& y_doc, bool moving) {
  const StageSymbols& s = d.s;
  Kernel k = plate_part(name, doc, d, true, moving);
  Kernel leg = leg_part(name, d, true, moving);
  for (Kernel* part : {&k, &leg}) {
    part->inputs.insert(part->inputs.begin() + 2, accelerations_input(s));
    if (moving) part->inputs.insert(part->inputs.begin() + 4, twist_rate_input(s));
  }
  const LegKinematics lk = bind_leg_kinematics(leg, d);
  // q'' = H p'' + s, once per leg; on a moving base (twist, q)' = [E 0; 0 H]
  // (twist, p)' and (twist, q)'' = (twist', H p'' + s).
  const int base = moving ? 6 : 0;
  ExMatrix H = zeros(base + 3, base + 6);
  std::vector<ex> qdd;
  for (int c = 0; c < base; ++c) {
    H[c][c] = 1;
    qdd.push_back(twist_rates()[c]);
  }
  const char* const accel_names[3] = {"d_ddot", "theta_ddot", "psi_ddot"};
  for (int r = 0; r < 3; ++r) {
    ex a = lk.s[r];
    for (int c = 0; c < 6; ++c) {
      H[base + r][base + c] = lk.H[r][c];
      a += lk.H[r][c] * plate_accelerations()[c];
    }
    qdd.push_back(bind_local(leg, accel_names[r], a));
  }
  // Per leg: its three bodies' inertial parameters in the param layout's
  // order, then its drive's reflected mass (m_r d'') and viscous friction
  // (c_v d'), each a column of six task forces: Y[6 * j + row].
  std::vector<ex> leg_columns;
  for (int j = L::leg_cross; j < L::kLegStride; ++j) {
    const std::vector<ex> c = regressor_column(moving ? d.twist_leg : d.leg[0], s.leg_param(0, j), H, qdd);
    leg_columns.insert(leg_columns.end(), c.begin() + base, c.end());
  }
  for (const ex& factor : {qdd[base], ex(s.d(0).rate)})
    for (int a = 0; a < 6; ++a)
      leg_columns.push_back(lk.H[0][a] * factor);
  leg.outputs = {jd_row(lk), helper_output(dense_vector("Y", "", leg_columns), kRegressorLegColumns * 6, false)};
  // The plate with its payload: its own coordinates, H = identity.
  ExMatrix E = zeros(base + 6, base + 6);
  for (int c = 0; c < base + 6; ++c)
    E[c][c] = 1;
  std::vector<ex> plate_qdd(qdd.begin(), qdd.begin() + base);
  plate_qdd.insert(plate_qdd.end(), plate_accelerations().begin(), plate_accelerations().end());
  std::vector<ex> plate_columns;
  std::vector<int> at;
  for (int j = 0; j < L::kInertial; ++j) {
    const std::vector<ex> c =
        regressor_column(moving ? d.twist_plate : d.plate, s.param[L::param_plate + j], E, plate_qdd);
    for (int a = 0; a < 6; ++a) {
      plate_columns.push_back(c[base + a]);
      at.push_back(6 * (L::kLegs * kRegressorLegColumns + j) + a);
    }
  }
  k.outputs.push_back(jd_output());
  KernelOutput Y = dense_vector("Y", y_doc, plate_columns);
  Y.index = at;
  Y.rows = 6 * kRegressorColumns;
  k.outputs.push_back(Y);
  finish(k, std::move(leg));
  return k;
}

Kernel task_regressor_kernel(const StageDerivation& d) {
  return regressor_kernel(d, "task_regressor",
                          "Regressor of a stage on a fixed base: Y(p, p', p'') theta = Mbar p'' + Cbar p' + Pbar = "
                          "J_d^T U, theta the standard parameters (docs/model.md section 12).",
                          "column-major, Y[6 * j + row]: per leg (32 columns) its cross, cylinder and piston (10 "
                          "each, as in param), its reflected mass and viscous friction, then the plate's 10",
                          false);
}

Kernel moving_task_regressor_kernel(const StageDerivation& d) {
  return regressor_kernel(d, "moving_task_regressor",
                          "Regressor of a stage on a moving base, from its twist and the twist's rate: Y theta = "
                          "J_d^T U, the plate rows of moving_task_space's Mbar [twist' ; p''] + Cbar_pd + Pbar, "
                          "theta as task_regressor's (docs/model.md section 12).",
                          "column-major, Y[6 * j + row], columns as task_regressor's", true);
}

Kernel base_twist_kernel(const StageDerivation& d) {
  const StageSymbols& s = d.s;
  Kernel k;
  k.name = "base_twist";
  k.doc =
      "Twist of the base frame (pose(base) * mount) in its own axes, twist = A base', its bias "
      "A' base' (twist' = A base'' + bias) and world gravity in base axes.";
  Coords base;
  for (const Coordinate& q : s.base)
    base.push_back(&q);
  k.inputs.push_back(values_input("base", "base pose in the world (the lower plate's pose)", base));
  k.inputs.push_back(rates_input("based", "its rates", base));
  k.inputs.push_back(param_input(s));
  bind_trig(k, base);
  const RigidFrame f = posed_base_frame(s);
  const std::vector<ex> twist = {f.v[0], f.v[1], f.v[2], f.w[0], f.w[1], f.w[2]};
  ExMatrix A = zeros(6, 6);
  std::vector<ex> bias;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c)
      A[r][c] = twist[r].diff(base[c]->rate);
    bias.push_back(time_derivative(twist[r], base));
  }
  k.outputs.push_back(dense_vector("twist", "(v, w) of the base in its axes", twist));
  k.outputs.push_back(dense_matrix("A", "d twist / d base' (6 x 6), row-major", A));
  k.outputs.push_back(dense_vector("twist_bias", "twist' - A base''", bias));
  k.outputs.push_back(dense_vector("gravity", "world gravity in base axes", {f.g[0], f.g[1], f.g[2]}));
  return k;
}

}  // namespace gsp::derive
