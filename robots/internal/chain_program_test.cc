// The compiled FK program's structure: every sphere and group centre is
// emitted exactly once, every row (ChainRow) reproduces its points'
// coordinates, and the rows pay off where they should (the Panda's hand and
// forearm). That the numbers are right is fk_reference_test's job (Eigen).
#include "robots/internal/chain_program.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "gtest/gtest.h"
#include "robots/internal/test_models.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

using robots_internal::ChainPoint;
using robots_internal::ChainProgram;
using robots_internal::ChainRow;
using robots_internal::ChainStep;
using robots_internal::kNumPointClasses;
using robots_internal::kRowTolerance;

int Nonzeros(const ChainPoint& p) {
  return (p.x != 0.0f ? 1 : 0) + (p.y != 0.0f ? 1 : 0) + (p.z != 0.0f ? 1 : 0);
}

TEST(ChainProgramTest, EveryPointOnceAndRowsReproduceTheirPoints) {
  for (const RobotModel& m : test_models::Arms()) {
    SCOPED_TRACE(m.name());
    const ChainProgram& prog = *m.layout().chain;
    std::vector<int> seen(prog.num_spheres + prog.num_groups, 0);
    for (const ChainPoint& p : prog.constant_points) ++seen[p.dest];
    for (const ChainStep& st : prog.steps) {
      for (uint32_t k = st.point_begin[0]; k < st.point_begin[kNumPointClasses]; ++k) {
        ++seen[prog.points[k].dest];
      }
      for (uint32_t r = st.row_begin; r < st.row_end; ++r) {
        const ChainRow& row = prog.rows[r];
        ASSERT_GE(row.end - row.begin, 2u);
        if (row.reuse_delta) {
          ASSERT_GT(r, st.row_begin);
          for (int c = 0; c < 3; ++c) EXPECT_EQ(row.d[c], prog.rows[r - 1].d[c]);
        }
        const ChainPoint& p0 = prog.points[row.begin];
        for (uint32_t k = row.begin; k < row.end; ++k) {
          const ChainPoint& p = prog.points[k];
          ++seen[p.dest];
          const double m_k = k - row.begin;
          const double want[3] = {p.x, p.y, p.z};
          const double got[3] = {p0.x + m_k * row.d[0], p0.y + m_k * row.d[1],
                                 p0.z + m_k * row.d[2]};
          for (int c = 0; c < 3; ++c) {
            // (the float d rounds by ~1e-9 m, times m)
            EXPECT_NEAR(got[c], want[c], kRowTolerance + 1e-8 * m_k) << "point " << p.dest;
          }
        }
      }
    }
    for (std::size_t d = 0; d < seen.size(); ++d) EXPECT_EQ(seen[d], 1) << "point " << d;
  }
}

// Each point on its own costs 6 operations per non-zero coordinate; the
// rows must cost less than that in total, and for the Panda they must hold
// the hand's 18 spheres and the forearm's 8 small ones.
TEST(ChainProgramTest, RowsSaveOperationsOnThePanda) {
  const RobotModel m = PandaModel();
  const ChainProgram& prog = *m.layout().chain;
  int alone = 0;
  for (const ChainPoint& p : prog.points) alone += 6 * Nonzeros(p);
  const int with_rows = robots_internal::PointOperations(prog);
  std::size_t in_rows = 0;
  for (const ChainRow& row : prog.rows) in_rows += row.end - row.begin;
  std::printf("Panda: %zu of %zu moving points in %zu rows; %d operations, %d without rows\n",
              in_rows, prog.points.size(), prog.rows.size(), with_rows, alone);
  EXPECT_GE(in_rows, 26u);
  EXPECT_LT(with_rows, alone);
}

}  // namespace
}  // namespace vamrmp
