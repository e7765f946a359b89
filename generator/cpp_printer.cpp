#include "cpp_printer.h"

#include <cstdio>
#include <sstream>

namespace gsp::derive {

std::string format_constant(const GiNaC::numeric& n) {
  if (n.is_integer()) return "real(" + std::to_string(n.to_long()) + ")";
  char buf[40];
  std::snprintf(buf, sizeof buf, "real(%.17g)", n.to_double());
  return buf;
}

namespace {

using K = OpNode::Kind;

enum class Context { Top, Factor };

class Printer {
 public:
  Printer(const Program& p, OpCounts& c) : p_(p), c_(c) {}

  std::string statement(const Statement& s) {
    const OpNode& n = p_.nodes[s.node];
    if (!s.is_output && s.target == n.name) {
      ++c_.locals;
      return "  const real " + s.target + " = " + expr(s.node, Context::Top) + ";\n";
    }
    const std::string lhs = s.is_output ? s.target : "const real " + s.target;
    if (s.accumulate) ++c_.additions;
    return "  " + lhs + (s.accumulate ? " += " : " = ") + ref(s.node, Context::Top) + ";\n";
  }

 private:
  std::string ref(int id, Context ctx) {
    const OpNode& n = p_.nodes[id];
    if (!n.name.empty()) return n.name;
    return expr(id, ctx);
  }

  std::string expr(int id, Context ctx) {
    const OpNode& n = p_.nodes[id];
    switch (n.kind) {
      case K::Leaf: return n.text;
      case K::Constant: return format_constant(n.number);
      case K::Sum: return sum(n, ctx);
      case K::Product: return product(1, n.args);
      case K::Scaled:
        if (n.number == -1) return signed_text(true, ref(n.args[0], Context::Factor), ctx);
        return product(n.number, core_factors(n));
      case K::Power: {
        const std::string s = product(1, {id}, /*inline_power=*/true);
        const bool compound = s.find_first_of("*/") != std::string::npos;
        return ctx == Context::Factor && compound ? "(" + s + ")" : s;
      }
      case K::Call: ++c_.trigonometric; return n.text + "(" + ref(n.args[0], Context::Top) + ")";
    }
    return {};
  }

  static std::string signed_text(bool negative, const std::string& s, Context ctx) {
    if (!negative) return s;
    return ctx == Context::Factor ? "(-" + s + ")" : "-" + s;
  }

  // The factors a Scaled node multiplies its coefficient into.
  std::vector<int> core_factors(const OpNode& n) const {
    const OpNode& core = p_.nodes[n.args[0]];
    if (core.name.empty() && core.kind == K::Product) return core.args;
    return {n.args[0]};
  }

  std::string sum(const OpNode& n, Context ctx) {
    std::string s;
    for (size_t i = 0; i < n.args.size(); ++i) {
      const bool negative = n.negative[i];
      const std::string term = ref(n.args[i], Context::Top);
      if (i == 0)
        s = negative ? "-" + term : term;
      else
        s += (negative ? " - " : " + ") + term;
    }
    c_.additions += static_cast<long>(n.args.size()) - 1;
    return ctx == Context::Factor ? "(" + s + ")" : s;
  }

  // b^e for e > 0 a multiple of 1/2, as products and a square root.
  std::string power_text(int base, const GiNaC::numeric& e) {
    const int twice = (2 * e).to_int();
    const int whole = twice / 2;
    const bool half = twice % 2 != 0;
    std::vector<std::string> parts;
    if (whole > 0) {
      const std::string b = ref(base, Context::Factor);
      for (int k = 0; k < whole; ++k)
        parts.push_back(b);
    }
    if (half) {
      ++c_.square_roots;
      parts.push_back("sqrt(" + ref(base, Context::Top) + ")");
    }
    std::string s;
    for (size_t i = 0; i < parts.size(); ++i)
      s += (i ? "*" : "") + parts[i];
    c_.multiplications += static_cast<long>(parts.size()) - 1;
    return s;
  }

  std::string product(const GiNaC::numeric& coeff, const std::vector<int>& factors, bool inline_power = false) {
    std::vector<std::string> num, den;
    if (coeff != 1) num.push_back(format_constant(coeff));
    for (int f : factors) {
      const OpNode& n = p_.nodes[f];
      const bool open_power = n.kind == K::Power && (n.name.empty() || inline_power);
      if (open_power && n.number < 0)
        den.push_back(power_text(n.args[0], -n.number));
      else if (open_power)
        num.push_back(power_text(n.args[0], n.number));
      else
        num.push_back(ref(f, Context::Factor));
    }
    std::string s;
    for (size_t i = 0; i < num.size(); ++i)
      s += (i ? "*" : "") + num[i];
    if (num.empty()) s = "real(1)";
    c_.multiplications += num.empty() ? 0 : static_cast<long>(num.size()) - 1;
    if (!den.empty()) {
      std::string d;
      for (size_t i = 0; i < den.size(); ++i)
        d += (i ? "*" : "") + den[i];
      const bool compound = den.size() > 1 || d.find('*') != std::string::npos;
      c_.multiplications += static_cast<long>(den.size()) - 1;
      ++c_.divisions;
      s += "/" + (compound ? "(" + d + ")" : d);
    }
    return s;
  }

  const Program& p_;
  OpCounts& c_;
};

}  // namespace

std::string print_body(const Program& p, OpCounts& counts) {
  Printer printer(p, counts);
  std::ostringstream os;
  for (const Statement& s : p.statements)
    os << printer.statement(s);
  return os.str();
}

}  // namespace gsp::derive
