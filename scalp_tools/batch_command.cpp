#include "scalp_tools/batch_command.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "cli/run_cli.h"
#include "core/error.h"
#include "core/sha256.h"
#include "core/stopwatch.h"
#include "gl/package_format.h"
#include "io/atomic_write.h"
#include "scalp_tools/contact_sheet.h"
#include "scalp_tools/preprocess_options.h"

namespace hairlod {
namespace {

namespace fs = std::filesystem;

struct Head {
  fs::path path;     // as listed
  std::string name;  // the package's folder under --out
};

struct Shard {
  int index = 1, count = 1;  // this machine's shard, 1-based, of count
};

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.count < 1 || s.index < 1 ||
      s.index > s.count)
    throw Error("--shard '" + text + "': expected I/N with 1 <= I <= N, e.g. 3/8");
  return s;
}

// A folder name from a path relative to the collection: separators and dots become '_'.
std::string package_name(const fs::path& relative) {
  std::string n = relative.generic_string();
  for (char& c : n)
    if (c == '/' || c == '.' || c == ' ' || c == '\\') c = '_';
  return n;
}

// Every mesh file under a folder (sorted), or every line of a list file
// (blank lines and '#' comments skipped; relative paths from the list's folder).
std::vector<Head> list_heads(const fs::path& source) {
  std::vector<Head> heads;
  if (fs::is_directory(source)) {
    for (const auto& e : fs::recursive_directory_iterator(source))
      if (e.is_regular_file() && mesh_extension_supported(e.path()))
        heads.push_back({e.path(), package_name(e.path().lexically_relative(source))});
  } else {
    std::ifstream in(source);
    if (!in) fail(source, "cannot open the list of heads (a folder or a text file of paths)");
    std::string line;
    while (std::getline(in, line)) {
      line.erase(0, line.find_first_not_of(" \t"));
      line.erase(line.find_last_not_of(" \t\r") + 1);
      if (line.empty() || line[0] == '#') continue;
      const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : source.parent_path() / line;
      heads.push_back({p, package_name(fs::path(line).filename())});
    }
  }
  // Two files of one name (a/head.obj, b/head.obj in a list) get _2, _3 ...
  std::map<std::string, int> seen;
  for (Head& h : heads)
    if (const int n = ++seen[h.name]; n > 1) h.name += "_" + std::to_string(n);
  std::sort(heads.begin(), heads.end(), [](const Head& a, const Head& b) { return a.name < b.name; });
  if (heads.empty()) fail(source, "no head files in it");
  return heads;
}

struct Row {
  Head head;
  std::string status, reason;  // ok, done-earlier, failed
  nlohmann::json manifest;
  double seconds = 0;
};

