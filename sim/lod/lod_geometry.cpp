#include "sim/lod/lod_geometry.h"

#include <cmath>

#include "sim/lod/hair_geometry.h"

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3f;

// Appends `part` to `all`, its triangles renumbered.
void append(HairSurface& all, const HairSurface& part) {
  const auto base = uint32_t(all.vertices());
  all.position.insert(all.position.end(), part.position.begin(), part.position.end());
  all.normal.insert(all.normal.end(), part.normal.begin(), part.normal.end());
  all.tangent.insert(all.tangent.end(), part.tangent.begin(), part.tangent.end());
  all.uv.insert(all.uv.end(), part.uv.begin(), part.uv.end());
  for (uint32_t t : part.triangles) all.triangles.push_back(base + t);
}

}  // namespace

LodStyle lod_style_for(double scalp_area_m2, int segments) {
  LodStyle s;
  const double spacing = std::sqrt(scalp_area_m2 / std::max(1, segments));
  s.cluster_radius_m = float(0.6 * spacing);
  s.strip_width_m = float(1.5 * spacing);
  return s;
}

void cluster_skeletons(const Vec3* x, int masses, const Vec3& centre, float radius, std::vector<Vec3>& a,
                       std::vector<Vec3>& b, std::vector<Vec3>& c) {
  a.resize(size_t(masses)), b.resize(size_t(masses)), c.resize(size_t(masses));
  for (int k = 0; k < masses; ++k) {
    const NodeFrame frame = node_frame(x, masses, k, centre);
    const Vec3 &o = frame.outward, &s = frame.across;
    const float r = radius * (1.f - 0.5f * float(k) / float(std::max(1, masses - 1)));
    a[size_t(k)] = x[k] + r * (-0.8660254f * s + 0.5f * o);  // left
    b[size_t(k)] = x[k] + r * (0.8660254f * s + 0.5f * o);   // right
    c[size_t(k)] = x[k] - r * o;                             // behind, towards the head
  }
}

LodGeometry::LodGeometry(int masses, int skeletons_per_segment, const LodStyle& style)
    : masses_(masses), per_segment_(skeletons_per_segment), style_(style),
      strip_(make_strip_subdivision(masses, style.strip_levels)) {}

std::vector<const GlPrimitive*> LodPrimitives::drawn() const {
  std::vector<const GlPrimitive*> out;
  for (const GlPrimitive* p : {&strands, &clusters, &strips})
    if (!p->vertices.empty()) out.push_back(p);
  return out;
}

void LodGeometry::build_into(const std::vector<Vec3>& x, const std::vector<HairLevel>& level, const Vec3& centre,
                             LodPrimitives& out, LodCounts* counts) const {
  const size_t n = size_t(masses_), seg = n * size_t(per_segment_);
  LodCounts k;
  Scratch& w = scratch_;
  w.strand_points.clear();
  for (HairSurface* s : {&w.clusters, &w.strips})
    s->position.clear(), s->normal.clear(), s->tangent.clear(), s->uv.clear(), s->triangles.clear();
  for (size_t s = 0; s < level.size() && (s + 1) * seg <= x.size(); ++s) {
    const Vec3* first = &x[s * seg];
    switch (level[s]) {
      case HairLevel::strands:
        w.strand_points.insert(w.strand_points.end(), first, first + n);
        ++k.strands;
        break;
      case HairLevel::clusters:
        if (per_segment_ == 3) {
          append(w.clusters, cluster_surface(first, first + n, first + 2 * n, masses_, style_.ring));
        } else {
          cluster_skeletons(first, masses_, centre, style_.cluster_radius_m, w.a, w.b, w.c);
          append(w.clusters, cluster_surface(w.a.data(), w.b.data(), w.c.data(), masses_, style_.ring));
        }
        ++k.clusters;
        break;
      case HairLevel::strips:
        append(w.strips, strip_surface(strip_, first, centre, style_.strip_width_m));
        ++k.strips;
        break;
    }
  }
  write_strand_lines(w.strand_points, masses_, out.strands);
  k.vertices += w.strand_points.size(), k.lines += out.strands.indices.size() / 2;
  write_surface(w.clusters, "clusters", out.clusters);
  write_surface(w.strips, "strips", out.strips);
  for (const HairSurface* s : {&w.clusters, &w.strips}) k.vertices += s->vertices(), k.triangles += s->triangles.size() / 3;
  if (counts) *counts = k;
}

std::vector<GlPrimitive> LodGeometry::build(const std::vector<Vec3>& x, const std::vector<HairLevel>& level,
                                            const Vec3& centre, LodCounts* counts) const {
  LodPrimitives prims;
  build_into(x, level, centre, prims, counts);
  std::vector<GlPrimitive> out;
  for (GlPrimitive* p : {&prims.strands, &prims.clusters, &prims.strips})
    if (!p->vertices.empty()) out.push_back(std::move(*p));
  return out;
}

}  // namespace hairlod
