#pragma once
// Ball-racket impact of a frictionless racket with restitution e (Muelling et al.):
//   O = I + (1 + e) n n^T (V - I)
// I, O: ball velocity before and after, n: racket normal, V: racket velocity. Inverting it for
// a wanted O gives n = (O - I)/|O - I| and, for a racket moving along n, V = ((O + e I).n/(1+e)) n.
#include <Eigen/Core>

namespace es {

inline Eigen::Vector3d mirror_law(const Eigen::Vector3d& incoming, const Eigen::Vector3d& normal,
                                  const Eigen::Vector3d& racket_velocity, double restitution) {
  return incoming + (1.0 + restitution) * normal * normal.dot(racket_velocity - incoming);
}

struct RacketState {
  Eigen::Vector3d normal;
  Eigen::Vector3d velocity;
};

inline RacketState racket_for_return(const Eigen::Vector3d& incoming, const Eigen::Vector3d& outgoing,
                                     double restitution) {
  const Eigen::Vector3d n = (outgoing - incoming).normalized();
  return {n, (outgoing + restitution * incoming).dot(n) / (1.0 + restitution) * n};
}

}  // namespace es
