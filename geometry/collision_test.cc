// The batched kernels of collision-inl.h (inlined here, and through the
// dispatched entry points of collision.h) against the scalar reference of
// collision_scalar.h: the masks must be EXACTLY equal, on random lanes and
// on lanes built to lie within 1e-5 (relative) of touching. hwy_gtest runs
// every test once per compiled target this CPU supports.

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "geometry/collision_test.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "geometry/collision.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "geometry/collision-inl.h"
#include "geometry/collision_scalar.h"
#include "geometry/environment.h"
#include "gtest/gtest.h"
#include "hwy/highway.h"
#include "hwy/tests/hwy_gtest.h"
#include "simd/batch-inl.h"

#ifndef VAMRMP_GEOMETRY_COLLISION_TEST_SHARED_
#define VAMRMP_GEOMETRY_COLLISION_TEST_SHARED_
namespace vamrmp {
namespace collision_test {

constexpr std::size_t kW = kBatchWidth;
// 12,500 batches of 8: 100,000 random lanes per shape type.
constexpr int kRandomBatches = 12500;
constexpr int kNearBatches = 2500;

enum class Type { kSphere, kCapsule, kCylinder, kCuboid };
constexpr Type kTypes[] = {Type::kSphere, Type::kCapsule, Type::kCylinder, Type::kCuboid};

struct Lanes {
  float x[kW], y[kW], z[kW];
};

inline float Uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}
inline Vector3 RandomPoint(std::mt19937& rng, float extent) {
  return {Uniform(rng, -extent, extent), Uniform(rng, -extent, extent),
          Uniform(rng, -extent, extent)};
}
// Unit vector, in double for building near-touching points accurately.
struct V3d {
  double x, y, z;
};
inline V3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  const V3d v{n(rng), n(rng), n(rng)};
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / len, v.y / len, v.z / len};
}
inline V3d D(const Vector3& v) { return {v.x, v.y, v.z}; }
inline V3d Add(const V3d& a, const V3d& b, double s = 1) {
  return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z};
}
inline double Dot(const V3d& a, const V3d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3d Normalized(const V3d& v) {
  const double len = std::sqrt(Dot(v, v));
  return {v.x / len, v.y / len, v.z / len};
}
// A unit vector perpendicular to unit `u`.
inline V3d RandomPerpendicular(std::mt19937& rng, const V3d& u) {
  for (;;) {
    const V3d v = RandomUnit(rng);
    const V3d p = Add(v, u, -Dot(v, u));
    if (Dot(p, p) > 1e-6) return Normalized(p);
  }
}

// One random obstacle of `type` within [-1, 1]^3 (plus its radius), offset
// by `at`.
inline void AddRandomObstacle(std::mt19937& rng, Type type, const Vector3& at, Environment& env) {
  switch (type) {
    case Type::kSphere:
      ASSERT_TRUE(env.AddSphere({at + RandomPoint(rng, 1), Uniform(rng, 0, 0.5f)}).ok());
      break;
    case Type::kCapsule: {
      const Vector3 p0 = at + RandomPoint(rng, 1);
      // One in eight degenerate (a sphere).
      const Vector3 p1 = rng() % 8 == 0 ? p0 : at + RandomPoint(rng, 1);
      ASSERT_TRUE(env.AddCapsule({p0, p1, Uniform(rng, 0, 0.4f)}).ok());
      break;
    }
    case Type::kCylinder: {
      const Vector3 p0 = at + RandomPoint(rng, 1);
      Vector3 p1 = at + RandomPoint(rng, 1);
      // Axis-aligned cylinders, like the cage's, one in four.
      if (rng() % 4 == 0) p1 = {p0.x, p0.y, p1.z};
      if ((p1 - p0).Norm() < 1e-3f) p1.z += 0.5f;
      ASSERT_TRUE(env.AddCylinder({p0, p1, Uniform(rng, 0.005f, 0.4f)}).ok());
      break;
    }
    case Type::kCuboid: {
      const Pose X = rng() % 4 == 0
                         ? Pose::FromTranslation(at + RandomPoint(rng, 1))
                         : Pose::FromRpy(Uniform(rng, -kPi, kPi), Uniform(rng, -kPi, kPi),
                                         Uniform(rng, -kPi, kPi), at + RandomPoint(rng, 1));
      ASSERT_TRUE(
          env.AddCuboid({X, {Uniform(rng, 0, 0.5f), Uniform(rng, 0, 0.5f), Uniform(rng, 0, 0.5f)}})
              .ok());
      break;
    }
  }
}

// A point at distance `dist` from the surface of obstacle `i` of `type` in
// `env`, along an outward normal of a random feature (for the cylinder:
// side, cap or rim; for the cuboid: face, edge or corner).
inline V3d PointNearSurface(std::mt19937& rng, Type type, const Environment& env, std::size_t i,
                            double dist) {
  switch (type) {
    case Type::kSphere: {
      const Sphere& s = env.spheres()[i];
      return Add(D(s.center), RandomUnit(rng), s.radius + dist);
    }
    case Type::kCapsule: {
      const Capsule& c = env.capsules()[i];
      const V3d a = D(c.p0), d = Add(D(c.p1), a, -1);
      const double len = std::sqrt(Dot(d, d));
      if (len == 0) return Add(a, RandomUnit(rng), c.radius + dist);
      const V3d u{d.x / len, d.y / len, d.z / len};
      const double t = std::uniform_real_distribution<double>(-0.3, 1.3)(rng);
      if (t >= 0 && t <= 1) {
        return Add(Add(a, d, t), RandomPerpendicular(rng, u), c.radius + dist);
      }
      V3d n = RandomUnit(rng);
      const double along = Dot(n, u);
      if ((t < 0) == (along > 0)) n = Add(n, u, -2 * along);  // into the outer hemisphere
      return Add(t < 0 ? a : D(c.p1), n, c.radius + dist);
    }
    case Type::kCylinder: {
      const Cylinder& c = env.cylinders()[i];
      const V3d a = D(c.p0), d = Add(D(c.p1), a, -1);
      const V3d u = Normalized(d);
      const V3d radial = RandomPerpendicular(rng, u);
      const int feature = static_cast<int>(rng() % 3);
      const double f = std::uniform_real_distribution<double>(0, 1)(rng);
      const bool top = rng() % 2;
      const V3d cap = top ? D(c.p1) : a;
      const double out = top ? 1 : -1;  // outward along u at that cap
      if (feature == 0) {               // side
        return Add(Add(a, d, f), radial, c.radius + dist);
      }
      if (feature == 1) {  // cap
        return Add(Add(cap, radial, f * c.radius), u, out * dist);
      }
      const double angle = f * M_PI / 2;  // rim: normals between radial and axial
      const V3d n = Add(
          V3d{radial.x * std::cos(angle), radial.y * std::cos(angle), radial.z * std::cos(angle)},
          u, out * std::sin(angle));
      return Add(Add(cap, radial, c.radius), n, dist);
    }
    case Type::kCuboid: {
      const Cuboid& b = env.cuboids()[i];
      const double h[3] = {b.half_extents.x, b.half_extents.y, b.half_extents.z};
      double q[3], n[3];
      int on_boundary = 0;
      for (int k = 0; k < 3; ++k) {
        const bool boundary = rng() % 2;
        const double sign = rng() % 2 ? 1 : -1;
        q[k] = boundary ? sign * h[k] : std::uniform_real_distribution<double>(-h[k], h[k])(rng);
        n[k] = boundary ? sign * std::uniform_real_distribution<double>(0.1, 1)(rng) : 0;
        on_boundary += boundary;
      }
      if (on_boundary == 0) {  // a face point
        q[2] = h[2];
        n[2] = 1;
      }
      const V3d nn = Normalized({n[0], n[1], n[2]});
      const V3d local = Add({q[0], q[1], q[2]}, nn, dist);
      const Rotation3& R = b.X_WC.rotation();
      const Vector3& p = b.X_WC.translation();
      return {R.r[0][0] * local.x + R.r[0][1] * local.y + R.r[0][2] * local.z + p.x,
              R.r[1][0] * local.x + R.r[1][1] * local.y + R.r[1][2] * local.z + p.y,
              R.r[2][0] * local.x + R.r[2][1] * local.y + R.r[2][2] * local.z + p.z};
    }
  }
  return {0, 0, 0};
}

inline uint32_t ScalarBits(Type type, const Lanes& q, float r, const EnvironmentView& v) {
  switch (type) {
    case Type::kSphere:
      return SphereLanesVsSpheresBitsScalar(q.x, q.y, q.z, r, v);
    case Type::kCapsule:
      return SphereLanesVsCapsulesBitsScalar(q.x, q.y, q.z, r, v);
    case Type::kCylinder:
      return SphereLanesVsCylindersBitsScalar(q.x, q.y, q.z, r, v);
    case Type::kCuboid:
      return SphereLanesVsCuboidsBitsScalar(q.x, q.y, q.z, r, v);
  }
  return 0;
}

inline uint32_t DispatchedBits(Type type, const Lanes& q, float r, const EnvironmentView& v) {
  switch (type) {
    case Type::kSphere:
      return SphereLanesVsSpheresBits(q.x, q.y, q.z, r, v);
    case Type::kCapsule:
      return SphereLanesVsCapsulesBits(q.x, q.y, q.z, r, v);
    case Type::kCylinder:
      return SphereLanesVsCylindersBits(q.x, q.y, q.z, r, v);
    case Type::kCuboid:
      return SphereLanesVsCuboidsBits(q.x, q.y, q.z, r, v);
  }
  return 0;
}

inline int PopCount(uint32_t bits) { return __builtin_popcount(bits); }

// Random sphere sets: `count` spheres in kW configurations, within
// [-extent, extent]^3.
struct SphereSetData {
  std::vector<float> x, y, z, r;
  SphereSetLanes lanes() const { return {x.data(), y.data(), z.data(), r.data(), r.size()}; }
};
inline SphereSetData RandomSphereSet(std::mt19937& rng, std::size_t count, float extent,
                                     float max_radius) {
  SphereSetData s;
  for (auto* v : {&s.x, &s.y, &s.z}) v->reserve(count * kW);
  s.r.reserve(count);
  for (std::size_t i = 0; i < count * kW; ++i) {
    const Vector3 p = RandomPoint(rng, extent);
    s.x.push_back(p.x);
    s.y.push_back(p.y);
    s.z.push_back(p.z);
  }
  for (std::size_t i = 0; i < count; ++i) s.r.push_back(Uniform(rng, 0, max_radius));
  return s;
}

}  // namespace collision_test
}  // namespace vamrmp
#endif  // VAMRMP_GEOMETRY_COLLISION_TEST_SHARED_

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using namespace collision_test;  // NOLINT
using FB = FloatBatch<kW>;
using MB = MaskBatch<kW>;

