#include "scalp_tools/ccd_queries.h"

#include <gmp.h>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace hairlod {
namespace {

// num / den rounded to the nearest double; `exact` whether it is that double.
double to_double(const std::string& num, const std::string& den, bool& exact, const std::string& where) {
  mpq_t q;
  mpq_init(q);
  const std::string text = num + "/" + den;
  if (mpq_set_str(q, text.c_str(), 10) != 0 || mpz_sgn(mpq_denref(q)) == 0) {
    mpq_clear(q);
    throw Error(where + ": not a rational: " + text);
  }
  mpq_canonicalize(q);
  mpfr_t f;
  mpfr_init2(f, 53);
  const int inexact = mpfr_set_q(f, q, MPFR_RNDN);
  const double d = mpfr_get_d(f, MPFR_RNDN);
  exact = inexact == 0;
  mpfr_clear(f);
  mpq_clear(q);
  return d;
}

}  // namespace

CcdQueryFile read_ccd_queries(const std::filesystem::path& csv, const std::filesystem::path& root) {
  CcdQueryFile f;
  f.path = std::filesystem::relative(csv, root).generic_string();
  const std::string folder = csv.parent_path().filename().string();
  if (folder == "vertex-face") f.kind = CcdKind::vertex_face;
  else if (folder == "edge-edge") f.kind = CcdKind::edge_edge;
  else throw Error(csv.string() + ": not under a vertex-face or edge-edge folder (the benchmark's layout)");
  std::ifstream in(csv);
  if (!in) throw Error(csv.string() + ": cannot read");
  std::string line;
  std::array<MovingPoint, 4> points;
  int row = 0, truth = 0;
  for (long n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    const std::string where = csv.string() + ":" + std::to_string(n);
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    if (cells.size() != 7) throw Error(where + ": expected 7 integers, found " + std::to_string(cells.size()));
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k) {
      bool exact = true;
      x[k] = to_double(cells[size_t(2 * k)], cells[size_t(2 * k + 1)], exact, where);
      ++f.coordinates, f.rounded += !exact;
    }
    const int t = std::stoi(cells[6]);
    if (t != 0 && t != 1) throw Error(where + ": the truth is 0 or 1, not " + cells[6]);
    if (row == 0) truth = t;
    else if (t != truth) throw Error(where + ": the truth differs within one query");
    (row < 4 ? points[size_t(row)].t0 : points[size_t(row - 4)].t1) = x;
    if (++row < 8) continue;
    if (f.kind == CcdKind::vertex_face) f.vertex_face.push_back({points[0], points[1], points[2], points[3]});
    else f.edge_edge.push_back({points[0], points[1], points[2], points[3]});
    f.truth.push_back(char(truth));
    row = 0;
  }
  if (row != 0) throw Error(csv.string() + ": " + std::to_string(row) + " rows left over (8 make a query)");
  return f;
}

std::vector<CcdQueryFile> read_ccd_query_folder(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw Error(dir.string() + ": not a folder");
  std::vector<std::filesystem::path> csvs;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".csv") csvs.push_back(e.path());
  std::sort(csvs.begin(), csvs.end());
  if (csvs.empty()) throw Error(dir.string() + ": no .csv query files under it");
  std::vector<CcdQueryFile> out;
  for (const auto& p : csvs) out.push_back(read_ccd_queries(p, dir));
  return out;
}

}  // namespace hairlod
