#include "sim/studies/bench_table1.h"

#include <algorithm>
#include <cmath>

#include "core/busy_processes.h"
#include "core/error.h"
#include "core/machine.h"
#include "core/stopwatch.h"
#include "sim/studies/frame_times.h"

#include "sim/physics/scalp_contact.h"
#include "sim/scene/head_motion.h"
#include "sim/scene/stepper.h"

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

int paper_substeps(const Table1Params& prm, const HairState& s) {
  if (prm.paper_substeps > 0) return prm.paper_substeps;
  return explicit_spring_substeps(prm.physics, s.mass_kg, prm.frame_s);
}

Table1Row run_row(const Package& pkg, const Table1Params& prm, int workload, int collisions, bool paper, bool continuous) {
  static const char* workloads[] = {"1 strand", "100 strands", "1 cluster", "100 clusters"};
  static const char* kinds[] = {"none", "SC", "HC", "SC+HC"};
  const bool sc = collisions == 1 || collisions == 3, hc = collisions >= 2;
  GrowParams g = prm.grow;
  g.strands = workload % 2 ? 100 : 1;
  GrowLayout layout;
  layout.skeletons_per_root = workload >= 2 ? 3 : 1;
  layout.drape_centre = drape_centre(pkg.scalp);
  HairState s = grow_skeletons(pkg.roots, g, layout);

  const ScalpContact scalp(pkg.scalp, sc ? (paper ? ScalpMethod::paper_exhaustive : ScalpMethod::swept) : ScalpMethod::none,
                           prm.shell);
  StepperSetup setup;
  setup.integrator = paper ? Integrator::paper : Integrator::ftl;
  setup.in.physics = &prm.physics;
  setup.in.scalp = sc ? &scalp : nullptr;
  setup.in.response = paper ? ContactResponse::paper : ContactResponse::projection;
  const int substeps = paper ? paper_substeps(prm, s) : prm.fast_substeps;
  setup.in.dt = prm.frame_s / substeps;
  setup.substeps = substeps;
  if (hc) setup.hair = paper ? BroadPhase::exhaustive : BroadPhase::uniform_grid;
  setup.hair_tolerance_m = prm.hair_tolerance_m;
  setup.hair_once_per_frame = paper;
  setup.hair_continuous = continuous;
  const MotionSpec motion = table1_motion();
  const PoseAt pose = [motion](double t) { return world_from_head(motion, t); };
  Table1Row row{workloads[workload], kinds[collisions], paper ? "paper" : continuous ? "fast_continuous" : "fast"};
  row.frames = paper ? prm.paper_frames : prm.frames;
  row.substeps = substeps;
  row.skeletons = s.strands();
  row.threads = paper ? 1 : table1_threads(prm);
  const PaperFigure fig = paper_figure(workload, collisions);
  row.paper_reported_s = fig.seconds, row.paper_reported_more_than = fig.more_than;

  // Ours on one thread and on row.threads, frame after frame in turn, so
  // both meet the same machine; the two must give the same positions.
  HairState one = row.threads > 1 ? s : HairState{};
  Stepper stepper(setup, pose), stepper_one(setup, pose);
  stepper.set_threads(row.threads);
  long long contacts = 0, pairs = 0, crossings = 0;
  std::vector<double> ms, ms_one;
  const auto timed = [](Stepper& st, HairState& h, std::vector<double>& into) {
    const auto start = SteadyClock::now();
    const FrameStats stats = st.frame(h);
    into.push_back(ms_since(start));
    return stats;
  };
  for (int f = 0; f < row.frames; ++f) {
    // Which of the two goes first alternates: the second of a pair finds the caches warmer
    // (measured: up to 15 % on the smallest rows).
    if (row.threads > 1 && f % 2 == 1) timed(stepper_one, one, ms_one);
    const FrameStats stats = timed(stepper, s, ms);
    contacts += stats.scalp_contacts, pairs += stats.hair_pairs, crossings += stats.hair_crossings;
    if (row.threads > 1 && f % 2 == 0) timed(stepper_one, one, ms_one);
  }
  if (row.threads > 1 && one.x != s.x)
    throw Error("bench table1: " + row.workload + " " + row.collisions + " on " + std::to_string(row.threads) +
                " threads gave other positions than on one");
  row.ms_per_frame = frame_times(ms).median_ms;
  row.ms_per_frame_1_thread = row.threads > 1 ? frame_times(ms_one).median_ms : row.ms_per_frame;
  row.scalp_contacts_per_frame = double(contacts) / row.frames;
  row.hair_pairs_per_frame = double(pairs) / row.frames;
  row.hair_crossings_per_frame = double(crossings) / row.frames;
  return row;
}

}  // namespace

MotionSpec table1_motion() {
  MotionSpec m;
  m.preset = MotionPreset::shake, m.amplitude_deg = 20, m.frequency_hz = 1;
  return m;
}

int table1_threads(const Table1Params& p) {
  return resolve_threads(p.threads);
}

std::vector<Table1Row> run_table1(const Package& pkg, const Table1Params& prm, const Table1Progress& progress) {
  std::vector<Table1Row> rows;
  for (int workload = 0; workload < 4; ++workload)
    for (int collisions = 0; collisions < 4; ++collisions)
      for (int method = 0; method < 3; ++method) {
        if (method == 2 && collisions < 2) continue;  // the continuous option is hair-hair's
        rows.push_back(run_row(pkg, prm, workload, collisions, method == 0, method == 2));
        Table1Row& r = rows.back();
        if (prm.contend > 0 && method > 0) {
          const BusyProcesses busy(prm.contend);
          const Table1Row c = run_row(pkg, prm, workload, collisions, false, method == 2);
          r.ms_contended = c.ms_per_frame, r.ms_contended_1_thread = c.ms_per_frame_1_thread;
        }
        char line[192];
        std::snprintf(line, sizeof line, "%-12s %-5s %-15s %9.3f ms/frame on %d thread%s (1 thread: %.3f; %d skeletons, %d substeps)",
                      r.workload.c_str(), r.collisions.c_str(), r.method.c_str(), r.ms_per_frame, r.threads,
                      r.threads > 1 ? "s" : "", r.ms_per_frame_1_thread, r.skeletons, r.substeps);
        progress(line);
        if (r.ms_contended >= 0) {
          std::snprintf(line, sizeof line, "%-12s %-5s %-15s %9.3f ms/frame beside %d busy process%s (1 thread: %.3f)",
                        r.workload.c_str(), r.collisions.c_str(), r.method.c_str(), r.ms_contended, prm.contend,
                        prm.contend > 1 ? "es" : "", r.ms_contended_1_thread);
          progress(line);
        }
      }
  return rows;
}

}  // namespace hairlod
