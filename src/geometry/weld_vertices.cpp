#include "geometry/weld_vertices.h"

#include <Eigen/Geometry>
#include <cmath>
#include <unordered_map>

namespace hairlod {
namespace {

struct CellHash {
  size_t operator()(const Eigen::Vector3i& c) const {
    return (static_cast<size_t>(c.x()) * 73856093u) ^ (static_cast<size_t>(c.y()) * 19349663u) ^
           (static_cast<size_t>(c.z()) * 83492791u);
  }
};
struct CellEqual {
  bool operator()(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const { return a == b; }
};

// Maps each input vertex to a representative: the first earlier vertex
// within `tol`, found in the 27 grid cells of side `tol` around it.
std::vector<int> representatives(const std::vector<Eigen::Vector3d>& v, double tol,
                                 long long& merged) {
  std::unordered_map<Eigen::Vector3i, std::vector<int>, CellHash, CellEqual> grid;
  grid.reserve(v.size());
  std::vector<int> rep(v.size());
  const Eigen::Vector3d origin = bounds(v).min;
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    const Eigen::Vector3i cell = ((v[i] - origin) / tol).array().floor().cast<int>();
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find(cell + Eigen::Vector3i(dx, dy, dz));
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((v[j] - v[i]).norm() <= tol) { found = j; break; }
        }
    if (found >= 0) {
      rep[i] = found;
      ++merged;
    } else {
      rep[i] = i;
      grid[cell].push_back(i);
    }
  }
  return rep;
}

// Zero area: a repeated vertex, or a height under `tol` above its longest edge.
bool degenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                double tol) {
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  if (longest <= tol) return true;
  return (b - a).cross(c - a).norm() / longest <= tol;
}

}  // namespace

WeldResult weld_vertices(const TriMesh& in, const WeldParams& params) {
  WeldResult out;
  const double diag = in.vertices.empty() ? 0.0 : bounds(in.vertices).extent().norm();
  const double tol = std::max(params.tolerance_rel * diag, 1e-300);
  const std::vector<int> rep = representatives(in.vertices, tol, out.merged_vertices);

  TriMesh& m = out.mesh;
  m.parts = in.parts;
  std::vector<int> new_index(in.vertices.size(), -1);
  for (size_t f = 0; f < in.faces.size(); ++f) {
    Eigen::Vector3i face(rep[in.faces[f][0]], rep[in.faces[f][1]], rep[in.faces[f][2]]);
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0] ||
        degenerate(in.vertices[face[0]], in.vertices[face[1]], in.vertices[face[2]], tol)) {
      ++out.degenerate_faces;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      int& ni = new_index[face[k]];
      if (ni < 0) {
        ni = static_cast<int>(m.vertices.size());
        m.vertices.push_back(in.vertices[face[k]]);
      }
      face[k] = ni;
    }
    m.faces.push_back(face);
    if (!in.corner_uv.empty())
      for (int k = 0; k < 3; ++k) m.corner_uv.push_back(in.corner_uv[3 * f + k]);
    if (!in.face_part.empty()) m.face_part.push_back(in.face_part[f]);
  }
  long long distinct = 0;
  for (int i = 0; i < static_cast<int>(rep.size()); ++i) distinct += (rep[i] == i);
  out.unused_vertices = distinct - static_cast<long long>(m.vertices.size());
  return out;
}

}  // namespace hairlod
