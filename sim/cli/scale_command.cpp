#include "sim/cli/scale_command.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/machine.h"
#include "io/atomic_write.h"
#include "io/run_plot.h"
#include "sim/studies/bench_scale.h"

namespace hairlod {
namespace {

nlohmann::json to_json(const FrameTimes& t) { return {{"median_ms", t.median_ms}, {"max_ms", t.max_ms}}; }

nlohmann::json to_json(const ScaleRun& r) {
  return {{"strands_simulated", r.strands_simulated}, {"masses", r.masses}, {"render_strands", r.render_strands},
          {"render_points", r.render_points}, {"frames", r.frames}, {"grow_and_settle_s", r.grow_and_settle_s},
          {"ties_ms_once", r.ties_ms}, {"simulate", to_json(r.simulate)}, {"interpolate", to_json(r.interpolate)},
          {"frame", to_json(r.total)}, {"scalp_contacts_per_frame", r.scalp_contacts_per_frame},
          {"beneath_at_end", r.beneath_at_end}, {"max_stretch_at_end", r.max_stretch_at_end},
          {"frames_on_all_threads", r.frames_on_all_threads}, {"vertex_buffer_bytes", r.vertex_buffer_bytes},
          {"counted_traffic_bytes", r.counted_traffic_bytes}};
}

nlohmann::json to_json(const MemoryBandwidth& b) {
  return {{"threads", b.threads}, {"array_bytes", b.array_bytes}, {"copy_gb_per_s", b.copy_gb_per_s},
          {"triad_gb_per_s", b.triad_gb_per_s}};
}

// The traffic counted for a run at the machine's triad bandwidth, in ms.
double bound_ms(const ScaleRun& r, const MemoryBandwidth& b) { return r.counted_traffic_bytes / (b.triad_gb_per_s * 1e6); }

std::string markdown(const ScaleResult& s) {
  std::ostringstream out;
  char line[640];
  out << "ms a frame, median (max) over the measured frames, on up to " << s.threads
      << " threads. Memory-bound floor: the counted traffic at the triad bandwidth below. Accuracy at the last "
         "frame: masses beneath the scalp (exact parity test), largest stretch.\n\n"
         "| collider | run | simulated | drawn | simulate | interpolate + buffers | frame | frames/s | memory-bound "
         "floor, ms | beneath | stretch | frames on all threads |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : s.colliders) {
    const std::string name(scalp_collision_name(c.collider));
    const auto row = [&](const char* what, const ScaleRun& r) {
      std::snprintf(line, sizeof line,
                    "| %s | %s | %d x %d | %s | %.1f (%.1f) | %.1f (%.1f) | **%.1f** (%.1f) | %.1f | %.1f | %d | %.2g | %lld of %d |\n",
                    name.c_str(), what, r.strands_simulated, r.masses,
                    r.render_strands ? (std::to_string(r.render_strands) + " x " + std::to_string(r.render_points)).c_str() : "every strand",
                    r.simulate.median_ms, r.simulate.max_ms, r.interpolate.median_ms, r.interpolate.max_ms,
                    r.total.median_ms, r.total.max_ms, 1000 / r.total.median_ms, bound_ms(r, s.bandwidth),
                    r.beneath_at_end, r.max_stretch_at_end, r.frames_on_all_threads, r.frames);
      out << line;
    };
    row("full head", c.full_head);
    row("full head, one thread", c.full_head_1_thread);
    if (c.full_head_contended.frames > 0) row("full head, a core kept busy", c.full_head_contended);
    for (const auto& r : c.guides_sweep) row("guides", r);
    for (const auto& r : c.every_strand) row("every strand", r);
  }
  std::snprintf(line, sizeof line,
                "\nMemory bandwidth (STREAM kernels, 3 arrays of %zu MiB, best of 5): copy %.1f GB/s, triad %.1f GB/s "
                "on %d threads; copy %.1f GB/s, triad %.1f GB/s on one.\n",
                s.bandwidth.array_bytes >> 20, s.bandwidth.copy_gb_per_s, s.bandwidth.triad_gb_per_s,
                s.bandwidth.threads, s.bandwidth_1_thread.copy_gb_per_s, s.bandwidth_1_thread.triad_gb_per_s);
  out << line;
  return out.str();
}

}  // namespace

