#pragma once
// Hair states for the physics tests, built from nothing but the physics'
// own types: one strand through given points, or strands hanging straight
// down from roots on the top of a 10 cm sphere, at rest length; all at rest.
#include <cmath>

#include <vector>

#include "sim/physics/hair_state.h"

namespace hairlod::test {

// One strand through x (x[0] its root, its scalp normal +Y).
inline HairState one_strand(std::vector<Eigen::Vector3d> x, double rest_length_m, double mass_kg) {
  HairState s;
  s.masses_per_strand = int(x.size());
  s.rest_length_m = rest_length_m;
  s.mass_kg = mass_kg;
  s.root_head = {x[0]};
  s.normal_head = {Eigen::Vector3d::UnitY()};
  s.v.assign(x.size(), Eigen::Vector3d::Zero());
  s.x = std::move(x);
  return s;
}

inline HairState hanging_strands(int strands, int masses = 80, double length_m = 0.25, double strand_mass_kg = 0.001) {
  HairState s;
  s.masses_per_strand = masses;
  s.rest_length_m = length_m / (masses - 1);
  s.mass_kg = strand_mass_kg / masses;
  for (int i = 0; i < strands; ++i) {
    const double a = 0.3 * i, z = 0.7 + 0.3 * double(i) / strands;
    const Eigen::Vector3d n(std::sqrt(1 - z * z) * std::cos(a), z, std::sqrt(1 - z * z) * std::sin(a));
    s.root_head.push_back(0.1 * n), s.normal_head.push_back(n);
    for (int k = 0; k < masses; ++k) s.x.push_back(0.1 * n - k * s.rest_length_m * Eigen::Vector3d::UnitY());
  }
  s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  return s;
}

}  // namespace hairlod::test
