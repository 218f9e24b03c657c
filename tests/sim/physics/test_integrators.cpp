// The integrators against what the issue asks of them: the paper's explicit
// integrator stable below dt = 2 sqrt(m/k) and not above it, rest length
// held by the position-based ones, roots pinned exactly to a moving head,
// bit-identical reruns.
#include "sim/physics/integrators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "core/error.h"
#include "sim/physics/forces.h"
#include "strands.h"

using namespace hairlod;

namespace {

// One free mass on a spring to a pinned root: the oscillator whose explicit
// stability limit is dt = 2 / omega = 2 sqrt(m / k).
HairState oscillator(double mass, double stretch) {
  return test::one_strand({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, -(0.01 + stretch), 0)}, 0.01, mass);
}

// Largest energy over `steps` steps of the paper's integrator, relative to the start.
double energy_growth(double dt, double mass, double k, int steps) {
  HairState s = oscillator(mass, 0.001);
  HairPhysics p;
  p.gravity_mps2 = 0, p.air_friction_n_s_per_m = 0, p.stiffness_n_per_m = k;
  StepInputs in;
  in.physics = &p, in.dt = dt;
  StepScratch w;
  const double e0 = total_energy(s, p);
  double worst = 1;
  for (int i = 0; i < steps; ++i) {
    step(Integrator::paper, s, in, w);
    const double e = total_energy(s, p) / e0;
    if (!std::isfinite(e)) return INFINITY;
    worst = std::max(worst, e);
  }
  return worst;
}

}  // namespace

TEST(Integrators, PaperExplicitLimitIsTwoSqrtMOverK) {
  const double m = 1e-5, k = 500, limit = 2 * std::sqrt(m / k);
  // Bounded at small dt: semi-implicit Euler's energy error stays O(omega dt).
  EXPECT_LT(energy_growth(0.1 * limit, m, k, 20000), 1.2);
  EXPECT_LT(energy_growth(0.9 * limit, m, k, 20000), 20.0);
  EXPECT_GT(energy_growth(1.05 * limit, m, k, 2000), 1e6);
  // Bisection for the largest dt whose energy stays within 100x over 4000 steps.
  double lo = 0.5 * limit, hi = 1.5 * limit;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (energy_growth(mid, m, k, 4000) < 100 ? lo : hi) = mid;
  }
  std::printf("stability limit found %.6g s, 2 sqrt(m/k) = %.6g s (ratio %.4f)\n", lo, limit, lo / limit);
  EXPECT_NEAR(lo / limit, 1.0, 0.02);
}

// Stretch of 10 hanging strands after 2 s.
double hanging_stretch(Integrator method, double dt, int xpbd_iterations) {
  HairState s = test::hanging_strands(10);
  HairPhysics p;
  StepInputs in;
  in.physics = &p, in.dt = dt, in.xpbd_iterations = xpbd_iterations;
  StepScratch w;
  for (int i = 0; i < int(std::lround(2.0 / dt)); ++i) step(method, s, in, w);
  return max_stretch(s);
}

TEST(Integrators, PositionBasedOnesHoldRestLength) {
  // Follow-the-leader places every mass at rest length by construction.
  const double ftl = hanging_stretch(Integrator::ftl, 1.0 / 240, 0);
  // XPBD converges only with small steps: at 4 substeps of a 1/60 s frame
  // and 4 sweeps its 80-mass chains are far from converged (printed, the
  // stability study charts it); at 64 substeps and 20 sweeps it reaches the
  // springs' own compliance, weight / k = 0.6 % at the root.
  const double xpbd_coarse = hanging_stretch(Integrator::xpbd, 1.0 / 240, 4);
  const double xpbd = hanging_stretch(Integrator::xpbd, 1.0 / 3840, 20);
  std::printf("stretch after 2 s hanging: ftl %.4f %%, xpbd %.3f %% (dt 1/3840 s, 20 sweeps), "
              "xpbd %.1f %% (dt 1/240 s, 4 sweeps)\n", 100 * ftl, 100 * xpbd, 100 * xpbd_coarse);
  EXPECT_LT(ftl, 1e-9);
  EXPECT_LT(xpbd, 0.01);
}

