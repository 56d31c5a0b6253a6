// Forward kinematics against an independent reference: an Eigen
// implementation of the URDF chain, reading the URDF files with urdfdom
// directly (not through the loader), in double. Checks every link frame
// (RobotModel::LinkPoses) and every sphere centre (the float FK of the
// kernels, through its bit-identical scalar twin) on 100k random
// configurations per arm, and the known Panda flange positions.
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "robots/internal/test_models.h"
#include "robots/panda.h"
#include "robots/robot_data.h"
#include "robots/scalar_kinematics.h"
#include "urdf_model/model.h"
#include "urdf_parser/urdf_parser.h"

namespace vamrmp {
namespace {

#ifdef NDEBUG
constexpr int kConfigs = 100000;
#else  // sanitizer / debug builds are ~10x slower
constexpr int kConfigs = 10000;
#endif

urdf::ModelInterfaceSharedPtr Parse(const std::string& path) {
  urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(path);
  if (m == nullptr) ADD_FAILURE() << "cannot parse " << path;
  return m;
}

Eigen::Isometry3d FromUrdf(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  X.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
  return X;
}

// X_BL of every link below `base`, from the URDF alone: planning joints take
// q (by name), mimic joints follow their master, other joints sit at 0.
std::map<std::string, Eigen::Isometry3d> EigenChain(const urdf::ModelInterface& urdf,
                                                    const std::string& base,
                                                    const std::vector<std::string>& joints,
                                                    const std::vector<float>& q) {
  std::map<std::string, double> value;
  for (std::size_t j = 0; j < joints.size(); ++j) value[joints[j]] = q[j];
  std::map<std::string, Eigen::Isometry3d> X;
  std::vector<urdf::LinkConstSharedPtr> todo = {urdf.getLink(base)};
  X[base] = Eigen::Isometry3d::Identity();
  while (!todo.empty()) {
    const urdf::LinkConstSharedPtr parent = todo.back();
    todo.pop_back();
    for (const urdf::JointSharedPtr& j : parent->child_joints) {
      double v = value.count(j->name) ? value[j->name] : 0.0;
      if (j->mimic != nullptr) {
        v = j->mimic->multiplier * (value.count(j->mimic->joint_name) ? value[j->mimic->joint_name]
                                                                      : 0.0) +
            j->mimic->offset;
      }
      const Eigen::Vector3d axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
        motion.rotate(Eigen::AngleAxisd(v, axis));
      } else if (j->type == urdf::Joint::PRISMATIC) {
        motion.translate(v * axis);
      }
      X[j->child_link_name] =
          X[parent->name] * FromUrdf(j->parent_to_joint_origin_transform) * motion;
      todo.push_back(urdf.getLink(j->child_link_name));
    }
  }
  return X;
}

struct Case {
  RobotModel model;
  std::string urdf, spheres;
};

std::vector<Case> Cases() {
  auto data = [](const char* f) { return *RobotDataPath(f); };
  return {{PandaModel(), data("panda/panda.urdf"), data("panda/panda_spherized.urdf")},
          {test_models::OrDie(LoadPanda(PandaSpheres::kOwn50)), data("panda/panda.urdf"),
           data("panda/panda_50.urdf")},
          {Ur5Model(), data("ur5/ur5.urdf"), data("ur5/ur5_spherized.urdf")},
          {test_models::TestArm(), "robots/testdata/arm.urdf", "robots/testdata/arm.urdf"}};
}

TEST(FkReferenceTest, LinkFramesAndSpheresMatchEigenChain) {
  std::mt19937 rng(5);
  for (const Case& c : Cases()) {
    const RobotModel& m = c.model;
    const RobotDescription& d = m.description();
    const urdf::ModelInterfaceSharedPtr urdf = Parse(c.urdf), spheres = Parse(c.spheres);
    ASSERT_TRUE(urdf && spheres);
    // The sphere centres in link frames, in the model's link order.
    std::vector<std::pair<std::string, Eigen::Vector3d>> local;
    for (const LinkInfo& l : d.links) {
      for (const urdf::CollisionSharedPtr& col : spheres->getLink(l.name)->collision_array) {
        if (col->geometry->type != urdf::Geometry::SPHERE) continue;
        const urdf::Vector3& p = col->origin.position;
        local.push_back({l.name, Eigen::Vector3d(p.x, p.y, p.z)});
      }
    }
    ASSERT_EQ(local.size(), m.num_spheres()) << m.name();
    std::vector<float> q(m.dof());
    std::vector<Vector3> sp(m.num_spheres());
    double worst_frame = 0, worst_sphere = 0;
    for (int n = 0; n < kConfigs; ++n) {
      for (std::size_t j = 0; j < m.dof(); ++j) {
        q[j] = std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
      }
      const auto ref = EigenChain(*urdf, d.links[0].name, d.joint_names, q);
      const std::vector<LinkPose> X = m.LinkPoses(q);
      ASSERT_EQ(X.size(), ref.size()) << m.name();
      for (std::size_t i = 0; i < X.size(); ++i) {
        const Eigen::Isometry3d& R = ref.at(d.links[i].name);
        for (int r = 0; r < 3; ++r) {
          worst_frame = std::max(worst_frame, std::abs(X[i].p[r] - R.translation()[r]));
          for (int k = 0; k < 3; ++k) {
            worst_frame = std::max(worst_frame, std::abs(X[i].R[r][k] - R.linear()(r, k)));
          }
        }
      }
      RobotSpheresScalar(m, q.data(), sp.data(), nullptr);
      for (std::size_t i = 0; i < sp.size(); ++i) {
        const Eigen::Vector3d p = ref.at(local[i].first) * local[i].second;
        worst_sphere = std::max(worst_sphere, (p - Eigen::Vector3d(sp[i].x, sp[i].y, sp[i].z)).norm());
      }
      ASSERT_LT(worst_frame, 1e-9) << m.name() << " configuration " << n;
      ASSERT_LT(worst_sphere, 1e-5) << m.name() << " configuration " << n;
    }
    std::printf("%s: largest link-frame error %.2g, sphere-centre error %.2g m\n",
                m.name().c_str(), worst_frame, worst_sphere);
  }
}

TEST(FkReferenceTest, KnownPandaFlangePositions) {
  const RobotModel panda = PandaModel();
  const int flange = panda.description().FindLink("panda_link8");
  ASSERT_GE(flange, 0);
  const std::vector<float> zero(7, 0.0f);
  const std::vector<float> ready = {0, -0.785f, 0, -2.356f, 0, 1.571f, 0.785f};
  const LinkPose a = panda.LinkPoses(zero)[flange], b = panda.LinkPoses(ready)[flange];
  // The README gives three decimals.
  EXPECT_NEAR(a.p[0], 0.088, 5e-4);
  EXPECT_NEAR(a.p[1], 0.0, 5e-4);
  EXPECT_NEAR(a.p[2], 0.926, 5e-4);
  EXPECT_NEAR(b.p[0], 0.307, 5e-4);
  EXPECT_NEAR(b.p[1], 0.0, 5e-4);
  EXPECT_NEAR(b.p[2], 0.590, 5e-4);
  // The tool centre point sits 0.105 m past the flange along the flange z.
  const Pose tcp = PandaTcpPoseScalar(ready.data());
  const double tz[3] = {b.R[0][2], b.R[1][2], b.R[2][2]};
  const Vector3& t = tcp.translation();
  const float p_BT[3] = {t.x, t.y, t.z};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p_BT[k], b.p[k] + 0.105 * tz[k], 1e-5);
}

TEST(FkReferenceTest, CheckedPosesNameBadInput) {
  const RobotModel panda = PandaModel();
  auto q = PandaReadyConfiguration();
  q[3] = 0.5f;  // joint 4 must be at most 0.0873
  const auto pose = PandaTcpPose(q);
  ASSERT_FALSE(pose.ok());
  EXPECT_EQ(pose.status().code(), absl::StatusCode::kOutOfRange);
  EXPECT_NE(pose.status().message().find("panda_joint4"), std::string::npos) << pose.status();
  EXPECT_NE(pose.status().message().find("0.5"), std::string::npos) << pose.status();
  q = PandaReadyConfiguration();
  q[2] = std::nanf("");
  EXPECT_NE(PandaTcpPose(q).status().message().find("panda_joint3"), std::string::npos);
  EXPECT_FALSE(panda.LinkPoseChecked(PandaReadyConfiguration(), "no_link").ok());
  EXPECT_TRUE(PandaTcpPose(PandaReadyConfiguration()).ok());
}

}  // namespace
}  // namespace vamrmp
