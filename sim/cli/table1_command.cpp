#include "sim/cli/table1_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/machine.h"
#include "io/atomic_write.h"
#include "sim/studies/bench_table1.h"

namespace hairlod {
namespace {

std::string csv(const std::vector<Table1Row>& rows) {
  std::ostringstream out;
  out << "workload,collisions,method,ms_per_frame,threads,ms_per_frame_1_thread,frames,substeps,skeletons,"
         "scalp_contacts_per_frame,hair_pairs_per_frame,hair_crossings_per_frame,paper_reported_s,ms_contended,"
         "ms_contended_1_thread\n";
  for (const auto& r : rows)
    out << r.workload << ',' << r.collisions << ',' << r.method << ',' << r.ms_per_frame << ',' << r.threads << ','
        << r.ms_per_frame_1_thread << ',' << r.frames << ',' << r.substeps << ',' << r.skeletons << ',' << r.scalp_contacts_per_frame << ',' << r.hair_pairs_per_frame << ',' << r.hair_crossings_per_frame << ','
        << (r.paper_reported_s < 0 ? std::string("n/a") : (r.paper_reported_more_than ? ">" : "") + std::to_string(r.paper_reported_s))
        << ',' << r.ms_contended << ',' << r.ms_contended_1_thread << '\n';
  return out.str();
}

std::string markdown(const std::vector<Table1Row>& rows) {
  std::map<std::pair<std::string, std::string>, const Table1Row*> paper, fast, continuous;
  std::vector<std::string> workloads;
  for (const auto& r : rows) {
    (r.method == "paper" ? paper : r.method == "fast" ? fast : continuous)[{r.workload, r.collisions}] = &r;
    if (std::find(workloads.begin(), workloads.end(), r.workload) == workloads.end()) workloads.push_back(r.workload);
  }
  std::ostringstream out;
  const Table1Row& ours = *fast.begin()->second;
  out << "Milliseconds per frame (1/30 s simulated, every substep and collision), one run. Each cell: the paper's "
         "Table 1 (2.4 GHz PC, 2006) / the paper's algorithms here (" << rows.front().substeps
      << " substeps, one thread) / ours (" << ours.substeps << " substep, " << ours.threads << " thread"
      << (ours.threads > 1 ? "s" : "") << ") / ours on one thread / paper-faithful over ours on one thread.\n\n";
  out << "| workload | none | SC | HC | SC+HC |\n|---|---|---|---|---|\n";
  char cell[256];
  for (const auto& w : workloads) {
    out << "| " << w;
    for (const char* c : {"none", "SC", "HC", "SC+HC"}) {
      const Table1Row *p = paper[{w, c}], *f = fast[{w, c}];
      std::string reported = p->paper_reported_s < 0 ? "n/a"
                             : (p->paper_reported_more_than ? ">" : "") + std::to_string(int(std::lround(p->paper_reported_s * 1e3)));
      std::snprintf(cell, sizeof cell, " | %s / %.2f / **%.3f** / %.3f / %.0fx", reported.c_str(), p->ms_per_frame,
                    f->ms_per_frame, f->ms_per_frame_1_thread, p->ms_per_frame / f->ms_per_frame_1_thread);
      out << cell;
    }
    out << " |\n";
  }
  out << "\nOurs with `collision.hair_continuous` (no strand passes through another during a substep) beside the "
         "discrete hair-hair contact, ms per frame on "
      << ours.threads << " thread" << (ours.threads > 1 ? "s" : "") << " / on one thread, same run:\n\n";
  out << "| workload | HC discrete | HC continuous | cost | SC+HC discrete | SC+HC continuous | cost | crossings kept "
         "from happening a frame (HC, SC+HC) |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& w : workloads) {
    const Table1Row *hd = fast[{w, "HC"}], *hc = continuous[{w, "HC"}], *bd = fast[{w, "SC+HC"}], *bc = continuous[{w, "SC+HC"}];
    std::snprintf(cell, sizeof cell, "| %s | %.3f / %.3f | **%.3f** / %.3f | %.1fx | %.3f / %.3f | **%.3f** / %.3f | %.1fx | %.1f, %.1f |\n",
                  w.c_str(), hd->ms_per_frame, hd->ms_per_frame_1_thread, hc->ms_per_frame, hc->ms_per_frame_1_thread,
                  hc->ms_per_frame / hd->ms_per_frame, bd->ms_per_frame, bd->ms_per_frame_1_thread, bc->ms_per_frame,
                  bc->ms_per_frame_1_thread, bc->ms_per_frame / bd->ms_per_frame, hc->hair_crossings_per_frame,
                  bc->hair_crossings_per_frame);
    out << cell;
  }
  if (ours.ms_contended >= 0) {
    out << "\nOurs beside busy processes of its own (`--contend`), ms per frame on " << ours.threads << " thread"
        << (ours.threads > 1 ? "s" : "") << " / on one thread / the two's ratio, then idle (above) for comparison:\n\n";
    out << "| workload | none | SC | HC | SC+HC |\n|---|---|---|---|---|\n";
    for (const auto& w : workloads) {
      out << "| " << w;
      for (const char* c : {"none", "SC", "HC", "SC+HC"}) {
        const Table1Row* f = fast[{w, c}];
        std::snprintf(cell, sizeof cell, " | **%.3f** / %.3f / %.2fx (idle %.3f / %.3f)", f->ms_contended,
                      f->ms_contended_1_thread, f->ms_contended / f->ms_contended_1_thread, f->ms_per_frame,
                      f->ms_per_frame_1_thread);
        out << cell;
      }
      out << " |\n";
    }
  }
  return out.str();
}

}  // namespace