TEST(Integrators, RootsFollowTheHeadExactly) {
  for (Integrator method : {Integrator::paper, Integrator::verlet, Integrator::implicit_euler, Integrator::xpbd,
                            Integrator::ftl}) {
    HairState s = test::hanging_strands(5, 20);
    HairPhysics p;
    StepInputs in;
    in.physics = &p, in.dt = 1e-4;
    StepScratch w;
    for (int i = 1; i <= 50; ++i) {
      in.pose0 = in.pose1;
      in.pose1 = Eigen::Translation3d(0.001 * i, 0, 0) * Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitY());
      step(method, s, in, w);
      for (int k = 0; k < s.strands(); ++k)
        ASSERT_EQ(s.x[size_t(k) * size_t(s.masses_per_strand)], in.pose1 * s.root_head[size_t(k)]) << integrator_name(method);
    }
  }
}

TEST(Integrators, SameInputsGiveBitIdenticalStates) {
  for (Integrator method : {Integrator::paper, Integrator::verlet, Integrator::implicit_euler, Integrator::xpbd,
                            Integrator::ftl}) {
    auto run = [&] {
      HairState s = test::hanging_strands(8);
      HairPhysics p;
      StepInputs in;
      in.physics = &p, in.dt = 1e-4;
      StepScratch w;
      for (int i = 0; i < 200; ++i) step(method, s, in, w);
      return s.x;
    };
    EXPECT_EQ(run(), run()) << integrator_name(method);
  }
}

TEST(Integrators, ImplicitEulerIsStableFarBeyondTheExplicitLimit) {
  HairState s = test::hanging_strands(4);
  HairPhysics p;
  StepInputs in;
  in.physics = &p, in.dt = 1.0 / 30;  // ~30x the explicit limit for these masses and springs
  StepScratch w;
  for (int i = 0; i < 90; ++i) step(Integrator::implicit_euler, s, in, w);
  for (const auto& x : s.x) ASSERT_TRUE(x.allFinite());
  std::printf("implicit Euler, dt = 1/30 s, 3 s hanging: stretch %.3f %%\n", 100 * max_stretch(s));
  EXPECT_LT(max_stretch(s), 0.1);
}

TEST(Integrators, RigidTranslationStaysRigid) {
  // Root and mass moving together at 1 m/s with no force: nothing may kick
  // the mass (implicit Euler once counted the root's motion twice: 1.91 m/s).
  for (Integrator method : {Integrator::paper, Integrator::verlet, Integrator::implicit_euler, Integrator::xpbd,
                            Integrator::ftl}) {
    HairState s = oscillator(1e-5, 0);
    s.v[1] = Eigen::Vector3d(1, 0, 0);
    HairPhysics p;
    p.gravity_mps2 = 0, p.air_friction_n_s_per_m = 0, p.stiffness_n_per_m = 100;
    StepInputs in;
    in.physics = &p, in.dt = 1e-3;
    StepScratch w;
    for (int i = 1; i <= 100; ++i) {
      in.pose0 = in.pose1;
      in.pose1 = Eigen::Isometry3d(Eigen::Translation3d(1e-3 * i, 0, 0));
      step(method, s, in, w);
    }
    EXPECT_NEAR(s.v[1].x(), 1.0, 1e-6) << integrator_name(method);
    EXPECT_LT(max_stretch(s), 1e-6) << integrator_name(method);
  }
}

TEST(Integrators, ImplicitEulerStepsStiffBendingThatAnExplicitStepCannot) {
  // A strand held out horizontally, bending springs as stiff as its
  // segments: their explicit limit 2 sqrt(m / k_b) is 0.3 ms; implicit Euler
  // steps them at 1/30 s only with bending in its matrix (left out, as it
  // was, the strand blew up).
  std::vector<Eigen::Vector3d> x;
  for (int k = 0; k < 20; ++k) x.push_back(Eigen::Vector3d(0.005 * k, 0, 0));
  HairState s = test::one_strand(x, 0.005, 1e-5);
  HairPhysics p;
  p.bending_n_per_m = 500;
  StepInputs in;
  in.physics = &p, in.dt = 1.0 / 30;
  StepScratch w;
  for (int i = 0; i < 90; ++i) step(Integrator::implicit_euler, s, in, w);
  for (const auto& v : s.x) ASSERT_TRUE(v.allFinite());
  double worst = 0;  // the bending springs' own stretch
  for (size_t i = 0; i + 2 < s.x.size(); ++i)
    worst = std::max(worst, std::abs((s.x[i + 2] - s.x[i]).norm() / (2 * s.rest_length_m) - 1));
  std::printf("implicit Euler, bending 500 N/m, dt = 1/30 s, 3 s: stretch %.3f %%, bending springs within %.3f %%\n",
              100 * max_stretch(s), 100 * worst);
  EXPECT_LT(max_stretch(s), 0.1);
  EXPECT_LT(worst, 0.1);
}