MB InlineMask(Type type, const Lanes& q, float r, const EnvironmentView& v) {
  const FB x = FB::Load(q.x), y = FB::Load(q.y), z = FB::Load(q.z);
  switch (type) {
    case Type::kSphere:
      return SphereVsSpheres(x, y, z, r, v);
    case Type::kCapsule:
      return SphereVsCapsules(x, y, z, r, v);
    case Type::kCylinder:
      return SphereVsCylinders(x, y, z, r, v);
    case Type::kCuboid:
      return SphereVsCuboids(x, y, z, r, v);
  }
  return MB::None();
}

// Every way of computing the mask of one batch agrees with the scalar one.
// The per-type kernels always; with `all_paths`, also the combined and
// early-exit ones (the environment holds one type only), which keeps the
// test fast under the sanitizers.
void ExpectSameMasks(Type type, const Lanes& q, float r, const Environment& env, bool all_paths,
                     int* hits) {
  const EnvironmentView v = env.view();
  const uint32_t expected = ScalarBits(type, q, r, v);
  ASSERT_EQ(InlineMask(type, q, r, v).Bits(), expected)
      << "type " << static_cast<int>(type) << " r " << r;
  ASSERT_EQ(DispatchedBits(type, q, r, v), expected) << "type " << static_cast<int>(type);
  *hits += PopCount(expected);
  if (!all_paths) return;
  // An environment of one type only: the combined kernels must agree too.
  const FB x = FB::Load(q.x), y = FB::Load(q.y), z = FB::Load(q.z);
  ASSERT_EQ(SphereVsEnvironment(x, y, z, r, v).Bits(), expected);
  ASSERT_EQ(SphereLanesVsEnvironmentBits(q.x, q.y, q.z, r, v), expected);
  ASSERT_EQ(SphereLanesVsEnvironmentBitsScalar(q.x, q.y, q.z, r, v), expected);
  const uint32_t early = SphereVsEnvironmentEarlyExit(x, y, z, r, v).Bits();
  ASSERT_EQ(early == 0, expected == 0);
  ASSERT_EQ(early & ~expected, 0u);
}

