#include "sim/studies/bench_bullet.h"

#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/stopwatch.h"
#include "sim/physics/accuracy.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/scene/head_motion.h"
#include "sim/scene/scene_sim.h"
#include "sim/studies/bench_table1.h"
#include "sim/studies/frame_times.h"

namespace hairlod {
namespace {

using Clock = SteadyClock;
constexpr double kFrame_s = 1.0 / 30;  // Table 1's frame

Scene peer_scene(const std::string& dir, const BulletParams& p, int substeps) {
  Scene s;
  s.package = dir;
  s.hair.strands = p.strands, s.hair.masses = p.masses, s.hair.length_m = p.length_m;
  s.hair.strand_mass_kg = p.strand_mass_kg;
  s.physics.stiffness_n_per_m = p.stiffness_n_per_m, s.physics.coulomb_mu = p.coulomb_mu;
  s.motion = table1_motion();
  s.time.frame_s = kFrame_s, s.time.substeps = substeps, s.time.duration_s = p.frames * kFrame_s;
  s.integrator = Integrator::ftl;
  s.contact = ContactModel::projection;
  s.collision.scalp = ScalpCollision::swept, s.collision.surface = CollisionSurface::scalp;  // Table 1's
  s.threads = p.threads;
  return s;
}

// The referee of one run, frame after frame: the scalp, seen from its drape centre.
AccuracyTrack scalp_referee(const Package& package) {
  return AccuracyTrack(AccuracyProbe(package.scalp, drape_centre(package.scalp), 0.0));
}

// One frame's accuracy into the run; false when the run is no longer stable.
bool judge(PeerRun& r, const HairState& s, AccuracyTrack& referee, const Eigen::Isometry3d& pose,
           const HairPhysics& physics) {
  for (const auto& x : s.x)
    if (!x.allFinite() || (x - pose.translation()).norm() > 1.0) return r.stable = false;
  const FrameAccuracy a = referee.measure(s, pose, physics);
  r.most_beneath = std::max(r.most_beneath, a.beneath);
  r.frames_with_beneath += a.beneath > 0;
  r.entered_around += a.entered_around, r.entered_after_parent += a.entered_after_parent;
  r.entered_through += a.entered_through;
  r.max_stretch = std::max(r.max_stretch, a.max_stretch);
  if (a.max_stretch > 0.10) return r.stable = false;
  return true;
}

void finish_times(PeerRun& r, const std::vector<double>& ms) {
  const FrameTimes t = frame_times(ms);
  r.ms_per_frame = t.median_ms, r.max_frame_ms = t.max_ms;
}

// Ours at `substeps`; start (if given) receives the grown and settled hair
// before the first frame (the same at any substep count: the settle has its own step).
PeerRun run_ours(const Package& package, const std::string& dir, const BulletParams& p, int substeps,
                 HairState* start = nullptr) {
  AccuracyTrack referee = scalp_referee(package);
  const Scene scene = peer_scene(dir, p, substeps);
  const auto motion = [&](double t) { return world_from_head(scene.motion, t); };
  SceneSim sim(scene, package, motion);
  if (start) *start = sim.state();
  referee.measure(sim.state(), motion(sim.t_s()), scene.physics);  // the start, so frame 1's entries are told
  PeerRun r{"ours", substeps, 0, 0};
  r.stable = true;
  std::vector<double> ms;
  for (int f = 0; f < p.frames && r.stable; ++f) {
    const auto t0 = Clock::now();
    sim.advance();
    ms.push_back(ms_since(t0));
    ++r.frames;
    judge(r, sim.state(), referee, motion(sim.t_s()), scene.physics);
  }
  finish_times(r, ms);
  return r;
}

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

btTransform bt(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  return btTransform(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
                     bt(Eigen::Vector3d(pose.translation())));
}

// Bullet's world, the scalp and the ropes, as a user of Bullet would set them up for this scene.
class BulletScene {
 public:
  BulletScene(const TriMesh& surface, const HairState& start, const BulletParams& p, int iterations,
              const Eigen::Isometry3d& pose0)
      : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_), compound_(true, int(surface.faces.size())) {
    world_.setGravity(btVector3(0, btScalar(-9.81), 0));
    btSoftBodyWorldInfo& info = world_.getWorldInfo();
    info.m_gravity = btVector3(0, btScalar(-9.81), 0);
    info.air_density = 0;
    // A hash table for a head's thousands of shapes (the default 2 383 buckets chain long), and room for
    // their cells before the cache is dropped.
    info.m_sparsesdf.Initialize(1 << 20, 1 << 21);
    info.m_sparsesdf.setDefaultVoxelsz(btScalar(p.voxel_m));
    info.m_sparsesdf.Reset();
    // The collider: a convex prism per triangle, the triangle and its copy prism_depth_m inward.
    for (const auto& f : surface.faces) {
      const Eigen::Vector3d &a = surface.vertices[f[0]], &b = surface.vertices[f[1]], &c = surface.vertices[f[2]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      if (cross.norm() == 0) continue;
      const Eigen::Vector3d n = cross.normalized();
      auto prism = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3d* v : {&a, &b, &c}) {
        prism->addPoint(bt(*v), false);
        prism->addPoint(bt(Eigen::Vector3d(*v - p.prism_depth_m * n)), false);
      }
      prism->recalcLocalAabb();
      prism->setMargin(btScalar(p.margin_m));
      compound_.addChildShape(btTransform::getIdentity(), prism.get());
      prisms_.push_back(std::move(prism));
    }
    motion_ = std::make_unique<btDefaultMotionState>(bt(pose0));
    head_ = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(0, motion_.get(), &compound_));
    head_->setCollisionFlags(head_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    head_->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(head_.get());
    // The ropes: links at the rest length, nodes where ours settled, the root anchored to the head.
    const int n = start.masses_per_strand;
    for (int s = 0; s < start.strands(); ++s) {
      const size_t base = size_t(s) * size_t(n);
      const Eigen::Vector3d root = start.x[base];
      btSoftBody* rope = btSoftBodyHelpers::CreateRope(
          info, bt(root), bt(Eigen::Vector3d(root - (n - 1) * start.rest_length_m * Eigen::Vector3d::UnitY())), n - 2, 0);
      for (int i = 0; i < n; ++i) {
        rope->m_nodes[i].m_x = rope->m_nodes[i].m_q = bt(start.x[base + size_t(i)]);
        rope->m_nodes[i].m_v = btVector3(0, 0, 0);
      }
      rope->m_cfg.piterations = iterations;
      rope->m_cfg.kDF = btScalar(p.coulomb_mu);
      rope->m_cfg.kCHR = 1, rope->m_cfg.kAHR = 1, rope->m_cfg.kDP = 0;
      rope->m_materials[0]->m_kLST = 1;
      rope->getCollisionShape()->setMargin(btScalar(p.margin_m));
      rope->setTotalMass(btScalar(p.strand_mass_kg));
      rope->transform(btTransform::getIdentity());  // bounds and tree from the nodes just set
      rope->appendAnchor(0, head_.get(), false);  // true would keep the whole rope from colliding with the head
      world_.addSoftBody(rope);
      ropes_.push_back(rope);
    }
  }
  ~BulletScene() {
    for (btSoftBody* r : ropes_) world_.removeSoftBody(r), delete r;
    world_.removeRigidBody(head_.get());
  }
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  void step(const Eigen::Isometry3d& pose, double dt) {
    const btTransform t = bt(pose);
    head_->setWorldTransform(t);
    motion_->setWorldTransform(t);
    world_.stepSimulation(btScalar(dt), 0);
  }
  void positions(HairState& s) const {
    const int n = s.masses_per_strand;
    for (size_t r = 0; r < ropes_.size(); ++r)
      for (int i = 0; i < n; ++i) {
        const btVector3& x = ropes_[r]->m_nodes[i].m_x;
        s.x[r * size_t(n) + size_t(i)] = Eigen::Vector3d(x.x(), x.y(), x.z());
      }
  }

