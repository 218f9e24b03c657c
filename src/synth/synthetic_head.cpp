#include "synth/synthetic_head.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>

#include "geometry/head_landmarks.h"

namespace hairlod {
namespace {

const Eigen::Vector3d kNoseDir = Eigen::Vector3d(0, -0.15, 1).normalized();
const Eigen::Vector3d kLeftEarDir = Eigen::Vector3d(1, -0.12, -0.05).normalized();
const Eigen::Vector3d kRightEarDir = Eigen::Vector3d(-1, -0.12, -0.05).normalized();

double ellipsoid_radius(const Eigen::Vector3d& semi, const Eigen::Vector3d& d) {
  return 1.0 / d.cwiseQuotient(semi).norm();
}

// Distance from the origin along d to the boundary of the capped cylinder
// x^2 + (z - z0)^2 < R^2, y > bottom, y < top (the origin is inside).
double neck_radius(const SyntheticHeadParams& p, const Eigen::Vector3d& d, double k) {
  const double r = p.neck_radius_m, z0 = p.neck_axis_z_m;
  const double a = d.x() * d.x() + d.z() * d.z();
  const double top = 0.02;  // cap inside the cranium, so the cylinder never pokes out above
  double side = 1e3;
  if (a > 1e-15) side = (d.z() * z0 + std::sqrt(d.z() * d.z() * z0 * z0 + a * (r * r - z0 * z0))) / a;
  double cap = 1e3;
  if (d.y() < -1e-15) cap = p.neck_bottom_y_m / d.y();
  if (d.y() > 1e-15) cap = top / d.y();
  // Smooth minimum: rounds the rim where the side meets the bottom cap.
  return std::pow(std::pow(side, -k) + std::pow(cap, -k), -1.0 / k);
}

double bump(const Eigen::Vector3d& d, const Eigen::Vector3d& centre, double width) {
  const double angle = std::acos(std::clamp(d.dot(centre), -1.0, 1.0));
  return std::exp(-0.5 * angle * angle / (width * width));
}

}  // namespace

void geodesic_sphere(int levels, std::vector<Eigen::Vector3d>& v, std::vector<Eigen::Vector3i>& f) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
       {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
       {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto [it, inserted] = midpoint.try_emplace(key, static_cast<int>(v.size()));
      if (inserted) v.push_back((v[a] + v[b]).normalized());
      return it->second;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
    }
    f.swap(next);
  }
}

double synthetic_head_radius(const SyntheticHeadParams& p, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d d = dir.normalized();
  const double k = p.blend_exponent;
  const double re = ellipsoid_radius(p.cranium_semi_axes_m, d);
  const double rn = neck_radius(p, d, k);
  double r = std::pow(std::pow(re, k) + std::pow(rn, k), 1.0 / k);
  r += p.nose_height_m * bump(d, kNoseDir, p.nose_width_rad);
  r += p.ear_height_m * (bump(d, kLeftEarDir, p.ear_width_rad) + bump(d, kRightEarDir, p.ear_width_rad));
  return r;
}

double synthetic_head_radial_gap(const SyntheticHeadParams& params, const Eigen::Vector3d& p) {
  const double n = p.norm();
  if (n == 0) return -synthetic_head_radius(params, Eigen::Vector3d::UnitY());
  return n - synthetic_head_radius(params, p / n);
}

bool synthetic_head_contains(const SyntheticHeadParams& params, const Eigen::Vector3d& p) {
  return synthetic_head_radial_gap(params, p) < 0;
}

HeadLandmarks synthetic_head_landmarks(const SyntheticHeadParams& p) {
  const double a = p.cranium_semi_axes_m.x(), b = p.cranium_semi_axes_m.y();
  HeadLandmarks h;
  h.crown = Eigen::Vector3d(0, synthetic_head_radius(p, Eigen::Vector3d::UnitY()), 0);
  h.cap_breadth_m = 2 * (2 * a * a * b / (a * a + b * b));
  std::vector<Eigen::Vector3d> surface;
  std::vector<Eigen::Vector3i> faces;
  geodesic_sphere(7, surface, faces);
  for (auto& v : surface) v *= synthetic_head_radius(p, v);
  find_ears(surface, h);
  return h;
}

bool synthetic_head_in_scalp(const SyntheticHeadParams& p, const HeadLandmarks& landmarks, const Eigen::Vector3d& point) {
  return hairline_margin(p.hairline, landmarks, point) > 0;
}

TriMesh make_synthetic_head(const SyntheticHeadParams& params) {
  TriMesh m;
  geodesic_sphere(params.subdivisions, m.vertices, m.faces);
  for (auto& v : m.vertices) v *= synthetic_head_radius(params, v);
  m.parts = {{"skin", "skin"}, {"scalp", "scalp"}};
  const HeadLandmarks landmarks = synthetic_head_landmarks(params);
  m.face_part.reserve(m.faces.size());
  for (const auto& f : m.faces) {
    const Eigen::Vector3d c = (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3.0;
    m.face_part.push_back(synthetic_head_in_scalp(params, landmarks, c) ? 1 : 0);
  }
  return m;
}

}  // namespace hairlod
