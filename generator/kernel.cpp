#include "kernel.h"

namespace gsp::derive {

KernelOutput dense_vector(const std::string& name, const std::string& doc, const std::vector<ex>& v) {
  KernelOutput o;
  o.name = name;
  o.doc = doc;
  o.rows = static_cast<int>(v.size());
  o.values = v;
  for (int k = 0; k < o.rows; ++k) {
    o.row.push_back(k);
    o.col.push_back(0);
  }
  return o;
}

namespace {
KernelOutput matrix_entries(const std::string& name, const std::string& doc, const ExMatrix& m, bool lower_only,
                            bool drop_zeros) {
  KernelOutput o;
  o.name = name;
  o.doc = doc;
  o.rows = static_cast<int>(m.size());
  o.cols = o.rows ? static_cast<int>(m[0].size()) : 0;
  o.symmetric = lower_only;
  for (int r = 0; r < o.rows; ++r)
    for (int c = 0; c < (lower_only ? r + 1 : o.cols); ++c) {
      if (drop_zeros && m[r][c].is_zero()) {
        o.sparse = true;
        continue;
      }
      o.values.push_back(m[r][c]);
      o.row.push_back(r);
      o.col.push_back(c);
    }
  return o;
}
}  // namespace

KernelOutput dense_matrix(const std::string& name, const std::string& doc, const ExMatrix& m) {
  return matrix_entries(name, doc, m, false, false);
}

KernelOutput symmetric_matrix(const std::string& name, const std::string& doc, const ExMatrix& m, bool drop_zeros) {
  return matrix_entries(name, doc, m, true, drop_zeros);
}

KernelOutput sparse_matrix(const std::string& name, const std::string& doc, const ExMatrix& m) {
  return matrix_entries(name, doc, m, false, true);
}

}  // namespace gsp::derive
