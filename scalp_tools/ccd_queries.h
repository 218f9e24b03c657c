#pragma once
// The CCD benchmark's query files (Wang et al. 2021, Sample-Queries; format
// in ../shared/assets/README.md): 8 rows per query, each row x, y, z as
// numerator, denominator pairs of integers (beyond 64 bits) and the exact
// truth. The rationals are parsed exactly (GMP) and rounded to the nearest
// double (MPFR); how many coordinates that rounding changed is counted, as
// a query whose doubles moved may have a different truth.
#include <filesystem>
#include <string>
#include <vector>

#include "collision/ccd.h"

namespace hairlod {

enum class CcdKind { vertex_face, edge_edge };

struct CcdQueryFile {
  std::string path;  // as found under the folder searched
  CcdKind kind = CcdKind::vertex_face;
  std::vector<VertexFaceQuery> vertex_face;  // one of the two, by kind
  std::vector<EdgeEdgeQuery> edge_edge;
  std::vector<char> truth;  // per query
  long coordinates = 0, rounded = 0;  // coordinates, and those not exact in a double
  size_t size() const { return truth.size(); }
};

// One file; its kind from its folder's name (vertex-face or edge-edge).
// Throws Error naming the file and line on anything else.
CcdQueryFile read_ccd_queries(const std::filesystem::path& csv, const std::filesystem::path& root);

// Every *.csv under dir, sorted by path.
std::vector<CcdQueryFile> read_ccd_query_folder(const std::filesystem::path& dir);

}  // namespace hairlod
