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
  for (const Coordinate* q : coords)
    d += partial(e, *q) * q->rate;
  return d;
}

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
    for (const Coordinate* q : coords)
      order.append(q->rate);
  for (const ex& t : trig)
    order.append(t);
  // No comparison with e here: e's tree depends on GiNaC's address-dependent
  // term order (the emitter's canonical DAG hides that from the output, a
  // count of e's tree would not), so the caller decides on the emitted cost.
  return GiNaC::collect(x, order);
}

}  // namespace gsp::derive
