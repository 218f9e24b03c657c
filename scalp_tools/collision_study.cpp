#include "scalp_tools/collision_study.h"

#include <map>
#include <random>

#include "core/stopwatch.h"
#include "collision/hair_broad_phase.h"
#include "collision/rough_rectangles.h"
#include "collision/sdf_grid.h"
#include "collision/segment_segment.h"
#include "collision/swept_point_scalp.h"
#include "reference/ccd_referee.h"
#include "reference/exact_cgal.h"
#include "reference/fcl_referee.h"
#include "scalp_tools/collision_queries.h"

namespace hairlod {
namespace {

using Clock = SteadyClock;

// The tolerance band: an answer may differ from the exact one only where the
// exact answer itself flips when the query moves by eps along an axis,
// eps = kBand * max(1, |largest coordinate|), about 500 ulps: our methods
// normalise a normal or divide once per axis, so their rounding stays far
// inside it. Wider disagreements are counted as outside_band.
constexpr double kBand = 1e-10;
// disagreements.jsonl keeps every disagreement of an exact method and the
// first kListed of any other method on each query set (counts are in the rows).
constexpr int kListed = 50;
double eps_at(const Eigen::Vector3d& p) { return kBand * std::max(1.0, p.cwiseAbs().maxCoeff()); }

// Queries per second of `query(i)` over n queries, the loop repeated until
// min_s has passed. `sink` keeps the answers alive.
template <class F>
double time_queries(int n, double min_s, F&& query) {
  long long done = 0, sink = 0;
  const auto start = Clock::now();
  do {
    for (int i = 0; i < n; ++i) sink += query(i) ? 1 : 0;
    done += n;
  } while (seconds_since(start) < min_s);
  volatile long long keep = sink;
  (void)keep;
  return done / seconds_since(start);
}

void count(StudyRow& row, bool answer, bool truth) {
  if (answer && truth) ++row.tp;
  else if (answer) ++row.fp;
  else if (truth) ++row.fn;
  else ++row.tn;
}

// ---- point against scalp -------------------------------------------------

// The exact referee for "is p in the shell of any scalp face": CGAL's exact
// predicate (reference/exact_cgal.h) on every face whose shell prism's box,
// grown by a margin far above rounding, contains p.
class ExactScalp {
 public:
  ExactScalp(const TriMesh& m, const ShellParams& shell) : mesh_(m), shell_(shell) {
    for (const auto& f : m.faces) {
      const Eigen::Vector3d &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d* v : {&a, &b, &c}) box.extend(*v - shell.thickness_m * n).extend(*v + shell.tolerance_m * n);
      const double margin = 1e-9 * std::max(1.0, box.max().cwiseAbs().maxCoeff()) + 1e-9;
      box.min().array() -= margin, box.max().array() += margin;
      boxes_.push_back(box);
      normals_.push_back(n);
    }
  }
  // Hit, and the depth (-signed distance, doubles) of the nearest hit plane.
  std::pair<bool, double> query(const Eigen::Vector3d& p) const {
    bool hit = false;
    double depth = 0;
    for (int f = 0; f < int(boxes_.size()); ++f) {
      if (!boxes_[f].contains(p)) continue;
      const Eigen::Vector3i& t = mesh_.faces[f];
      if (!exact::point_in_triangle_shell(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]], shell_))
        continue;
      const double d = -normals_[f].dot(p - mesh_.vertices[t[0]]);
      if (!hit || std::abs(d) < std::abs(depth)) depth = d;
      hit = true;
    }
    return {hit, depth};
  }
  bool flips_nearby(const Eigen::Vector3d& p) const {
    const bool at = query(p).first;
    const double eps = eps_at(p);
    for (int k = 0; k < 3; ++k)
      for (double s : {-eps, eps}) {
        Eigen::Vector3d q = p;
        q[k] += s;
        if (query(q).first != at) return true;
      }
    return false;
  }

 private:
  const TriMesh& mesh_;
  ShellParams shell_;
  std::vector<Eigen::AlignedBox3d> boxes_;
  std::vector<Eigen::Vector3d> normals_;
};

struct PointMethod {
  std::string name;
  bool exact = false, paper = false, fcl = false;
  double build_s = 0;
  std::function<PointHit(const Eigen::Vector3d&)> query;
};

template <class Collider>
PointMethod point_method(std::string name, bool exact, bool paper, const std::function<Collider()>& make) {
  const auto start = Clock::now();
  auto collider = std::make_shared<Collider>(make());
  PointMethod m{std::move(name), exact, paper, false, seconds_since(start), {}};
  m.query = [collider](const Eigen::Vector3d& p) { return collider->query(p); };
  return m;
}

