#include "coordinates.h"

namespace gsp::derive {

Coordinate make_length(const std::string& name) {
  Coordinate c;
  c.name = name;
  c.unit = "m";
  c.value = symbol(name);
  c.rate = symbol(name + "_dot");
  return c;
}

Coordinate make_angle(const std::string& name) {
  Coordinate c;
  c.name = name;
  c.unit = "rad";
  c.is_angle = true;
  c.value = symbol(name);
  c.rate = symbol(name + "_dot");
  c.sin_value = symbol("s_" + name);
  c.cos_value = symbol("c_" + name);
  return c;
}

Coordinate make_speed(const std::string& name, const std::string& unit) {
  Coordinate c;
  c.name = name;
  c.unit = unit;
  c.value = symbol(name + "_unused");
  c.rate = symbol(name);
  return c;
}

ex partial(const ex& e, const Coordinate& q) {
  ex d = e.diff(q.value);
  if (q.is_angle) d += e.diff(q.sin_value) * q.cos_value - e.diff(q.cos_value) * q.sin_value;
  return d;
}

ex time_derivative(const ex& e, const std::vector<const Coordinate*>& coords) {
  ex d = 0;
  for (const Coordinate* q : coords) d += partial(e, *q) * q->rate;
  return d;
}

namespace {

// Arithmetic operations of an expression tree, shared subtrees counted each time.
long tree_operations(const ex& e) {
  long n = 0;
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) n += static_cast<long>(e.nops()) - 1;
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
    const GiNaC::numeric k = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(e.op(1)));
    n += k.is_integer() ? k.to_long() - 1 : 1;
    return n + tree_operations(e.op(0));
  }
  for (size_t i = 0; i < e.nops(); ++i) n += tree_operations(e.op(i));
  return n;
}

}  // namespace

ex reduce_trig(const ex& e, const std::vector<const Coordinate*>& coords, bool rates_first) {
  GiNaC::exmap rules;
  GiNaC::lst trig;
  for (const Coordinate* q : coords)
    if (q->is_angle) {
      rules[pow(q->sin_value, 2)] = 1 - pow(q->cos_value, 2);
      trig.append(q->sin_value);
      trig.append(q->cos_value);
    }
  if (rules.empty()) return e;
  ex x = e.expand();
  for (;;) {
    const ex y = x.subs(rules, GiNaC::subs_options::algebraic).expand();
    if (y.is_equal(x)) break;
    x = y;
  }
  GiNaC::lst order;
  if (rates_first)
    for (const Coordinate* q : coords) order.append(q->rate);
  for (const ex& t : trig) order.append(t);
  x = GiNaC::collect(x, order);
  return tree_operations(x) < tree_operations(e) ? x : e;
}

}  // namespace gsp::derive
