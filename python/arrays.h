// NumPy arrays in and out of the module. An input is one state, shape
// (width,), or a batch, shape (N, width); any real dtype is converted to
// float64 and any layout copied to C order, and what cannot be (a wrong
// shape, a complex or text dtype, NaN or Inf, a number beyond the CLI's
// range) is refused with ValueError in the words of `gsp dynamics`. An
// output has the batch's leading dimension, or none for one state.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <initializer_list>
#include <limits>

namespace gsp::python {

namespace py = pybind11;

// The ranges `gsp dynamics` takes (each entry, SI): beyond them no machine of
// this kind moves, and products of the model's terms could overflow double.
constexpr double kMaxPose = 100;          // m, rad
constexpr double kMaxRate = 100;          // m/s, rad/s
constexpr double kMaxAcceleration = 1e5;  // m/s^2, rad/s^2
constexpr double kMaxLegForce = 1e8;      // N (and N, N m on the plate)
constexpr double kNoRange = std::numeric_limits<double>::infinity();

// float64 in C order, converted from whatever NumPy gives.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

class StateArray {
 public:
  StateArray(DoubleArray array, long rows, bool batch, int width)
      : array_(std::move(array)), data_(array_.data()), rows_(rows), batch_(batch), width_(width) {}

  long rows() const { return rows_; }  // 1 for one state
  bool batch() const { return batch_; }
  // Row k of the batch; one state serves every row.
  const double* row(long k) const { return batch_ ? data_ + k * width_ : data_; }
  template <int N>
  Eigen::Map<const Eigen::Matrix<double, N, 1>> vec(long k) const {
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(row(k));
  }

 private:
  DoubleArray array_;  // keeps the (converted) data alive
  const double* data_;
  long rows_;
  bool batch_;
  int width_;
};

// `value` as states of `width` numbers, named `name` in messages ("p",
// "pd", "U"), each entry within +-max_abs (`unit` for the message).
StateArray stateArray(py::handle value, const char* name, int width, double max_abs, const char* unit);
// The same, or one state of zeros when `value` is None.
StateArray stateArrayOrZeros(py::handle value, const char* name, int width, double max_abs, const char* unit);
// One state of `width` numbers given in C++ (a default).
StateArray constantState(const double* values, int width);

// The rows a call computes: N when any input is a batch (every batch must
// have the same N; a single state is used for every row), else one state.
struct Batch {
  long rows = 1;
  bool batch = false;
  long row(long k) const { return batch ? k : -1; }  // for messages: -1 for one state
};
Batch commonBatch(std::initializer_list<const StateArray*> inputs);

// A float64 output of shape (rows, dims...) for a batch, (dims...) for one
// state; made while the GIL is held, filled after it is released.
py::array_t<double> outputArray(const Batch& b, std::initializer_list<py::ssize_t> dims);

// `count` doubles as a 1-D array (a copy).
py::array_t<double> vectorArray(const double* data, py::ssize_t count);
// A fixed-size Eigen matrix as a C-order NumPy array (a copy).
template <class Matrix>
py::array_t<double> matrixArray(const Matrix& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  double* o = out.mutable_data();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      *o++ = m(r, c);
  return out;
}
// Writes a matrix into `out` in C order (row-major).
template <class Matrix>
void writeRowMajor(const Matrix& m, double* out) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      *out++ = m(r, c);
}

}  // namespace gsp::python
