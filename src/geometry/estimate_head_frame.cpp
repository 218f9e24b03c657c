#include "geometry/estimate_head_frame.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "core/error.h"
#include "geometry/head_landmarks.h"
#include "geometry/mesh_topology.h"
#include "geometry/point_grid.h"
#include "geometry/surface_samples.h"

namespace hairlod {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec = Eigen::Vector3d;

[[noreturn]] void ambiguous(const std::string& why) {
  throw Error("cannot find the head's orientation: " + why +
              "; give it with --up AXIS --front AXIS (a Y-up file facing +Z: --up +Y --front +Z) or --frame-from");
}

double angle_deg(const Vec& a, const Vec& b) {
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180 / kPi;
}

Vec reflect(const Vec& p, const Vec& n, double offset) { return p - 2 * (n.dot(p) - offset) * n; }

// Two unit vectors perpendicular to n and to each other, as columns 0 and 1.
Eigen::Matrix3d tangent_basis(const Vec& n) {
  const Vec a = (std::abs(n.x()) < 0.9 ? Vec::UnitX() : Vec::UnitY()).cross(n).normalized();
  Eigen::Matrix3d b;
  b.col(0) = a;
  b.col(1) = n.cross(a);
  b.col(2) = n;
  return b;
}

struct Plane {
  Vec n, c;
  double misfit = 1e300;
};

// Mirror gap of samples (centred on their centroid) through a plane.
class Mirror {
 public:
  Mirror(const SurfaceSamples& s, double radius) : s_(s), grid_(s.point, radius), radius_(radius) {}

  // Mean point-to-plane distance from each reflected sample to its nearest
  // sample whose normal agrees, capped at the radius (also the gap of an
  // unmatched sample); over every step-th sample.
  double misfit(const Plane& p, int count) const {
    const int step = std::max<int>(1, static_cast<int>(s_.point.size()) / std::max(1, count));
    double sum = 0;
    int used = 0;
    for (size_t i = 0; i < s_.point.size(); i += step, ++used) {
      const Vec q = reflect(s_.point[i], p.n, p.n.dot(p.c));
      const int j = match(i, q, p.n);
      sum += j < 0 ? radius_ : std::min(radius_, std::abs((q - s_.point[j]).dot(s_.normal[j])));
    }
    return sum / std::max(1, used);
  }

  // Local pattern search on the misfit itself over the plane's normal (two
  // tilts) and offset: try a step each way in each, take the best that
  // lowers the misfit, halve the steps when none does.
  void refine(Plane& p, int halvings) const {
    double angle = 4 * kPi / 180, shift = 0.02 * std::sqrt(s_.area);
    int count = 0;
    for (int h = 0; h < halvings;) {
      // Coarse steps on a quarter of the samples, fine ones on all.
      const int wanted = angle > 0.5 * kPi / 180 ? static_cast<int>(s_.point.size()) / 4 : static_cast<int>(s_.point.size());
      if (wanted != count) count = wanted, p.misfit = misfit(p, count);
      const Eigen::Matrix3d basis = tangent_basis(p.n);
      Plane best = p;
      for (int k = 0; k < 6; ++k) {
        Plane t = p;
        const double sign = k % 2 ? -1.0 : 1.0;
        if (k < 4) t.n = (p.n + std::tan(sign * angle) * basis.col(k / 2)).normalized();
        else t.c = p.c + sign * shift * p.n;
        t.misfit = misfit(t, count);
        if (t.misfit < best.misfit) best = t;
      }
      if (best.misfit < p.misfit) {
        p = best;
      } else {
        angle *= 0.5, shift *= 0.5, ++h;
      }
    }
  }

 private:
  int match(size_t i, const Vec& q, const Vec& n) const {
    const int j = grid_.nearest(q);
    if (j < 0) return -1;
    const Vec mirrored_normal = s_.normal[i] - 2 * n.dot(s_.normal[i]) * n;
    return mirrored_normal.dot(s_.normal[j]) > 0.5 ? j : -1;
  }
  const SurfaceSamples& s_;
  PointGrid grid_;
  double radius_;
};

std::vector<Vec> fibonacci_hemisphere(int count) {
  std::vector<Vec> d;
  const double golden = kPi * (1 + std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = (i + 0.5) / count, r = std::sqrt(1 - z * z), t = golden * (i + 0.5);
    d.emplace_back(r * std::cos(t), r * std::sin(t), z);
  }
  return d;
}

Eigen::Matrix3d principal_axes(const std::vector<Vec>& points) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (const auto& p : points) m += p * p.transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvectors();  // columns, ascending variance
}

