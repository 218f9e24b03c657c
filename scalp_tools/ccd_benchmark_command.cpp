#include "scalp_tools/ccd_benchmark_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_write.h"
#include "io/run_plot.h"
#include "reference/fcl_continuous.h"
#include "scalp_tools/ccd_queries.h"

namespace hairlod {
namespace {

struct FileRow {
  std::string path, kind, method;
  long queries = 0, fits = 0, tp = 0, fp = 0, fn = 0, tn = 0, capped = 0, rounded = 0;
  double ns_per_query = 0, max_us = 0;
};

// One method's answer to one query.
struct Answer {
  bool fits = true, contact = false, capped = false;
};
using Method = std::function<Answer(const CcdQueryFile&, size_t)>;

// Every query of f that the method can represent: the confusion counts
// against the truth, and the time per query (those queries repeated until
// they have run min_s).
FileRow run_method(const CcdQueryFile& f, const std::string& name, const Method& one, double min_s) {
  using Clock = std::chrono::steady_clock;
  FileRow r;
  r.path = f.path, r.kind = f.kind == CcdKind::vertex_face ? "vertex-face" : "edge-edge";
  r.method = name, r.queries = long(f.size()), r.rounded = f.rounded;
  std::vector<size_t> fitting;
  for (size_t i = 0; i < f.size(); ++i) {
    const auto t0 = Clock::now();
    const Answer a = one(f, i);
    if (!a.fits) continue;
    r.max_us = std::max(r.max_us, std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    fitting.push_back(i);
    const bool truth = f.truth[i] != 0;
    r.tp += a.contact && truth, r.fp += a.contact && !truth, r.fn += !a.contact && truth, r.tn += !a.contact && !truth;
    r.capped += a.capped;
  }
  r.fits = long(fitting.size());
  if (fitting.empty()) return r;
  long runs = 0;
  volatile int contacts = 0;  // read back, so the loop is not optimised away
  const auto start = Clock::now();
  double s = 0;
  do {
    for (const size_t i : fitting) contacts = contacts + one(f, i).contact;
    ++runs;
    s = std::chrono::duration<double>(Clock::now() - start).count();
  } while (s < min_s);
  r.ns_per_query = 1e9 * s / double(runs * long(fitting.size()));
  return r;
}

// Ours, with or without the exact corners.
Method ours(const CcdParams& p) {
  return [p](const CcdQueryFile& f, size_t i) {
    const CcdResult c = f.kind == CcdKind::vertex_face ? vertex_face_ccd(f.vertex_face[i], p)
                                                       : edge_edge_ccd(f.edge_edge[i], p);
    return Answer{true, c.contact, c.capped};
  };
}

Method fcl_method(fcl_ref::FclCcdAnswer (*vf)(const VertexFaceQuery&), fcl_ref::FclCcdAnswer (*ee)(const EdgeEdgeQuery&)) {
  return [vf, ee](const CcdQueryFile& f, size_t i) {
    const fcl_ref::FclCcdAnswer a = f.kind == CcdKind::vertex_face ? vf(f.vertex_face[i]) : ee(f.edge_edge[i]);
    return Answer{a.fits, a.contact, false};
  };
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

void add_ccd_benchmark_command(CLI::App& app) {
  struct Options {
    std::string queries, out;
    CcdParams params;
    double min_timing_s = 0.2;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "ccd-benchmark",
      "Continuous collision (vertex-face, edge-edge; src/collision/ccd.h) on the public CCD benchmark's\n"
      "query files (Wang et al. 2021): every CSV under DIR, parsed as exact rationals and rounded to\n"
      "doubles, each answer against the file's exact truth; ours with exact corners and in doubles only.\n"
      "Writes DIR/results.csv (per file and method: true/false positives and negatives, ns a query),\n"
      "summary.json and speed_vs_false_positives.png. FCL 0.7's continuous collision runs beside ours (src/reference/\n"
      "fcl_continuous.h): its polynomial test on every query, its conservative advancement on the queries\n"
      "whose primitives translate rigidly (the only motion it takes for a mesh), counted as queries_fit.");
  cmd->add_option("--queries", o->queries, "A folder of the benchmark's CSVs (e.g. ../shared/assets/ccd)")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--tolerance", o->params.tolerance_m, "Our CCD's tolerance: the accepted box's image size")
      ->check(CLI::Range(1e-15, 1.0))->capture_default_str();
  cmd->add_option("--max-boxes", o->params.max_boxes, "Our CCD's cap on boxes a query: then contact is answered, counted as capped")
      ->check(CLI::Range(1L, 1000000000L))->capture_default_str();
  cmd->add_option("--separation", o->params.separation_m, "A gap this small counts as contact (the minimum-separation variant)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--min-timing-s", o->min_timing_s, "Each file's timing loop runs at least this long")
      ->check(CLI::Range(0.0, 60.0))->capture_default_str();
  cmd->callback([o] {
    const std::filesystem::path dir(o->out);
    const std::vector<CcdQueryFile> files = read_ccd_query_folder(o->queries);
    std::vector<FileRow> rows;
    CcdParams doubles = o->params;
    doubles.exact_corners = false;
    const std::vector<std::pair<std::string, Method>> methods = {
        {"hairlod", ours(o->params)},
        {"hairlod_doubles", ours(doubles)},
        {"fcl_polynomial", fcl_method(fcl_ref::vertex_face_polynomial, fcl_ref::edge_edge_polynomial)},
        {"fcl_conservative_advancement",
         fcl_method(fcl_ref::vertex_face_conservative_advancement, fcl_ref::edge_edge_conservative_advancement)}};
    for (const CcdQueryFile& f : files)
      for (const auto& [name, method] : methods) {
        rows.push_back(run_method(f, name, method, o->min_timing_s));
        const FileRow& r = rows.back();
        std::fprintf(stderr, "ccd-benchmark: %-52s %-28s %4ld of %4ld queries fit  FN %ld FP %ld  %.0f ns a query (max %.0f us)\n",
                     r.path.c_str(), r.method.c_str(), r.fits, r.queries, r.fn, r.fp, r.ns_per_query, r.max_us);
      }
    std::ostringstream csv;
    csv << "file,kind,method,queries,queries_fit,tp,fp,fn,tn,capped,coordinates_rounded,ns_per_query,max_us_per_query\n";
    nlohmann::json per_file = nlohmann::json::array(), totals = nlohmann::json::object();
    for (const FileRow& r : rows) {
      csv << r.path << ',' << r.kind << ',' << r.method << ',' << r.queries << ',' << r.fits << ',' << r.tp << ',' << r.fp << ',' << r.fn
          << ',' << r.tn << ',' << r.capped << ',' << r.rounded << ',' << r.ns_per_query << ',' << r.max_us << '\n';
      per_file.push_back({{"file", r.path}, {"kind", r.kind}, {"method", r.method}, {"queries", r.queries}, {"queries_fit", r.fits}, {"tp", r.tp},
                          {"fp", r.fp}, {"fn", r.fn}, {"tn", r.tn}, {"capped", r.capped},
                          {"coordinates_rounded", r.rounded}, {"ns_per_query", r.ns_per_query},
                          {"max_us_per_query", r.max_us}});
    }
    for (const auto& [method, run] : methods)
      for (const std::string kind : {"edge-edge", "vertex-face"}) {
        long q = 0, fits = 0, tp = 0, fp = 0, fn = 0, tn = 0;
        std::vector<double> ns;
        for (const FileRow& r : rows)
          if (r.kind == kind && r.method == method) {
            q += r.queries, fits += r.fits, tp += r.tp, fp += r.fp, fn += r.fn, tn += r.tn;
            if (r.fits > 0) ns.push_back(r.ns_per_query);
          }
        totals[method][kind] = {{"queries", q}, {"queries_fit", fits}, {"tp", tp}, {"fp", fp}, {"fn", fn}, {"tn", tn},
                                {"median_file_ns_per_query", median(ns)},
                                {"slowest_file_ns_per_query", ns.empty() ? 0 : *std::max_element(ns.begin(), ns.end())}};
        std::fprintf(stderr, "ccd-benchmark: %s %s: %ld of %ld queries fit, %ld false negatives, %ld false positives, median file %.0f ns a query\n",
                     method.c_str(), kind.c_str(), fits, q, fn, fp, median(ns));
      }
    const nlohmann::json summary = {
        {"command", "scalp_tools ccd-benchmark --queries " + std::filesystem::path(o->queries).filename().string() +
                        " --out " + dir.filename().string()},
        {"referee", "the benchmark's exact ground truth (rational inputs)"},
        {"methods", {{"hairlod", "inclusion (src/collision/ccd.h), boxes kept by the rounding bound decided exactly"},
                     {"hairlod_doubles", "the same in doubles with the rounding bound only (Tight-Inclusion's way)"},
                     {"fcl_polynomial", "FCL 0.7's Intersect::intersect_VF / intersect_EE (its mesh CCD's primitive test), every vertex's own motion"},
                     {"fcl_conservative_advancement", "FCL 0.7's continuousCollide, CCDC_CONSERVATIVE_ADVANCEMENT on BVHModel<RSS> with TranslationMotion: only queries whose primitives translate rigidly"}}},
        {"params", {{"tolerance", o->params.tolerance_m}, {"separation", o->params.separation_m},
                    {"max_boxes", o->params.max_boxes}}},
        {"totals", totals}, {"files", per_file}};
    write_files_atomically({{dir / "results.csv", csv.str()}, {dir / "summary.json", summary.dump(2) + "\n"}});
    run_plot("ccd", {(dir / "summary.json").string(), (dir / "speed_vs_false_positives.png").string()});
    std::fprintf(stderr, "ccd-benchmark: wrote %s (results.csv, summary.json, speed_vs_false_positives.png)\n",
                 o->out.c_str());
  });
}

}  // namespace hairlod
