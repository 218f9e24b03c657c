#include <cmath>

#include "sim/lod/hair_surface.h"

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3f;

struct Circle {
  Vec3 centre, e1, e2;  // e1 towards skeleton a, e2 = axis x e1
  float radius = 0;
  bool valid = false;
};

// The circle through a, b, c (the circumcircle); invalid when they are (near)
// collinear.
Circle circle_through(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
  const float n2 = n.squaredNorm();
  Circle out;
  if (!(n2 > 1e-8f * ab.squaredNorm() * ac.squaredNorm())) return out;
  out.centre = a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2 * n2);
  out.radius = (a - out.centre).norm();
  out.e1 = (a - out.centre) / out.radius;
  out.e2 = (n / std::sqrt(n2)).cross(out.e1);
  out.valid = out.radius > 0;
  return out;
}

}  // namespace

HairSurface cluster_surface(const Vec3* a, const Vec3* b, const Vec3* c, int masses, int ring) {
  HairSurface s;
  if (masses < 2 || ring < 3) return s;
  std::vector<Circle> circles(static_cast<size_t>(masses));
  for (int k = 0; k < masses; ++k) circles[size_t(k)] = circle_through(a[k], b[k], c[k]);
  // A degenerate node takes the nearest valid node's frame and radius,
  // centred on its own three points' mean.
  for (int k = 0; k < masses; ++k) {
    if (circles[size_t(k)].valid) continue;
    for (int d = 1; d < masses; ++d) {
      const int near = k - d >= 0 && circles[size_t(k - d)].valid ? k - d : k + d < masses && circles[size_t(k + d)].valid ? k + d : -1;
      if (near < 0) continue;
      Circle f = circles[size_t(near)];
      f.centre = (a[k] + b[k] + c[k]) / 3;
      f.valid = false;  // borrowed
      circles[size_t(k)] = f;
      break;
    }
    if (circles[size_t(k)].radius == 0) return s;  // every node degenerate: no surface
  }
  // The hair's direction along the axis; rings are turned so that they go
  // counter-clockwise around it (e1, e2, axis right-handed).
  std::vector<Vec3> axis(static_cast<size_t>(masses));
  for (int k = 0; k < masses; ++k) {
    const Vec3 d = circles[size_t(std::min(k + 1, masses - 1))].centre - circles[size_t(std::max(k - 1, 0))].centre;
    axis[size_t(k)] = d.norm() > 0 ? Vec3(d.normalized()) : Vec3(circles[size_t(k)].e1.cross(circles[size_t(k)].e2));
    Circle& f = circles[size_t(k)];
    if (f.e1.cross(f.e2).dot(axis[size_t(k)]) < 0) f.e2 = -f.e2;
  }
  const float kTwoPi = 6.28318530718f;
  std::vector<float> cos_t, sin_t;
  for (int j = 0; j <= ring; ++j) {
    cos_t.push_back(std::cos(kTwoPi * float(j % ring) / float(ring)));
    sin_t.push_back(std::sin(kTwoPi * float(j % ring) / float(ring)));
  }
  const size_t count = size_t(masses) * size_t(ring + 1);
  s.position.reserve(count), s.normal.reserve(count), s.tangent.reserve(count), s.uv.reserve(count);
  for (int k = 0; k < masses; ++k) {
    const Circle& f = circles[size_t(k)];
    for (int j = 0; j <= ring; ++j) {
      const float cs = cos_t[size_t(j)], sn = sin_t[size_t(j)];
      const Vec3 radial = cs * f.e1 + sn * f.e2;
      s.position.push_back(f.centre + f.radius * radial);
      s.normal.push_back(radial);
      const Vec3 around = -sn * f.e1 + cs * f.e2;  // increasing u
      s.tangent.emplace_back(around.x(), around.y(), around.z(), radial.cross(around).dot(axis[size_t(k)]) >= 0 ? 1.f : -1.f);
      s.uv.emplace_back(float(j) / float(ring), float(k) / float(masses - 1));
    }
  }
  const uint32_t row = uint32_t(ring + 1);
  for (int k = 0; k + 1 < masses; ++k)
    for (int j = 0; j < ring; ++j) {
      const uint32_t v00 = uint32_t(k) * row + uint32_t(j), v01 = v00 + 1, v10 = v00 + row, v11 = v10 + 1;
      s.triangles.insert(s.triangles.end(), {v00, v01, v11, v00, v11, v10});
    }
  return s;
}

}  // namespace hairlod
