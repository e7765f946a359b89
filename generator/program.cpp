#include "program.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace gsp::derive {

namespace {

using ExSet = std::unordered_set<ex, std::hash<ex>, GiNaC::ex_is_equal>;
template <class T>
using ExMap = std::unordered_map<ex, T, std::hash<ex>, GiNaC::ex_is_equal>;

void collect_symbols(const ex& e, ExSet& visited, ExSet& symbols) {
  if (!visited.insert(e).second) return;
  if (GiNaC::is_a<symbol>(e)) {
    symbols.insert(e);
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i)
    collect_symbols(e.op(i), visited, symbols);
}

bool is_half_integer_power(const GiNaC::numeric& n) { return (2 * n).is_integer(); }

// 64-bit FNV-1a over the bytes of the parts of a node.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  Fnv& add(const std::string& s) {
    for (unsigned char c : s)
      h = (h ^ c) * 1099511628211ull;
    return add_byte(0);
  }
  Fnv& add(std::uint64_t v) {
    for (int k = 0; k < 8; ++k)
      add_byte(static_cast<unsigned char>(v >> (8 * k)));
    return *this;
  }
  Fnv& add_byte(unsigned char c) {
    h = (h ^ c) * 1099511628211ull;
    return *this;
  }
};

std::string exact_text(const GiNaC::numeric& n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

struct Ref {
  int id;
  bool negated;  // the expression is minus the node
};

class Lowering {
 public:
  explicit Lowering(const Kernel& k) : k_(k) {}

  Program run() {
    for (size_t a = 0; a < k_.inputs.size(); ++a)
      for (size_t i = 0; i < k_.inputs[a].symbols.size(); ++i)
        leaf_[k_.inputs[a].symbols[i]] = {k_.inputs[a].name + "[" + std::to_string(i) + "]", static_cast<int>(a)};
    std::unordered_set<std::string> arrays;
    for (const KernelInput& in : k_.inputs)
      arrays.insert(in.name);
    for (const KernelOutput& o : k_.outputs)
      arrays.insert(o.name);
    for (const Binding& b : k_.bindings) {
      if (arrays.count(b.name))
        throw std::runtime_error("kernel " + k_.name + ": local '" + b.name + "' would shadow an argument");
      leaf_[b.sym] = {b.name, -1};
    }
    prog_.input_used.assign(k_.inputs.size(), false);

    const std::vector<bool> live = live_bindings();
    std::vector<int> binding_root(k_.bindings.size(), -1);
    for (size_t b = 0; b < k_.bindings.size(); ++b)
      if (live[b]) binding_root[b] = root(k_.bindings[b].value);
    std::vector<std::vector<int>> output_root(k_.outputs.size());
    for (size_t o = 0; o < k_.outputs.size(); ++o)
      if (!k_.outputs[o].filled_by_helper)
        for (const ex& v : k_.outputs[o].values)
          output_root[o].push_back(root(v));

    // Bindings name their node; an alias is needed when the node is a leaf or
    // already carries another binding's name.
    std::vector<bool> alias(k_.bindings.size(), false);
    for (size_t b = 0; b < k_.bindings.size(); ++b) {
      if (!live[b]) continue;
      OpNode& n = prog_.nodes[binding_root[b]];
      if (n.kind == OpNode::Kind::Leaf || n.kind == OpNode::Kind::Constant || !n.name.empty())
        alias[b] = true;
      else
        n.name = k_.bindings[b].name;
    }
    mark_names();

    emitted_.assign(prog_.nodes.size(), false);
    for (size_t b = 0; b < k_.bindings.size(); ++b) {
      if (!live[b]) continue;
      emit(binding_root[b]);
      if (alias[b]) prog_.statements.push_back({binding_root[b], k_.bindings[b].name, false});
    }
    for (size_t o = 0; o < k_.outputs.size(); ++o) {
      const KernelOutput& out = k_.outputs[o];
      for (size_t i = 0; i < output_root[o].size(); ++i) {
        emit(output_root[o][i]);
        const int at = out.index.empty() ? static_cast<int>(i) : out.index[i];
        prog_.statements.push_back(
            {output_root[o][i], out.name + "[" + std::to_string(at) + "]", true, out.accumulate});
      }
    }
    return prog_;
  }

 private:
  using K = OpNode::Kind;

  struct LeafInfo {
    std::string text;
    int input;  // index of the input array, -1 for a bound symbol
  };

  std::vector<bool> live_bindings() {
    ExSet visited, used;
    for (const KernelOutput& o : k_.outputs)
      if (!o.filled_by_helper)
        for (const ex& v : o.values)
          collect_symbols(v, visited, used);
    std::vector<bool> live(k_.bindings.size(), false);
    for (size_t b = k_.bindings.size(); b-- > 0;) {
      if (!used.count(k_.bindings[b].sym)) continue;
      live[b] = true;
      collect_symbols(k_.bindings[b].value, visited, used);
    }
    return live;
  }

  int root(const ex& e) {
    const Ref r = lower(e);
    const int id = r.negated ? negation(r.id) : r.id;
    ++prog_.nodes[id].uses;
    return id;
  }

  static bool same(const OpNode& a, const OpNode& b) {
    return a.kind == b.kind && a.text == b.text && a.number == b.number && a.args == b.args && a.negative == b.negative;
  }

  // Hash-consing: returns the node equal to n, adding it when new.
  int intern(OpNode n) {
    if (n.kind == K::Sum) {
      std::vector<std::pair<std::uint64_t, size_t>> order;
      for (size_t i = 0; i < n.args.size(); ++i)
        order.push_back({prog_.nodes[n.args[i]].key * 2 + (n.negative[i] ? 1 : 0), i});
      std::sort(order.begin(), order.end());
      std::vector<int> args;
      std::vector<bool> neg;
      for (const auto& [key, i] : order) {
        args.push_back(n.args[i]);
        neg.push_back(n.negative[i]);
      }
      n.args = args;
      n.negative = neg;
    } else if (n.kind == K::Product) {
      std::sort(n.args.begin(), n.args.end(), [&](int a, int b) { return prog_.nodes[a].key < prog_.nodes[b].key; });
    }
    Fnv f;
    f.add(static_cast<std::uint64_t>(n.kind)).add(n.text);
    if (n.kind == K::Constant || n.kind == K::Scaled || n.kind == K::Power) f.add(exact_text(n.number));
    for (size_t i = 0; i < n.args.size(); ++i)
      f.add(prog_.nodes[n.args[i]].key).add_byte(n.kind == K::Sum && n.negative[i] ? 1 : 0);
    n.key = f.h;
    std::vector<int>& bucket = by_key_[n.key];
    for (int id : bucket)
      if (same(prog_.nodes[id], n)) return id;
    for (int a : n.args)
      ++prog_.nodes[a].uses;
    prog_.nodes.push_back(std::move(n));
    const int id = static_cast<int>(prog_.nodes.size()) - 1;
    bucket.push_back(id);
    return id;
  }

  int negation(int id) {
    OpNode n;
    n.kind = K::Scaled;
    n.number = -1;
    n.args = {id};
    return intern(std::move(n));
  }

  Ref lower(const ex& e) {
    if (auto it = memo_.find(e); it != memo_.end()) return it->second;
    const Ref r = lower_new(e);
    memo_.emplace(e, r);
    return r;
  }

  Ref lower_new(const ex& e) {
    OpNode n;
    if (GiNaC::is_a<symbol>(e)) {
      auto it = leaf_.find(e);
      if (it == leaf_.end())
        throw std::runtime_error("kernel " + k_.name + ": symbol '" + GiNaC::ex_to<symbol>(e).get_name() +
                                 "' is neither an input nor bound");
      n.kind = K::Leaf;
      n.text = it->second.text;
      if (it->second.input >= 0) prog_.input_used[it->second.input] = true;
      return {intern(std::move(n)), false};
    }
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      const GiNaC::numeric& v = GiNaC::ex_to<GiNaC::numeric>(e);
      n.kind = K::Constant;
      n.number = abs(v);
      return {intern(std::move(n)), v < 0};
    }
    if (GiNaC::is_a<GiNaC::add>(e)) {
      std::vector<Monomial> terms;
      for (size_t i = 0; i < e.nops(); ++i)
        terms.push_back(monomial(lower(e.op(i))));
      return sum_of(factorize(std::move(terms)));
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      GiNaC::numeric coeff = 1;
      bool negated = false;
      std::vector<int> factors;
      for (size_t i = 0; i < e.nops(); ++i) {
        if (GiNaC::is_a<GiNaC::numeric>(e.op(i))) {
          coeff *= GiNaC::ex_to<GiNaC::numeric>(e.op(i));
          continue;
        }
        const Ref f = lower(e.op(i));
        negated = negated != f.negated;
        factors.push_back(f.id);
      }
      negated = negated != (coeff < 0);
      int core = factors.front();
      if (factors.size() > 1) {
        n.kind = K::Product;
        n.args = factors;
        core = intern(std::move(n));
      }
      if (abs(coeff) == 1) return {core, negated};
      OpNode s;
      s.kind = K::Scaled;
      s.number = abs(coeff);
      s.args = {core};
      return {intern(std::move(s)), negated};
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      if (!GiNaC::is_a<GiNaC::numeric>(e.op(1)) || !is_half_integer_power(GiNaC::ex_to<GiNaC::numeric>(e.op(1))))
        throw std::runtime_error("kernel " + k_.name + ": unsupported power exponent");
      const GiNaC::numeric& exponent = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
      const Ref base = lower(e.op(0));
      bool negated = false;
      int base_id = base.id;
      if (base.negated) {
        if (exponent.is_integer())
          negated = exponent.is_odd();
        else
          base_id = negation(base.id);
      }
      n.kind = K::Power;
      n.number = exponent;
      n.args = {base_id};
      return {intern(std::move(n)), negated};
    }
    const bool is_sin = GiNaC::is_the_function<GiNaC::sin_SERIAL>(e);
    if (is_sin || GiNaC::is_the_function<GiNaC::cos_SERIAL>(e)) {
      const Ref arg = lower(e.op(0));
      n.kind = K::Call;
      n.text = is_sin ? "std::sin" : "std::cos";
      n.args = {arg.id};
      // sin is odd and cos even.
      return {intern(std::move(n)), is_sin && arg.negated};
    }
    throw std::runtime_error("kernel " + k_.name + ": unsupported expression type");
  }

  // A term of a sum as sign * coeff * product of factors (a factor repeated n
  // times stands for a power n).
  struct Monomial {
    bool negated = false;
    GiNaC::numeric coeff = 1;
    std::vector<int> factors;  // sorted by id
  };

  Monomial monomial(const Ref& r) {
    Monomial m;
    m.negated = r.negated;
    int id = r.id;
    const OpNode* n = &prog_.nodes[id];
    if (n->kind == K::Scaled && n->number == -1) {
      m.negated = !m.negated;
      id = n->args[0];
      n = &prog_.nodes[id];
    }
    if (n->kind == K::Constant) {
      m.coeff = n->number;
      return m;
    }
    if (n->kind == K::Scaled) {
      m.coeff = n->number;
      id = n->args[0];
      n = &prog_.nodes[id];
    }
    const std::vector<int> parts = n->kind == K::Product ? n->args : std::vector<int>{id};
    for (int f : parts) {
      const OpNode& fn = prog_.nodes[f];
      if (fn.kind == K::Power && fn.number.is_pos_integer() && fn.number <= 4)
        m.factors.insert(m.factors.end(), fn.number.to_int(), fn.args[0]);
      else
        m.factors.push_back(f);
    }
    std::sort(m.factors.begin(), m.factors.end());
    return m;
  }

  // Greedy multivariate Horner scheme: the factor shared by most terms is
  // taken out, recursively, so a b + a c becomes a (b + c).
  std::vector<Monomial> factorize(std::vector<Monomial> terms) {
    std::map<int, int> count;
    for (const Monomial& m : terms) {
      std::vector<int> distinct = m.factors;
      distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
      for (int f : distinct)
        ++count[f];
    }
    int best = -1, best_count = 1;
    for (const auto& [f, c] : count)
      if (c > best_count || (c == best_count && best >= 0 && prog_.nodes[f].key < prog_.nodes[best].key)) {
        best = f;
        best_count = c;
      }
    if (best < 0) return terms;
    std::vector<Monomial> with, without;
    for (Monomial& m : terms) {
      auto it = std::find(m.factors.begin(), m.factors.end(), best);
      if (it == m.factors.end()) {
        without.push_back(std::move(m));
        continue;
      }
      m.factors.erase(it);
      with.push_back(std::move(m));
    }
    std::vector<Monomial> inner = factorize(std::move(with));
    Monomial taken_out;
    if (inner.size() == 1) {
      taken_out = inner.front();
    } else {
      const Ref r = sum_of(inner);
      taken_out.negated = r.negated;
      taken_out.factors = {r.id};
    }
    taken_out.factors.push_back(best);
    std::sort(taken_out.factors.begin(), taken_out.factors.end());
    std::vector<Monomial> result = factorize(std::move(without));
    result.push_back(std::move(taken_out));
    return result;
  }

  // The node of sign * coeff * factors, repeated factors as powers.
  Ref node_of(const Monomial& m) {
    std::vector<int> parts;
    for (size_t i = 0; i < m.factors.size();) {
      size_t j = i;
      while (j < m.factors.size() && m.factors[j] == m.factors[i])
        ++j;
      if (j - i == 1) {
        parts.push_back(m.factors[i]);
      } else {
        OpNode p;
        p.kind = K::Power;
        p.number = static_cast<long>(j - i);
        p.args = {m.factors[i]};
        parts.push_back(intern(std::move(p)));
      }
      i = j;
    }
    int core;
    if (parts.empty()) {
      OpNode c;
      c.kind = K::Constant;
      c.number = m.coeff;
      return {intern(std::move(c)), m.negated};
    }
    if (parts.size() == 1) {
      core = parts.front();
    } else {
      OpNode p;
      p.kind = K::Product;
      p.args = parts;
      core = intern(std::move(p));
    }
    if (m.coeff == 1) return {core, m.negated};
    OpNode sc;
    sc.kind = K::Scaled;
    sc.number = m.coeff;
    sc.args = {core};
    return {intern(std::move(sc)), m.negated};
  }

  // A sum with its canonical sign: the first term (in key order) is added.
  Ref sum_of(const std::vector<Monomial>& terms) {
    if (terms.size() == 1) return node_of(terms.front());
    OpNode n;
    n.kind = K::Sum;
    for (const Monomial& m : terms) {
      const Ref t = node_of(m);
      n.args.push_back(t.id);
      n.negative.push_back(t.negated);
    }
    size_t first = 0;
    for (size_t i = 1; i < n.args.size(); ++i) {
      const std::uint64_t ki = prog_.nodes[n.args[i]].key * 2 + n.negative[i];
      const std::uint64_t kf = prog_.nodes[n.args[first]].key * 2 + n.negative[first];
      if (ki < kf) first = i;
    }
    const bool flip = n.negative[first];
    if (flip)
      for (size_t i = 0; i < n.negative.size(); ++i)
        n.negative[i] = !n.negative[i];
    return {intern(std::move(n)), flip};
  }

  // A node used more than once, a function call, or the base of a power
  // is computed once into a local.
  void mark_names() {
    for (OpNode& n : prog_.nodes) {
      if (n.kind == K::Call) n.must_name = true;
      if (n.kind == K::Power) {
        const GiNaC::numeric e = abs(n.number);
        if (e != 1 && e != GiNaC::numeric(1, 2) && prog_.nodes[n.args[0]].kind != K::Leaf)
          prog_.nodes[n.args[0]].must_name = true;
      }
    }
    for (OpNode& n : prog_.nodes) {
      if (n.kind == K::Leaf || n.kind == K::Constant) continue;
      const bool cheap_negation = n.kind == K::Scaled && n.number == -1 && prog_.nodes[n.args[0]].kind == K::Leaf;
      if (n.uses >= 2 && !cheap_negation) n.must_name = true;
    }
  }

  void emit(int id) {
    if (emitted_[id]) return;
    emitted_[id] = true;
    OpNode& n = prog_.nodes[id];
    for (int a : n.args)
      emit(a);
    if (n.kind == K::Leaf || n.kind == K::Constant) return;
    if (!n.must_name && n.name.empty()) return;
    if (n.name.empty()) n.name = "t" + std::to_string(temp_count_++);
    prog_.statements.push_back({id, n.name, false});
  }

  const Kernel& k_;
  Program prog_;
  ExMap<Ref> memo_;
  std::unordered_map<std::uint64_t, std::vector<int>> by_key_;
  ExMap<LeafInfo> leaf_;
  std::vector<bool> emitted_;
  int temp_count_ = 0;
};

}  // namespace

Program lower(const Kernel& k) { return Lowering(k).run(); }

}  // namespace gsp::derive
