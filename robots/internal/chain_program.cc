#include "robots/internal/chain_program.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include "absl/strings/str_cat.h"
#include "robots/internal/generated_kernels.h"
#include "simd/width.h"

namespace vamrmp {
namespace robots_internal {
namespace {

using Vec = std::array<double, 3>;

// cos(pi/2) written as 1.57079632679 in a URDF is 5e-12, not 0: entries this
// close to 0 or +-1 are taken as exact, so such frames keep their zero
// terms. 1e-9 is below half an ulp of float at 0.1 m, so the float
// constants hardly ever change.
constexpr double kSnap = 1e-9;
double Snap(double v) {
  if (std::abs(v) < kSnap) return 0.0;
  if (std::abs(v - 1.0) < kSnap) return 1.0;
  if (std::abs(v + 1.0) < kSnap) return -1.0;
  return v;
}

// A rotation C with C e_z = axis: a signed permutation for the coordinate
// axes (so the step's A stays sparse), else the smallest rotation.
LinkPose AxisToZ(const Vec& a) {
  LinkPose C;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(a[k]) - 1.0) < kSnap) {
      const double s = a[k] > 0 ? 1.0 : -1.0;
      // Columns: (e_{k+1}, e_{k+2}, s e_k) keep det = +1 for s = 1; for s =
      // -1 flip the first column too.
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      for (int i = 0; i < 3; ++i) {
        C.R[i][0] = (i == k1 ? s : 0.0);
        C.R[i][1] = (i == k2 ? 1.0 : 0.0);
        C.R[i][2] = (i == k ? s : 0.0);
      }
      return C;
    }
  }
  // Rotation taking e_z to a about e_z x a (a is not +-e_z here).
  const double c = a[2];
  const Vec k{-a[1], a[0], 0.0};  // e_z x a, |k| = sin
  const double s = std::sqrt(k[0] * k[0] + k[1] * k[1]);
  const Vec u{k[0] / s, k[1] / s, 0.0};
  const double K[3][3] = {{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double kk = 0;
      for (int m = 0; m < 3; ++m) kk += K[i][m] * K[m][j];
      C.R[i][j] = (i == j ? 1.0 : 0.0) + s * K[i][j] + (1 - c) * kk;
    }
  }
  return C;
}

LinkPose Transpose(const LinkPose& X) {
  LinkPose T;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) T.R[i][j] = X.R[j][i];
  }
  return T;  // rotations only (p = 0)
}

int PointClass(const ChainPoint& p) {
  return (p.x != 0.0f ? 1 : 0) | (p.y != 0.0f ? 2 : 0) | (p.z != 0.0f ? 4 : 0);
}
int Nonzeros(const ChainPoint& p) { return __builtin_popcount(PointClass(p)); }

// SphereBatch's storage: per coordinate, the spheres' rows then the groups',
// so point dest's x is row dest.
ChainPoint MakePoint(const LinkPose& X_FL, const Vector3& p_L, uint32_t dest) {
  const Vec v = X_FL * Vec{p_L.x, p_L.y, p_L.z};
  return {static_cast<float>(Snap(v[0])), static_cast<float>(Snap(v[1])),
          static_cast<float>(Snap(v[2])), dest,
          dest * static_cast<uint32_t>(kBatchWidth)};
}

// Operations (multiplies and adds) of the kernel's ways to emit a point: on
// its own (3 multiplies and 3 adds per non-zero coordinate), or as the next
// of a row (3 adds) after the row's first; a row's base-frame step is 9
// multiplies and 6 adds unless it reuses the previous row's.
int PointCost(const ChainPoint& p) { return 6 * Nonzeros(p); }
constexpr int kRowPointCost = 3;
constexpr int kRowDeltaCost = 15;
int RowCost(const ChainPoint& first, std::size_t size, bool reuse_delta) {
  return PointCost(first) + (reuse_delta ? 0 : kRowDeltaCost) +
         kRowPointCost * static_cast<int>(size - 1);
}

