#include "robots/robot_loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "console_bridge/console.h"
#include "tinyxml2.h"
#include "urdf_model/model.h"
#include "urdf_parser/urdf_parser.h"

namespace vamrmp {
namespace {

constexpr double kPiD = 3.14159265358979323846;

absl::StatusOr<std::string> ReadFile(const std::string& path, const char* what) {
  if (path.empty()) return absl::InvalidArgumentError(absl::StrCat("no ", what, " file given"));
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(absl::StrCat("cannot read the ", what, " file ", path));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Directory(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// urdfdom reports what is wrong through console_bridge; this collects it
// for the error message (and keeps it off stderr).
class CaptureLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

absl::StatusOr<urdf::ModelInterfaceSharedPtr> ParseUrdf(const std::string& path) {
  absl::StatusOr<std::string> xml = ReadFile(path, "URDF");
  if (!xml.ok()) return xml.status();
  static std::mutex* const mu = new std::mutex;  // console_bridge's handler is global
  std::lock_guard<std::mutex> lock(*mu);
  CaptureLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(*xml);
  } catch (const std::exception& e) {
    log.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, nullptr, 0);
  }
  console_bridge::restorePreviousOutputHandler();
  if (model == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": not a valid URDF: ", log.text().empty() ? "(no detail)" : log.text()));
  }
  return model;
}

LinkPose FromUrdf(const urdf::Pose& p) {
  LinkPose X;
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  X.R[0][0] = 1 - 2 * (y * y + z * z);
  X.R[0][1] = 2 * (x * y - z * w);
  X.R[0][2] = 2 * (x * z + y * w);
  X.R[1][0] = 2 * (x * y + z * w);
  X.R[1][1] = 1 - 2 * (x * x + z * z);
  X.R[1][2] = 2 * (y * z - x * w);
  X.R[2][0] = 2 * (x * z - y * w);
  X.R[2][1] = 2 * (y * z + x * w);
  X.R[2][2] = 1 - 2 * (x * x + y * y);
  X.p[0] = p.position.x;
  X.p[1] = p.position.y;
  X.p[2] = p.position.z;
  return X;
}

std::string ResolveMesh(const std::string& urdf_path, const std::string& name) {
  std::string rel = name;
  if (absl::StartsWith(rel, "package://")) rel = rel.substr(10);
  if (absl::StartsWith(rel, "file://")) return rel.substr(7);
  if (!rel.empty() && rel[0] == '/') return rel;
  return Directory(urdf_path) + "/" + rel;
}

// What the SRDF says: disabled pairs and planning groups.
struct Srdf {
  std::set<std::pair<std::string, std::string>> disabled;  // (min, max) names
  struct Group {
    std::string base, tip;            // a <chain>, or
    std::vector<std::string> joints;  // <joint>s
    std::vector<std::string> unsupported;
  };
  std::map<std::string, Group> groups;
};

absl::StatusOr<Srdf> ParseSrdf(const std::string& path, const urdf::ModelInterface& urdf) {
  absl::StatusOr<std::string> xml = ReadFile(path, "SRDF");
  if (!xml.ok()) return xml.status();
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml->data(), xml->size()) != tinyxml2::XML_SUCCESS) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": malformed XML: ", doc.ErrorStr() != nullptr ? doc.ErrorStr() : ""));
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": no <robot> element"));
  }
  Srdf srdf;
  auto attr = [](const tinyxml2::XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return std::string(v == nullptr ? "" : v);
  };
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement("disable_collisions");
       e != nullptr; e = e->NextSiblingElement("disable_collisions")) {
    const std::string a = attr(e, "link1"), b = attr(e, "link2");
    for (const std::string& l : {a, b}) {
      if (urdf.getLink(l) == nullptr) {
        return absl::InvalidArgumentError(absl::StrCat(
            path, ": <disable_collisions link1=\"", a, "\" link2=\"", b, "\"> names link '", l,
            "', which the URDF does not have"));
      }
    }
    srdf.disabled.insert({std::min(a, b), std::max(a, b)});
  }
  for (const tinyxml2::XMLElement* g = robot->FirstChildElement("group"); g != nullptr;
       g = g->NextSiblingElement("group")) {
    Srdf::Group group;
    for (const tinyxml2::XMLElement* e = g->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "chain") {
        group.base = attr(e, "base_link");
        group.tip = attr(e, "tip_link");
      } else if (tag == "joint") {
        group.joints.push_back(attr(e, "name"));
      } else {
        group.unsupported.push_back(tag);
      }
    }
    srdf.groups[attr(g, "name")] = std::move(group);
  }
  return srdf;
}