void TestRandomLanesPerType() {
  for (const Type type : kTypes) {
    std::mt19937 rng(100 + static_cast<int>(type));
    int hits = 0;
    Environment env;
    for (int batch = 0; batch < kRandomBatches; ++batch) {
      // A fresh environment every 50 batches: many obstacle shapes.
      if (batch % 50 == 0) {
        env = Environment();
        for (int k = 0; k < 4; ++k) AddRandomObstacle(rng, type, {}, env);
      }
      Lanes q;
      for (std::size_t i = 0; i < kW; ++i) {
        const Vector3 p = RandomPoint(rng, 1.0f);
        q.x[i] = p.x;
        q.y[i] = p.y;
        q.z[i] = p.z;
      }
      ExpectSameMasks(type, q, Uniform(rng, 0, 0.3f), env, /*all_paths=*/batch % 8 == 0, &hits);
      if (::testing::Test::HasFatalFailure()) return;
    }
    const int lanes = kRandomBatches * static_cast<int>(kW);
    EXPECT_GT(hits, lanes / 20) << "type " << static_cast<int>(type);
    EXPECT_LT(hits, lanes * 19 / 20) << "type " << static_cast<int>(type);
  }
}

void TestNearTouchingLanes() {
  // Relative offsets of the distance from the surface, of the query radius.
  const double kOffsets[] = {-1e-5, -1e-6, 0.0, 1e-6, 1e-5};
  for (const Type type : kTypes) {
    std::mt19937 rng(200 + static_cast<int>(type));
    // Obstacles 4 apart, so a lane near one touches no other.
    Environment env;
    for (int k = 0; k < 4; ++k) AddRandomObstacle(rng, type, {4.0f * k, 0, 0}, env);
    int hits = 0;
    for (int batch = 0; batch < kNearBatches; ++batch) {
      const float r = Uniform(rng, 0.01f, 0.2f);
      Lanes q;
      for (std::size_t i = 0; i < kW; ++i) {
        const double offset = kOffsets[rng() % 5];
        const V3d p = PointNearSurface(rng, type, env, rng() % 4, r * (1 + offset));
        q.x[i] = static_cast<float>(p.x);
        q.y[i] = static_cast<float>(p.y);
        q.z[i] = static_cast<float>(p.z);
      }
      ExpectSameMasks(type, q, r, env, /*all_paths=*/true, &hits);
      if (::testing::Test::HasFatalFailure()) return;
    }
    // Both outcomes are common: the lanes really straddle the boundary.
    const int lanes = kNearBatches * static_cast<int>(kW);
    EXPECT_GT(hits, lanes / 5) << "type " << static_cast<int>(type);
    EXPECT_LT(hits, lanes * 4 / 5) << "type " << static_cast<int>(type);
  }
}

