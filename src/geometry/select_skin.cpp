#include "geometry/select_skin.h"

#include <fnmatch.h>

#include <algorithm>
#include <set>

#include "geometry/mesh_topology.h"

namespace hairlod {
namespace {

double face_area(const TriMesh& m, const Eigen::Vector3i& t) {
  return 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
}

// Crossings of the ray p + s d (s > 0) with the skin's faces (Moller-Trumbore).
int crossings(const TriMesh& m, const std::vector<int>& faces, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  int n = 0;
  for (int f : faces) {
    const auto& t = m.faces[f];
    const Eigen::Vector3d e1 = m.vertices[t[1]] - m.vertices[t[0]], e2 = m.vertices[t[2]] - m.vertices[t[0]];
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector3d s = p - m.vertices[t[0]];
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++n;
  }
  return n;
}

// Inside by majority over up to 9 of its vertices, each by majority over three
// skewed rays (odd crossings): robust to a skin open at the neck.
bool mostly_inside(const TriMesh& m, const std::vector<int>& skin, const std::vector<int>& piece) {
  const Eigen::Vector3d rays[3] = {Eigen::Vector3d(0.31, 0.89, 0.33).normalized(),
                                   Eigen::Vector3d(-0.87, 0.21, 0.45).normalized(),
                                   Eigen::Vector3d(0.12, -0.38, 0.92).normalized()};
  int inside = 0, tried = 0;
  const size_t step = std::max<size_t>(1, piece.size() / 9);
  for (size_t i = 0; i < piece.size(); i += step, ++tried) {
    const Eigen::Vector3d p = m.vertices[m.faces[piece[i]][0]];
    int odd = 0;
    for (const auto& d : rays) odd += crossings(m, skin, p, d) % 2;
    inside += odd >= 2;
  }
  return 2 * inside > tried;
}

}  // namespace

SkinSelection select_skin(const TriMesh& mesh) {
  const std::vector<int> comp = face_components(mesh);
  const int count = comp.empty() ? 0 : *std::max_element(comp.begin(), comp.end()) + 1;
  std::vector<std::vector<int>> pieces(count);
  std::vector<double> area(count, 0.0);
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    pieces[comp[f]].push_back(f);
    area[comp[f]] += face_area(mesh, mesh.faces[f]);
  }
  std::vector<int> order(count);
  for (int i = 0; i < count; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
  SkinSelection out;
  if (count == 0) return out;
  out.skin_faces = pieces[order[0]];
  for (int k = 1; k < count; ++k) {
    const int c = order[k];
    LeftOutPiece p;
    std::set<std::string> names;
    for (int f : pieces[c])
      if (!mesh.face_part.empty()) {
        const MeshPart& part = mesh.parts[mesh.face_part[f]];
        names.insert(part.name.empty() ? part.material : part.name);
      }
    for (const auto& n : names) p.parts += (p.parts.empty() ? "" : ", ") + n;
    p.faces = static_cast<long long>(pieces[c].size());
    p.area = area[c];
    p.share_of_skin = area[c] / std::max(area[order[0]], 1e-300);
    p.inside = k <= 20 && mostly_inside(mesh, out.skin_faces, pieces[c]);  // the 20 largest are placed
    out.left_out.push_back(p);
  }
  return out;
}

std::vector<char> faces_matching_groups(const TriMesh& mesh, const std::vector<std::string>& globs) {
  std::vector<char> match(mesh.faces.size(), 0);
  if (mesh.face_part.empty()) return match;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const MeshPart& part = mesh.parts[mesh.face_part[f]];
    for (const auto& g : globs)
      if (fnmatch(g.c_str(), part.name.c_str(), 0) == 0 || fnmatch(g.c_str(), part.material.c_str(), 0) == 0)
        match[f] = 1;
  }
  return match;
}

}  // namespace hairlod