// The best mirror plane and how it compares with the best plane more than 20 degrees from it.
struct Symmetry {
  Plane best;
  double ratio = 1;
};

Symmetry symmetry_plane(const SurfaceSamples& s, const FrameEstimateParams& params) {
  const Mirror mirror(s, 0.05 * std::sqrt(s.area));
  std::vector<Plane> coarse;
  for (const Vec& n : fibonacci_hemisphere(params.coarse_directions)) {
    Plane p{n, Vec::Zero()};
    p.misfit = mirror.misfit(p, params.coarse_samples);
    coarse.push_back(p);
  }
  std::sort(coarse.begin(), coarse.end(), [](const Plane& a, const Plane& b) { return a.misfit < b.misfit; });
  coarse.resize(std::min<size_t>(coarse.size(), params.refined_candidates));
  const Eigen::Matrix3d axes = principal_axes(s.point);
  for (int k = 0; k < 3; ++k) coarse.push_back({axes.col(k), Vec::Zero()});
  std::vector<Plane> refined;
  for (Plane p : coarse) {
    mirror.refine(p, params.refine_halvings);
    refined.push_back(p);
  }
  std::sort(refined.begin(), refined.end(), [](const Plane& a, const Plane& b) { return a.misfit < b.misfit; });
  Symmetry out{refined.front(), 1.0};
  for (const Plane& p : refined)
    if (angle_deg(p.n, out.best.n) > 20) {
      out.ratio = out.best.misfit / std::max(p.misfit, 1e-300);
      break;
    }
  out.best.misfit /= std::sqrt(s.area);
  return out;
}

// Rotation whose rows are (n, u, n x u): n to +X, u to +Y.
Eigen::Matrix3d frame_rows(const Vec& n, const Vec& u) {
  Eigen::Matrix3d r;
  r.row(0) = n.transpose();
  r.row(1) = u.transpose();
  r.row(2) = n.cross(u).transpose();
  return r;
}

TriMesh rotated(const TriMesh& skin, const Eigen::Matrix3d& r) {
  TriMesh m;
  m.faces = skin.faces;
  for (const auto& v : skin.vertices) m.vertices.push_back(r * v);
  return m;
}

// Vertical axis of a quadric fitted (algebraically, mirror-symmetric about
// the plane) to the samples within `depth` of the top along u:
//   A x^2 + B y^2 + C z^2 + 2 D y z + 2 E y + 2 F z = 1   (x lateral, y along u, z = n x u)
// The in-plane axes are the eigenvectors of [[B, D], [D, C]]; the one nearer u is returned.
Vec vault_axis(const std::vector<Vec>& points, const Vec& n, const Vec& u, double top, double depth, double scale) {
  const Vec f = n.cross(u);
  std::vector<Vec> region;
  Vec mean = Vec::Zero();
  for (const auto& p : points)
    if (p.dot(u) >= top - depth) region.push_back(p), mean += p;
  if (region.size() < 30) return u;
  mean /= static_cast<double>(region.size());
  Eigen::MatrixXd a(region.size(), 6);
  for (size_t i = 0; i < region.size(); ++i) {
    const Vec q = (region[i] - mean) / scale;
    const double x = q.dot(n), y = q.dot(u), z = q.dot(f);
    a.row(i) << x * x, y * y, z * z, 2 * y * z, 2 * y, 2 * z;
  }
  const Eigen::VectorXd sol = a.colPivHouseholderQr().solve(Eigen::VectorXd::Ones(region.size()));
  Eigen::Matrix2d q2;
  q2 << sol[1], sol[3], sol[3], sol[2];
  const Eigen::Matrix2d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(q2).eigenvectors();
  Eigen::Vector2d v = std::abs(e(0, 0)) > std::abs(e(0, 1)) ? e.col(0) : e.col(1);
  if (v[0] < 0) v = -v;
  return (v[0] * u + v[1] * f).normalized();
}

// Surface detail: dihedral angle x length at each interior edge's midpoint,
// beside the faces' area-weighted centroids, in file coordinates.
struct Detail {
  std::vector<Vec> edge_mid, face_centre;
  std::vector<double> edge_weight, face_area;
};

