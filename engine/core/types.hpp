#pragma once
// Linear algebra vocabulary shared by the whole engine.
#include <Eigen/Dense>

namespace es {
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
}  // namespace es
