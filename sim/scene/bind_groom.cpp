#include "sim/scene/bind_groom.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.h"
#include "core/parallel_for.h"
#include "geometry/closest_on_triangle.h"
#include "geometry/head_frame.h"
#include "gl/package_format.h"
#include "gl/read_manifest.h"

namespace hairlod {
namespace {

struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  int face = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

Nearest nearest_on(const TriMesh& m, const Eigen::Vector3d& p) {
  Nearest best;
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    const Eigen::Vector3d q = closest_on_triangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]).point;
    const double d = (p - q).norm();
    if (d < best.distance) best = {d, int(f), q};
  }
  return best;
}

Eigen::Vector3d barycentric_of(const TriMesh& m, int face, const Eigen::Vector3d& p) {
  const auto& t = m.faces[size_t(face)];
  const Eigen::Vector3d a = m.vertices[t[0]], v0 = m.vertices[t[1]] - a, v1 = m.vertices[t[2]] - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::abs(den) > 0)) return {1, 0, 0};
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {1 - v - w, v, w};
}

Eigen::Vector3d face_normal(const TriMesh& m, int face) {
  const auto& t = m.faces[size_t(face)];
  const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
  return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitY();
}

// `count` points at equal arc length along the polyline, first and last kept.
std::vector<Eigen::Vector3d> resample(const std::vector<Eigen::Vector3d>& line, int count) {
  std::vector<double> at(line.size(), 0.0);
  for (size_t i = 1; i < line.size(); ++i) at[i] = at[i - 1] + (line[i] - line[i - 1]).norm();
  std::vector<Eigen::Vector3d> out;
  size_t seg = 1;
  for (int k = 0; k < count; ++k) {
    const double s = at.back() * k / (count - 1);
    while (seg + 1 < line.size() && at[seg] < s) ++seg;
    const double len = at[seg] - at[seg - 1];
    const double u = len > 0 ? std::clamp((s - at[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(line[seg - 1] + u * (line[seg] - line[seg - 1]));
  }
  return out;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

BoundGroom bind_groom(const HairStrands& g, const Package& package, const GroomBinding& p) {
  if (p.masses < 2) throw Error("groom: masses per strand must be 2 or more");
  const size_t strands = g.size();
  BoundGroom out;
  out.place.assign(strands, RootPlace::off);
  out.root_to_scalp_m.assign(strands, 0.0);
  out.root_to_head_m.assign(strands, 0.0);
  std::vector<Nearest> on_scalp(strands), on_head(strands);
  parallel_ranges(p.threads, int(strands), 8, [&](int first, int last) {
    for (int s = first; s < last; ++s) {
      const Eigen::Vector3d root = p.head_from_file * g.root(size_t(s));
      on_scalp[size_t(s)] = nearest_on(package.scalp, root);
      on_head[size_t(s)] = nearest_on(package.head, root);
    }
  });
  HairState& st = out.state;
  st.masses_per_strand = p.masses;
  st.mass_kg = p.strand_mass_kg / p.masses;
  double rest_sum = 0;
  for (size_t s = 0; s < strands; ++s) {
    out.root_to_scalp_m[s] = on_scalp[s].distance, out.root_to_head_m[s] = on_head[s].distance;
    std::vector<Eigen::Vector3d> line;
    for (int q = g.first_point[s]; q < g.first_point[s + 1]; ++q) line.push_back(p.head_from_file * g.points[size_t(q)]);
    double length = 0;
    for (size_t i = 1; i < line.size(); ++i) length += (line[i] - line[i - 1]).norm();
    RootPlace& place = out.place[s];
    if (line.size() < 2 || !(length > 1e-6)) place = RootPlace::too_short;
    else if (on_scalp[s].distance <= p.on_scalp_m) place = RootPlace::scalp;
    else if (on_head[s].distance <= p.on_head_m) place = RootPlace::head;
    else place = RootPlace::off;
    out.on_scalp += place == RootPlace::scalp, out.on_head += place == RootPlace::head;
    out.off += place == RootPlace::off, out.too_short += place == RootPlace::too_short;
    const bool keep = place == RootPlace::scalp || (place == RootPlace::head && !p.drop_off_scalp);
    if (!keep) {
      ++out.dropped;
      continue;
    }
    const bool scalp = place == RootPlace::scalp;
    const TriMesh& surface = scalp ? package.scalp : package.head;
    const Nearest& at = scalp ? on_scalp[s] : on_head[s];
    const Eigen::Vector3d shift = at.point - line.front();
    std::vector<Eigen::Vector3d> x = resample(line, p.masses);
    for (auto& q : x) q += shift;
    out.source.push_back(int(s));
    out.face.push_back(at.face);
    out.barycentric.push_back(barycentric_of(surface, at.face, at.point));
    st.root_head.push_back(x.front());
    st.normal_head.push_back(face_normal(surface, at.face));
    for (int m = 0; m < p.masses; ++m) {
      const double rest = m ? (x[size_t(m)] - x[size_t(m) - 1]).norm() : 0.0;
      st.x.push_back(x[size_t(m)]);
      st.v.push_back(Eigen::Vector3d::Zero());
      st.link_rest_m.push_back(rest);
      rest_sum += rest;
    }
  }
  const size_t kept = out.source.size();
  const double median_to_head = median_of(out.root_to_head_m);
  if (out.off * 2 > int(strands))
    throw Error("groom: " + std::to_string(out.off) + " of " + std::to_string(strands) +
                " roots are off the head (median " + std::to_string(median_to_head * 1e3) +
                " mm from it, " + std::to_string(p.on_head_m * 1e3) +
                " mm allowed): the groom is not in its head's frame or unit; set the groom's units "
                "(\"groom\": {\"units\": ...}) or preprocess its own head with the axes it was made in");
  if (kept == 0)
    throw Error("groom: no strand kept (" + std::to_string(out.on_scalp) + " on the scalp, " +
                std::to_string(out.on_head) + " on the head, " + std::to_string(out.off) + " off, " +
                std::to_string(out.too_short) + " too short)");
  st.rest_length_m = rest_sum / double(kept * size_t(p.masses - 1));
  return out;
}

Eigen::Matrix3d head_from_file_of_package(const std::filesystem::path& dir, const std::string& units) {
  std::optional<LengthUnit> unit;
  if (!units.empty() && !(unit = parse_unit(units)))
    throw Error("groom units '" + units + "': not a unit (m, cm, mm, in, ...)");
  const Eigen::Matrix3d r = read_manifest_frame(dir / package_format::kManifestFile).head_from_file;
  return unit ? Eigen::Matrix3d(metres_per_unit(*unit) / r.row(0).norm() * r) : r;
}

}  // namespace hairlod
