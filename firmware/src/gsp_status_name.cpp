// gsp_status_name of gsp_controller.h, shared by both precisions.
#include "gsp/gsp_controller.h"

extern "C" const char* gsp_status_name(gsp_status status) {
  switch (status) {
    case GSP_OK: return "ok";
    case GSP_BAD_MEASUREMENT: return "bad_measurement";
    case GSP_BAD_REFERENCE: return "bad_reference";
    case GSP_UNREACHABLE: return "unreachable";
    case GSP_SINGULAR: return "singular";
    case GSP_NOT_FINITE: return "not_finite";
    case GSP_BAD_ARGUMENT: return "bad_argument";
    case GSP_LEG_TOO_SHORT: return "leg_too_short";
    case GSP_LEG_TOO_LONG: return "leg_too_long";
    case GSP_NEAR_SINGULAR: return "near_singular";
    case GSP_FORCE_LIMIT: return "force_limit";
    case GSP_NO_CONVERGENCE: return "no_convergence";
  }
  return "unknown";
}
