#include "scalp_tools/ccd_benchmark_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_write.h"
#include "io/run_plot.h"
#include "scalp_tools/ccd_queries.h"

namespace hairlod {
namespace {

struct FileRow {
  std::string path, kind, method;
  long queries = 0, tp = 0, fp = 0, fn = 0, tn = 0, capped = 0, rounded = 0;
  double ns_per_query = 0, max_us = 0;
};

// Every query of f by our CCD: the confusion counts against the truth, and
// the time per query (the whole file repeated until it has run min_s).
FileRow run_ours(const CcdQueryFile& f, const CcdParams& p, double min_s) {
  using Clock = std::chrono::steady_clock;
  FileRow r;
  r.path = f.path, r.kind = f.kind == CcdKind::vertex_face ? "vertex-face" : "edge-edge";
  r.method = p.exact_corners ? "hairlod" : "hairlod_doubles";
  r.queries = long(f.size()), r.rounded = f.rounded;
  const auto one = [&](size_t i) {
    return f.kind == CcdKind::vertex_face ? vertex_face_ccd(f.vertex_face[i], p) : edge_edge_ccd(f.edge_edge[i], p);
  };
  for (size_t i = 0; i < f.size(); ++i) {
    const auto t0 = Clock::now();
    const CcdResult c = one(i);
    r.max_us = std::max(r.max_us, std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    const bool truth = f.truth[i] != 0;
    r.tp += c.contact && truth, r.fp += c.contact && !truth, r.fn += !c.contact && truth, r.tn += !c.contact && !truth;
    r.capped += c.capped;
  }
  long runs = 0;
  volatile int contacts = 0;  // read back, so the loop is not optimised away
  const auto start = Clock::now();
  double s = 0;
  do {
    for (size_t i = 0; i < f.size(); ++i) contacts = contacts + one(i).contact;
    ++runs;
    s = std::chrono::duration<double>(Clock::now() - start).count();
  } while (s < min_s);
  r.ns_per_query = 1e9 * s / double(runs * long(f.size()));
  return r;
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
      "summary.json and speed_vs_false_positives.png.");
  cmd->add_option("--queries", o->queries, "A folder of the benchmark's CSVs (e.g. ../shared/assets/ccd)")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--tolerance", o->params.tolerance_m, "Our CCD's tolerance: the accepted box's image size")
      ->check(CLI::Range(1e-15, 1.0))->capture_default_str();
  cmd->add_option("--separation", o->params.separation_m, "A gap this small counts as contact (the minimum-separation variant)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--min-timing-s", o->min_timing_s, "Each file's timing loop runs at least this long")
      ->check(CLI::Range(0.0, 60.0))->capture_default_str();
  cmd->callback([o] {
    const std::filesystem::path dir(o->out);
    const std::vector<CcdQueryFile> files = read_ccd_query_folder(o->queries);
    std::vector<FileRow> rows;
    for (const CcdQueryFile& f : files)
      for (const bool exact : {true, false}) {
        CcdParams p = o->params;
        p.exact_corners = exact;
        rows.push_back(run_ours(f, p, o->min_timing_s));
        const FileRow& r = rows.back();
        std::fprintf(stderr, "ccd-benchmark: %-52s %-15s %4ld queries  FN %ld FP %ld  %.0f ns a query (max %.0f us)\n",
                     r.path.c_str(), r.method.c_str(), r.queries, r.fn, r.fp, r.ns_per_query, r.max_us);
      }
    std::ostringstream csv;
    csv << "file,kind,method,queries,tp,fp,fn,tn,capped,coordinates_rounded,ns_per_query,max_us_per_query\n";
    nlohmann::json per_file = nlohmann::json::array(), totals = nlohmann::json::object();
    for (const FileRow& r : rows) {
      csv << r.path << ',' << r.kind << ',' << r.method << ',' << r.queries << ',' << r.tp << ',' << r.fp << ',' << r.fn
          << ',' << r.tn << ',' << r.capped << ',' << r.rounded << ',' << r.ns_per_query << ',' << r.max_us << '\n';
      per_file.push_back({{"file", r.path}, {"kind", r.kind}, {"method", r.method}, {"queries", r.queries}, {"tp", r.tp},
                          {"fp", r.fp}, {"fn", r.fn}, {"tn", r.tn}, {"capped", r.capped},
                          {"coordinates_rounded", r.rounded}, {"ns_per_query", r.ns_per_query},
                          {"max_us_per_query", r.max_us}});
    }
    for (const std::string method : {"hairlod", "hairlod_doubles"})
      for (const std::string kind : {"edge-edge", "vertex-face"}) {
        long q = 0, tp = 0, fp = 0, fn = 0, tn = 0;
        std::vector<double> ns;
        for (const FileRow& r : rows)
          if (r.kind == kind && r.method == method)
            q += r.queries, tp += r.tp, fp += r.fp, fn += r.fn, tn += r.tn, ns.push_back(r.ns_per_query);
        totals[method][kind] = {{"queries", q}, {"tp", tp}, {"fp", fp}, {"fn", fn}, {"tn", tn},
                                {"median_file_ns_per_query", median(ns)},
                                {"slowest_file_ns_per_query", ns.empty() ? 0 : *std::max_element(ns.begin(), ns.end())}};
        std::fprintf(stderr, "ccd-benchmark: %s %s: %ld queries, %ld false negatives, %ld false positives, median file %.0f ns a query\n",
                     method.c_str(), kind.c_str(), q, fn, fp, median(ns));
      }
    const nlohmann::json summary = {
        {"command", "scalp_tools ccd-benchmark --queries " + std::filesystem::path(o->queries).filename().string() +
                        " --out " + dir.filename().string()},
        {"referee", "the benchmark's exact ground truth (rational inputs)"},
        {"methods", {{"hairlod", "inclusion (src/collision/ccd.h), boxes kept by the rounding bound decided exactly"},
                     {"hairlod_doubles", "the same in doubles with the rounding bound only (Tight-Inclusion's way)"}}},
        {"params", {{"tolerance", o->params.tolerance_m}, {"separation", o->params.separation_m},
                    {"max_boxes", o->params.max_boxes}}},
        {"totals", totals}, {"files", per_file}};
    write_file_atomically(dir / "results.csv", csv.str());
    write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
    run_plot("ccd", {(dir / "summary.json").string(), (dir / "speed_vs_false_positives.png").string()});
    std::fprintf(stderr, "ccd-benchmark: wrote %s (results.csv, summary.json, speed_vs_false_positives.png)\n",
                 o->out.c_str());
  });
}

}  // namespace hairlod
