// A plant that is not the controllers' model: the nominal robots with each
// parameter's deviation drawn from a distribution (docs/model.md section 5,
// "Tolerances"). Read from a TOML file whose tables are [lower.<parameter>]
// and [upper.<parameter>], each
//   distribution = "normal" or "uniform"
//   bounds = [lo, hi]    in the parameter's unit (normal: truncated there)
//   sigma = ...          normal only, > 0 (and mean = ..., default 0)
// The parameters and their units:
//   payload_mass       kg   added to the payload's mass (a robot without one gets a point mass)
//   payload_com        mm   added to each coordinate of its centre of mass (one draw each)
//   payload_inertia    %    of each moment of its tensor (one draw each)
//   joint_position     mm   added to each coordinate of each joint, base and plate (36 draws)
//   leg_length_offset  mm   each leg's encoder zero: it reads the leg this much short
//   friction           %    of each leg's drive friction (Coulomb, breakaway and viscous alike)
//   reflected_inertia  %    of each leg's rotor inertia
// Drawn in that order, stage 1 then stage 2, from one seeded generator: a
// seed gives the same plant on every machine and for any number of workers.
#pragma once

#include "gsp/robot_description.h"
#include "gsp/types.h"

#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

namespace gsp {

class ToleranceFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Distribution {
  enum class Kind { normal, uniform } kind = Kind::uniform;
  double mean = 0, sigma = 0;  // normal
  double lo = 0, hi = 0;       // bounds
};

struct StageTolerances {
  std::optional<Distribution> payload_mass, payload_com, payload_inertia, joint_position, leg_length_offset, friction,
      reflected_inertia;
  bool empty() const;
};

struct PlantTolerances {
  std::string source;  // the file, for messages
  StageTolerances lower, upper;
};

// Throws ToleranceFileError naming the file, line and key.
PlantTolerances readToleranceFile(const std::string& path);
PlantTolerances parseToleranceText(const std::string& text, const std::string& source_name);

// The generator a plant's draws come from: the standard's mt19937_64 and
// this file's own transforms (uniform from 53 bits, normal by Box-Muller,
// truncated by rejection), so a seed draws the same numbers with any
// standard library.
class ToleranceDraws {
 public:
  explicit ToleranceDraws(std::uint64_t seed) : engine_(seed) {}
  double draw(const Distribution& d);

 private:
  std::mt19937_64 engine_;
  double uniform01();
};

// `nominal` with the stage's deviations drawn; each leg's encoder zero into
// `leg_offsets` (m). The robot is checked again (a draw that makes it no
// robot, a negative payload mass or a tensor not positive definite, is a
// ToleranceFileError naming the parameter).
RobotDescription drawRobot(const RobotDescription& nominal, const StageTolerances& t, ToleranceDraws& draws,
                           const std::string& source, const std::string& stage, Vector6d& leg_offsets);

}  // namespace gsp
