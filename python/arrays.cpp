#include "arrays.h"

#include "errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace gsp::python {

namespace {

// As Python writes a shape: "(3, 5)", "(7,)", "()".
std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k)
    s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string expectedShapes(const char* name, int width) {
  return fmt::format("\"{}\" must be one state, shape ({},), or a batch, shape (N, {})", name, width, width);
}

// Every entry finite and within +-max_abs, named as the CLI names them
// ("p"[3]), with the row first in a batch ("p"[2, 3]).
void checkEntries(const double* v, long rows, bool batch, int width, const char* name, double max_abs,
                  const char* unit) {
  for (long r = 0; r < rows; ++r)
    for (int k = 0; k < width; ++k) {
      const double x = v[r * width + k];
      if (std::isfinite(x) && std::abs(x) <= max_abs) continue;
      const std::string where = batch ? fmt::format("\"{}\"[{}, {}]", name, r, k) : fmt::format("\"{}\"[{}]", name, k);
      if (!std::isfinite(x)) throw InputError(where + " is not finite");
      throw InputError(fmt::format("{} = {:g} is outside +-{:g} ({})", where, x, max_abs, unit));
    }
}

}  // namespace

StateArray stateArray(py::handle value, const char* name, int width, double max_abs, const char* unit) {
  // np.asarray first, so that the dtype can be judged before converting it.
  const py::array any = py::array::ensure(value);
  if (!any) throw InputError(expectedShapes(name, width) + " of numbers");
  const char kind = any.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw InputError(fmt::format("\"{}\" must hold real numbers, got dtype {}", name,
                                 py::str(static_cast<py::object>(any.dtype())).cast<std::string>()));
  if (any.ndim() == 1 && any.shape(0) != width)
    throw InputError(fmt::format("\"{}\" has {} entries, expected {}", name, any.shape(0), width));
  if (!(any.ndim() == 1 || (any.ndim() == 2 && any.shape(1) == width)))
    throw InputError(expectedShapes(name, width) + ", got shape " + shapeText(any));
  // float64 in C order: a copy only when the dtype or the layout differs.
  auto a = DoubleArray::ensure(any);
  if (!a) throw InputError(expectedShapes(name, width) + " of numbers");
  const bool batch = a.ndim() == 2;
  const long rows = batch ? static_cast<long>(a.shape(0)) : 1;
  checkEntries(a.data(), rows, batch, width, name, max_abs, unit);
  return StateArray(std::move(a), rows, batch, width);
}

StateArray stateArrayOrZeros(py::handle value, const char* name, int width, double max_abs, const char* unit) {
  if (!value.is_none()) return stateArray(value, name, width, max_abs, unit);
  const std::vector<double> zeros(static_cast<size_t>(width), 0.0);
  return constantState(zeros.data(), width);
}

StateArray constantState(const double* values, int width) {
  DoubleArray a(width);
  std::copy(values, values + width, a.mutable_data());
  return StateArray(std::move(a), 1, false, width);
}

Batch commonBatch(std::initializer_list<const StateArray*> inputs) {
  Batch b;
  for (const StateArray* s : inputs) {
    if (!s->batch()) continue;
    if (b.batch && s->rows() != b.rows)
      throw InputError(fmt::format("the batches differ in length: {} and {} rows", b.rows, s->rows()));
    b.batch = true;
    b.rows = s->rows();
  }
  return b;
}

py::array_t<double> outputArray(const Batch& b, std::initializer_list<py::ssize_t> dims) {
  std::vector<py::ssize_t> shape;
  if (b.batch) shape.push_back(b.rows);
  shape.insert(shape.end(), dims.begin(), dims.end());
  return py::array_t<double>(shape);
}

py::array_t<double> vectorArray(const double* data, py::ssize_t count) {
  py::array_t<double> out(count);
  std::copy(data, data + count, out.mutable_data());
  return out;
}

}  // namespace gsp::python