bool Moves(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
         j.type == urdf::Joint::PRISMATIC;
}

// The bound of a group of spheres: a near-minimal enclosing sphere
// (Badoiu-Clarkson iterations from the bounding box centre), padded.
SphereGroup BoundSpheres(const std::vector<LinkSphere>& s, uint32_t begin, uint32_t end) {
  auto reach = [&](const std::array<double, 3>& c, uint32_t* far) {
    double r = -1;
    for (uint32_t i = begin; i < end; ++i) {
      const double dx = s[i].p_F.x - c[0], dy = s[i].p_F.y - c[1], dz = s[i].p_F.z - c[2];
      const double e = std::sqrt(dx * dx + dy * dy + dz * dz) + s[i].radius;
      if (e > r) {
        r = e;
        *far = i;
      }
    }
    return r;
  };
  std::array<double, 3> lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (uint32_t i = begin; i < end; ++i) {
    const double p[3] = {s[i].p_F.x, s[i].p_F.y, s[i].p_F.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k] - s[i].radius);
      hi[k] = std::max(hi[k], p[k] + s[i].radius);
    }
  }
  std::array<double, 3> c{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  std::array<double, 3> best = c;
  uint32_t far = begin;
  double best_r = reach(c, &far);
  for (int it = 1; it <= 2000; ++it) {
    // Step towards the point of the farthest sphere's surface seen from c.
    const LinkSphere& f = s[far];
    const double d[3] = {f.p_F.x - c[0], f.p_F.y - c[1], f.p_F.z - c[2]};
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (n == 0) break;
    for (int k = 0; k < 3; ++k) c[k] += (d[k] + d[k] / n * f.radius) / (it + 1);
    const double r = reach(c, &far);
    if (r < best_r) {
      best_r = r;
      best = c;
    }
  }
  SphereGroup g;
  g.center_F = {static_cast<float>(best[0]), static_cast<float>(best[1]),
                static_cast<float>(best[2])};
  // Radius from the float centre, so containment holds for what is stored.
  double r = 0;
  for (uint32_t i = begin; i < end; ++i) {
    const double dx = s[i].p_F.x - double{g.center_F.x}, dy = s[i].p_F.y - double{g.center_F.y},
                 dz = s[i].p_F.z - double{g.center_F.z};
    r = std::max(r, std::sqrt(dx * dx + dy * dy + dz * dz) + s[i].radius);
  }
  g.radius = static_cast<float>(r) + kGroupBoundPad;
  g.begin = begin;
  g.end = end;
  return g;
}

// A link's spheres in groups of at most max_spheres (0: one group), by
// recursive halving along the axis in which their centres spread most: near
// spheres share a group, so a group bound far from the other body culls all
// of its members. Deterministic (stable sorts of the file's order).
std::vector<std::vector<LinkSphere>> SplitSpheres(std::vector<LinkSphere> s, int max_spheres) {
  if (max_spheres <= 0 || static_cast<int>(s.size()) <= max_spheres) return {std::move(s)};
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  auto coord = [](const LinkSphere& x, int k) {
    return k == 0 ? x.p_F.x : k == 1 ? x.p_F.y : x.p_F.z;
  };
  for (const LinkSphere& x : s) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], coord(x, k));
      hi[k] = std::max(hi[k], coord(x, k));
    }
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k) axis = hi[k] - lo[k] > hi[axis] - lo[axis] ? k : axis;
  std::stable_sort(s.begin(), s.end(), [&](const LinkSphere& a, const LinkSphere& b) {
    return coord(a, axis) < coord(b, axis);
  });
  // Halves whose sizes are multiples of max_spheres where possible, so 12
  // spheres in groups of 4 make 4 + 8 -> 4 + 4 + 4, not 6 + 6 -> 3 x 4.
  const std::size_t n = s.size(), m = static_cast<std::size_t>(max_spheres);
  const std::size_t parts = (n + m - 1) / m;
  const std::size_t left = std::min(n - 1, (parts / 2) * m);
  std::vector<std::vector<LinkSphere>> out =
      SplitSpheres(std::vector<LinkSphere>(s.begin(), s.begin() + left), max_spheres);
  for (std::vector<LinkSphere>& p :
       SplitSpheres(std::vector<LinkSphere>(s.begin() + left, s.end()), max_spheres)) {
    out.push_back(std::move(p));
  }
  return out;
}