TEST(Integrators, ImplicitEulerSolvesEachStrandOnItsOwnWhateverTheOthersLookLike) {
  // Strand 0 has a zero-length segment (its spring drops out of the matrix);
  // strand 1 must step as it does alone.
  HairState both = test::hanging_strands(2, 10);
  both.x[3] = both.x[2];
  HairState alone = test::hanging_strands(2, 10);
  alone.masses_per_strand = 10;
  alone.x.erase(alone.x.begin(), alone.x.begin() + 10), alone.v.erase(alone.v.begin(), alone.v.begin() + 10);
  alone.root_head.erase(alone.root_head.begin()), alone.normal_head.erase(alone.normal_head.begin());
  HairPhysics p;
  StepInputs in;
  in.physics = &p, in.dt = 1.0 / 60;
  StepScratch w1, w2;
  for (int i = 0; i < 30; ++i) step(Integrator::implicit_euler, both, in, w1), step(Integrator::implicit_euler, alone, in, w2);
  for (size_t k = 0; k < 10; ++k) EXPECT_EQ(both.x[10 + k], alone.x[k]) << k;
}

// Follow-the-leader with the projection response: a mass thrown at a flat
// scalp (y = 0) from beside its parent meets it closer to the parent than
// the rest length, so restoring the length swings it through the surface.
// Kept at length, the segment ends at its rest length and above the scalp;
// pushed out along the normal (the response before, keep_lengths = false),
// it ends 9 % short.
TEST(Integrators, FollowTheLeaderKeepsRestLengthAgainstTheScalp) {
  TriMesh flat;
  flat.vertices = {{-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}};
  flat.faces = {{0, 1, 2}, {0, 2, 3}};
  const ScalpContact scalp(flat, ScalpMethod::swept);
  const auto run = [&](bool keep_lengths) {
    HairState s = test::one_strand({{0, 0.006, 0}, {0.0095, 0.003, 0}, {0.0195, 0.003, 0}}, 0.01, 1e-5);
    s.v[1] = s.v[2] = Eigen::Vector3d(-0.5, -0.5, 0);
    HairPhysics physics;
    physics.gravity_mps2 = 0;
    StepInputs in;
    in.physics = &physics, in.scalp = &scalp, in.dt = 1.0 / 60, in.keep_lengths = keep_lengths;
    StepScratch w;
    step(Integrator::ftl, s, in, w);
    return std::pair(max_stretch(s), std::min(s.x[1].y(), s.x[2].y()));
  };
  const auto [kept, kept_lowest] = run(true);
  const auto [pushed, pushed_lowest] = run(false);
  std::printf("|stretch| kept at length %.2e, pushed out %.3f; lowest mass %.2e / %.2e m\n", kept, pushed, kept_lowest,
              pushed_lowest);
  EXPECT_LT(kept, 1e-12);
  EXPECT_GE(kept_lowest, 0.0);
  EXPECT_GT(pushed, 0.05) << "the old response shortened this segment: without it the test shows nothing";
  EXPECT_GE(pushed_lowest, 0.0);
}

