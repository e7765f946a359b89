// The five arrays of a task-space model over a batch: J_d and Mbar (N x N,
// C order), Cbar p', Pbar and Qbar (N), made while the GIL is held, filled
// row by row after it is released, then handed to Python as one dict.
#pragma once

#include "arrays.h"

namespace gsp::python {

template <int N>
class TaskSpaceArrays {
 public:
  explicit TaskSpaceArrays(const Batch& b)
      : Jd_(outputArray(b, {N, N})),
        Mbar_(outputArray(b, {N, N})),
        Cbar_pd_(outputArray(b, {N})),
        Pbar_(outputArray(b, {N})),
        Qbar_(outputArray(b, {N})),
        jd_(Jd_.mutable_data()),
        mbar_(Mbar_.mutable_data()),
        c_(Cbar_pd_.mutable_data()),
        p_(Pbar_.mutable_data()),
        q_(Qbar_.mutable_data()) {}

  // Row r's model; no Python call, so it runs without the GIL.
  template <class JdMatrix, class MbarMatrix, class Vector>
  void write(long r, const JdMatrix& Jd, const MbarMatrix& Mbar, const Vector& Cbar_pd, const Vector& Pbar,
             const Vector& Qbar) {
    writeRowMajor(Jd, jd_ + N * N * r);
    writeRowMajor(Mbar, mbar_ + N * N * r);
    writeRowMajor(Cbar_pd, c_ + N * r);
    writeRowMajor(Pbar, p_ + N * r);
    writeRowMajor(Qbar, q_ + N * r);
  }

  py::dict dict() const {
    py::dict out;
    out["Jd"] = Jd_;
    out["Mbar"] = Mbar_;
    out["Cbar_pd"] = Cbar_pd_;
    out["Pbar"] = Pbar_;
    out["Qbar"] = Qbar_;
    return out;
  }

 private:
  py::array_t<double> Jd_, Mbar_, Cbar_pd_, Pbar_, Qbar_;
  double *jd_, *mbar_, *c_, *p_, *q_;
};

}  // namespace gsp::python