std::string csv_field(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv(const std::vector<Row>& rows) {
  std::ostringstream out;
  out << "name,source,status,reason,scalp_cm2,boundary_loops,roots,hausdorff_mm,frame_source,frame_confidence,units,seconds\n";
  for (const Row& r : rows) {
    const nlohmann::json& m = r.manifest;
    const bool have = m.contains("scalp");
    char figures[256] = "";
    if (have)
      std::snprintf(figures, sizeof figures, "%.1f,%d,%d,%.3f,%s,%s,%s", m["scalp"]["area_m2"].get<double>() * 1e4,
                    m["scalp"]["boundary_loops"].get<int>(), m["roots"]["count"].get<int>(),
                    m["scalp"]["hausdorff_m"].get<double>() * 1e3, m["frame"]["source"].get<std::string>().c_str(),
                    m["frame"].contains("confidence") ? std::to_string(m["frame"]["confidence"].get<double>()).c_str() : "",
                    m["source"]["units"].get<std::string>().c_str());
    else
      std::snprintf(figures, sizeof figures, ",,,,,,");
    out << csv_field(r.head.name) << "," << csv_field(r.head.path.generic_string()) << "," << r.status << ","
        << csv_field(r.reason) << "," << figures << "," << r.seconds << "\n";
  }
  return out.str();
}

// The finished package of an earlier run with the same source and options, if any.
std::optional<nlohmann::json> done_earlier(const fs::path& package, const std::string& key) {
  std::ifstream in(package / package_format::kManifestFile);
  if (!in) return std::nullopt;
  try {
    nlohmann::json m = nlohmann::json::parse(in);
    if (m.value("batch_key", "") == key) return m;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Every option's value as CLI11 writes a config file, but those that only say
// where this run reads and writes: what a package's resume key depends on.
std::string preprocess_options_text(const CLI::App& cmd) {
  std::istringstream all(cmd.config_to_str(true, false));
  std::string line, kept;
  while (std::getline(all, line)) {
    bool where = false;
    for (const char* key : {"out=", "shard=", "no-sheet=", "LIST_OR_DIR="}) where |= line.rfind(key, 0) == 0;
    if (!where) kept += line + "\n";
  }
  return kept;
}

Row run_one(const Head& h, const PreprocessOptions& o, const std::string& options_hash, const fs::path& out) {
  Row row{h, "ok", "", {}, 0};
  const auto start = SteadyClock::now();
  try {
    const std::string key = sha256_file_hex(h.path) + "/" + options_hash;
    if (auto m = done_earlier(out / h.name, key)) {
      row.status = "done-earlier";
      row.manifest = *m;
      return row;
    }
    row.manifest = preprocess_to_package(o, request_from(o, h.path), h.path, out / h.name, {{"batch_key", key}}).manifest;
  } catch (const std::exception& e) {  // one head's failure never stops the rest
    row.status = "failed";
    row.reason = e.what();
  }
  row.seconds = seconds_since(start);
  return row;
}

}  // namespace

void add_batch_command(CLI::App& app) {
  struct Options {
    std::string source, out, shard = "1/1";
    bool no_sheet = false;
    PreprocessOptions run;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Preprocess a collection of heads, one package each under --out/NAME (NAME from the file's path).\n"
      "Resumable: a head whose package exists from the same source (sha256) and options is skipped.\n"
      "--shard I/N takes every N-th head from the I-th (for GNU parallel or a Slurm array; no\n"
      "coordination needed). One head's failure never stops the rest. Writes summary.csv and\n"
      "contact_sheet.png (every head front and side, scalp tinted; with --shard, one pair per shard).\n"
      "Exit status 1 when any head failed, after all were tried.");
  cmd->add_option("LIST_OR_DIR", o->source, "A folder of head files (searched recursively), or a text file of paths")
      ->required();
  cmd->add_option("--out", o->out, "Folder for the packages and the summary")->required();
  cmd->add_option("--shard", o->shard, "I/N: this run's share of the heads")->capture_default_str();
  cmd->add_flag("--no-sheet", o->no_sheet, "No contact sheet (no OpenGL needed)");
  add_preprocess_options(*cmd, o->run);
  cmd->callback([o, cmd] {
    const Shard shard = parse_shard(o->shard);
    const std::vector<Head> all = list_heads(o->source);
    const std::string options_hash = sha256_hex(preprocess_options_text(*cmd)).substr(0, 16);
    fs::create_directories(o->out);
    std::vector<Row> rows;
    for (size_t k = 0; k < all.size(); ++k) {
      if (static_cast<int>(k % shard.count) + 1 != shard.index) continue;
      rows.push_back(run_one(all[k], o->run, options_hash, o->out));
      const Row& r = rows.back();
      std::fprintf(stderr, "batch: [%zu/%zu] %s: %s%s%s (%.1f s)\n", k + 1, all.size(), r.head.name.c_str(),
                   r.status.c_str(), r.reason.empty() ? "" : ": ", r.reason.c_str(), r.seconds);
    }
    const std::string suffix = shard.count == 1 ? "" : "_shard_" + std::to_string(shard.index) + "_of_" +
                                                           std::to_string(shard.count);
    const fs::path table = fs::path(o->out) / ("summary" + suffix + ".csv");
    write_file_atomically(table, csv(rows));
    int failed = 0;
    std::vector<SheetEntry> sheet;
    for (const Row& r : rows) {
      failed += r.status == "failed";
      char caption[160];
      if (r.status == "failed")  // the reason without the file's path, which the name already gives
        std::snprintf(caption, sizeof caption, "%s",
                      r.reason.rfind(r.head.path.string() + ": ", 0) == 0
                          ? r.reason.substr(r.head.path.string().size() + 2).c_str()
                          : r.reason.c_str());
      else
        std::snprintf(caption, sizeof caption, "%.0f cm2, %d roots, conf %.2f",
                      r.manifest["scalp"]["area_m2"].get<double>() * 1e4, r.manifest["roots"]["count"].get<int>(),
                      r.manifest["frame"].value("confidence", 1.0));
      sheet.push_back({r.head.name, r.status == "failed" ? fs::path() : fs::path(o->out) / r.head.name, caption});
    }
    std::printf("batch: %zu heads in this shard, %d failed; wrote %s\n", rows.size(), failed, table.string().c_str());
    if (!o->no_sheet && !rows.empty()) {
      const fs::path png = fs::path(o->out) / ("contact_sheet" + suffix + ".png");
      write_contact_sheet(sheet, png);
      std::printf("batch: wrote %s\n", png.string().c_str());
    }
    for (const Row& r : rows)
      if (r.status == "failed") std::printf("failed: %s: %s\n", r.head.name.c_str(), r.reason.c_str());
    if (failed) throw ExitWith{1};
  });
}

}  // namespace hairlod
