#include "sim/scene/stepper.h"

#include "core/stopwatch.h"
#include "sim/physics/hair_crossings.h"
#include "sim/physics/hair_support.h"

namespace hairlod {

Stepper::Stepper(const StepperSetup& setup, PoseAt pose)
    : setup_(setup), pose_(std::move(pose)), choice_(setup.in.threads) {}

int Stepper::hair_contacts(HairState& s) {
  last_pairs_ = setup_.hair ? resolve_hair_contacts(s, setup_.in, *setup_.hair, setup_.hair_tolerance_m) : 0;
  return last_pairs_;
}

FrameStats Stepper::substep(HairState& s) {
  StepInputs& in = setup_.in;
  in.pose0 = pose_(t_s());
  in.pose1 = pose_(double(steps_ + 1) * in.dt);
  FrameStats out;
  // With contact passes the step's own pairs are resolved after it, and the response before it is not run.
  const bool passes = setup_.contact.passes > 0 && setup_.hair;
  if (setup_.hair_continuous) start_ = s.x;
  if (!setup_.hair_once_per_frame && !passes) out.hair_pairs = hair_contacts(s);
  if (setup_.hair_support > 0 && setup_.hair) {
    const std::vector<ClosePair> near =
        find_close_pairs(s, *setup_.hair, kPairReach * setup_.hair_tolerance_m, in.threads);
    support_hair(s, in, near, setup_.hair_tolerance_m, setup_.hair_support, &scratch_);
  }
  out.scalp_contacts = step(setup_.integrator, s, in, scratch_).scalp_contacts;
  if (passes) {
    last_pairs_ = out.hair_pairs =
        contact_and_length_passes(s, in, *setup_.hair, setup_.hair_tolerance_m, setup_.contact).pairs_found;
  }
  if (setup_.hair_continuous) {
    const CrossingStats c = prevent_crossings(s, start_, in.pose1 * in.pose0.inverse(), in.dt);
    out.hair_crossings = c.contacts, out.strands_stopped = c.stopped, out.hair_crossings_left = c.left;
  }
  ++steps_;
  return out;
}

FrameStats Stepper::frame(HairState& s) {
  const int threads = setup_.in.threads;
  setup_.in.threads = last_threads_ = choice_.next();
  const auto start = SteadyClock::now();
  FrameStats out;
  if (setup_.hair_once_per_frame) {
    setup_.in.pose0 = setup_.in.pose1 = pose_(t_s());
    out.hair_pairs = hair_contacts(s);
  }
  for (int k = 0; k < setup_.substeps; ++k) {
    const FrameStats sub = substep(s);
    out.scalp_contacts += sub.scalp_contacts, out.hair_pairs += sub.hair_pairs;
    out.hair_crossings += sub.hair_crossings, out.strands_stopped += sub.strands_stopped;
    out.hair_crossings_left += sub.hair_crossings_left;
  }
  out.last_hair_pairs = last_pairs_;
  choice_.record(ms_since(start));
  setup_.in.threads = threads;
  return out;
}

}  // namespace hairlod