Detail surface_detail(const TriMesh& skin) {
  Detail d;
  std::vector<Vec> normal(skin.faces.size());
  for (size_t f = 0; f < skin.faces.size(); ++f) {
    const auto& t = skin.faces[f];
    const Vec c = (skin.vertices[t[1]] - skin.vertices[t[0]]).cross(skin.vertices[t[2]] - skin.vertices[t[0]]);
    normal[f] = c.normalized();
    d.face_area.push_back(0.5 * c.norm());
    d.face_centre.push_back((skin.vertices[t[0]] + skin.vertices[t[1]] + skin.vertices[t[2]]) / 3.0);
  }
  std::unordered_map<unsigned long long, std::pair<int, int>> edges;  // key -> (first face, count)
  for (int f = 0; f < static_cast<int>(skin.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = skin.faces[f][k], b = skin.faces[f][(k + 1) % 3];
      auto [it, fresh] = edges.try_emplace(undirected_edge_key(a, b), f, 0);
      if (++it->second.second == 2) {
        const double angle = std::acos(std::clamp(normal[it->second.first].dot(normal[f]), -1.0, 1.0));
        d.edge_mid.push_back(0.5 * (skin.vertices[a] + skin.vertices[b]));
        d.edge_weight.push_back(angle * (skin.vertices[a] - skin.vertices[b]).norm());
      }
    }
  return d;
}

// Offset of the detail centroid from the area centroid, over what lies within `depth` of the top along u.
Vec detail_offset(const Detail& d, const Vec& u, double top, double depth) {
  Vec area_c = Vec::Zero(), detail_c = Vec::Zero();
  double area = 0, weight = 0;
  for (size_t f = 0; f < d.face_centre.size(); ++f)
    if (d.face_centre[f].dot(u) >= top - depth) area_c += d.face_area[f] * d.face_centre[f], area += d.face_area[f];
  for (size_t e = 0; e < d.edge_mid.size(); ++e)
    if (d.edge_mid[e].dot(u) >= top - depth) detail_c += d.edge_weight[e] * d.edge_mid[e], weight += d.edge_weight[e];
  if (area <= 0 || weight <= 0) return Vec::Zero();
  return detail_c / weight - area_c / area;
}

// A candidate up (step 2): its skull-cap breadth, top flatness, the detail it sees (step 3).
struct Start {
  Vec up, front;
  double cap_breadth = 0, top_ratio = 1, change_deg = 0;
  Vec detail = Vec::Zero();
  double score = -1e300;  // (detail in front - detail up) / S
  bool rounded = false;
};

double top_along(const TriMesh& skin, const Vec& u) {
  double top = -1e300;
  for (const auto& v : skin.vertices) top = std::max(top, v.dot(u));
  return top;
}

// The start's cap, flatness and detail score, with up = u as it is.
Start judge_start(const TriMesh& skin, const Detail& detail, const Vec& n, const Vec& u,
                  const FrameEstimateParams& params) {
  Start s;
  s.up = u;
  const auto cap = cap_section(rotated(skin, frame_rows(n, u)));
  if (!cap) return s;
  s.cap_breadth = 2 * cap->depth;
  s.top_ratio = cap->top_width_ratio;
  s.rounded = s.top_ratio <= params.max_flat_top_ratio;
  s.detail = detail_offset(detail, u, top_along(skin, u), params.head_depth * s.cap_breadth);
  const Vec side = n.cross(u);
  s.front = s.detail.dot(side) >= 0 ? side : Vec(-side);
  s.score = (s.detail.dot(s.front) - s.detail.dot(u)) / s.cap_breadth;
  return s;
}

// Damped fixed-point iteration of the vault axis from u, the vault's depth
// held at the start's: half a step each time; then the result judged.
Start refine_start(const TriMesh& skin, const std::vector<Vec>& points, const Detail& detail, const Vec& n, Vec u,
                   const FrameEstimateParams& params) {
  const auto cap = cap_section(rotated(skin, frame_rows(n, u)));
  if (!cap) return {};
  const double s_breadth = 2 * cap->depth;
  double change = 0;
  for (int it = 0; it < params.vault_iterations; ++it) {
    const Vec fitted = vault_axis(points, n, u, top_along(skin, u), params.vault_depth * s_breadth, s_breadth);
    const Vec next = (u + fitted).normalized();
    change = angle_deg(next, u);
    u = next;
    if (change < 0.01) break;
  }
  Start s = judge_start(skin, detail, n, u, params);
  s.change_deg = change;
  return s;
}

}  // namespace

