#pragma once
// One time step of the hair, behind one interface. Every integrator pins the
// roots to the head (x_root = pose1 * root_head, v_root its velocity over
// the step), moves the other masses, and applies the scalp contact response
// chosen (StepInputs::response): the paper's before it moves the masses,
// the projection after (follow-the-leader: inside its sweep).
//   paper           the paper's: v += a dt, x += v dt (semi-implicit Euler)
//   verlet          velocity Verlet: x += v dt + a dt^2 / 2, v += (a + a') dt / 2
//   implicit_euler  linearly implicit (backward) Euler, one Newton step per
//                   strand: (M - dt C - dt^2 K) dv = dt (f + dt K v), K the
//                   springs' and bending springs' stiffness matrix with
//                   the transverse part dropped for compressed springs (Choi
//                   and Ko 2002), a block-banded Cholesky solve per strand
//                   (block_band.h)
//   xpbd            extended position-based dynamics (Macklin et al. 2016):
//                   predict, project each segment's distance constraint with
//                   compliance 1 / k (xpbd_iterations Gauss-Seidel sweeps),
//                   v = (x - x_old) / dt
//   ftl             dynamic follow-the-leader (Mueller et al. 2012): predict,
//                   place each mass at rest length from its projected
//                   parent, velocity corrected by -damping * d_{i+1} / dt;
//                   the one integrator with the shape force that holds a
//                   style (the others throw Error on a state with shape_head):
//                   f_i = k_s (x_{i-1} + R o_i - x_i), a zero-length spring
//                   from each mass to where the style puts it beside its
//                   parent (o_i = HairState::shape_head, head frame; R the
//                   head's rotation: a global shape constraint as TressFX's,
//                   on the parent's frame carried by the head). Taken by
//                   backward Euler on x_i beside the parent already placed:
//                   p_i <- (p_i + a (x_{i-1} + R o_i)) / (1 + a), a = k_s dt^2 / m,
//                   stable for any k_s; with its damping c (v_{i-1} - v_i),
//                   c = 2 ratio sqrt(k_s m), implicit too: b = c dt / m,
//                   p_i <- (p_i + a (x_{i-1} + R o_i) + b (x_i + dx_{i-1})) / (1 + a + b),
//                   dx_{i-1} the parent's move this step (a style at rest
//                   stays at rest). It acts on i alone (not in total_energy).
#include <string>
#include <vector>

#include "sim/physics/block_band.h"
#include "sim/physics/hair_state.h"
#include "sim/physics/scalp_contact.h"

namespace hairlod {

enum class Integrator { paper, verlet, implicit_euler, xpbd, ftl };
const char* integrator_name(Integrator i);  // paper, verlet, implicit_euler, xpbd, ftl

// The explicit integrators' (paper, verlet) largest stable step for the
// springs, sqrt(m / k), k the stretch spring plus four times the bending
// spring (the stability study's map, results/stability/).
double explicit_spring_limit_s(const HairPhysics& p, double mass_kg);
double explicit_spring_stiffness(const HairPhysics& p);  // that k, N/m
// The substeps a frame of frame_s needs to step at 0.8 of that limit.
int explicit_spring_substeps(const HairPhysics& p, double mass_kg, double frame_s);

// ftl takes the bending springs (HairPhysics::bending_n_per_m) explicitly, in
// its prediction, and past k_b dt^2 / m = this the hair kinks into tangles
// with no other sign: on the demo's scene at 2 to 32 substeps (README), the
// mean turn between segments at 0.5 is within 11 % of the chain's without
// bending, at 1 up to 1.7x it, at 3 up to 15x. step() refuses it, naming the
// step and the bending that would do.
inline constexpr double kFtlBendingLimit = 0.5;
// The stiffest bending ftl steps at dt for masses of mass_kg: kFtlBendingLimit m / dt^2, N/m.
inline double ftl_bending_limit_n_per_m(double mass_kg, double dt) { return kFtlBendingLimit * mass_kg / (dt * dt); }

struct StepInputs {
  const HairPhysics* physics = nullptr;
  Eigen::Isometry3d pose0 = Eigen::Isometry3d::Identity(), pose1 = Eigen::Isometry3d::Identity();  // head -> world
  const ScalpContact* scalp = nullptr;          // none when null
  ContactResponse response = ContactResponse::projection;
  double dt = 1.0 / 30;
  double ftl_damping = 0.9;                     // ftl's s_damping
  int xpbd_iterations = 4;                      // Gauss-Seidel sweeps per (sub)step
  int threads = 1;                              // ftl: strands in parallel (same answer for any count)
  // ftl with the projection response: a mass whose segment from its parent
  // went through the scalp turns about the parent onto the contact plane at
  // rest length (keep_outside_at_length); false: it is pushed out along the
  // normal by its depth, stretching the segment (the response before issue 19).
  bool keep_lengths = true;
};

// What a step reports.
struct StepStats {
  int scalp_contacts = 0;
};

// Reused buffers (no allocation per step once sized).
struct StepScratch {
  std::vector<Eigen::Vector3d> f, x_prev, a_prev, v_now, predicted;
  std::vector<int> strand_order;  // ftl: strands_by_root, made at the first step
  // ftl with projection contact: per mass, the outward normal of the step's scalp contact (world
  // frame), zero where the mass did not touch.
  std::vector<Eigen::Vector3d> contact_normal;
  std::vector<double> lambda;  // xpbd: per segment
  BlockBand band;              // implicit Euler: one strand's system
  Eigen::VectorXd rhs;
};

// Every strand once, neighbours on the head next to each other: sorted by
// the Morton code of the root (head frame, 10 bits an axis over the roots'
// box). Follow-the-leader steps its strands in this order, so the strands
// stepped together query the same part of the scalp's collision grid while
// it is in cache; the strands are independent in that step, so the order
// changes no result.
std::vector<int> strands_by_root(const HairState& s);

StepStats step(Integrator method, HairState& s, const StepInputs& in, StepScratch& scratch);

}  // namespace hairlod