std::vector<PointMethod> point_methods(const TriMesh& scalp, const CollisionStudyParams& prm) {
  const ShellParams sh = prm.shell;
  std::vector<PointMethod> out;
  out.push_back(point_method<PointScalpCollider>("paper_exhaustive", true, true, [&] {
    return PointScalpCollider(scalp, sh, PointScalpMethod::exhaustive); }));
  out.push_back(point_method<PointScalpCollider>("paper_binary_search", false, true, [&] {
    return PointScalpCollider(scalp, sh, PointScalpMethod::binary_search); }));
  for (int faces : prm.rectangle_faces)
    out.push_back(point_method<RoughRectangleCollider>("paper_rough_rectangles_" + std::to_string(faces), false, true, [&] {
      return RoughRectangleCollider(scalp, sh, {faces}); }));
  out.push_back(point_method<PointScalpCollider>("bvh", true, false, [&] {
    return PointScalpCollider(scalp, sh, PointScalpMethod::bvh); }));
  for (double cell : prm.sdf_cells_m) {
    char name[64];
    std::snprintf(name, sizeof name, "sdf_grid_%gmm", cell * 1e3);
    out.push_back(point_method<SdfGridCollider>(name, false, false, [&] {
      SdfGridParams g;
      g.cell_m = cell;
      return SdfGridCollider(scalp, sh, g); }));
  }
  PointMethod fcl = point_method<fcl_ref::FclScalp>("fcl_bvh_distance", false, false, [&] {
    return fcl_ref::FclScalp(scalp, sh); });
  fcl.fcl = true;
  out.push_back(fcl);
  return out;
}

