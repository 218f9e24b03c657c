#include "geometry/cross_sections.h"

#include <algorithm>
#include <cmath>

namespace hairlod {
namespace {

// Adds where the plane y = y0 cuts triangle (a, b, c) to `s`.
void cut(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double y0,
         Section& s) {
  const Eigen::Vector3d* p[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& u = *p[k];
    const Eigen::Vector3d& v = *p[(k + 1) % 3];
    if ((u.y() - y0) * (v.y() - y0) > 0) continue;
    const double dy = v.y() - u.y();
    const double t = dy == 0 ? 0.0 : (y0 - u.y()) / dy;
    const Eigen::Vector3d q = u + t * (v - u);
    s.xmin = std::min(s.xmin, q.x());
    s.xmax = std::max(s.xmax, q.x());
    s.zmin = std::min(s.zmin, q.z());
    s.zmax = std::max(s.zmax, q.z());
  }
}

}  // namespace

SectionProfile section_profile(const TriMesh& mesh, int slices) {
  SectionProfile prof;
  const Bounds3 box = bounds(mesh.vertices);
  prof.top = box.max.y();
  prof.step = box.extent().y() / slices;
  prof.at.assign(slices + 1, Section{});
  if (!(prof.step > 0)) return prof;
  for (const auto& f : mesh.faces) {
    const auto &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
    const int i0 = std::max(0, static_cast<int>(std::ceil((prof.top - ymax) / prof.step)));
    const int i1 = std::min(slices, static_cast<int>(std::floor((prof.top - ymin) / prof.step)));
    for (int i = i0; i <= i1; ++i) cut(a, b, c, prof.top - i * prof.step, prof.at[i]);
  }
  return prof;
}

Section section_at(const TriMesh& mesh, double depth) {
  const double y0 = bounds(mesh.vertices).max.y() - depth;
  Section s;
  for (const auto& f : mesh.faces) cut(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]], y0, s);
  return s;
}

int cap_fixed_point(const SectionProfile& profile) {
  for (int i = 1; i < static_cast<int>(profile.at.size()); ++i)
    if (profile.at[i].width() <= 2.0 * i * profile.step) return i;
  return -1;
}

}  // namespace hairlod
