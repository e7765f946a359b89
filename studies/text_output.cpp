#include "text_output.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::studies {

nlohmann::json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k)
    a.push_back(v[k]);
  return a;
}

nlohmann::json matrixJson(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    a.push_back(vectorJson(Eigen::VectorXd(m.row(r).transpose())));
  return a;
}

std::string poseText(const Eigen::Ref<const Eigen::VectorXd>& p) {
  std::string s;
  for (Eigen::Index k = 0; k + 5 < p.size(); k += 6) {
    if (k) s += " | ";
    s += fmt::format("x {:.4f} m, y {:.4f} m, z {:.4f} m, alpha {:.3f} deg, beta {:.3f} deg, gamma {:.3f} deg", p[k],
                     p[k + 1], p[k + 2], p[k + 3] * kRadToDeg, p[k + 4] * kRadToDeg, p[k + 5] * kRadToDeg);
  }
  return s;
}

std::string accelerationText(const std::string& title, const Eigen::Ref<const Eigen::VectorXd>& a) {
  std::string s = title + ":\n";
  for (Eigen::Index k = 0; k + 5 < a.size(); k += 6)
    s += fmt::format("  linear {:10.5f} {:10.5f} {:10.5f} m/s^2   angular {:10.5f} {:10.5f} {:10.5f} rad/s^2\n", a[k],
                     a[k + 1], a[k + 2], a[k + 3], a[k + 4], a[k + 5]);
  return s;
}

std::string legForceText(const std::string& title, const Eigen::Ref<const Eigen::VectorXd>& U) {
  std::string s = title + " (N):\n ";
  for (Eigen::Index k = 0; k < U.size(); ++k)
    s += fmt::format(" {:>11.3f}", U[k]);
  return s + "\n";
}

std::string legLengthText(const std::string& title, const Eigen::Ref<const Eigen::VectorXd>& d, double min,
                          double max) {
  std::string s = fmt::format("{} (m; stroke {:.4f} to {:.4f}):\n ", title, min, max);
  for (Eigen::Index k = 0; k < d.size(); ++k)
    s += fmt::format(" {:>11.6f}", d[k]);
  return s + "\n";
}

std::string matrixText(const std::string& title, const Eigen::Ref<const Eigen::MatrixXd>& m) {
  std::string s = title + ":\n";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    s += " ";
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      s += fmt::format(" {:>11.5g}", m(r, c));
    s += "\n";
  }
  return s;
}

}  // namespace gsp::studies
