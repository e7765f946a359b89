// A kernel before emission: named input arrays of symbols, an ordered chain of
// bound intermediate symbols ("let" bindings), and output arrays.
#pragma once

#include "lagrangian.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gsp::derive {

struct KernelInput {
  KernelInput() = default;
  KernelInput(std::string name_, std::string doc_, std::vector<ex> symbols_ = {},
              std::vector<std::string> element_names_ = {})
      : name(std::move(name_)),
        doc(std::move(doc_)),
        symbols(std::move(symbols_)),
        element_names(std::move(element_names_)) {}

  std::string name;  // C++ parameter name
  std::string doc;
  std::vector<ex> symbols;                 // element k is name[k]
  std::vector<std::string> element_names;  // for the generated header
  // For a leg helper's input: what the kernel passes (default: the array of
  // the same name), and whether it depends on the leg index i.
  std::string call_argument;
  bool per_leg = false;
};

struct KernelOutput {
  std::string name;
  std::string doc;
  int rows = 0, cols = 1;
  // Entry k is value[k] at (row[k], col[k]); row-major order of the stored entries.
  std::vector<ex> values;
  std::vector<int> row, col;
  bool symmetric = false;  // only the lower triangle is stored
  bool sparse = false;     // some entries of the rows x cols shape are not stored

  // Emission: entry k is written to name[index[k]] (index empty: name[k]),
  // added to what is there when `accumulate`.
  std::vector<int> index;
  bool accumulate = false;
  bool local = false;             // a local array of the kernel, not a parameter
  bool filled_by_helper = false;  // only the leg helper writes it
  int leg_stride = 0;             // for a leg helper's output: the pointer passed advances by this per leg
};

// The entries an output's array holds: entries written at an index (a
// plate part filling only its share of a leg helper's array) still need
// the whole array.
inline size_t stored_size(const KernelOutput& o) {
  size_t n = o.values.size();
  for (int i : o.index)
    n = std::max(n, static_cast<size_t>(i) + 1);
  return n;
}

struct Binding {
  symbol sym;
  ex value;
  std::string name;  // C++ identifier of the local variable
};

struct Kernel {
  std::string name;
  std::string doc;
  std::vector<KernelInput> inputs;
  std::vector<Binding> bindings;  // in dependency order
  std::vector<KernelOutput> outputs;
  // Work repeated per leg, emitted once as a helper and called for each leg
  // after the kernel's own statements. Its inputs name the kernel's inputs and
  // locals, and "leg": the leg's block of param. Its outputs name the
  // kernel's outputs (see KernelOutput::leg_stride).
  std::shared_ptr<const Kernel> leg_helper;
};

// Name of the leg-parameter input of a leg helper.
inline constexpr const char* kLegInput = "leg";

// Output builders.
KernelOutput dense_vector(const std::string& name, const std::string& doc, const std::vector<ex>& v);
// Row-major dense matrix.
KernelOutput dense_matrix(const std::string& name, const std::string& doc, const ExMatrix& m);
// Lower triangle of a symmetric matrix, row-major, entries that are not
// identically zero only when `drop_zeros`.
KernelOutput symmetric_matrix(const std::string& name, const std::string& doc, const ExMatrix& m, bool drop_zeros);
// Entries that are not identically zero, row-major.
KernelOutput sparse_matrix(const std::string& name, const std::string& doc, const ExMatrix& m);

}  // namespace gsp::derive