// A step's points as the kernel emits them: single points, then rows.
struct PointPlan {
  std::vector<ChainPoint> singles;
  struct Row {
    Vec d;
    std::vector<ChainPoint> points;
  };
  std::vector<Row> rows;  // rows with the same d next to each other
  int cost = 0;
  // Whether row r adds the vector of row r - 1 (the kernel keeps one).
  bool ReusesDelta(std::size_t r) const { return r > 0 && rows[r - 1].d == rows[r].d; }
};

Vec Coords(const ChainPoint& p) { return {p.x, p.y, p.z}; }

// Whether q is within kRowTolerance of p + m d in every coordinate.
bool Fits(const Vec& p, const Vec& d, double m, const Vec& q) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(p[k] + m * d[k] - q[k]) > kRowTolerance) return false;
  }
  return true;
}

// Whether the points of `row` are its first plus multiples of d.
bool RowFits(const std::vector<ChainPoint>& row, const Vec& d) {
  for (std::size_t m = 1; m < row.size(); ++m) {
    if (!Fits(Coords(row[0]), d, static_cast<double>(m), Coords(row[m]))) return false;
  }
  return true;
}

// Rows chosen greedily, the one that saves most first, while one saves
// anything: for every ordered pair (i, j) of points not yet in a row,
// d = p_j - p_i, and the row holds p_i + m d for m = 0, 1, ... for as long
// as such points are left (p_i - d must not be one, or the row would start
// later than it could). A row reuses the d of an earlier one when its
// points fit that d too. A step has at most a few tens of points, so the
// search is cheap.
PointPlan PlanPoints(const std::vector<ChainPoint>& pts) {
  const std::size_t n = pts.size();
  std::vector<bool> used(n, false);
  // An unused point within kRowTolerance of p + m d, or -1.
  auto find = [&](const Vec& p, const Vec& d, double m) -> int {
    for (std::size_t k = 0; k < n; ++k) {
      if (!used[k] && Fits(p, d, m, Coords(pts[k]))) return static_cast<int>(k);
    }
    return -1;
  };
  PointPlan plan;
  // The earlier row whose d these points fit (its vector is then reused).
  auto reusable = [&](const std::vector<ChainPoint>& row) -> const PointPlan::Row* {
    for (const PointPlan::Row& r : plan.rows) {
      if (RowFits(row, r.d)) return &r;
    }
    return nullptr;
  };
  for (;;) {
    int best_saving = 0;
    std::vector<int> best;  // indices into pts
    std::vector<ChainPoint> best_row;
    Vec best_d{};
    for (std::size_t i = 0; i < n; ++i) {
      if (used[i]) continue;
      const Vec a = Coords(pts[i]);
      for (std::size_t j = 0; j < n; ++j) {
        if (used[j] || j == i) continue;
        const Vec b = Coords(pts[j]);
        const Vec d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        if (find(a, d, -1.0) >= 0) continue;
        std::vector<int> members{static_cast<int>(i)};
        used[i] = true;
        auto next = [&] { return find(a, d, static_cast<double>(members.size())); };
        for (int k = next(); k >= 0; k = next()) {
          members.push_back(k);
          used[k] = true;
        }
        std::vector<ChainPoint> row;
        for (int k : members) {
          used[k] = false;
          row.push_back(pts[k]);
        }
        // The first point costs the same either way.
        int saving = reusable(row) != nullptr ? 0 : -kRowDeltaCost;
        for (std::size_t k = 1; k < row.size(); ++k) saving += PointCost(row[k]) - kRowPointCost;
        if (saving > best_saving) {
          best_saving = saving, best = members, best_row = std::move(row), best_d = d;
        }
      }
    }
    if (best.empty()) break;
    for (int k : best) used[k] = true;
    // Right after the row whose d it reuses (the kernel keeps one vector).
    auto at = plan.rows.end();
    if (const PointPlan::Row* r = reusable(best_row); r != nullptr) {
      best_d = r->d;
      at = plan.rows.begin() + (r - plan.rows.data()) + 1;
    }
    plan.rows.insert(at, PointPlan::Row{best_d, std::move(best_row)});
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!used[k]) plan.singles.push_back(pts[k]);
  }
  for (const ChainPoint& p : plan.singles) plan.cost += PointCost(p);
  for (std::size_t r = 0; r < plan.rows.size(); ++r) {
    const PointPlan::Row& row = plan.rows[r];
    plan.cost += RowCost(row.points[0], row.points.size(), plan.ReusesDelta(r));
  }
  return plan;
}

