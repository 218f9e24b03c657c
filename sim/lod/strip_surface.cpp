#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <cmath>

#include "sim/lod/hair_surface.h"

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3f;
using StripMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// The control strip: vertex 2k is node k's left point, 2k + 1 its right one;
// quads counter-clockwise seen from outside (u: left -> right, v: root ->
// tip, and across x tangent points outward). points[i] for vertex i.
StripMesh control_strip(int masses, const std::vector<Vec3>& points) {
  StripMesh mesh;
  std::vector<StripMesh::VertexHandle> v;
  for (const Vec3& p : points) v.push_back(mesh.add_vertex(StripMesh::Point(p.x(), p.y(), p.z())));
  for (int k = 0; k + 1 < masses; ++k)
    mesh.add_face(std::vector<StripMesh::VertexHandle>{v[size_t(2 * k)], v[size_t(2 * k + 1)], v[size_t(2 * k + 3)],
                                                       v[size_t(2 * k + 2)]});
  return mesh;
}

void subdivide(StripMesh& mesh, int levels) {
  OpenMesh::Subdivider::Uniform::CatmullClarkT<StripMesh> cc;
  cc.attach(mesh);
  cc(size_t(std::max(0, levels)));
  cc.detach();
}

}  // namespace

NodeFrame node_frame(const Vec3* x, int masses, int k, const Vec3& centre) {
  NodeFrame f;
  const Vec3 d = x[std::min(k + 1, masses - 1)] - x[std::max(k - 1, 0)];
  f.tangent = d.norm() > 0 ? Vec3(d.normalized()) : Vec3::UnitY();
  Vec3 o = x[k] - centre;
  o -= f.tangent * f.tangent.dot(o);
  f.outward = o.norm() > 1e-9f ? Vec3(o.normalized()) : Vec3(f.tangent.unitOrthogonal());
  f.across = f.tangent.cross(f.outward);
  return f;
}

StripSubdivision make_strip_subdivision(int masses, int levels) {
  StripSubdivision sub;
  sub.masses = masses, sub.levels = levels;
  if (masses < 2) return sub;
  const int controls = 2 * masses;
  // Three control points at a time carry unit values, one per coordinate:
  // each fine vertex's point is then its three weights.
  std::vector<std::vector<std::pair<int, float>>> weights;
  for (int first = 0; first < controls; first += 3) {
    std::vector<Vec3> points(size_t(controls), Vec3::Zero());
    for (int a = 0; a < 3 && first + a < controls; ++a) points[size_t(first + a)][a] = 1;
    StripMesh mesh = control_strip(masses, points);
    subdivide(mesh, levels);
    if (first == 0) {
      weights.resize(mesh.n_vertices());
      for (const auto f : mesh.faces()) {
        std::array<uint32_t, 4> q{};
        int corner = 0;
        for (const auto v : mesh.fv_range(f)) q[size_t(corner++ % 4)] = uint32_t(v.idx());
        sub.quads.push_back(q);
      }
    }
    for (const auto v : mesh.vertices())
      for (int a = 0; a < 3 && first + a < controls; ++a)
        if (std::abs(mesh.point(v)[a]) > 1e-7f) weights[size_t(v.idx())].push_back({first + a, mesh.point(v)[a]});
  }
  // Flattened, and the texture coordinates: the same map applied to (u, v) = (0 or 1, k / (masses - 1)).
  sub.uv.assign(weights.size(), Eigen::Vector2f::Zero());
  for (size_t i = 0; i < weights.size(); ++i) {
    sub.start.push_back(uint32_t(sub.control.size()));
    for (const auto& [j, w] : weights[i]) {
      sub.control.push_back(uint32_t(j)), sub.weight.push_back(w);
      sub.uv[i] += w * Eigen::Vector2f(float(j % 2), float(j / 2) / float(masses - 1));
    }
  }
  sub.start.push_back(uint32_t(sub.control.size()));
  // Per corner: e = a dP/du + b dP/dv for both edges, solved once for the gradients.
  for (const auto& q : sub.quads) {
    sub.triangles.insert(sub.triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    for (size_t c = 0; c < 4; ++c) {
      const Eigen::Vector2f t1 = sub.uv[q[(c + 1) % 4]] - sub.uv[q[c]], t2 = sub.uv[q[(c + 3) % 4]] - sub.uv[q[c]];
      const float det = t1.x() * t2.y() - t2.x() * t1.y();
      const bool ok = std::abs(det) > 1e-20f;
      sub.du_from_edges.push_back(ok ? Eigen::Vector2f(t2.y() / det, -t1.y() / det) : Eigen::Vector2f::Zero());
      sub.dv_from_edges.push_back(ok ? Eigen::Vector2f(-t2.x() / det, t1.x() / det) : Eigen::Vector2f::Zero());
    }
  }
  return sub;
}

HairSurface strip_surface(const StripSubdivision& sub, const Vec3* x, const Vec3& centre, float width_m) {
  HairSurface s;
  const int masses = sub.masses;
  if (masses < 2) return s;
  std::vector<Vec3> control(size_t(2 * masses));
  for (int k = 0; k < masses; ++k) {
    const Vec3 across = node_frame(x, masses, k, centre).across;
    control[size_t(2 * k)] = x[k] - 0.5f * width_m * across;
    control[size_t(2 * k + 1)] = x[k] + 0.5f * width_m * across;
  }
  const size_t nv = sub.vertices();
  s.position.assign(nv, Vec3::Zero());
  for (size_t i = 0; i < nv; ++i)
    for (uint32_t k = sub.start[i]; k < sub.start[i + 1]; ++k) s.position[i] += sub.weight[k] * control[sub.control[k]];
  // Per vertex: the normal and the texture gradients from the corners of the
  // surrounding quads, made orthonormal.
  std::vector<Vec3> normal(nv, Vec3::Zero()), du(nv, Vec3::Zero()), dv(nv, Vec3::Zero());
  for (size_t f = 0; f < sub.quads.size(); ++f) {
    const auto& q = sub.quads[f];
    for (size_t c = 0; c < 4; ++c) {
      const uint32_t i = q[c], next = q[(c + 1) % 4], prev = q[(c + 3) % 4];
      const Vec3 e1 = s.position[next] - s.position[i], e2 = s.position[prev] - s.position[i];
      normal[i] += e1.cross(e2);
      const Eigen::Vector2f a = sub.du_from_edges[4 * f + c], b = sub.dv_from_edges[4 * f + c];
      du[i] += a.x() * e1 + a.y() * e2;
      dv[i] += b.x() * e1 + b.y() * e2;
    }
  }
  s.normal.resize(nv);
  s.tangent.resize(nv);
  for (size_t i = 0; i < nv; ++i) {
    const Vec3 n = normal[i].normalized();
    Vec3 t = du[i] - du[i].dot(n) * n;
    t = t.norm() > 0 ? Vec3(t.normalized()) : n.unitOrthogonal();
    s.normal[i] = n;
    s.tangent[i] = Eigen::Vector4f(t.x(), t.y(), t.z(), n.cross(t).dot(dv[i]) >= 0 ? 1.f : -1.f);
  }
  s.uv = sub.uv;
  s.triangles = sub.triangles;
  return s;
}

}  // namespace hairlod