// Follow-the-leader steps its strands in the order of strands_by_root (a
// permutation, neighbours on the head next to each other); the strands are
// independent within the step, so any order gives the same bits.
TEST(Integrators, FtlStrandOrderIsByRootAndChangesNothing) {
  HairState s = test::hanging_strands(400, 20);
  std::mt19937 rng(3);  // roots moved to random places on a 20 cm square: stored in no order
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const size_t n = size_t(s.masses_per_strand);
  for (size_t k = 0; k < s.root_head.size(); ++k) {
    const Eigen::Vector3d shift = Eigen::Vector3d(u(rng), 0.1, u(rng)) - s.root_head[k];
    s.root_head[k] += shift;
    for (size_t i = 0; i < n; ++i) s.x[k * n + i] += shift;
  }
  const std::vector<int> order = strands_by_root(s);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < int(sorted.size()); ++k) ASSERT_EQ(sorted[size_t(k)], k);
  const auto mean_step = [&](const std::vector<int>& o) {
    double sum = 0;
    for (size_t k = 1; k < o.size(); ++k) sum += (s.root_head[size_t(o[k])] - s.root_head[size_t(o[k - 1])]).norm();
    return sum / double(o.size() - 1);
  };
  std::vector<int> stored(order.size());
  std::iota(stored.begin(), stored.end(), 0);
  EXPECT_LT(mean_step(order), 0.5 * mean_step(stored)) << "neighbours next to each other";

  HairPhysics p;
  StepInputs in;
  in.physics = &p, in.dt = 1.0 / 60;
  in.pose1.rotate(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  HairState a = s, b = s;
  StepScratch by_root, as_stored;
  as_stored.strand_order = stored;  // the right size: kept
  for (int i = 0; i < 20; ++i) step(Integrator::ftl, a, in, by_root), step(Integrator::ftl, b, in, as_stored);
  EXPECT_EQ(by_root.strand_order, order);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.v, b.v);
}

// ftl's bending is explicit (integrators.h, kFtlBendingLimit): 20 strands hanging from a 10 cm
// sphere shaken 40 deg at 1.5 Hz for 2 s (the demo's shake), at 1/120 s: with bending springs at
// 0.9x the limit the mean turn between segments stays within 1.5x the unbent chains'; at 1.1x
// step() refuses, naming the step and the bending that would do. (With the refusal
// lifted, when the limit was set: 1.03 deg unbent, 1.03 at 0.9x, 2x and 3x, 18.8 at 6x. Free
// strands kink later than hair on a head, whose contacts start the kinks: README.)
TEST(Integrators, FtlStepsBendingUpToItsExplicitLimitAndRefusesPastIt) {
  const auto mean_turn_deg = [](double bending_ratio) {
    HairState s = test::hanging_strands(20);
    HairPhysics p;
    StepInputs in;
    in.physics = &p, in.dt = 1.0 / 120;
    p.bending_n_per_m = bending_ratio * ftl_bending_limit_n_per_m(s.mass_kg, in.dt);
    const auto pose = [](double t) {
      return Eigen::Isometry3d(Eigen::AngleAxisd(40 * M_PI / 180 * std::sin(2 * M_PI * 1.5 * t), Eigen::Vector3d::UnitX()));
    };
    StepScratch w;
    for (int i = 0; i < 240; ++i) {
      in.pose0 = pose(i * in.dt), in.pose1 = pose((i + 1) * in.dt);
      step(Integrator::ftl, s, in, w);
    }
    double sum = 0;
    int count = 0;
    for (size_t i = 1; i + 1 < s.x.size(); ++i)
      if (!s.is_root(i) && !s.is_root(i + 1)) {
        const double c = (s.x[i] - s.x[i - 1]).normalized().dot((s.x[i + 1] - s.x[i]).normalized());
        sum += std::acos(std::clamp(c, -1.0, 1.0)), ++count;
      }
    return sum / count * 180 / M_PI;
  };
  const double unbent = mean_turn_deg(0), bent = mean_turn_deg(0.9);
  std::printf("ftl, 20 strands shaken 2 s at 1/120 s: mean turn %.2f deg unbent, %.2f deg at 0.9x the limit\n", unbent,
              bent);
  EXPECT_LT(bent, 1.5 * unbent);
  try {
    mean_turn_deg(1.1);
    FAIL() << "bending past ftl's explicit limit was stepped";
  } catch (const Error& e) {
    const std::string text = e.what();
    for (const char* word : {"hair.bending_n_per_m", "time.substeps", "kinks"})
      EXPECT_NE(text.find(word), std::string::npos) << word << " not in: " << text;
  }
}