int PointsCost(const std::vector<ChainPoint>& pts) { return PlanPoints(pts).cost; }

// Operations of a step's constant part, as the kernel does them: the axes
// sum_k A[k][j] P_k (9 multiplies by +-1 for a signed permutation, else 45
// operations) and the origin's offset (6 per non-zero t[k]).
int StepCost(const ChainStep& s) {
  int ops = s.permutation ? 9 : 45;
  for (int k = 0; k < 3; ++k) ops += s.t[k] != 0.0f ? 6 : 0;
  return ops;
}

void SetConstants(const LinkPose& X, ChainStep* s) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) s->A[i][j] = static_cast<float>(Snap(X.R[i][j]));
    s->t[i] = static_cast<float>(Snap(X.p[i]));
  }
  s->t_mask = 0;
  for (int k = 0; k < 3; ++k) s->t_mask |= s->t[k] != 0.0f ? (1u << k) : 0u;
  s->permutation = true;
  for (int j = 0; j < 3; ++j) {
    int nonzero = 0;
    for (int k = 0; k < 3; ++k) {
      const float a = s->A[k][j];
      if (a == 0.0f) continue;
      ++nonzero;
      s->perm[j] = static_cast<uint8_t>(k);
      s->sign[j] = a;
      if (a != 1.0f && a != -1.0f) s->permutation = false;
    }
    if (nonzero != 1) s->permutation = false;
  }
}

// The motion of a joint held at value v (for links that do not move).
LinkPose HeldMotion(const LinkInfo& l, double v) {
  LinkPose M;
  if (v == 0.0) return M;
  if (l.joint_type == JointType::kPrismatic) {
    for (int k = 0; k < 3; ++k) M.p[k] = v * l.axis[k];
    return M;
  }
  if (l.joint_type == JointType::kFixed) return M;
  const LinkPose C = AxisToZ(l.axis);
  LinkPose Rz;
  Rz.R[0][0] = std::cos(v);
  Rz.R[0][1] = -std::sin(v);
  Rz.R[1][0] = std::sin(v);
  Rz.R[1][1] = std::cos(v);
  return C * Rz * Transpose(C);
}

}  // namespace

