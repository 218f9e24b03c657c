#include "sim/scene/stepper.h"

#include "sim/physics/contact_passes.h"

namespace hairlod {

Stepper::Stepper(const StepperSetup& setup, PoseAt pose) : setup_(setup), pose_(std::move(pose)) {}

int Stepper::hair_contacts(HairState& s) {
  pairs_.clear();
  return setup_.hair ? resolve_hair_contacts(s, setup_.in, *setup_.hair, setup_.hair_tolerance_m, &pairs_) : 0;
}

FrameStats Stepper::substep(HairState& s) {
  StepInputs& in = setup_.in;
  in.pose0 = pose_(t_s());
  in.pose1 = pose_(double(steps_ + 1) * in.dt);
  FrameStats out;
  if (!setup_.hair_once_per_frame) out.hair_pairs = hair_contacts(s);
  out.scalp_contacts = step(setup_.integrator, s, in, scratch_).scalp_contacts;
  if (setup_.contact_passes > 0)
    contact_and_length_passes(s, in, pairs_, setup_.hair_tolerance_m, setup_.contact_passes);
  ++steps_;
  return out;
}

FrameStats Stepper::frame(HairState& s) {
  FrameStats out;
  if (setup_.hair_once_per_frame) {
    setup_.in.pose0 = setup_.in.pose1 = pose_(t_s());
    out.hair_pairs = hair_contacts(s);
  }
  for (int k = 0; k < setup_.substeps; ++k) {
    const FrameStats sub = substep(s);
    out.scalp_contacts += sub.scalp_contacts, out.hair_pairs += sub.hair_pairs;
  }
  out.last_hair_pairs = int(pairs_.size());
  return out;
}

}  // namespace hairlod