void add_bench_table1_command(CLI::App& bench) {
  struct Options {
    std::string package, out;
    Table1Params params;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "table1",
      "The paper's Table 1: ms per frame for 1 and 100 strands, 1 and 100 clusters (80 masses), with no\n"
      "collision, scalp (SC), hair-hair (HC) and both, the paper's algorithms and ours in one run.\n"
      "Use a package whose scalp is remeshed to about 104 triangles, as the paper's (results/table1/run.sh).\n"
      "Writes DIR/table1.csv, table1.md, summary.json.");
  cmd->add_option("--package", o->package, "A scalp_tools preprocess output folder")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--frames", o->params.frames, "Frames measured per row of ours")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--paper-frames", o->params.paper_frames, "Frames measured per row of the paper's")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--threads", o->params.threads,
                  "Threads for ours (0: every core); ours is also timed on one thread, frame for frame in turn")
      ->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--contend", o->params.contend,
                  "Time ours once more with N busy processes of its own beside it (started per row, stopped after),\n"
                  "as when a user's machine runs something else: the shared-machine columns")
      ->check(CLI::Range(0, 64))->capture_default_str();
  cmd->callback([o] {
    const Package pkg = read_package(o->package);
    std::fprintf(stderr, "table1: scalp of %zu triangles, %zu roots\n", pkg.scalp.faces.size(), pkg.roots.size());
    const auto rows = run_table1(pkg, o->params, [](const std::string& s) { std::fprintf(stderr, "table1: %s\n", s.c_str()); });
    const auto or_null = [](double x) { return x < 0 ? nlohmann::json(nullptr) : nlohmann::json(x); };  // -1: not run
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
      j.push_back({{"workload", r.workload}, {"collisions", r.collisions}, {"method", r.method}, {"ms_per_frame", r.ms_per_frame},
                   {"threads", r.threads}, {"ms_per_frame_1_thread", r.ms_per_frame_1_thread}, {"frames", r.frames}, {"substeps", r.substeps}, {"skeletons", r.skeletons},
                   {"scalp_contacts_per_frame", r.scalp_contacts_per_frame}, {"hair_pairs_per_frame", r.hair_pairs_per_frame},
                   {"hair_crossings_per_frame", r.hair_crossings_per_frame},
                   {"ms_contended", or_null(r.ms_contended)},
                   {"ms_contended_1_thread", or_null(r.ms_contended_1_thread)},
                   {"paper_reported_s", or_null(r.paper_reported_s)},
                   {"paper_reported_more_than", r.paper_reported_more_than}});
    const std::filesystem::path dir(o->out);
    const nlohmann::json summary = {{"command", "hairsim bench table1 --package " + o->package + " --out " + o->out +
                                                    (o->params.contend > 0 ? " --contend " + std::to_string(o->params.contend) : "")},
                                    {"scalp_faces", pkg.scalp.faces.size()}, {"frame_s", o->params.frame_s},
                                    {"contend", o->params.contend},
                                    {"masses_per_skeleton", o->params.grow.masses},
                                    {"machine", {{"cpu", cpu_model()}, {"hardware_threads", hardware_threads()},
                                                 {"threads_used", table1_threads(o->params)}}},
                                    {"rows", j}};
    write_files_atomically({{dir / "table1.csv", csv(rows)}, {dir / "table1.md", markdown(rows)},
                            {dir / "summary.json", summary.dump(2) + "\n"}});
    std::fprintf(stderr, "table1: wrote %s (table1.csv, table1.md, summary.json)\n", o->out.c_str());
  });
}

}  // namespace hairlod
