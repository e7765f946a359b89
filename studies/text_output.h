// Text and JSON renderings of vectors and matrices for the gsp command.
#pragma once

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <string>

namespace gsp::studies {

nlohmann::json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& v);
// Rows as arrays (row-major).
nlohmann::json matrixJson(const Eigen::Ref<const Eigen::MatrixXd>& m);

// "x 0.000 m, y ..., alpha 0.000 deg ..."
std::string poseText(const Eigen::Ref<const Eigen::VectorXd>& p);
std::string accelerationText(const std::string& title, const Eigen::Ref<const Eigen::VectorXd>& a);
std::string legForceText(const std::string& title, const Eigen::Ref<const Eigen::VectorXd>& U);
std::string legLengthText(const std::string& title, const Eigen::Ref<const Eigen::VectorXd>& d, double min, double max);
std::string matrixText(const std::string& title, const Eigen::Ref<const Eigen::MatrixXd>& m);

}  // namespace gsp::studies
