#pragma once
// Base skeletons (the paper, section 2.2): every strand is a chain of point
// masses joined by springs, mass 0 the root, pinned to the scalp. State as
// struct-of-arrays: mass m of strand s is element s * masses_per_strand + m
// of every array. World frame = the head frame moved by the head's pose.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace hairlod {

struct HairState {
  int masses_per_strand = 0;
  double rest_length_m = 0;  // between consecutive masses (their mean when link_rest_m is given)
  double mass_kg = 0;        // of each mass
  std::vector<Eigen::Vector3d> x, v;  // world positions (m) and velocities (m/s)
  std::vector<Eigen::Vector3d> root_head, normal_head;  // per strand: root and scalp normal in the head frame
  // Per mass: the rest length of the segment from its parent (roots: 0), for
  // strands of different lengths (grooms); empty: rest_length_m everywhere.
  std::vector<double> link_rest_m;
  // Per mass: the shape force's rest offset from its parent, head frame
  // (roots: 0; sim/physics/rest_shape.h); empty: no shape force.
  std::vector<Eigen::Vector3d> shape_head;
  int strands() const { return masses_per_strand ? int(x.size()) / masses_per_strand : 0; }
  bool is_root(size_t i) const { return i % size_t(masses_per_strand) == 0; }
  // The rest length of the segment from mass i's parent to i.
  double rest(size_t i) const { return link_rest_m.empty() ? rest_length_m : link_rest_m[i]; }
};

// The masses' positions in single precision, as geometry and rendering take them.
inline void positions_as_float(const HairState& s, std::vector<Eigen::Vector3f>& out) {
  out.resize(s.x.size());
  for (size_t i = 0; i < s.x.size(); ++i) out[i] = s.x[i].cast<float>();
}

// Everything the forces and contact responses read, SI units.
struct HairPhysics {
  double gravity_mps2 = 9.81;                 // along -Y
  double stiffness_n_per_m = 500;             // Hooke spring between consecutive masses
  double spring_damping_n_s_per_m = 0;        // along each spring, on the relative velocity
  double bending_n_per_m = 0;                 // spring between masses i and i + 2 (0: the paper, none)
  double air_friction_n_s_per_m = 1e-5;       // F = -c (v - wind)
  Eigen::Vector3d wind_mps = Eigen::Vector3d::Zero();
  // The paper's scalp response, each force proportional to the speed just
  // before contact: friction and absorption along that velocity, repulsion
  // against it (section 2.1, steps 2-4).
  double scalp_friction_n_s_per_m = 0, scalp_absorption_n_s_per_m = 0, scalp_repulsion_n_s_per_m = 0;
  double coulomb_mu = 0.3;                    // the projection response's friction
  // The shape force (sim/physics/rest_shape.h), on states with shape_head:
  // F_i = k_shape (x_parent + R shape_head_i - x_i), R the head's rotation (integrators.h, ftl).
  double shape_stiffness_n_per_m = 0.1;
  // Its damping, c (v_parent - v_i) with c = 2 ratio sqrt(k_shape m): a
  // fraction of the critical damping of one mass on its shape spring.
  double shape_damping_ratio = 1.0;
  bool operator==(const HairPhysics&) const = default;
};

// The paper's three contact forces together: (friction + absorption -
// repulsion) * v_before.
inline double paper_response_coefficient(const HairPhysics& p) {
  return p.scalp_friction_n_s_per_m + p.scalp_absorption_n_s_per_m - p.scalp_repulsion_n_s_per_m;
}

}  // namespace hairlod
