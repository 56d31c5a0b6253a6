#include "primitives/baselines/fcl_backend.h"

#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "geometry/fcl_geometry.h"
#include "primitives/baselines/fcl_robot.h"
#include "primitives/baselines/sequential_scan.h"

namespace vamrmp {
namespace {

class FclBackend final : public SequentialScanBackend {
 public:
  FclBackend(std::shared_ptr<const Team> team, std::vector<FclRobot> robots)
      : SequentialScanBackend(std::move(team)), robots_(std::move(robots)) {
    states_.resize(robots_.size());
  }

  std::string name() const override { return "fcl"; }

  FclObstacleSet& obstacles() { return obstacles_; }

 private:
  // Links are placed lazily, when a check first needs them.
  struct State {
    const float* q = nullptr;
    bool placed = false;
  };

  void SetState(std::size_t i, const float* q) override { states_[i] = {q, false}; }

  const FclRobot& Placed(std::size_t i) {
    State& s = states_[i];
    if (!s.placed) {
      robots_[i].Place({s.q, team().model(i).dof()});
      s.placed = true;
    }
    return robots_[i];
  }

  bool EnvironmentOrSelf(std::size_t i) override {
    const FclRobot& r = Placed(i);
    return r.SelfCollides() || r.Collides(obstacles_);
  }

  bool Pair(std::size_t i, std::size_t j) override { return Placed(i).Collides(Placed(j)); }

  FclObstacleSet obstacles_;
  std::vector<FclRobot> robots_;
  std::vector<State> states_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<ValidationBackend>> MakeFclBackend(std::shared_ptr<const Team> team) {
  if (team == nullptr) return absl::InvalidArgumentError("MakeFclBackend: no team given");
  std::vector<FclRobot> robots;
  for (std::size_t i = 0; i < team->size(); ++i) {
    absl::StatusOr<FclRobot> robot = FclRobot::Create(team->model(i), team->mount(i).X_WB());
    if (!robot.ok()) return robot.status();
    robots.push_back(*std::move(robot));
  }
  auto backend = std::make_unique<FclBackend>(team, std::move(robots));
  const Environment& world = team->world();
  absl::Status s;
  for (const Sphere& o : world.spheres()) s.Update(backend->obstacles().Add(o));
  for (const Capsule& o : world.capsules()) s.Update(backend->obstacles().Add(o));
  for (const Cylinder& o : world.cylinders()) s.Update(backend->obstacles().Add(o));
  for (const Cuboid& o : world.cuboids()) s.Update(backend->obstacles().Add(o));
  if (!s.ok()) return s;
  backend->obstacles().Finalize();
  return backend;
}

}  // namespace vamrmp
