#include "primitives/internal/mv_context.h"

#include <algorithm>

#include "robots/kinematics.h"
#include "simd/width.h"

namespace vamrmp {
namespace primitives_internal {

MvContext::MvContext(const Team& team) {
  const std::size_t n = team.size();
  std::size_t max_dof = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const RobotModel& m = team.model(i);
    for (int k = 0; k < 3; ++k) storage.push_back(std::make_unique<SphereBatch>(m));
    robots.push_back({m.kind(), static_cast<int>(m.dof()), team.mount(i).X_WB(), &m.layout(),
                      team.environment_in_base(i).view(), storage[3 * i].get(),
                      storage[3 * i + 1].get(), storage[3 * i + 2].get(),
                      ComputeSpheresPairPays(m.layout())});
    max_dof = std::max(max_dof, m.dof());
    for (WindowGrowth& g : growth) {
      g.grown.push_back(m.layout());
      g.sphere_radius.emplace_back(m.num_spheres());
      g.group_radius.emplace_back(m.num_groups());
      g.pair_pad.emplace_back(m.layout().num_self_pairs);
    }
    const RobotLayout& L = m.layout();
    const std::size_t items = L.num_groups + L.num_self_pairs;
    const std::size_t width = (items + kBatchWidth - 1) / kBatchWidth * kBatchWidth;
    std::vector<float> t(L.dof * width, 0.0f);
    for (std::size_t j = 0; j < L.dof; ++j) {
      for (std::size_t g = 0; g < L.num_groups; ++g) {
        t[j * width + g] = L.group_motion[g * L.dof + j];
      }
      for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
        t[j * width + L.num_groups + p] = L.pair_motion[p * L.dof + j];
      }
    }
    motion_t.push_back(std::move(t));
    item_growth.resize(std::max(item_growth.size(), width));
    window_reach.emplace_back(m.dof());
    world_group_ready.emplace_back(m.num_groups(), 0);
  }
  const bool one_pass_cpu = ComputeSpheresPairInOnePass();
  for (const RobotRuntime& r : robots) one_pass.push_back(r.pair_fk && one_pass_cpu);
  one_pass_batch.resize(n);
  checked_ahead.resize(n);
  q_soa.resize(max_dof * kBatchWidth);
  q_soa_next.resize(max_dof * kBatchWidth);
  local_ready.resize(n);
  next_call.resize(n);
  next_timesteps.resize(n);
  world_ready.resize(n);
  path.resize(n);
  t_offset.resize(n);
  motion_a.resize(n);
  motion_b.resize(n);
  for (WindowGrowth& g : growth) {
    for (std::size_t i = 0; i < n; ++i) {
      g.grown[i].sphere_radius = g.sphere_radius[i].data();
      g.grown[i].group_radius = g.group_radius[i].data();
    }
  }
  const std::size_t relations = n + n * (n - 1) / 2;
  window_relations.reserve(relations);
  window_open.reserve(relations);
  fine_open.reserve(relations);
  fine_lanes.reserve(relations);
  window_need.reserve(relations);
  window_robots.reserve(n * n);  // every robot of env and pairs, before duplicates go
}

BasicSphereBatch<2 * kBatchWidth>* MvContext::OnePassBatch(std::size_t i) {
  if (!one_pass[i]) return nullptr;
  if (one_pass_batch[i] == nullptr) {
    const RobotLayout& L = *robots[i].layout;
    one_pass_batch[i] =
        std::make_unique<BasicSphereBatch<2 * kBatchWidth>>(L.num_spheres, L.num_groups);
  }
  return one_pass_batch[i].get();
}

}  // namespace primitives_internal
}  // namespace vamrmp
