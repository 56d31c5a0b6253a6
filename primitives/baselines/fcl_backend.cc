#include "primitives/baselines/fcl_backend.h"

#include <functional>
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
  absl::StatusOr<std::unique_ptr<ValidationBackend>> DoForTeam(
      std::shared_ptr<const Team> team) const override;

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

// The backend for `team` with each robot's FCL objects made by `robot`
// (loaded, or shared with another backend's) and the team's obstacles.
absl::StatusOr<std::unique_ptr<ValidationBackend>> MakeWithRobots(
    std::shared_ptr<const Team> team,
    const std::function<absl::StatusOr<FclRobot>(std::size_t)>& robot) {
  std::vector<FclRobot> robots;
  for (std::size_t i = 0; i < team->size(); ++i) {
    absl::StatusOr<FclRobot> r = robot(i);
    if (!r.ok()) return r.status();
    robots.push_back(*std::move(r));
  }
  auto backend = std::make_unique<FclBackend>(team, std::move(robots));
  const Environment& world = backend->team().world();
  absl::Status s;
  for (const Sphere& o : world.spheres()) s.Update(backend->obstacles().Add(o));
  for (const Capsule& o : world.capsules()) s.Update(backend->obstacles().Add(o));
  for (const Cylinder& o : world.cylinders()) s.Update(backend->obstacles().Add(o));
  for (const Cuboid& o : world.cuboids()) s.Update(backend->obstacles().Add(o));
  if (!s.ok()) return s;
  backend->obstacles().Finalize();
  return std::unique_ptr<ValidationBackend>(std::move(backend));
}

// Whether two models have the same FCL geometry: the same collision meshes
// (files and scales, per link) and the same spheres.
bool SameGeometry(const RobotModel& a, const RobotModel& b) {
  const RobotDescription& x = a.description();
  const RobotDescription& y = b.description();
  if (x.links.size() != y.links.size() || x.spheres.size() != y.spheres.size()) return false;
  for (std::size_t l = 0; l < x.links.size(); ++l) {
    const std::vector<CollisionMesh>& m = x.links[l].meshes;
    const std::vector<CollisionMesh>& n = y.links[l].meshes;
    if (m.size() != n.size()) return false;
    for (std::size_t k = 0; k < m.size(); ++k) {
      if (m[k].path != n[k].path || m[k].scale != n[k].scale) return false;
    }
  }
  for (std::size_t k = 0; k < x.spheres.size(); ++k) {
    const LinkSphere& s = x.spheres[k];
    const LinkSphere& t = y.spheres[k];
    if (s.frame != t.frame || s.radius != t.radius || s.p_F.x != t.p_F.x || s.p_F.y != t.p_F.y ||
        s.p_F.z != t.p_F.z) {
      return false;
    }
  }
  return true;
}

// Meshes are the expensive part of a backend (files, BVHs): a sub-team's
// backend shares the geometry of this one's robots of the same model and
// loads only models this team does not have.
absl::StatusOr<std::unique_ptr<ValidationBackend>> FclBackend::DoForTeam(
    std::shared_ptr<const Team> team) const {
  return MakeWithRobots(team, [&](std::size_t i) -> absl::StatusOr<FclRobot> {
    const RobotModel& m = team->model(i);
    for (const FclRobot& r : robots_) {
      if (SameGeometry(r.model(), m)) {
        return r.WithMount(team->mount(i).X_WB());
      }
    }
    return FclRobot::Create(m, team->mount(i).X_WB());
  });
}

}  // namespace

absl::StatusOr<std::unique_ptr<ValidationBackend>> MakeFclBackend(std::shared_ptr<const Team> team) {
  if (team == nullptr) return absl::InvalidArgumentError("MakeFclBackend: no team given");
  return MakeWithRobots(team, [&](std::size_t i) {
    return FclRobot::Create(team->model(i), team->mount(i).X_WB());
  });
}

}  // namespace vamrmp
