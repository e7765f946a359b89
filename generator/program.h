// A kernel lowered to straight-line code: a DAG of operations with common
// subexpressions merged (GiNaC has no CSE of its own), each node either
// inlined into its single user or given a local name.
//
// GiNaC orders the terms of sums and products by hash values that depend on
// memory addresses, so the same expression can come out as c (a - b) in one
// run and -c (b - a) in the next. The lowering therefore builds its own
// canonical form: operands sorted by a content hash and every sum's sign
// normalised (its first term positive, the sign moved to its user). The
// emitted code is then the same on every run and machine, and a - b and
// b - a share one node.
#pragma once

#include "kernel.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gsp::derive {

struct OpNode {
  enum class Kind {
    Leaf,      // an input element or a bound local
    Constant,  // a positive number
    Sum,       // args with signs `negative`
    Product,   // two or more positive factors
    Scaled,    // number * args[0], number > 0, or -1 for an explicit negation
    Power,     // args[0] ^ number, number a multiple of 1/2
    Call       // text(args[0]): std::sin, std::cos
  };
  Kind kind = Kind::Leaf;
  std::string text;            // Leaf: the C++ operand; Call: the function
  GiNaC::numeric number;       // Constant value, Scaled factor, Power exponent
  std::vector<int> args;       // operands, in canonical order
  std::vector<bool> negative;  // Sum: whether each term is subtracted
  int uses = 0;                // references from other nodes and statements
  std::uint64_t key = 0;       // content hash
  bool must_name = false;      // computed once into a local
  std::string name;            // local variable, empty when inlined
};

struct Statement {
  int node = -1;
  std::string target;  // "out[3]" for an output, a local's name otherwise
  bool is_output = false;
  bool accumulate = false;  // +=
};

struct Program {
  std::vector<OpNode> nodes;
  std::vector<Statement> statements;  // in emission order, locals before their uses
  std::vector<bool> input_used;       // per kernel input array
};

// Merges common subexpressions, drops dead bindings and orders the statements.
Program lower(const Kernel& k);

}  // namespace gsp::derive
