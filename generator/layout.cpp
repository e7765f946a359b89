#include "layout.h"

namespace gsp::derive::layout {

namespace {
const char* const kPlateNames[6] = {"x (m)", "y (m)", "z (m)", "alpha (rad)", "beta (rad)", "gamma (rad)"};

void add_inertial(std::vector<std::string>& out, const std::string& body) {
  const char* const fields[kInertial] = {"mass (kg)",    "m*c_x (kg m)", "m*c_y (kg m)", "m*c_z (kg m)",
                                         "Ixx (kg m^2)", "Iyy (kg m^2)", "Izz (kg m^2)", "Ixy (kg m^2)",
                                         "Ixz (kg m^2)", "Iyz (kg m^2)"};
  for (const char* f : fields)
    out.push_back(body + " " + f);
}
}  // namespace

std::vector<std::string> x_names() {
  std::vector<std::string> n;
  for (int i = 1; i <= kLegs; ++i)
    n.push_back("d_" + std::to_string(i) + " (m)");
  for (int i = 1; i <= kLegs; ++i)
    n.push_back("theta_" + std::to_string(i) + " (rad)");
  for (int i = 1; i <= kLegs; ++i)
    n.push_back("psi_" + std::to_string(i) + " (rad)");
  for (const char* p : kPlateNames)
    n.push_back(std::string("plate ") + p);
  return n;
}

std::vector<std::string> x_moving_names() {
  std::vector<std::string> n;
  for (const char* p : kPlateNames)
    n.push_back(std::string("base ") + p);
  for (const std::string& s : x_names())
    n.push_back(s);
  return n;
}

std::vector<std::string> param_names() {
  std::vector<std::string> n;
  for (int i = 1; i <= kLegs; ++i) {
    const std::string leg = "leg " + std::to_string(i);
    n.push_back(leg + " b_x (m)");
    n.push_back(leg + " b_y (m)");
    n.push_back(leg + " b_z (m)");
    n.push_back(leg + " cos(phi_b)");
    n.push_back(leg + " sin(phi_b)");
    n.push_back(leg + " a_x (m)");
    n.push_back(leg + " a_y (m)");
    n.push_back(leg + " a_z (m)");
    add_inertial(n, leg + " base cross");
    add_inertial(n, leg + " cylinder");
    add_inertial(n, leg + " piston");
  }
  add_inertial(n, "plate");
  for (const char* a : {"x", "y", "z"})
    n.push_back(std::string("gravity in base frame, ") + a + " (m/s^2)");
  for (const char* a : {"x", "y", "z"})
    n.push_back(std::string("gravity in world, ") + a + " (m/s^2)");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      n.push_back("mount rotation R(" + std::to_string(r) + "," + std::to_string(c) + ")");
  for (const char* a : {"x", "y", "z"})
    n.push_back(std::string("mount translation ") + a + " (m)");
  return n;
}

}  // namespace gsp::derive::layout