absl::StatusOr<ChainProgram> CompileChain(const RobotDescription& d) {
  ChainProgram prog;
  prog.num_spheres = static_cast<uint32_t>(d.spheres.size());
  prog.num_groups = static_cast<uint32_t>(d.groups.size());
  const std::size_t n = d.links.size();
  if (n == 0) return absl::InvalidArgumentError(absl::StrCat(d.name, ": no links"));

  // Points per link: its spheres and its group centres.
  std::vector<std::vector<std::pair<Vector3, uint32_t>>> link_points(n);
  for (std::size_t i = 0; i < d.spheres.size(); ++i) {
    link_points[d.spheres[i].frame].push_back({d.spheres[i].p_F, static_cast<uint32_t>(i)});
  }
  for (std::size_t g = 0; g < d.groups.size(); ++g) {
    link_points[d.groups[g].frame].push_back(
        {d.groups[g].center_F, prog.num_spheres + static_cast<uint32_t>(g)});
  }
  auto points_in = [&](std::size_t link, const LinkPose& X_FL) {
    std::vector<ChainPoint> pts;
    for (const auto& [p, dest] : link_points[link]) {
      pts.push_back(MakePoint(X_FL, p, dest));
    }
    return pts;
  };

  // Each link lives in frame frame_of[i] (a step, or -1 = the base) at X_FL[i].
  std::vector<int> frame_of(n, -1);
  std::vector<LinkPose> X_FL(n);
  std::vector<std::vector<ChainPoint>> step_points;
  for (std::size_t i = 1; i < n; ++i) {
    const LinkInfo& l = d.links[i];
    if (l.parent < 0 || static_cast<std::size_t>(l.parent) >= i) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": link ", l.name, " has parent ", l.parent));
    }
    const int pf = frame_of[l.parent];
    const LinkPose X_FJ = X_FL[l.parent] * l.X_PJ;
    const bool moves = l.joint_type != JointType::kFixed && l.dof >= 0;
    if (!moves) {
      const LinkPose X = X_FJ * HeldMotion(l, l.fixed_value);
      frame_of[i] = pf;
      X_FL[i] = X;
      if (pf < 0 || link_points[i].empty()) continue;
      // Folded into the parent's frame, or a frame of its own?
      ChainStep own;
      own.kind = StepKind::kFixed;
      own.parent = pf;
      SetConstants(X, &own);
      const int fold = PointsCost(points_in(i, X));
      const int split = StepCost(own) + PointsCost(points_in(i, LinkPose()));
      if (split < fold) {
        frame_of[i] = static_cast<int>(prog.steps.size());
        X_FL[i] = LinkPose();
        prog.steps.push_back(own);
        step_points.emplace_back();
      }
      continue;
    }
    ChainValue v;
    v.dof = l.dof;
    v.multiplier = static_cast<float>(l.multiplier);
    v.offset = static_cast<float>(l.offset);
    v.identity = l.multiplier == 1.0 && l.offset == 0.0;
    ChainStep s;
    s.kind = l.joint_type == JointType::kPrismatic ? StepKind::kPrismatic : StepKind::kRevolute;
    s.parent = pf;
    s.value = static_cast<int>(prog.values.size());
    prog.values.push_back(v);
    const LinkPose C = AxisToZ(l.axis);
    SetConstants(X_FJ * C, &s);  // the axis turned onto z, the origin kept
    frame_of[i] = static_cast<int>(prog.steps.size());
    X_FL[i] = Transpose(C);
    prog.steps.push_back(s);
    step_points.emplace_back();
  }

  if (prog.steps.size() > kMaxChainSteps) {
    return absl::InvalidArgumentError(absl::StrCat(d.name, ": ", prog.steps.size(),
                                                   " moving frames; at most ", kMaxChainSteps));
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<ChainPoint> pts = points_in(i, X_FL[i]);
    if (frame_of[i] < 0) {
      prog.constant_points.insert(prog.constant_points.end(), pts.begin(), pts.end());
    } else {
      auto& dst = step_points[frame_of[i]];
      dst.insert(dst.end(), pts.begin(), pts.end());
    }
  }
  for (std::size_t s = 0; s < prog.steps.size(); ++s) {
    PointPlan plan = PlanPoints(step_points[s]);
    std::vector<ChainPoint>& pts = plan.singles;
    std::stable_sort(pts.begin(), pts.end(), [](const ChainPoint& a, const ChainPoint& b) {
      return PointClass(a) < PointClass(b);
    });
    ChainStep& st = prog.steps[s];
    uint32_t at = static_cast<uint32_t>(prog.points.size());
    std::size_t k = 0;
    for (int c = 0; c < kNumPointClasses; ++c) {
      st.point_begin[c] = at;
      while (k < pts.size() && PointClass(pts[k]) == c) {
        prog.points.push_back(pts[k++]);
        ++at;
      }
    }
    st.point_begin[kNumPointClasses] = at;
    st.row_begin = static_cast<uint32_t>(prog.rows.size());
    for (std::size_t r = 0; r < plan.rows.size(); ++r) {
      const PointPlan::Row& pr = plan.rows[r];
      ChainRow row;
      row.reuse_delta = plan.ReusesDelta(r);
      for (int c = 0; c < 3; ++c) row.d[c] = static_cast<float>(pr.d[c]);
      row.begin = static_cast<uint32_t>(prog.points.size());
      prog.points.insert(prog.points.end(), pr.points.begin(), pr.points.end());
      row.end = static_cast<uint32_t>(prog.points.size());
      prog.rows.push_back(row);
    }
    st.row_end = static_cast<uint32_t>(prog.rows.size());
  }
  prog.kernel = GeneratedKernelFor(prog);
  return prog;
}

