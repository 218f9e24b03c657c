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
#include "sim/hair_state.h"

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

  // Is the mass at world position x (head at `pose`) touching the scalp?
  bool touching(const Eigen::Isometry3d& pose, const Eigen::Vector3d& x) const;

  // Did the mass moving from x0 (head at pose0) to x1 (head at pose1) reach
  // the scalp? Discrete methods test x1; swept follows the path in the head
  // frame. On contact: the surface point and outward normal, world frame.
  bool reached(const Eigen::Isometry3d& pose0, const Eigen::Vector3d& x0, const Eigen::Isometry3d& pose1,
               const Eigen::Vector3d& x1, Eigen::Vector3d& surface, Eigen::Vector3d& normal) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The paper's response at the start of a step: for every non-root mass
// touching the scalp, v is zeroed and (friction + absorption - repulsion)
// * v_before is added to f. Returns the number of masses in contact.
int paper_scalp_response(HairState& s, const HairPhysics& p, const ScalpContact& scalp,
                         const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3d>& f);

// The projection response after a step from x_prev: see above. Returns the
// number of masses put back.
int project_out_of_scalp(HairState& s, const std::vector<Eigen::Vector3d>& x_prev, const HairPhysics& p,
                         const ScalpContact& scalp, const Eigen::Isometry3d& pose0, const Eigen::Isometry3d& pose1);

}  // namespace hairlod