// Exactly representable touching cases: every lane collides, on every
// target, in the kernels as in the scalar tests.
void TestExactlyTouching() {
  Environment env;
  ASSERT_TRUE(env.AddSphere({{0, 0, 0}, 0.5f}).ok());
  ASSERT_TRUE(env.AddCapsule({{4, 0, -1}, {4, 0, 1}, 0.5f}).ok());
  ASSERT_TRUE(env.AddCylinder({{8, 0, -1}, {8, 0, 1}, 0.5f}).ok());
  ASSERT_TRUE(env.AddCuboid({Pose::FromTranslation({12, 0, 0}), {0.5f, 0.25f, 0.25f}}).ok());
  // Query radius 5/16; offsets from the surfaces are (3, 4)/16 or 5/16.
  const float r = 0.3125f;
  // sphere, capsule side, cylinder side, cylinder rim, cuboid face, cuboid
  // edge, capsule end, cuboid y face; repeated over wider batches.
  const float cx[8] = {0.8125f, 4.8125f, 8.0f, 8.6875f, 12.8125f, 12.6875f, 4.0f, 12.0f};
  const float cy[8] = {0, 0, 0.8125f, 0, 0, 0, 0, 0.5625f};
  const float cz[8] = {0, 0.5f, 0, 1.25f, 0, 0.5f, 1.8125f, 0};
  Lanes q;
  for (std::size_t i = 0; i < kW; ++i) {
    q.x[i] = cx[i % 8];
    q.y[i] = cy[i % 8];
    q.z[i] = cz[i % 8];
  }
  const uint32_t all = (1u << kW) - 1u;  // every lane
  const EnvironmentView v = env.view();
  EXPECT_EQ(SphereLanesVsEnvironmentBitsScalar(q.x, q.y, q.z, r, v), all);
  EXPECT_EQ(SphereLanesVsEnvironmentBits(q.x, q.y, q.z, r, v), all);
  EXPECT_EQ(SphereVsEnvironment(FB::Load(q.x), FB::Load(q.y), FB::Load(q.z), r, v).Bits(), all);
  // A hair smaller, nothing touches.
  const float r_less = r - 1e-6f;
  EXPECT_EQ(SphereLanesVsEnvironmentBitsScalar(q.x, q.y, q.z, r_less, v), 0u);
  EXPECT_EQ(SphereLanesVsEnvironmentBits(q.x, q.y, q.z, r_less, v), 0u);
}

