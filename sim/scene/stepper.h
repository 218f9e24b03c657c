#pragma once
// The one place hair time advances: the run, the viewer, the guides command
// and both studies step through a Stepper. Time is the step count times dt
// (no sum of dt drifting); each substep moves the head from pose(t) to
// pose(t + dt), resolves hair-hair contacts (before the integrator, so the
// step's own constraints, follow-the-leader's lengths, have the last word,
// as the paper's response changes the net force before it integrates), then
// takes one step of the integrator with its scalp contacts. With
// contact_passes > 0 the response before the step is not run: the step's
// own hair pairs are solved after it, with the lengths, in up to that many
// rounds (contact_passes.h). With hair_support > 0, first, hair lying on
// hair is held up against the step's gravity (hair_support.h). With
// hair_continuous, last, every mass's move in the substep is checked against
// the other strands' (hair_crossings.h).
#include <functional>
#include <optional>

#include "sim/physics/contact_passes.h"
#include "sim/physics/hair_contact.h"
#include "sim/physics/integrators.h"
#include "sim/scene/thread_choice.h"

namespace hairlod {

// The head's pose (head -> world) at time t_s.
using PoseAt = std::function<Eigen::Isometry3d(double t_s)>;

struct StepperSetup {
  Integrator integrator = Integrator::ftl;
  StepInputs in;  // physics, scalp, response, dt, threads; the poses are the stepper's
  int substeps = 1;  // per frame
  std::optional<BroadPhase> hair;  // hair-hair contact, none when empty
  double hair_tolerance_m = 0.002;
  bool hair_once_per_frame = false;  // the paper's Table 1 timing: hair-hair once a frame, before its substeps
  ContactRounds contact;   // after each substep: rounds of hair contacts and lengths (contact_passes.h); passes 0: none
  int hair_support = 0;    // before each substep: sweeps holding hair on hair against its gravity (hair_support.h)
  bool hair_continuous = false;  // last in each substep: no strand passes through another (hair_crossings.h)
};

struct FrameStats {
  // hair_pairs: found before the substeps' integrator steps, or with contact
  // passes after them (under the tolerance, before the rounds).
  int scalp_contacts = 0, hair_pairs = 0;
  // frame(): the close pairs its last substep found: after the integrator
  // step when contact passes run (the pairs they resolve), before it otherwise.
  int last_hair_pairs = 0;
  // hair_continuous: segment pairs that met during the substeps (before being taken back), and
  // strands set to their start shape carried by the head, pairs still meeting when the rounds ran out.
  int hair_crossings = 0, strands_stopped = 0, hair_crossings_left = 0;
};

class Stepper {
 public:
  Stepper(const StepperSetup& setup, PoseAt pose);

  // One substep of dt; its hair pairs too unless hair_once_per_frame.
  FrameStats substep(HairState& s);
  // `substeps` substeps.
  FrameStats frame(HairState& s);

  long steps() const { return steps_; }
  double t_s() const { return double(steps_) * setup_.in.dt; }
  double dt() const { return setup_.in.dt; }
  // At most this many threads a frame: frame() picks this many or one, by measured time
  // (thread_choice.h); substep() alone uses this many.
  void set_threads(int threads) { setup_.in.threads = threads, choice_ = ThreadChoice(threads); }
  int last_frame_threads() const { return last_threads_; }

 private:
  int hair_contacts(HairState& s);
  int last_pairs_ = 0;  // FrameStats::last_hair_pairs

  StepperSetup setup_;
  PoseAt pose_;
  long steps_ = 0;
  StepScratch scratch_;
  std::vector<Eigen::Vector3d> start_;  // hair_continuous: positions at the substep's start
  ThreadChoice choice_;
  int last_threads_ = 1;
};

}  // namespace hairlod