// The leaf below `root` with the most planning joints (movable, not mimic)
// above it; the first in depth-first order on a tie.
std::string LongestChainTip(const urdf::LinkConstSharedPtr& root) {
  std::string best = root->name;
  int best_joints = -1;
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack = {{root, 0}};
  while (!stack.empty()) {
    const auto [l, joints] = stack.back();
    stack.pop_back();
    if (l->child_links.empty() && joints > best_joints) {
      best = l->name;
      best_joints = joints;
    }
    for (auto it = l->child_links.rbegin(); it != l->child_links.rend(); ++it) {
      const urdf::JointConstSharedPtr& j = (*it)->parent_joint;
      const bool planning = j != nullptr && Moves(*j) && j->mimic == nullptr;
      stack.push_back({*it, joints + (planning ? 1 : 0)});
    }
  }
  return best;
}

// What LoadRobotModel reads before the spheres: the parsed URDF and SRDF,
// and the description's joints and links (depth first from the base).
struct Tree {
  urdf::ModelInterfaceSharedPtr urdf;
  Srdf srdf;
  RobotDescription d;
  std::map<std::string, int> index;  // link name -> model link index
  std::vector<urdf::LinkConstSharedPtr> links;
};

absl::StatusOr<Tree> LoadTree(const RobotFiles& files) {
  absl::StatusOr<urdf::ModelInterfaceSharedPtr> parsed = ParseUrdf(files.urdf);
  if (!parsed.ok()) return parsed.status();
  Tree tree;
  tree.urdf = *parsed;
  const urdf::ModelInterface& urdf = **parsed;
  const std::string& path = files.urdf;

  Srdf& srdf = tree.srdf;
  if (!files.srdf.empty()) {
    absl::StatusOr<Srdf> s = ParseSrdf(files.srdf, urdf);
    if (!s.ok()) return s.status();
    srdf = *std::move(s);
  }

  // The base and the planning joints' source.
  std::string base = files.base_link, tip = files.tip_link;
  std::vector<std::string> group_joints;
  if (base.empty() && tip.empty() && files.group.empty()) {
    // Neither given: the whole robot, root to its longest chain.
    base = urdf.getRoot()->name;
    tip = LongestChainTip(urdf.getRoot());
  }
  const bool by_chain = !base.empty() || !tip.empty();
  if (by_chain && !files.group.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": give either a chain (base_link and tip_link) or an SRDF group, not both"));
  }
  if (!files.group.empty()) {
    if (files.srdf.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("group '", files.group, "' asked for, but no SRDF file given"));
    }
    const auto it = srdf.groups.find(files.group);
    if (it == srdf.groups.end()) {
      std::vector<std::string> names;
      for (const auto& [n, g] : srdf.groups) names.push_back(n);
      return absl::NotFoundError(absl::StrCat(files.srdf, ": no group '", files.group,
                                              "' (groups: ", absl::StrJoin(names, ", "), ")"));
    }
    const Srdf::Group& g = it->second;
    if (!g.unsupported.empty() || (g.base.empty() == g.joints.empty())) {
      return absl::InvalidArgumentError(absl::StrCat(
          files.srdf, ": group '", files.group,
          "' must be one <chain> or a list of <joint>s (it has: ",
          absl::StrJoin(g.unsupported, ", "), g.base.empty() ? "" : " chain",
          g.joints.empty() ? "" : " joints", ")"));
    }
    base = g.base;
    tip = g.tip;
    group_joints = g.joints;
    if (base.empty()) {
      // A joint list: the base is the parent link of the first joint.
      const urdf::JointConstSharedPtr j = urdf.getJoint(group_joints[0]);
      if (j == nullptr) {
        return absl::NotFoundError(absl::StrCat(files.srdf, ": group '", files.group,
                                                "' names joint '", group_joints[0],
                                                "', which ", path, " does not have"));
      }
      base = j->parent_link_name;
    }
  }
  if (by_chain && (base.empty() || tip.empty())) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": a chain needs both base_link and tip_link"));
  }
  const urdf::LinkConstSharedPtr base_link = urdf.getLink(base);
  if (base_link == nullptr) {
    return absl::NotFoundError(absl::StrCat(path, ": no link named '", base, "' (base link)"));
  }

  // The subtree below the base, depth first.
  RobotDescription& d = tree.d;
  d.kind = RobotKind::kArm;
  d.name = files.name.empty() ? urdf.getName() : files.name;
  d.source = path;
  std::map<std::string, int>& index = tree.index;
  std::vector<urdf::LinkConstSharedPtr>& links = tree.links;
  std::vector<urdf::LinkConstSharedPtr> stack = {base_link};
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    if (index.count(l->name) != 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ": link '", l->name, "' is reached twice from '", base,
          "': the joints form a loop (a URDF must be a tree)"));
    }
    index[l->name] = static_cast<int>(links.size());
    links.push_back(l);
    for (auto it = l->child_links.rbegin(); it != l->child_links.rend(); ++it) {
      stack.push_back(*it);
    }
  }

  // Planning joints: on the path base -> tip (or the group's list).
  std::vector<std::string> planning;
  if (!tip.empty()) {
    urdf::LinkConstSharedPtr t = urdf.getLink(tip);
    if (t == nullptr) {
      return absl::NotFoundError(absl::StrCat(path, ": no link named '", tip, "' (tip link)"));
    }
    std::vector<std::string> up;
    for (std::size_t steps = 0; t != nullptr && t->name != base; ++steps) {
      if (steps > urdf.links_.size()) {
        t = nullptr;  // a loop above the base: tip is not below it
        break;
      }
      if (t->parent_joint != nullptr && Moves(*t->parent_joint) &&
          t->parent_joint->mimic == nullptr) {
        up.push_back(t->parent_joint->name);
      }
      t = t->getParent();
    }
    if (t == nullptr) {
      return absl::InvalidArgumentError(absl::StrCat(path, ": tip link '", tip,
                                                     "' is not below base link '", base, "'"));
    }
    planning.assign(up.rbegin(), up.rend());
  } else {
    for (const std::string& name : group_joints) {
      const urdf::JointConstSharedPtr j = urdf.getJoint(name);
      if (j == nullptr || index.count(j->child_link_name) == 0) {
        return absl::NotFoundError(absl::StrCat(files.srdf, ": group '", files.group,
                                                "' names joint '", name, "', which is not in ",
                                                path, " below link '", base, "'"));
      }
      if (Moves(*j) && j->mimic == nullptr) planning.push_back(name);
    }
  }
  if (planning.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": no movable joint between '", base,
                                                   "' and '", tip, "'"));
  }
  std::map<std::string, int> dof_of;
  for (const std::string& name : planning) {
    const urdf::JointConstSharedPtr j = urdf.getJoint(name);
    dof_of[name] = static_cast<int>(d.joint_names.size());
    d.joint_names.push_back(name);
    double lo = -kPiD, hi = kPiD;
    if (j->type != urdf::Joint::CONTINUOUS) {
      if (j->limits == nullptr) {
        return absl::InvalidArgumentError(
            absl::StrCat(path, ": joint '", name, "' has no <limit>"));
      }
      lo = j->limits->lower;
      hi = j->limits->upper;
      if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
        return absl::InvalidArgumentError(absl::StrCat(path, ": joint '", name, "' has limits [",
                                                       lo, ", ", hi, "]"));
      }
    }
    d.lower.push_back(static_cast<float>(lo));
    d.upper.push_back(static_cast<float>(hi));
  }

  // Links and their joints.
  for (std::size_t i = 0; i < links.size(); ++i) {
    LinkInfo info;
    info.name = links[i]->name;
    if (i > 0) {
      const urdf::Joint& j = *links[i]->parent_joint;
      info.parent = index.at(j.parent_link_name);
      info.joint = j.name;
      info.X_PJ = FromUrdf(j.parent_to_joint_origin_transform);
      switch (j.type) {
        case urdf::Joint::FIXED:
          info.joint_type = JointType::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
          info.joint_type = JointType::kRevolute;
          break;
        case urdf::Joint::CONTINUOUS:
          info.joint_type = JointType::kContinuous;
          break;
        case urdf::Joint::PRISMATIC:
          info.joint_type = JointType::kPrismatic;
          break;
        default:
          return absl::InvalidArgumentError(
              absl::StrCat(path, ": joint '", j.name,
                           "' is floating or planar; only revolute, continuous, prismatic and "
                           "fixed joints are supported"));
      }
      if (Moves(j)) {
        const double n = std::sqrt(j.axis.x * j.axis.x + j.axis.y * j.axis.y + j.axis.z * j.axis.z);
        if (!(n > 0) || !std::isfinite(n)) {
          return absl::InvalidArgumentError(
              absl::StrCat(path, ": joint '", j.name, "' has a zero axis"));
        }
        info.axis = {j.axis.x / n, j.axis.y / n, j.axis.z / n};
        std::string master = j.name;
        if (j.mimic != nullptr) {
          master = j.mimic->joint_name;
          info.multiplier = j.mimic->multiplier;
          info.offset = j.mimic->offset;
          const urdf::JointConstSharedPtr m = urdf.getJoint(master);
          if (m == nullptr) {
            return absl::NotFoundError(absl::StrCat(path, ": joint '", j.name,
                                                    "' mimics unknown joint '", master, "'"));
          }
          if (m->mimic != nullptr) {
            return absl::InvalidArgumentError(absl::StrCat(
                path, ": joint '", j.name, "' mimics '", master, "', itself a mimic joint"));
          }
        }
        const auto it = dof_of.find(master);
        if (it != dof_of.end()) {
          info.dof = it->second;
        } else {
          // Held still: at 0 when the master's limits allow it.
          const urdf::JointConstSharedPtr m = urdf.getJoint(master);
          double held = 0;
          if (m->type != urdf::Joint::CONTINUOUS && m->limits != nullptr &&
              (held < m->limits->lower || held > m->limits->upper)) {
            held = m->limits->lower;
          }
          info.fixed_value = held * info.multiplier + info.offset;
          info.multiplier = 1;
          info.offset = 0;
        }
      }
    }
    for (const urdf::CollisionSharedPtr& c : links[i]->collision_array) {
      if (c == nullptr || c->geometry == nullptr || c->geometry->type != urdf::Geometry::MESH) {
        continue;
      }
      const auto& mesh = static_cast<const urdf::Mesh&>(*c->geometry);
      CollisionMesh m;
      m.path = ResolveMesh(path, mesh.filename);
      m.scale = {mesh.scale.x, mesh.scale.y, mesh.scale.z};
      m.X_LM = FromUrdf(c->origin);
      info.meshes.push_back(std::move(m));
    }
    d.links.push_back(std::move(info));
  }

  return tree;
}

}  // namespace