void TestMixedEnvironmentAndEarlyExit() {
  std::mt19937 rng(300);
  int hits = 0;
  for (int e = 0; e < 200; ++e) {
    Environment env;
    for (const Type type : kTypes) {
      const int n = static_cast<int>(rng() % 3);
      for (int k = 0; k < n; ++k) AddRandomObstacle(rng, type, {}, env);
    }
    for (int batch = 0; batch < 50; ++batch) {
      Lanes q;
      for (std::size_t i = 0; i < kW; ++i) {
        const Vector3 p = RandomPoint(rng, 1.0f);
        q.x[i] = p.x;
        q.y[i] = p.y;
        q.z[i] = p.z;
      }
      const float r = Uniform(rng, 0, 0.3f);
      const EnvironmentView v = env.view();
      const uint32_t expected = SphereLanesVsEnvironmentBitsScalar(q.x, q.y, q.z, r, v);
      const FB x = FB::Load(q.x), y = FB::Load(q.y), z = FB::Load(q.z);
      ASSERT_EQ(SphereVsEnvironment(x, y, z, r, v).Bits(), expected);
      ASSERT_EQ(SphereVsEnvironment(x, y, z, r, v, /*early_exit=*/false).Bits(), expected);
      ASSERT_EQ(SphereLanesVsEnvironmentBits(q.x, q.y, q.z, r, v), expected);
      for (const uint32_t early : {SphereVsEnvironment(x, y, z, r, v, /*early_exit=*/true).Bits(),
                                   SphereLanesVsEnvironmentEarlyExitBits(q.x, q.y, q.z, r, v)}) {
        ASSERT_EQ(early == 0, expected == 0);
        ASSERT_EQ(early & ~expected, 0u);
      }
      hits += PopCount(expected);
    }
  }
  EXPECT_GT(hits, 200 * 50 * static_cast<int>(kW) / 20);
  // An empty environment collides with nothing.
  const Environment empty;
  const Lanes q{};
  EXPECT_EQ(SphereLanesVsEnvironmentBits(q.x, q.y, q.z, 1.0f, empty.view()), 0u);
}

