#pragma once
// Masses against the scalp, which moves with the head: queries are taken
// into the head frame, answered by one of the collision issue's methods,
// and the answers brought back. Two responses:
//   paper       (section 2.1) a mass in contact has its velocity copied and
//               zeroed, then friction, absorption (along the copied velocity)
//               and repulsion (against it) forces proportional to its speed
//   projection  the standard response: a mass that reached the scalp during
//               the step is put back on the surface, its inward normal
//               velocity removed and its tangential velocity reduced by
//               Coulomb friction, |dv_t| <= mu |dv_n|
#include <memory>

#include "collision/point_scalp.h"
#include "sim/physics/hair_state.h"

namespace hairlod {

enum class ScalpMethod { none, paper_exhaustive, paper_binary_search, bvh, sdf_grid, swept };
enum class ContactResponse { paper, projection };

class ScalpContact {
 public:
  // scalp in the head frame. swept needs no shell; the others use `shell`.
  ScalpContact(const TriMesh& scalp, ScalpMethod method, const ShellParams& shell = {});
  ~ScalpContact();
  ScalpContact(ScalpContact&&) noexcept;
  ScalpMethod method() const;

  // Is the mass at world position x touching the scalp? head_from_world
  // is the inverse of the head's pose.
  bool touching(const Eigen::Isometry3d& head_from_world, const Eigen::Vector3d& x) const;

  // The head's poses over a step and their inverses, computed once a step.
  struct StepPoses {
    Eigen::Isometry3d pose1, head_from_world0, head_from_world1;
    StepPoses(const Eigen::Isometry3d& pose0, const Eigen::Isometry3d& p1)
        : pose1(p1), head_from_world0(pose0.inverse()), head_from_world1(p1.inverse()) {}
  };

  // Did the mass moving from x0 (head at pose0) to x1 (head at pose1) reach
  // the scalp? Discrete methods test x1; swept follows the path in the head
  // frame. On contact: the surface point and outward normal, world frame.
  bool reached(const StepPoses& poses, const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, Eigen::Vector3d& surface,
               Eigen::Vector3d& normal) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The paper's response at the start of a step: for every non-root mass
// touching the scalp, v is zeroed and (friction + absorption - repulsion)
// * v_before is added to f. Returns the number of masses in contact.
int paper_scalp_response(HairState& s, const HairPhysics& p, const ScalpContact& scalp,
                         const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3d>& f);

// Masses are put back this far outside the surface (hair's own thickness and
// a margin), so a resting mass is not left exactly on it.
inline constexpr double kSkin_m = 0.0005;

// x behind a contact (surface point and outward normal n, world frame), or
// closer to it than the skin, goes back to the contact point plus the skin,
// or with along_normal = true out along n by its depth.
void put_outside(const Eigen::Vector3d& surface, const Eigen::Vector3d& n, Eigen::Vector3d& x, bool along_normal = false);

// The projection response for one mass that moved from x0 to x: on contact,
// if x ended behind the surface it goes back to the contact point (plus the
// skin), or with along_normal = true it moves out along the contact's
// normal by its depth (a short move for a short path, e.g. a segment from
// its parent); v (when given) loses its inward normal part and Coulomb
// friction acts on the rest. Returns whether it touched.
bool push_out_of_scalp(const ScalpContact& scalp, const ScalpContact::StepPoses& poses, const HairPhysics& p,
                       const Eigen::Vector3d& x0, Eigen::Vector3d& x, Eigen::Vector3d* v, bool along_normal = false);

// A mass at rest length L from its parent kept outside the surface: while
// the segment parent -> x reaches the surface (head at its end pose), x turns
// about the parent onto the contact's plane lifted by the skin (the point of
// the sphere |x - parent| = L nearest x on the outer side; a plane at most L
// below the parent), up to eight times for a curved surface; if it still
// reaches it, x goes to the first point whose segment meets nothing of:
// those planes' points, the contact's normal and 26 directions around the
// parent, all at rest length; then, length given up before the contact, out
// along the normal by its depth, back to where the segment met the surface,
// or short of that along the segment; else the segment's start
// (scalp_contact.cpp, clear_fallback). The segment is tested from `from`
// when given (segment_start), else from the parent. Returns 0 when it never
// reached the surface, 1 when it was kept at length, 2 when it gave up length.
int keep_outside_at_length(const ScalpContact& scalp, const ScalpContact::StepPoses& end_poses,
                           const Eigen::Vector3d& parent, double length_m, Eigen::Vector3d& x,
                           const Eigen::Vector3d* from = nullptr);

// Where mass i's segment from its parent is tested from: the parent, or
// when the parent is the root, the root lifted by the skin along its scalp
// normal (pose: the head's), since a root sits on the remeshed scalp, which
// can lie a chord's sag inside the head surface, and a test from inside
// finds nothing between two points inside.
inline Eigen::Vector3d segment_start(const HairState& s, const Eigen::Isometry3d& pose, size_t i) {
  const size_t parent = i - 1;
  if (!s.is_root(parent)) return s.x[parent];
  return s.x[parent] + kSkin_m * (pose.linear() * s.normal_head[parent / size_t(s.masses_per_strand)]);
}

// Non-root mass i of s kept outside at rest length from its parent, its
// segment tested from segment_start (the head at its end pose).
inline int keep_mass_outside(const ScalpContact& scalp, const ScalpContact::StepPoses& end_poses, HairState& s,
                             size_t i) {
  const Eigen::Vector3d start = segment_start(s, end_poses.pose1, i);
  return keep_outside_at_length(scalp, end_poses, s.x[i - 1], s.rest(i), s.x[i], &start);
}

// The projection response after a step from x_prev, for every non-root
// mass. Returns the number of masses that touched.
int project_out_of_scalp(HairState& s, const std::vector<Eigen::Vector3d>& x_prev, const HairPhysics& p,
                         const ScalpContact& scalp, const Eigen::Isometry3d& pose0, const Eigen::Isometry3d& pose1);

}  // namespace hairlod