namespace {

bool Same(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <std::size_t N>
bool Same(const float (&a)[N], const float (&b)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!Same(a[i], b[i])) return false;
  }
  return true;
}
bool Same(const ChainValue& a, const ChainValue& b) {
  return a.dof == b.dof && Same(a.multiplier, b.multiplier) && Same(a.offset, b.offset) &&
         a.identity == b.identity;
}
bool Same(const ChainStep& a, const ChainStep& b) {
  for (int i = 0; i < 3; ++i) {
    if (!Same(a.A[i], b.A[i]) || a.perm[i] != b.perm[i]) return false;
  }
  return a.kind == b.kind && a.parent == b.parent && a.value == b.value && Same(a.t, b.t) &&
         a.permutation == b.permutation && Same(a.sign, b.sign) && a.t_mask == b.t_mask &&
         std::equal(std::begin(a.point_begin), std::end(a.point_begin),
                    std::begin(b.point_begin)) &&
         a.row_begin == b.row_begin && a.row_end == b.row_end;
}
bool Same(const ChainPoint& a, const ChainPoint& b) {
  return Same(a.x, b.x) && Same(a.y, b.y) && Same(a.z, b.z) && a.dest == b.dest &&
         a.offset == b.offset;
}
bool Same(const ChainRow& a, const ChainRow& b) {
  return Same(a.d, b.d) && a.reuse_delta == b.reuse_delta && a.begin == b.begin &&
         a.end == b.end;
}
template <class T>
bool Same(const std::vector<T>& a, const std::vector<T>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const T& x, const T& y) { return Same(x, y); });
}

}  // namespace

bool SameProgram(const ChainProgram& a, const ChainProgram& b) {
  return a.num_spheres == b.num_spheres && a.num_groups == b.num_groups &&
         Same(a.values, b.values) && Same(a.steps, b.steps) && Same(a.points, b.points) &&
         Same(a.rows, b.rows) && Same(a.constant_points, b.constant_points);
}

ChainKernel GeneratedKernelFor(const ChainProgram& prog) {
  if (SameProgram(prog, generated_panda59::Program())) return ChainKernel::kPanda59;
  if (SameProgram(prog, generated_ur5::Program())) return ChainKernel::kUr5;
  if (SameProgram(prog, generated_panda50::Program())) return ChainKernel::kPanda50;
  if (SameProgram(prog, generated_panda_covering::Program())) return ChainKernel::kPandaCovering;
  return ChainKernel::kWalk;
}

int PointOperations(const ChainProgram& prog) {
  int ops = 0;
  for (const ChainStep& st : prog.steps) {
    for (uint32_t p = st.point_begin[0]; p < st.point_begin[kNumPointClasses]; ++p) {
      ops += PointCost(prog.points[p]);
    }
    for (uint32_t r = st.row_begin; r < st.row_end; ++r) {
      const ChainRow& row = prog.rows[r];
      ops += RowCost(prog.points[row.begin], row.end - row.begin, row.reuse_delta);
    }
  }
  return ops;
}

}  // namespace robots_internal
}  // namespace vamrmp