void add_bench_scale_command(CLI::App& bench) {
  struct Options {
    std::string package, out;
    ScaleParams params;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "scale",
      "A full head on this CPU: --guides skeletons simulated (follow-the-leader, scalp collision, the head\n"
      "turning) and --render-strands interpolated from them into GL-ready vertex buffers written in place, per\n"
      "frame, on every core, on one, and beside --contend busy processes; then, for each --counts, that many\n"
      "strands drawn from count / 30 guides and that many strands all simulated; all of it for each of\n"
      "--colliders, with the masses beneath the scalp at the end; and the machine's memory bandwidth (STREAM\n"
      "copy and triad) in the same run. The package needs\n"
      "as many roots as the largest count (scalp_tools preprocess --roots 150000). Writes DIR/scale.json,\n"
      "scale.md and scale.png (ms a frame against strand count).");
  cmd->add_option("--package", o->package, "A scalp_tools preprocess output folder")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--guides", o->params.guides, "Guides of the full head")->check(CLI::Range(1, 10000000))->capture_default_str();
  cmd->add_option("--masses", o->params.masses, "Masses a skeleton")->check(CLI::Range(2, 1000))->capture_default_str();
  cmd->add_option("--render-strands", o->params.render_strands, "Strands drawn on the full head")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  cmd->add_option("--render-points", o->params.render_points, "Points a drawn strand")->check(CLI::Range(2, 1000))->capture_default_str();
  cmd->add_option("--substeps", o->params.substeps, "Substeps a frame of 1/30 s")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--frames", o->params.frames, "Frames measured with guides")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--every-strand-frames", o->params.every_strand_frames, "Frames measured with every strand simulated")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--counts", o->params.counts, "Strand counts of the sweep")->check(CLI::Range(1, 10000000))->capture_default_str();
  cmd->add_option("--threads", o->params.threads, "At most this many threads (0: every core)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option_function<std::vector<std::string>>(
         "--colliders",
         [o](const std::vector<std::string>& names) {
           o->params.colliders.clear();
           for (const auto& n : names) {
             const auto c = parse_scalp_collision(n);
             if (!c || *c == ScalpCollision::none) throw CLI::ValidationError("--colliders", "not a scalp collider: " + n);
             o->params.colliders.push_back(*c);
           }
         },
         "Scalp colliders, each timed the whole way (default: swept sdf_grid)");
  cmd->add_option("--contend", o->params.contend, "Time the full head again beside N busy processes of its own")
      ->check(CLI::Range(0, 64))->capture_default_str();
  cmd->callback([o] {
    const Package pkg = read_package(o->package);
    const ScaleResult s = run_scale(pkg, o->package, o->params, [](const std::string& t) { std::fprintf(stderr, "bench scale: %s\n", t.c_str()); });
    nlohmann::json colliders = nlohmann::json::array();
    for (const auto& c : s.colliders) {
      nlohmann::json guides = nlohmann::json::array(), every = nlohmann::json::array();
      for (const auto& r : c.guides_sweep) guides.push_back(to_json(r));
      for (const auto& r : c.every_strand) every.push_back(to_json(r));
      nlohmann::json cj = {{"collider", std::string(scalp_collision_name(c.collider))}, {"full_head", to_json(c.full_head)},
                           {"guides_sweep", guides}, {"every_strand", every}};
      cj["full_head_1_thread"] = to_json(c.full_head_1_thread);
      if (c.full_head_contended.frames > 0) cj["full_head_contended"] = to_json(c.full_head_contended);
      colliders.push_back(cj);
    }
    const nlohmann::json j = {{"machine", {{"cpu", cpu_model()}, {"hardware_threads", hardware_threads()}, {"threads", s.threads}}},
                              {"scalp_faces", pkg.scalp.faces.size()}, {"roots", pkg.roots.size()},
                              {"substeps", o->params.substeps}, {"contend", o->params.contend},
                              {"bandwidth", to_json(s.bandwidth)}, {"bandwidth_1_thread", to_json(s.bandwidth_1_thread)},
                              {"colliders", colliders}};
    const std::filesystem::path dir(o->out);
    write_files_atomically({{dir / "scale.json", j.dump(2) + "\n"}, {dir / "scale.md", markdown(s)}});
    run_plot("scale", {(dir / "scale.json").string(), (dir / "scale.png").string()});
    std::fprintf(stderr, "bench scale: wrote %s/scale.json, scale.md, scale.png\n", o->out.c_str());
  });
}

}  // namespace hairlod
