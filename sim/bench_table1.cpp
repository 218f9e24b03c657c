#include "sim/bench_table1.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim/hair_contact.h"
#include "sim/head_motion.h"
#include "sim/integrators.h"
#include "sim/scalp_contact.h"

namespace hairlod {
namespace {

struct PaperFigure {
  double seconds;  // -1: n/a
  bool more_than;
};

// Table 1 of the paper, seconds per frame, rows x (none, SC, HC, SC+HC).
PaperFigure paper_figure(int row, int column) {
  static const PaperFigure t[4][4] = {{{0.04, false}, {0.04, false}, {-1, false}, {0.04, false}},
                                      {{0.08, false}, {0.27, false}, {0.88, false}, {2.0, true}},
                                      {{0.05, false}, {0.05, false}, {-1, false}, {0.05, false}},
                                      {{0.09, false}, {0.44, false}, {0.94, false}, {3.0, true}}};
  return t[row][column];
}

MotionSpec gentle_shake() {
  MotionSpec m;
  m.preset = MotionPreset::shake, m.amplitude_deg = 20, m.frequency_hz = 1;
  return m;
}

int paper_substeps(const Table1Params& prm, const HairState& s) {
  if (prm.paper_substeps > 0) return prm.paper_substeps;
  return int(std::ceil(prm.frame_s / (0.8 * std::sqrt(s.mass_kg / prm.physics.stiffness_n_per_m))));
}

Table1Row run_row(const Package& pkg, const Table1Params& prm, int workload, int collisions, bool paper) {
  static const char* workloads[] = {"1 strand", "100 strands", "1 cluster", "100 clusters"};
  static const char* kinds[] = {"none", "SC", "HC", "SC+HC"};
  const bool sc = collisions == 1 || collisions == 3, hc = collisions >= 2;
  GrowParams g = prm.grow;
  g.strands = workload % 2 ? 100 : 1;
  g.skeletons_per_root = workload >= 2 ? 3 : 1;
  g.drape_centre = drape_centre(pkg.scalp);
  HairState s = grow_skeletons(pkg.roots, g);

  const ScalpContact scalp(pkg.scalp, sc ? (paper ? ScalpMethod::paper_exhaustive : ScalpMethod::swept) : ScalpMethod::none,
                           prm.shell);
  StepInputs in;
  in.physics = &prm.physics;
  in.scalp = sc ? &scalp : nullptr;
  in.response = paper ? ContactResponse::paper : ContactResponse::projection;
  const int substeps = paper ? paper_substeps(prm, s) : prm.fast_substeps;
  in.dt = prm.frame_s / substeps;
  StepScratch scratch;
  const MotionSpec motion = gentle_shake();
  Table1Row row{workloads[workload], kinds[collisions], paper ? "paper" : "fast"};
  row.frames = paper ? prm.paper_frames : prm.frames;
  row.substeps = substeps;
  row.skeletons = s.strands();
  const PaperFigure fig = paper_figure(workload, collisions);
  row.paper_reported_s = fig.seconds, row.paper_reported_more_than = fig.more_than;

  std::vector<double> ms;
  long long contacts = 0, pairs = 0;
  double t = 0;
  for (int frame = 0; frame < row.frames; ++frame) {
    const auto start = std::chrono::steady_clock::now();
    if (hc && paper) pairs += resolve_hair_contacts(s, in, BroadPhase::exhaustive, prm.hair_tolerance_m);  // once a frame
    for (int k = 0; k < substeps; ++k) {
      in.pose0 = world_from_head(motion, t), in.pose1 = world_from_head(motion, t + in.dt);
      if (hc && !paper) pairs += resolve_hair_contacts(s, in, BroadPhase::uniform_grid, prm.hair_tolerance_m);
      contacts += step(paper ? Integrator::paper : Integrator::ftl, s, in, scratch).scalp_contacts;
      t += in.dt;
    }
    ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  row.ms_per_frame = ms[ms.size() / 2];
  row.scalp_contacts_per_frame = double(contacts) / row.frames;
  row.hair_pairs_per_frame = double(pairs) / row.frames;
  return row;
}

}  // namespace

std::vector<Table1Row> run_table1(const Package& pkg, const Table1Params& prm, const Table1Progress& progress) {
  std::vector<Table1Row> rows;
  for (int workload = 0; workload < 4; ++workload)
    for (int collisions = 0; collisions < 4; ++collisions)
      for (bool paper : {true, false}) {
        rows.push_back(run_row(pkg, prm, workload, collisions, paper));
        const Table1Row& r = rows.back();
        char line[160];
        std::snprintf(line, sizeof line, "%-12s %-5s %-5s %9.3f ms/frame (%d skeletons, %d substeps)", r.workload.c_str(),
                      r.collisions.c_str(), r.method.c_str(), r.ms_per_frame, r.skeletons, r.substeps);
        progress(line);
      }
  return rows;
}

}  // namespace hairlod
