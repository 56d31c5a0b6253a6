#include "primitives/internal/mv_context.h"

#include <algorithm>

#include "simd/width.h"

namespace vamrmp {
namespace primitives_internal {

MvContext::MvContext(const Team& team) {
  const std::size_t n = team.size();
  std::size_t max_dof = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const RobotModel& m = team.model(i);
    storage.push_back(std::make_unique<SphereBatch>(m));
    storage.push_back(std::make_unique<SphereBatch>(m));
    robots.push_back({m.kind(), static_cast<int>(m.dof()), team.mount(i).X_WB(), &m.layout(),
                      team.environment_in_base(i).view(), storage[2 * i].get(),
                      storage[2 * i + 1].get()});
    max_dof = std::max(max_dof, m.dof());
    world_group_ready.emplace_back(m.num_groups(), 0);
  }
  q_soa.resize(max_dof * kBatchWidth);
  local_ready.resize(n);
  world_ready.resize(n);
  path.resize(n);
  t_offset.resize(n);
  motion_a.resize(n);
  motion_b.resize(n);
}

}  // namespace primitives_internal
}  // namespace vamrmp