FrameEstimate estimate_head_frame(const TriMesh& mesh, const std::vector<int>& faces, const FrameEstimateParams& params) {
  TriMesh skin = faces.empty() ? mesh : submesh(mesh, faces);
  skin.corner_uv.clear();
  // Centred, so that far-off coordinates lose no precision and the grid stays small.
  Vec centre = Vec::Zero();
  for (const auto& v : skin.vertices) centre += v;
  centre /= std::max<size_t>(1, skin.vertices.size());
  for (auto& v : skin.vertices) v -= centre;

  const SurfaceSamples plane_samples = sample_surface_uniform(skin, {}, params.samples, 1);
  if (!(plane_samples.area > 0)) ambiguous("the surface has no area");
  const Symmetry sym = symmetry_plane(plane_samples, params);
  std::ostringstream why;
  if (sym.best.misfit > params.max_symmetry_misfit) {
    why << "no mirror-symmetry plane fits (mean mirror gap " << sym.best.misfit << " of the size, at most "
        << params.max_symmetry_misfit << " on a face)";
    ambiguous(why.str());
  }
  if (sym.ratio > params.max_symmetry_ratio) {
    why << "several mirror planes fit about equally well (misfit ratio " << sym.ratio << ", at most "
        << params.max_symmetry_ratio << "): a sphere, an egg or a featureless shape";
    ambiguous(why.str());
  }
  const Vec n = sym.best.n;

  // The surface's principal axes within the plane, and its detail.
  const SurfaceSamples dense = sample_surface_uniform(skin, {}, 4 * params.samples, 2);
  std::vector<Vec> in_plane;
  for (const auto& p : dense.point) in_plane.push_back(p - n.dot(p) * n);
  const Eigen::Matrix3d axes = principal_axes(in_plane);
  const Detail detail = surface_detail(skin);
  // Step 2: up is along the shape's longest axis within the plane (a neck,
  // shoulders or a body below the head; a head alone is taller than long),
  // at the end with a rounded top, and where the detail is more in front and
  // below; then refined by the vault.
  std::vector<Start> starts;
  for (double sign : {1.0, -1.0}) {
    const Vec axis = axes.col(2);
    starts.push_back(judge_start(skin, detail, n, (sign * (axis - n.dot(axis) * n)).normalized(), params));
  }
  std::sort(starts.begin(), starts.end(), [](const Start& a, const Start& b) {
    return a.rounded != b.rounded ? a.rounded : a.score > b.score;
  });
  if (!starts[0].rounded) ambiguous("neither end of the shape has a rounded top (both are flat)");
  const double runner_up = starts[1].rounded ? starts[1].score : -1e300;
  const double margin = runner_up == -1e300 ? 1.0 : (starts[0].score - runner_up) / std::abs(starts[0].score);
  if (!(starts[0].score > 0) || margin < params.min_detail_margin) {
    why << "the crown's end is unclear (detail score " << starts[0].score << " against " << runner_up << ")";
    ambiguous(why.str());
  }
  const Start best = refine_start(skin, dense.point, detail, n, starts[0].up, params);
  if (best.change_deg >= params.max_vault_change_deg) {
    why << "the skull vault's axis did not settle (last step " << best.change_deg << " deg)";
    ambiguous(why.str());
  }
  if (!best.rounded) ambiguous("the top found along the skull vault's axis is flat");
  double bottom = 1e300;
  for (const auto& v : skin.vertices) bottom = std::min(bottom, v.dot(best.up));
  const double height = (top_along(skin, best.up) - bottom) / best.cap_breadth;
  if (height < params.min_height) {
    why << "the surface ends " << height << " S below its top (a head reaches its chin at about 1.5 S): "
        << "a head cut above the chin, or not a head";
    ambiguous(why.str());
  }
  const double offset = best.detail.norm() / best.cap_breadth;
  if (offset < params.min_detail_offset) {
    why << "no facial detail: the surface's detail sits " << offset << " S from its centre (at least "
        << params.min_detail_offset << " on a face)";
    ambiguous(why.str());
  }

  FrameEstimate out;
  out.head_from_file.row(1) = best.up.transpose();
  out.head_from_file.row(2) = best.front.transpose();
  out.head_from_file.row(0) = best.up.cross(best.front).transpose();
  out.symmetry_misfit = sym.best.misfit;
  out.symmetry_ratio = sym.ratio;
  out.detail_front = best.detail.dot(best.front) / best.cap_breadth;
  out.detail_up = best.detail.dot(best.up) / best.cap_breadth;
  out.detail_margin = std::min(1.0, margin);
  out.vault_change_deg = best.change_deg;
  out.confidence = std::clamp(std::min(1 - sym.ratio, out.detail_margin), 0.0, 1.0);
  out.method = "automatic: mirror-symmetry plane, skull-vault ellipsoid axis, facial detail in front and below";
  return out;
}

}  // namespace hairlod