absl::StatusOr<std::vector<LinkInfo>> LoadLinkTree(const RobotFiles& files) {
  absl::StatusOr<Tree> tree = LoadTree(files);
  if (!tree.ok()) return tree.status();
  return std::move(tree->d.links);
}

absl::StatusOr<RobotModel> LoadRobotModel(const RobotFiles& files) {
  absl::StatusOr<Tree> tree = LoadTree(files);
  if (!tree.ok()) return tree.status();
  const urdf::ModelInterface& urdf = *tree->urdf;
  const std::string& path = files.urdf;
  const Srdf& srdf = tree->srdf;
  RobotDescription& d = tree->d;
  const std::map<std::string, int>& index = tree->index;
  const std::vector<urdf::LinkConstSharedPtr>& links = tree->links;

  // Spheres, by link in model order.
  urdf::ModelInterfaceSharedPtr spheres_model = tree->urdf;
  std::string spheres_path = path;
  if (!files.spheres_urdf.empty()) {
    absl::StatusOr<urdf::ModelInterfaceSharedPtr> s = ParseUrdf(files.spheres_urdf);
    if (!s.ok()) return s.status();
    spheres_model = *s;
    spheres_path = files.spheres_urdf;
  }
  std::vector<std::vector<LinkSphere>> per_link(links.size());
  std::vector<urdf::LinkSharedPtr> sphere_links;
  spheres_model->getLinks(sphere_links);
  for (const urdf::LinkSharedPtr& l : sphere_links) {
    int k = 0;
    for (const urdf::CollisionSharedPtr& c : l->collision_array) {
      if (c == nullptr || c->geometry == nullptr || c->geometry->type != urdf::Geometry::SPHERE) {
        continue;
      }
      const double r = static_cast<const urdf::Sphere&>(*c->geometry).radius;
      const auto it = index.find(l->name);
      if (it == index.end() && urdf.getLink(l->name) != nullptr) break;  // above the base
      if (it == index.end()) {
        return absl::InvalidArgumentError(absl::StrCat(
            spheres_path, ": a sphere on link '", l->name, "', which the URDF ", path,
            " does not have"));
      }
      if (!(r > 0) || !std::isfinite(r)) {
        return absl::InvalidArgumentError(absl::StrCat(spheres_path, ": link '", l->name,
                                                       "': sphere ", k, " has radius ", r));
      }
      const urdf::Vector3& p = c->origin.position;
      per_link[it->second].push_back(
          {it->second,
           {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)},
           static_cast<float>(r)});
      ++k;
    }
  }
  if (files.max_group_spheres < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": max_group_spheres is ", files.max_group_spheres, "; give 0 (one group per link) "
        "or a positive count"));
  }
  // Groups of each link: [link_groups[i], link_groups[i + 1]).
  std::vector<int> link_groups(links.size() + 1, 0);
  for (std::size_t i = 0; i < links.size(); ++i) {
    link_groups[i] = static_cast<int>(d.groups.size());
    if (per_link[i].empty()) continue;
    const std::vector<std::vector<LinkSphere>> parts =
        SplitSpheres(per_link[i], files.max_group_spheres);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const uint32_t begin = static_cast<uint32_t>(d.spheres.size());
      d.spheres.insert(d.spheres.end(), parts[k].begin(), parts[k].end());
      SphereGroup g = BoundSpheres(d.spheres, begin, static_cast<uint32_t>(d.spheres.size()));
      g.name = parts.size() == 1 ? d.links[i].name : absl::StrCat(d.links[i].name, "#", k);
      g.frame = static_cast<int>(i);
      d.groups.push_back(g);
    }
  }
  link_groups[links.size()] = static_cast<int>(d.groups.size());
  auto has_group = [&](std::size_t i) { return link_groups[i + 1] > link_groups[i]; };
  if (d.spheres.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(spheres_path, ": no <collision><sphere> below link '", d.links[0].name, "'"));
  }

  // Self-collision pairs. body[i]: links joined by joints that never move
  // share a body (named by its first link); near[i]: the nearest ancestor
  // with spheres.
  std::vector<int> body(links.size()), near(links.size(), -1);
  for (std::size_t i = 0; i < links.size(); ++i) {
    const LinkInfo& l = d.links[i];
    if (i == 0) {
      body[i] = 0;
      continue;
    }
    const bool moves = l.joint_type != JointType::kFixed && l.dof >= 0;
    body[i] = moves ? static_cast<int>(i) : body[l.parent];
    near[i] = has_group(l.parent) ? l.parent : near[l.parent];
  }
  // The body across the joint that moves each body (-1 for the base's).
  std::vector<int> parent_body(links.size(), -1);
  for (std::size_t i = 1; i < links.size(); ++i) {
    if (body[i] == static_cast<int>(i)) parent_body[i] = body[d.links[i].parent];
  }
  for (std::size_t a = 0; a < links.size(); ++a) {
    for (std::size_t b = a + 1; b < links.size(); ++b) {
      if (!has_group(a) || !has_group(b)) continue;
      if (body[a] == body[b]) continue;
      if (near[b] == static_cast<int>(a) || near[a] == static_cast<int>(b)) continue;
      if (parent_body[body[a]] == body[b] || parent_body[body[b]] == body[a]) continue;
      const std::string &na = d.links[a].name, &nb = d.links[b].name;
      if (srdf.disabled.count({std::min(na, nb), std::max(na, nb)}) != 0) continue;
      for (int ga = link_groups[a]; ga < link_groups[a + 1]; ++ga) {
        for (int gb = link_groups[b]; gb < link_groups[b + 1]; ++gb) {
          d.self_collision_pairs.push_back({static_cast<uint32_t>(ga), static_cast<uint32_t>(gb)});
        }
      }
    }
  }
  std::sort(d.self_collision_pairs.begin(), d.self_collision_pairs.end());
  if (!files.spheres_urdf.empty()) d.source = absl::StrCat(path, " + ", files.spheres_urdf);

  absl::StatusOr<RobotModel> model = robot_model_internal::Factory::Make(std::move(d));
  if (!model.ok()) {
    return absl::Status(model.status().code(),
                        absl::StrCat(path, ": ", model.status().message()));
  }
  return model;
}

}  // namespace vamrmp