nlohmann::json vec(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

void study_points(const TriMesh& scalp, const std::vector<PointQuerySet>& sets, const CollisionStudyParams& prm,
                  CollisionStudy& out, const Progress& progress) {
  const ExactScalp referee(scalp, prm.shell);
  const std::vector<PointMethod> methods = point_methods(scalp, prm);
  for (const PointQuerySet& set : sets) {
    progress("point-scalp, " + set.name + ": exact referee on " + std::to_string(set.points.size()) + " points");
    const int n = int(set.points.size());
    std::vector<std::pair<bool, double>> truth(n);
    for (int i = 0; i < n; ++i) truth[i] = referee.query(set.points[i]);
    std::vector<std::vector<PointHit>> answers(methods.size(), std::vector<PointHit>(n));
    std::vector<StudyRow> rows;
    for (size_t m = 0; m < methods.size(); ++m) {
      const PointMethod& pm = methods[m];
      StudyRow row{"point_scalp", pm.name, set.name, pm.exact, pm.paper};
      row.build_s = pm.build_s;
      double error_sum = 0;
      for (int i = 0; i < n; ++i) {
        const PointHit h = answers[m][i] = pm.query(set.points[i]);
        count(row, h.hit, truth[i].first);
        if (h.hit && truth[i].first) {
          const double e = std::abs(h.depth - truth[i].second);
          row.max_error_m = std::max(row.max_error_m, e);
          error_sum += e;
        }
      }
      row.mean_error_m = row.tp ? error_sum / row.tp : 0;
      row.queries_per_s = time_queries(n, prm.min_timing_s, [&](int i) { return pm.query(set.points[i]).hit; });
      rows.push_back(row);
    }
    // Band check for every disagreement; records of every query an exact
    // method gets wrong and of the first kListed per other method and set.
    std::map<std::string, int> listed;
    for (int i = 0; i < n; ++i) {
      bool record = false;
      std::optional<bool> in_band;
      for (size_t m = 0; m < methods.size(); ++m) {
        if (answers[m][i].hit == truth[i].first) continue;
        if (!in_band) in_band = referee.flips_nearby(set.points[i]);
        if (!*in_band) ++rows[m].outside_band;
        if (methods[m].exact || listed[methods[m].name]++ < kListed) record = true;
      }
      if (!record) continue;
      nlohmann::json answers_json;
      for (size_t m = 0; m < methods.size(); ++m)
        answers_json[methods[m].name] = {{"hit", answers[m][i].hit}, {"face", answers[m][i].face},
                                         {"depth_m", answers[m][i].depth}};
      out.disagreements.push_back({{"family", "point_scalp"}, {"query_set", set.name}, {"index", i},
                                   {"point", vec(set.points[i])}, {"exact_cgal", truth[i].first},
                                   {"within_band", in_band.value_or(false)}, {"answers", answers_json}});
    }
    for (size_t m = 0; m < methods.size(); ++m) (methods[m].fcl ? out.fcl : out.methods).push_back(rows[m]);
  }
}

// ---- segment against box -------------------------------------------------

bool segment_box_flips_nearby(const SegmentBoxQuery& q) {
  const bool at = exact::segment_intersects_box(q.segment, q.box);
  const double eps = kBand * std::max({1.0, q.segment.a.cwiseAbs().maxCoeff(), q.segment.b.cwiseAbs().maxCoeff(),
                                       q.box.max.cwiseAbs().maxCoeff()});
  for (int k = 0; k < 3; ++k)
    for (double s : {-eps, eps}) {
      Segment3 t = q.segment;
      t.a[k] += s, t.b[k] += s;
      if (exact::segment_intersects_box(t, q.box) != at) return true;
    }
  return false;
}

void study_segment_boxes(const std::vector<SegmentBoxQuerySet>& sets, const CollisionStudyParams& prm,
                         CollisionStudy& out, const Progress& progress) {
  struct Method {
    std::string name;
    bool exact, paper, referee;
    std::function<bool(const Segment3&, const Box3&)> test;
  };
  const std::vector<Method> methods = {
      {"paper_strand_box_slab", true, true, false, [](const Segment3& s, const Box3& b) { return segment_intersects_box(s, b); }},
      {"fcl_capsule_box", false, false, true, [](const Segment3& s, const Box3& b) { return fcl_ref::segment_intersects_box(s, b); }},
      {"libccd_gjk", false, false, true, [](const Segment3& s, const Box3& b) { return ccd_ref::segment_intersects_box(s, b); }}};
  for (const SegmentBoxQuerySet& set : sets) {
    progress("segment-box, " + set.name);
    const int n = int(set.queries.size());
    std::vector<char> truth(n);
    for (int i = 0; i < n; ++i) truth[i] = exact::segment_intersects_box(set.queries[i].segment, set.queries[i].box);
    for (const Method& m : methods) {
      StudyRow row{"segment_box", m.name, set.name, m.exact, m.paper};
      int listed = 0;
      for (int i = 0; i < n; ++i) {
        const SegmentBoxQuery& q = set.queries[i];
        const bool a = m.test(q.segment, q.box);
        count(row, a, truth[i]);
        if (a == bool(truth[i])) continue;
        const bool band = segment_box_flips_nearby(q);
        if (!band) ++row.outside_band;
        if (!m.exact && listed++ >= kListed) continue;
        out.disagreements.push_back({{"family", "segment_box"}, {"query_set", set.name}, {"index", i},
                                     {"segment", {vec(q.segment.a), vec(q.segment.b)}},
                                     {"box", {vec(q.box.min), vec(q.box.max)}}, {"exact_cgal", bool(truth[i])},
                                     {"within_band", band}, {"method", m.name}, {"answer", a}});
      }
      row.queries_per_s = time_queries(n, prm.min_timing_s, [&](int i) { return m.test(set.queries[i].segment, set.queries[i].box); });
      (m.referee ? out.fcl : out.methods).push_back(row);
    }
  }
}

// ---- segment against segment ---------------------------------------------

void study_segment_segment(const CollisionStudyParams& prm, CollisionStudy& out, const Progress& progress) {
  std::mt19937 rng(prm.seed + 7);
  std::uniform_real_distribution<double> u(0, 0.05), len(0.001, 0.005), dir(-1, 1), angle(1e-6, 1e-3);
  auto random_dir = [&] { Eigen::Vector3d d; do d = {dir(rng), dir(rng), dir(rng)}; while (d.norm() < 0.1); return d.normalized(); };
  std::vector<std::pair<std::string, std::vector<std::pair<Segment3, Segment3>>>> sets(2);
  sets[0].first = "hair_segments", sets[1].first = "near_parallel";
  for (int i = 0; i < prm.segments_per_set; ++i) {
    // Hair-scale segments in a 5 mm box, so about half the pairs are in contact.
    auto seg = [&](const Eigen::Vector3d& d) {
      const Eigen::Vector3d a(u(rng) / 10, u(rng) / 10, u(rng) / 10);
      return Segment3{a, a + len(rng) * d};
    };
    sets[0].second.push_back({seg(random_dir()), seg(random_dir())});
    const Eigen::Vector3d d = random_dir();
    const Eigen::Vector3d d2 = Eigen::AngleAxisd(angle(rng), random_dir().cross(d).normalized()) * d;
    sets[1].second.push_back({seg(d), seg(d2)});
  }
  for (size_t k = 0; k < 2; ++k) {
    auto far = sets[k].second;
    const Eigen::Vector3d o = Eigen::Vector3d::Constant(prm.offset_m);
    for (auto& [a, b] : far) a.a += o, a.b += o, b.a += o, b.b += o;
    sets.push_back({sets[k].first + "_10km", far});
  }
  struct Method {
    std::string name;
    bool referee;
    std::function<double(const Segment3&, const Segment3&)> distance;
  };
  const std::vector<Method> methods = {
      {"ericson_closest_points", false, [](const Segment3& a, const Segment3& b) { return segment_distance(a, b).distance; }},
      {"fcl_capsule_capsule", true, [](const Segment3& a, const Segment3& b) { return fcl_ref::segment_distance(a, b).distance; }}};
  for (const auto& [name, pairs] : sets) {
    progress("segment-segment, " + name);
    const int n = int(pairs.size());
    std::vector<double> truth(n);
    for (int i = 0; i < n; ++i) truth[i] = std::sqrt(exact::segment_squared_distance(pairs[i].first, pairs[i].second));
    for (const Method& m : methods) {
      StudyRow row{"segment_segment", m.name, name, true, false};
      double error_sum = 0;
      for (int i = 0; i < n; ++i) {
        const double d = m.distance(pairs[i].first, pairs[i].second);
        const bool close = d <= prm.contact_m, truly = truth[i] <= prm.contact_m;
        count(row, close, truly);
        const double e = std::abs(d - truth[i]);
        row.max_error_m = std::max(row.max_error_m, e), error_sum += e;
        const double eps = std::max(eps_at(pairs[i].first.a), eps_at(pairs[i].second.a));
        if (close != truly && std::abs(truth[i] - prm.contact_m) > eps) ++row.outside_band;
      }
      row.mean_error_m = error_sum / n;
      row.queries_per_s = time_queries(n, prm.min_timing_s, [&](int i) {
        return m.distance(pairs[i].first, pairs[i].second) <= prm.contact_m; });
      (m.referee ? out.fcl : out.methods).push_back(row);
    }
  }
}

// ---- hair-hair broad phase -----------------------------------------------

// Strands hanging from random scalp points: out along the normal for the
// first centimetre, then bending down under gravity, masses 1.25 mm apart
// with a small random wiggle, so neighbouring strands touch.
StrandSet hanging_strands(const TriMesh& scalp, const CollisionStudyParams& prm) {
  std::mt19937 rng(prm.seed + 11);
  std::uniform_int_distribution<int> face(0, int(scalp.faces.size()) - 1);
  std::normal_distribution<double> wiggle(0, 0.0003);
  StrandSet s;
  s.masses_per_strand = prm.masses_per_strand;
  for (int k = 0; k < prm.strands; ++k) {
    const Eigen::Vector3i& t = scalp.faces[face(rng)];
    Eigen::Vector3d p = (scalp.vertices[t[0]] + scalp.vertices[t[1]] + scalp.vertices[t[2]]) / 3;
    const Eigen::Vector3d n = (scalp.vertices[t[1]] - scalp.vertices[t[0]]).cross(scalp.vertices[t[2]] - scalp.vertices[t[0]]).normalized();
    Eigen::Vector3d d = n;
    for (int m = 0; m < prm.masses_per_strand; ++m) {
      s.positions.push_back(p);
      d = (d + 0.08 * Eigen::Vector3d(0, -1, 0)).normalized();
      p += 0.00125 * d + Eigen::Vector3d(wiggle(rng), wiggle(rng), wiggle(rng));
    }
  }
  return s;
}

void study_broad_phase(const TriMesh& scalp, const CollisionStudyParams& prm, CollisionStudy& out,
                       const Progress& progress) {
  StrandSet origin = hanging_strands(scalp, prm), far = origin;
  for (auto& p : far.positions) p += Eigen::Vector3d::Constant(prm.offset_m);
  const std::string shape = std::to_string(prm.strands) + "x" + std::to_string(prm.masses_per_strand);
  for (const auto& [name, strands] : {std::pair{"strands_" + shape, &origin}, std::pair{"strands_" + shape + "_10km", &far}}) {
    progress("hair-hair broad phase, " + name);
    const double tol = prm.hair_tolerance_m;
    const std::vector<ClosePair> truth = close_pairs(*strands, tol, BroadPhase::exhaustive);
    const long long masses = (long long)strands->positions.size();
    const long long all_pairs = masses * (masses - prm.masses_per_strand) / 2;
    struct Method {
      std::string name;
      bool paper, referee;
      std::function<std::vector<ClosePair>()> run;
    };
    const std::vector<Method> methods = {
        {"paper_exhaustive", true, false, [&] { return close_pairs(*strands, tol, BroadPhase::exhaustive); }},
        {"paper_strand_boxes", true, false, [&] { return close_pairs(*strands, tol, BroadPhase::strand_boxes); }},
        {"uniform_grid", false, false, [&] { return close_pairs(*strands, tol, BroadPhase::uniform_grid); }},
        {"fcl_dynamic_aabb_tree", false, true, [&] { return fcl_ref::close_pairs(*strands, tol); }}};
    for (const Method& m : methods) {
      StudyRow row{"broad_phase", m.name, name, true, m.paper};
      const std::vector<ClosePair> got = m.run();
      std::vector<ClosePair> common;
      std::set_intersection(got.begin(), got.end(), truth.begin(), truth.end(), std::back_inserter(common));
      row.tp = (long long)common.size();
      row.fp = (long long)got.size() - row.tp;
      row.fn = (long long)truth.size() - row.tp;
      row.tn = all_pairs - row.tp - row.fp - row.fn;
      row.outside_band = row.fp + row.fn;  // the same doubles, the same comparison: no band
      // Queries are masses: one call tests every mass against the others.
      const auto start = Clock::now();
      int calls = 0;
      do m.run(), ++calls; while (seconds_since(start) < prm.min_timing_s);
      row.queries_per_s = calls * double(masses) / seconds_since(start);
      (m.referee ? out.fcl : out.methods).push_back(row);
    }
  }
}

// ---- tunnelling ----------------------------------------------------------

void study_tunnelling(const TriMesh& scalp, const CollisionStudyParams& prm, CollisionStudy& out,
                      const Progress& progress) {
  const PointScalpCollider discrete(scalp, prm.shell, PointScalpMethod::bvh);
  const SweptPointScalpCollider continuous(scalp, prm.shell);
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& f : scalp.faces) {
    Eigen::AlignedBox3d b;
    for (int k = 0; k < 3; ++k) b.extend(scalp.vertices[f[k]]);
    boxes.push_back(b);
  }
  auto crosses = [&](const FiredMass& m) {  // exact CGAL, every face whose box meets the path's box
    Eigen::AlignedBox3d path;
    path.extend(m.p0).extend(m.p1);
    for (int f = 0; f < int(boxes.size()); ++f) {
      if (!boxes[f].intersects(path)) continue;
      const Eigen::Vector3i& t = scalp.faces[f];
      if (exact::segment_intersects_triangle({m.p0, m.p1}, scalp.vertices[t[0]], scalp.vertices[t[1]], scalp.vertices[t[2]]))
        return true;
    }
    return false;
  };
  for (double speed : prm.speeds_mps) {
    char label[64];
    std::snprintf(label, sizeof label, "tunnelling at %g m/s", speed);
    progress(label);
    const std::vector<FiredMass> masses = fired_masses(scalp, prm.masses_per_speed, speed, prm.dt_s, prm.seed + 3);
    TunnelRow d{"discrete_paper_test_at_new_position", speed, int(masses.size())};
    TunnelRow c{"continuous_swept", speed, int(masses.size())};
    for (const FiredMass& m : masses) {
      if (!crosses(m)) continue;
      ++d.crossed, ++c.crossed;
      if (!discrete.query(m.p1).hit) ++d.tunnelled;
      if (!continuous.query(m.p0, m.p1).hit) ++c.tunnelled;
    }
    out.tunnelling.push_back(d);
    out.tunnelling.push_back(c);
  }
}

TriMesh offset_mesh(TriMesh m, double offset) {
  for (auto& v : m.vertices) v.array() += offset;
  return m;
}

}  // namespace

CollisionStudy run_collision_study(const TriMesh& scalp, const CollisionStudyParams& prm, const Progress& progress) {
  CollisionStudy out;
  out.scalp_faces = int(scalp.faces.size());
  out.band_relative = kBand;
  std::vector<PointQuerySet> sets = point_query_sets(scalp, prm.points_per_set, prm.seed);
  study_points(scalp, sets, prm, out, progress);
  // The far copy: scalp and near-surface points moved by the offset on every axis.
  const TriMesh far = offset_mesh(scalp, prm.offset_m);
  PointQuerySet near_far{"near_surface_10km", sets[1].points};
  for (auto& p : near_far.points) p.array() += prm.offset_m;
  study_points(far, {near_far}, prm, out, progress);
  study_segment_boxes(segment_box_query_sets(prm.segments_per_set, prm.seed + 1, prm.offset_m), prm, out, progress);
  study_segment_segment(prm, out, progress);
  study_broad_phase(scalp, prm, out, progress);
  study_tunnelling(scalp, prm, out, progress);
  return out;
}

}  // namespace hairlod
