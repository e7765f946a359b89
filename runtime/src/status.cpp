#include "gsp/status.h"

#include <cstdio>

namespace gsp {

const char* toString(StatusCode c) {
  switch (c) {
    case StatusCode::ok: return "ok";
    case StatusCode::not_finite: return "not_finite";
    case StatusCode::bad_measurement: return "bad_measurement";
    case StatusCode::leg_too_short: return "leg_too_short";
    case StatusCode::leg_too_long: return "leg_too_long";
    case StatusCode::near_singularity: return "near_singularity";
    case StatusCode::no_convergence: return "no_convergence";
    case StatusCode::singular_matrix: return "singular_matrix";
    case StatusCode::unreachable: return "unreachable";
    case StatusCode::force_limit: return "force_limit";
  }
  return "unknown";
}

std::string describe(const Status& s) {
  const auto [code, leg, stage, value, limit] = s;
  const std::string where = stage > 0 ? "stage " + std::to_string(stage) + (leg >= 0 ? " " : ": ") : "";
  char buf[256];
  switch (code) {
    case StatusCode::ok: return "ok";
    case StatusCode::not_finite: std::snprintf(buf, sizeof buf, "an input is NaN or infinite"); break;
    case StatusCode::bad_measurement: std::snprintf(buf, sizeof buf, "a measured value is NaN or infinite"); break;
    case StatusCode::leg_too_short:
      std::snprintf(buf, sizeof buf, "leg %d is %.6g m, below its stroke (min %.6g m)", leg + 1, value, limit);
      break;
    case StatusCode::leg_too_long:
      std::snprintf(buf, sizeof buf, "leg %d is %.6g m, above its stroke (max %.6g m)", leg + 1, value, limit);
      break;
    case StatusCode::near_singularity:
      std::snprintf(buf, sizeof buf, "too close to a singularity: cond(J_d) = %.4g exceeds the limit %.4g", value,
                    limit);
      break;
    case StatusCode::no_convergence:
      std::snprintf(buf, sizeof buf, "forward kinematics did not converge: leg-length residual %.3g m", value);
      break;
    case StatusCode::singular_matrix: std::snprintf(buf, sizeof buf, "a linear system is singular"); break;
    case StatusCode::unreachable:
      if (leg >= 0)
        std::snprintf(buf, sizeof buf, "leg %d cannot reach the pose (its axis would be horizontal)", leg + 1);
      else
        std::snprintf(buf, sizeof buf, "the pose is out of reach: no real leg configuration takes it");
      break;
    case StatusCode::force_limit:
      std::snprintf(buf, sizeof buf, "leg %d's force %.6g N is beyond its limit of %.6g N", leg + 1, value, limit);
      break;
  }
  return where + buf;
}

}  // namespace gsp