 private:
  btSoftBodyRigidBodyCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btSoftRigidDynamicsWorld world_;
  btCompoundShape compound_;
  std::vector<std::unique_ptr<btConvexHullShape>> prisms_;
  std::unique_ptr<btDefaultMotionState> motion_;
  std::unique_ptr<btRigidBody> head_;
  std::vector<btSoftBody*> ropes_;
};

PeerRun run_bullet(const Package& package, const HairState& start, const BulletParams& p, int substeps) {
  AccuracyTrack referee = scalp_referee(package);
  const MotionSpec motion = table1_motion();
  BulletScene scene(package.scalp, start, p, p.bullet_iterations, world_from_head(motion, 0));
  HairState mirror = start;
  HairPhysics physics;
  physics.stiffness_n_per_m = p.stiffness_n_per_m;
  referee.measure(mirror, world_from_head(motion, 0), physics);  // the start, so frame 1's entries are told
  PeerRun r{"bullet", substeps, p.bullet_iterations, 0};
  r.stable = true;
  const double dt = kFrame_s / substeps;
  std::vector<double> ms;
  for (int f = 0; f < p.frames && r.stable; ++f) {
    const auto t0 = Clock::now();
    for (int k = 0; k < substeps; ++k) scene.step(world_from_head(motion, f * kFrame_s + (k + 1) * dt), dt);
    ms.push_back(ms_since(t0));
    ++r.frames;
    scene.positions(mirror);
    judge(r, mirror, referee, world_from_head(motion, (f + 1) * kFrame_s), physics);
  }
  finish_times(r, ms);
  return r;
}

double largest_stable_dt(const std::vector<PeerRun>& ladder) {
  double best = 0;
  for (const auto& r : ladder)
    if (r.stable) best = std::max(best, kFrame_s / r.substeps);
  return best;
}

}  // namespace

BulletResult run_bullet_peer(const Package& package, const std::string& dir, const BulletParams& p,
                             const BulletProgress& progress) {
  BulletResult out;
  out.collider_triangles = int(package.scalp.faces.size());
  out.bullet_version = btGetVersion();
  HairState start;  // the start both get: ours grown and settled
  const auto say = [&](const PeerRun& r) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s, %d substeps%s: %.2f ms a frame (max %.2f) over %d frames, most beneath the scalp %d, stretch %.3g, %s",
                  r.method.c_str(), r.substeps, r.iterations ? (" x " + std::to_string(r.iterations) + " iterations").c_str() : "",
                  r.ms_per_frame, r.max_frame_ms, r.frames, r.most_beneath, r.max_stretch, r.stable ? "stable" : "unstable");
    progress(line);
  };
  out.ours = run_ours(package, dir, p, p.ours_substeps, &start);
  say(out.ours);
  out.bullet = run_bullet(package, start, p, p.bullet_substeps);
  say(out.bullet);
  for (const int s : p.substep_ladder) {
    out.ours_ladder.push_back(run_ours(package, dir, p, s));
    say(out.ours_ladder.back());
    out.bullet_ladder.push_back(run_bullet(package, start, p, s));
    say(out.bullet_ladder.back());
  }
  out.ours_largest_stable_dt_s = largest_stable_dt(out.ours_ladder);
  out.bullet_largest_stable_dt_s = largest_stable_dt(out.bullet_ladder);
  return out;
}

}  // namespace hairlod
