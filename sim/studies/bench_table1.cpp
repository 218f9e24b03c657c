#include "sim/studies/bench_table1.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/machine.h"

#include "sim/physics/hair_contact.h"
#include "sim/scene/head_motion.h"
#include "sim/physics/integrators.h"
#include "sim/physics/scalp_contact.h"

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
  const MotionSpec motion = gentle_shake();
  Table1Row row{workloads[workload], kinds[collisions], paper ? "paper" : "fast"};
  row.frames = paper ? prm.paper_frames : prm.frames;
  row.substeps = substeps;
  row.skeletons = s.strands();
  row.threads = paper ? 1 : table1_threads(prm);
  const PaperFigure fig = paper_figure(workload, collisions);
  row.paper_reported_s = fig.seconds, row.paper_reported_more_than = fig.more_than;

  // One frame of `state` on `threads`; its wall time in ms.
  long long contacts = 0, pairs = 0;
  const auto frame = [&](HairState& state, StepScratch& scratch, int threads, double t, bool count) {
    StepInputs fin = in;
    fin.threads = threads;
    long long c = 0, h = 0;
    const auto start = std::chrono::steady_clock::now();
    if (hc && paper) h += resolve_hair_contacts(state, fin, BroadPhase::exhaustive, prm.hair_tolerance_m);  // once a frame
    for (int k = 0; k < substeps; ++k) {
      fin.pose0 = world_from_head(motion, t), fin.pose1 = world_from_head(motion, t + fin.dt);
      if (hc && !paper) h += resolve_hair_contacts(state, fin, BroadPhase::uniform_grid, prm.hair_tolerance_m);
      c += step(paper ? Integrator::paper : Integrator::ftl, state, fin, scratch).scalp_contacts;
      t += fin.dt;
    }
    const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (count) contacts += c, pairs += h;
    return ms;
  };
  // Ours on one thread and on row.threads, frame after frame in turn, so
  // both meet the same machine; the two must give the same positions.
  HairState one = row.threads > 1 ? s : HairState{};
  StepScratch scratch, scratch_one;
  std::vector<double> ms, ms_one;
  for (int f = 0; f < row.frames; ++f) {
    const double t = f * prm.frame_s;
    ms.push_back(frame(s, scratch, row.threads, t, true));
    if (row.threads > 1) ms_one.push_back(frame(one, scratch_one, 1, t, false));
  }
  if (row.threads > 1 && one.x != s.x)
    throw Error("bench table1: " + row.workload + " " + row.collisions + " on " + std::to_string(row.threads) +
                " threads gave other positions than on one");
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  row.ms_per_frame = median(ms);
  row.ms_per_frame_1_thread = row.threads > 1 ? median(ms_one) : row.ms_per_frame;
  row.scalp_contacts_per_frame = double(contacts) / row.frames;
  row.hair_pairs_per_frame = double(pairs) / row.frames;
  return row;
}

}  // namespace

int table1_threads(const Table1Params& p) {
  return resolve_threads(p.threads);
}

std::vector<Table1Row> run_table1(const Package& pkg, const Table1Params& prm, const Table1Progress& progress) {
  std::vector<Table1Row> rows;
  for (int workload = 0; workload < 4; ++workload)
    for (int collisions = 0; collisions < 4; ++collisions)
      for (bool paper : {true, false}) {
        rows.push_back(run_row(pkg, prm, workload, collisions, paper));
        const Table1Row& r = rows.back();
        char line[160];
        std::snprintf(line, sizeof line, "%-12s %-5s %-5s %9.3f ms/frame on %d thread%s (1 thread: %.3f; %d skeletons, %d substeps)",
                      r.workload.c_str(), r.collisions.c_str(), r.method.c_str(), r.ms_per_frame, r.threads,
                      r.threads > 1 ? "s" : "", r.ms_per_frame_1_thread, r.skeletons, r.substeps);
        progress(line);
      }
  return rows;
}

}  // namespace hairlod