void TestSphereSetsOverlap() {
  std::mt19937 rng(400);
  int hits = 0, early_subsets = 0;
  // 12,500 pairs of sets: 100,000 lanes.
  for (int c = 0; c < kRandomBatches; ++c) {
    const SphereSetData a = RandomSphereSet(rng, 1 + rng() % 6, 0.6f, 0.2f);
    const SphereSetData b = RandomSphereSet(rng, 1 + rng() % 6, 0.6f, 0.2f);
    const uint32_t expected = SphereSetsOverlapBitsScalar(a.lanes(), b.lanes());
    ASSERT_EQ(SphereSetsOverlap(a.lanes(), b.lanes(), /*early_exit=*/false).Bits(), expected);
    ASSERT_EQ(SphereSetsOverlapExact(a.lanes(), b.lanes()).Bits(), expected);
    ASSERT_EQ(SphereSetsOverlapBits(a.lanes(), b.lanes()), expected);
    // Symmetric (checked on a quarter of the cases, for the sanitizer builds' sake).
    if (c % 4 == 0) {
      ASSERT_EQ(SphereSetsOverlapBits(b.lanes(), a.lanes()), expected);
    }
    for (const uint32_t early :
         {SphereSetsOverlap(a.lanes(), b.lanes(), /*early_exit=*/true).Bits(),
          SphereSetsOverlapEarlyExitBits(a.lanes(), b.lanes())}) {
      ASSERT_EQ(early == 0, expected == 0);
      ASSERT_EQ(early & ~expected, 0u);
      early_subsets += early != expected;
    }
    hits += PopCount(expected);
  }
  const int lanes = kRandomBatches * static_cast<int>(kW);
  EXPECT_GT(hits, lanes / 10);
  EXPECT_LT(hits, lanes * 9 / 10);
  EXPECT_GT(early_subsets, 0);  // early exit really stops early sometimes

  // Near-touching pairs: sphere j of b at distance (ra + rb)(1 + offset)
  // from sphere j of a in every lane.
  const double kOffsets[] = {-1e-5, -1e-6, 0.0, 1e-6, 1e-5};
  int near_hits = 0;
  for (int c = 0; c < kNearBatches; ++c) {
    const std::size_t n = 1 + rng() % 4;
    SphereSetData a = RandomSphereSet(rng, n, 1.0f, 0.15f);
    SphereSetData b = a;
    for (std::size_t j = 0; j < n; ++j) b.r[j] = Uniform(rng, 0.01f, 0.15f);
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t lane = 0; lane < kW; ++lane) {
        const std::size_t k = j * kW + lane;
        // Far from every other sphere of a: along a random direction, then
        // shifted by 10 per sphere index so pairs (i != j) stay apart.
        a.x[k] += 10.0f * j;
        const V3d dir = RandomUnit(rng);
        const double dist = (double{a.r[j]} + b.r[j]) * (1 + kOffsets[rng() % 5]);
        b.x[k] = static_cast<float>(a.x[k] + dir.x * dist);
        b.y[k] = static_cast<float>(a.y[k] + dir.y * dist);
        b.z[k] = static_cast<float>(a.z[k] + dir.z * dist);
      }
    }
    const uint32_t expected = SphereSetsOverlapBitsScalar(a.lanes(), b.lanes());
    ASSERT_EQ(SphereSetsOverlapBits(a.lanes(), b.lanes()), expected);
    ASSERT_EQ(SphereSetsOverlapExact(a.lanes(), b.lanes()).Bits(), expected);
    near_hits += PopCount(expected);
  }
  EXPECT_GT(near_hits, kNearBatches * static_cast<int>(kW) / 5);
  EXPECT_LT(near_hits, kNearBatches * static_cast<int>(kW) * 19 / 20);
}

void TestSphereSetVsEnvironment() {
  std::mt19937 rng(500);
  for (int e = 0; e < 100; ++e) {
    Environment env;
    for (const Type type : kTypes) AddRandomObstacle(rng, type, {}, env);
    for (int c = 0; c < 20; ++c) {
      const SphereSetData s = RandomSphereSet(rng, 1 + rng() % 8, 2.0f, 0.05f);
      const uint32_t expected = SphereSetVsEnvironmentBitsScalar(s.lanes(), env.view());
      ASSERT_EQ(SphereSetVsEnvironment(s.lanes(), env.view(), false).Bits(), expected);
      ASSERT_EQ(SphereSetVsEnvironmentBits(s.lanes(), env.view(), false), expected);
      const uint32_t early = SphereSetVsEnvironmentBits(s.lanes(), env.view(), true);
      ASSERT_EQ(early == 0, expected == 0);
      ASSERT_EQ(early & ~expected, 0u);
    }
  }
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {
namespace {
HWY_BEFORE_TEST(CollisionTest);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestRandomLanesPerType);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestNearTouchingLanes);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestExactlyTouching);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestMixedEnvironmentAndEarlyExit);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestSphereSetsOverlap);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestSphereSetVsEnvironment);
}  // namespace
}  // namespace vamrmp
#endif
