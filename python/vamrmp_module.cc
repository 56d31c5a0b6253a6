// The `vamrmp` Python module: teams, forward kinematics, the validation
// primitives (MotionValidation, FindFirstConflict), the planner registry and
// the built-in scenarios, on numpy arrays. The Python package (vamrmp/
// __init__.py) re-exports everything here; the docstrings are the reference.
//
//   import vamrmp, numpy as np
//   problem = vamrmp.scenario("cage-4").task(seed=1)
//   result = vamrmp.plan(problem, planner="composite_rrt_connect", seed=1)
//
// Conversions are checked once at this boundary and raise what Python users
// expect: TypeError for a wrong dtype or a non-numeric value, ValueError for a
// wrong shape or a value the C++ API rejects (with the C++ message: NaN,
// bounds, dimension, unknown names). Configurations and paths are float32,
// because that is what the kernels compute in; a float64 array is refused
// rather than silently rounded. Python lists of numbers are read as float32.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "experiments/scenarios.h"
#include "geometry/environment.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"
#include "planners/planner.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"
#include "primitives/baselines/mesh_certifier.h"
#include "primitives/packing.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"
#include "python/fast_method.h"
#include "robots/mount.h"
#include "robots/panda.h"
#include "robots/point_robots.h"
#include "robots/robot_data.h"
#include "robots/robot_loader.h"
#include "robots/robot_model.h"
#include "robots/ur5.h"
#include "viewer/solution_page.h"
#include "viewer/world_spheres.h"

namespace py = pybind11;

namespace vamrmp {
namespace python_internal {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// kInvalidArgument and kOutOfRange are the caller's fault: ValueError with
// the C++ message. Anything else is a failure of ours: RuntimeError.
[[noreturn]] void Raise(const absl::Status& status) {
  const std::string message(status.message());
  if (absl::IsInvalidArgument(status) || absl::IsOutOfRange(status)) {
    throw py::value_error(message);
  }
  throw std::runtime_error(absl::StrCat(absl::StatusCodeToString(status.code()), ": ", message));
}

void Check(const absl::Status& status) {
  if (!status.ok()) Raise(status);
}

template <class T>
T Unwrap(absl::StatusOr<T> value) {
  if (!value.ok()) Raise(value.status());
  return *std::move(value);
}

std::string ShapeString(const std::vector<py::ssize_t>& shape) {
  return absl::StrCat("(", absl::StrJoin(shape, ", "), shape.size() == 1 ? ",)" : ")");
}

// The values of a numpy float32 array or a (nested) list of numbers, C
// order, with its shape. `what` names the argument in errors.
struct FloatInput {
  FloatArray array;  // keeps `data` alive
  const float* data = nullptr;
  std::size_t size = 0;
  std::vector<py::ssize_t> shape;

  std::vector<float> values() const { return std::vector<float>(data, data + size); }
};

FloatInput ReadFloats(const py::handle& obj, const std::string& what) {
  FloatArray array;
  if (py::isinstance<py::array>(obj)) {
    const py::array a = py::reinterpret_borrow<py::array>(obj);
    if (!a.dtype().is(py::dtype::of<float>())) {
      throw py::type_error(absl::StrCat(what, ": dtype ", std::string(py::str(a.dtype())),
                                        ", expected float32 (use .astype(numpy.float32))"));
    }
    array = FloatArray::ensure(a);
  } else {
    // A list or tuple of numbers; anything numpy cannot read as numbers
    // (strings, None, ragged lists) is a TypeError.
    py::array a;
    try {
      a = py::array(py::module_::import("numpy").attr("asarray")(obj));
    } catch (const py::error_already_set&) {
      a = py::array();
    }
    if (!a || a.dtype().kind() == 'O' || a.dtype().kind() == 'U' || a.dtype().kind() == 'S' ||
        a.dtype().kind() == 'b') {
      throw py::type_error(
          absl::StrCat(what, ": expected a numpy float32 array or a list of numbers, got ",
                       std::string(py::str(py::type::handle_of(obj).attr("__name__")))));
    }
    array = FloatArray::ensure(a);
  }
  if (!array) throw py::error_already_set();
  FloatInput in;
  in.shape.assign(array.shape(), array.shape() + array.ndim());
  in.data = array.data();
  in.size = static_cast<std::size_t>(array.size());
  in.array = std::move(array);
  return in;
}

// One configuration: shape (n,). The dimension, finiteness and bounds are
// checked by the C++ API (so the messages are its own).
std::vector<float> ReadConfiguration(const py::handle& obj, const std::string& what) {
  FloatInput in = ReadFloats(obj, what);
  if (in.shape.size() != 1) {
    throw py::value_error(absl::StrCat(
        what, ": expected a configuration of shape (dof,), got shape ", ShapeString(in.shape)));
  }
  return in.values();
}

// One configuration per robot.
std::vector<std::vector<float>> ReadComposite(const py::handle& obj, const std::string& what) {
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj)) {
    throw py::type_error(absl::StrCat(what, ": expected a list with one configuration per robot"));
  }
  std::vector<std::vector<float>> q;
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    q.push_back(ReadConfiguration(seq[i], absl::StrCat(what, " of robot ", i)));
  }
  return q;
}

py::array_t<float> ToArray(const std::vector<float>& values, std::vector<py::ssize_t> shape) {
  py::array_t<float> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<float> PathToArray(const RobotPath& path) {
  py::array_t<float> a(
      {static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(path.dimension())});
  std::copy(path.states().begin(), path.states().end(), a.mutable_data());
  return a;
}

py::list CompositeToList(const CompositeConfig& q) {
  py::list out;
  for (const std::vector<float>& qi : q) out.append(ToArray(qi, {(py::ssize_t)qi.size()}));
  return out;
}

py::list PathsToList(const PathSet& paths) {
  py::list out;
  for (const RobotPath& p : paths) out.append(PathToArray(p));
  return out;
}

Vector3 ReadVector3(const py::handle& obj, const std::string& what) {
  const std::vector<float> v = ReadConfiguration(obj, what);
  if (v.size() != 3) {
    throw py::value_error(absl::StrCat(what, ": expected 3 values, got ", v.size()));
  }
  return {v[0], v[1], v[2]};
}

Rotation3 ReadRotation(const py::handle& obj, const std::string& what) {
  const FloatInput in = ReadFloats(obj, what);
  if (in.shape != std::vector<py::ssize_t>{3, 3}) {
    throw py::value_error(absl::StrCat(what, ": expected a 3 x 3 rotation matrix, got shape ",
                                       ShapeString(in.shape)));
  }
  Rotation3 R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R.r[i][j] = in.data[3 * i + j];
  }
  return R;
}

py::tuple PoseToTuple(const Pose& X) {
  std::vector<float> R(9);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R[3 * i + j] = X.rotation().r[i][j];
  }
  const Vector3& t = X.translation();
  return py::make_tuple(ToArray(R, {3, 3}), ToArray({t.x, t.y, t.z}, {3}));
}

// Joint bounds laid out for a branch-free check of a whole path: the
// states' values are read in blocks of kBlock floats (one GCC vector)
// against the bounds of their joints, repeated over kBlock * dof values (a
// whole number of states). Infinite bounds become +-FLT_MAX, so the same
// comparisons reject infinities; NaN fails them all. The check reads every
// value a caller passes, so its speed is the Python overhead on a motion
// that fails early: it is vectorised by hand and compiled for AVX-512, AVX2
// and baseline x86-64, chosen when the module loads (target_clones).
constexpr std::size_t kBlock = 8;
typedef float FloatBlock __attribute__((vector_size(kBlock * sizeof(float))));
typedef std::int32_t MaskBlock __attribute__((vector_size(kBlock * sizeof(float))));

struct ChunkBounds {
  std::size_t dof = 0;
  std::vector<float> lo, hi;  // kBlock * dof values: joint k % dof at k
};

ChunkBounds MakeChunkBounds(const RobotDescription& d) {
  ChunkBounds b;
  b.dof = d.dof();
  for (std::size_t k = 0; k < kBlock * b.dof; ++k) {
    b.lo.push_back(std::max(d.lower[k % b.dof], -std::numeric_limits<float>::max()));
    b.hi.push_back(std::min(d.upper[k % b.dof], std::numeric_limits<float>::max()));
  }
  return b;
}

// The first `n - n % (kBlock * dof)` values of x against the bounds, OR-ed
// into a mask of lanes that saw a bad value; returns how many were read.
// kDof > 0: the bounds of one period (kDof blocks) stay in registers, and
// two accumulators halve the dependency chain (about 1.7x faster than
// reloading them for a Panda team); kDof = 0: any dof, bounds reloaded.
template <std::size_t kDof>
__attribute__((always_inline)) inline std::size_t OutsidePeriods(const ChunkBounds& b,
                                                                 const float* x, std::size_t n,
                                                                 MaskBlock* outside) {
  const std::size_t blocks = kDof > 0 ? kDof : b.dof;  // per period
  const std::size_t period = blocks * kBlock;
  std::size_t k = 0;
  if constexpr (kDof > 0) {
    FloatBlock lo[kDof], hi[kDof];  // memcpy: the arrays are only float-aligned
    for (std::size_t j = 0; j < kDof; ++j) {
      std::memcpy(&lo[j], b.lo.data() + j * kBlock, sizeof(FloatBlock));
      std::memcpy(&hi[j], b.hi.data() + j * kBlock, sizeof(FloatBlock));
    }
    MaskBlock even = {}, odd = {};
    for (; k + period <= n; k += period) {
#pragma GCC unroll 16
      for (std::size_t j = 0; j < kDof; ++j) {
        FloatBlock v;
        std::memcpy(&v, x + k + j * kBlock, sizeof v);
        const MaskBlock in = (v >= lo[j]) & (v <= hi[j]);
        if (j % 2 == 0) {
          even |= ~in;
        } else {
          odd |= ~in;
        }
      }
    }
    *outside |= even | odd;
  } else {
    for (; k + period <= n; k += period) {
      for (std::size_t j = 0; j < period; j += kBlock) {
        FloatBlock v, lo, hi;
        std::memcpy(&v, x + k + j, sizeof v);
        std::memcpy(&lo, b.lo.data() + j, sizeof lo);
        std::memcpy(&hi, b.hi.data() + j, sizeof hi);
        *outside |= ~((v >= lo) & (v <= hi));
      }
    }
  }
  return k;
}

// True iff each of the n values at x (whole states, from a state's first
// joint) is finite and inside its joint's bounds.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) bool StatesInside(
    const ChunkBounds& b, const float* x, std::size_t n) {
  MaskBlock outside = {};
  std::size_t k = 0;
  switch (b.dof) {  // the robots we ship: arms of 6 and 7 joints, 2 and 3 for point robots
    case 2: k = OutsidePeriods<2>(b, x, n, &outside); break;
    case 3: k = OutsidePeriods<3>(b, x, n, &outside); break;
    case 6: k = OutsidePeriods<6>(b, x, n, &outside); break;
    case 7: k = OutsidePeriods<7>(b, x, n, &outside); break;
    default: k = OutsidePeriods<0>(b, x, n, &outside); break;
  }
  std::int32_t any = 0;
  for (std::size_t l = 0; l < kBlock; ++l) any |= outside[l];
  for (std::size_t p = 0; k < n; ++k, ++p) {  // fewer than kBlock states left
    any |= !(x[k] >= b.lo[p] && x[k] <= b.hi[p]);
  }
  return any == 0;
}

// A team and its validation backends, made on first use by name and kept
// (a backend's scratch buffers are reused across calls; the GIL serialises
// the calls, as a backend is not thread-safe).
struct PyTeam {
  std::shared_ptr<const Team> team;
  std::map<std::string, std::unique_ptr<ValidationBackend>> backends;
  // The views of the current validate_motion / first_conflict call's
  // arrays (ScopedPathViews: empty between calls), and the arrays numpy
  // converted for it; kept here so a call allocates nothing once they fit.
  PathSet scratch;
  std::vector<py::object> keep_alive;
  std::vector<ChunkBounds> bounds;  // per robot, see Bounds()
  std::unique_ptr<MeshCertifier> certifier;  // made on the first certify()

  ValidationBackend& Backend(const std::string& name) {
    auto it = backends.find(name);
    if (it == backends.end()) {
      it = backends.emplace(name, Unwrap(MakeValidationBackend(name, team))).first;
    }
    return *it->second;
  }

  void CheckRobot(int robot) const {
    if (robot < 0 || static_cast<std::size_t>(robot) >= team->size()) {
      throw py::value_error(
          absl::StrCat("robot ", robot, " out of range: the team has ", team->size(), " robots"));
    }
  }

  // The joint bounds of robot i as ChunkBounds (made on first use).
  const ChunkBounds& Bounds(std::size_t i) {
    if (bounds.size() != team->size()) {
      bounds.clear();
      for (std::size_t r = 0; r < team->size(); ++r) {
        bounds.push_back(MakeChunkBounds(team->model(r).description()));
      }
    }
    return bounds[i];
  }

  // User paths, one T x dof array per robot, as RobotPath views of the
  // arrays (RobotPath::View: nothing is copied), valid while `obj` lives,
  // i.e. during the call. A C-contiguous float32 array of the robot's
  // dimension is viewed as it is; anything else numpy converts (a list, a
  // strided view) is converted once and the result kept in `keep_alive`.
  // Every state is checked against the joint bounds in one vectorised pass
  // (which also rejects NaN and infinities); only on a failure does the C++
  // check that names the value run (RobotPath::CheckStates for non-finite
  // values, CheckConfiguration for bounds); check_states = false skips
  // this pass for states the caller knows are good. A wrong shape gets
  // ValidatePathSet's message. The caller clears `out` before `obj` goes.
  void ViewPaths(const py::handle& obj, PathSet* out, bool check_states = true) {
    if (!py::isinstance<py::list>(obj) && !py::isinstance<py::tuple>(obj)) {
      if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj)) {
        throw py::type_error("paths: expected a list with one T x dof array per robot");
      }
    }
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
    const py::detail::npy_api& api = py::detail::npy_api::get();
    PathSet& paths = *out;
    paths.clear();
    keep_alive.clear();
    const std::size_t n = seq.size();
    for (std::size_t i = 0; i < n; ++i) {
      const py::object item = seq[i];
      const float* data = nullptr;
      std::size_t T = 0, dim = 0;
      const bool known_robot = i < team->size();
      if (api.PyArray_Check_(item.ptr())) {
        const py::detail::PyArray_Proxy* a = py::detail::array_proxy(item.ptr());
        const py::detail::PyArrayDescr_Proxy* d = py::detail::array_descriptor_proxy(a->descr);
        constexpr int kFlags = py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ |
                               py::detail::npy_api::NPY_ARRAY_ALIGNED_;
        if (a->nd == 2 && d->type_num == py::detail::npy_api::NPY_FLOAT_ &&
            (d->byteorder == '=' || d->byteorder == '<') && (a->flags & kFlags) == kFlags &&
            known_robot && a->dimensions[1] == team->dimensions()[i] && a->dimensions[0] > 0) {
          data = reinterpret_cast<const float*>(a->data);
          T = static_cast<std::size_t>(a->dimensions[0]);
          dim = static_cast<std::size_t>(a->dimensions[1]);
        }
      }
      if (data == nullptr) {  // the general case, with every error message
        const std::string what = absl::StrCat("path of robot ", i);
        FloatInput in = ReadFloats(item, what);
        if (in.shape.size() != 2 || in.shape[1] == 0) {
          throw py::value_error(
              absl::StrCat(what, ": expected shape (T, dof), got shape ", ShapeString(in.shape)));
        }
        dim = static_cast<std::size_t>(in.shape[1]);
        T = static_cast<std::size_t>(in.shape[0]);
        if (absl::Status s = RobotPath::CheckStates(static_cast<int>(dim),
                                                    absl::MakeConstSpan(in.data, in.size));
            !s.ok()) {
          throw py::value_error(absl::StrCat(what, ": ", s.message()));
        }
        data = in.data;
        keep_alive.push_back(std::move(in.array));
      }
      paths.push_back(RobotPath::View(static_cast<int>(dim), absl::MakeConstSpan(data, T * dim)));
      if (check_states && known_robot && static_cast<int>(dim) == team->dimensions()[i]) {
        CheckBounds(static_cast<int>(i), data, T);
      }
    }
    Check(ValidatePathSet(paths, team->dimensions()));
  }

  // Raises ValueError naming the first bad value of robot `robot`'s T
  // states at `data`, if any.
  void CheckBounds(int robot, const float* data, std::size_t T) {
    const ChunkBounds& b = Bounds(static_cast<std::size_t>(robot));
    if (StatesInside(b, data, T * b.dof)) return;
    const absl::Span<const float> all = absl::MakeConstSpan(data, T * b.dof);
    if (absl::Status s = RobotPath::CheckStates(static_cast<int>(b.dof), all); !s.ok()) {
      throw py::value_error(absl::StrCat("path of robot ", robot, ": ", s.message()));
    }
    for (std::size_t t = 0; t < T; ++t) {
      const absl::Status s = team->model(robot).CheckConfiguration(all.subspan(t * b.dof, b.dof));
      if (!s.ok()) {
        throw py::value_error(
            absl::StrCat("path of robot ", robot, ", timestep ", t, ": ", s.message()));
      }
    }
  }
};

// Paths checked once and copied (Team.path_set): the Python form of the
// PathSet a C++ caller builds with RobotPath::FromStates and then validates
// as often as it likes, so that each validation costs only the call.
struct PyPathSet {
  std::shared_ptr<const Team> team;  // the team whose bounds they were checked against
  PathSet paths;
};

// The paths of one call: a PathSet's own (checked again only if it was made
// for another team), or views of the arrays that ViewPaths made, dropped
// when the call returns (or throws), so no RobotPath outlives the arrays it
// reads.
class ScopedPathViews {
 public:
  ScopedPathViews(PyTeam& team, const py::handle& obj, bool check_states = true) : team_(team) {
    if (const PyPathSet* set = CppObject<PyPathSet>(obj); set != nullptr) {
      const PyPathSet& s = *set;
      if (s.team != team_.team) {  // checked against another team's dimensions and bounds
        Check(ValidatePathSet(s.paths, team_.team->dimensions()));
        for (std::size_t i = 0; i < s.paths.size(); ++i) {
          team_.CheckBounds(static_cast<int>(i), s.paths[i].states().data(), s.paths[i].size());
        }
      }
      paths_ = &s.paths;
      return;
    }
    team_.ViewPaths(obj, &team_.scratch, check_states);
    paths_ = &team_.scratch;
  }
  ~ScopedPathViews() {
    team_.scratch.clear();
    team_.keep_alive.clear();
  }
  const PathSet& paths() const { return *paths_; }

 private:
  PyTeam& team_;
  const PathSet* paths_ = nullptr;
};

// A PathSet owning copies of the paths, checked as validate_motion checks
// arrays (shapes, dimensions, finite values, joint bounds).
PyPathSet MakePathSet(PyTeam& team, const py::handle& obj) {
  PyPathSet out{team.team, {}};
  const ScopedPathViews views(team, obj);
  for (const RobotPath& v : views.paths()) {
    // Copies (the arrays may change after this call), already checked by
    // the views.
    out.paths.emplace_back(v.dimension());
    out.paths.back().AppendPath(v);
  }
  return out;
}

MvOptions ReadMvOptions(const std::string& order, const std::string& packing,
                        bool check_environment, bool early_termination) {
  MvOptions o;
  if (order == "combined") {
    o.order = MvOrder::kCombined;
  } else if (order == "hierarchical") {
    o.order = MvOrder::kHierarchical;
  } else {
    throw py::value_error(
        absl::StrCat("unknown MV order '", order, "' (known: combined, hierarchical)"));
  }
  if (packing == "rake") {
    o.packing = Packing::kRake;
  } else if (packing == "linear") {
    o.packing = Packing::kLinear;
  } else {
    throw py::value_error(absl::StrCat("unknown packing '", packing, "' (known: rake, linear)"));
  }
  o.check_environment = check_environment;
  o.early_termination = early_termination;
  return o;
}

// validate_motion and first_conflict: the calls whose own work can take
// less than a microsecond (a motion that collides in its first batch), so
// they are fast methods (fast_method.h), not pybind11 functions.
PyObject* ValidateMotion(PyObject* self, PyObject* const* args, Py_ssize_t nargs,
                         PyObject* kwnames) {
  return CallTranslatingErrors([&]() -> py::object {
    const FastArguments<8> a("validate_motion",
                             {"paths", "backend", "order", "packing", "check_environment",
                              "early_termination", "return_effort", "check_states"},
                             1, args, nargs, kwnames);
    PyTeam& t = SelfAs<PyTeam>(self);
    const MvOptions options = ReadMvOptions(
        a.Get<std::string>(2, "combined"), a.Get<std::string>(3, "rake"), a.Get<bool>(4, true),
        a.Get<bool>(5, true));
    ValidationBackend& b = t.Backend(a.Get<std::string>(1, "vamrmp"));
    const bool return_effort = a.Get<bool>(6, false);
    const ScopedPathViews views(t, a[0], a.Get<bool>(7, true));
    Effort effort;
    const bool valid = Unwrap(b.MotionValidation(views.paths(), options, &effort));
    if (!return_effort) return py::bool_(valid);
    return py::make_tuple(valid, effort.executed, effort.available);
  });
}

PyMethodDef validate_motion_def = {
    "validate_motion", FAST_METHOD(ValidateMotion),
    "validate_motion($self, paths, backend='vamrmp', order='combined', packing='rake', "
    "check_environment=True, early_termination=True, return_effort=False, check_states=True)\n"
    "--\n\n"
    "MotionValidation (Alg. 1) of one float32 path of shape (T_i, dof_i) per robot on the "
    "1/128 time grid (shorter paths are padded with their last state), or of a PathSet "
    "(Team.path_set). True iff no robot hits the environment or itself (if check_environment) "
    "and no two robots collide at any timestep. order: 'combined' | 'hierarchical'; packing: "
    "'rake' | 'linear'. With return_effort, returns (valid, checks executed, checks "
    "available). The arrays are read in place (C-contiguous float32 ones are not copied). "
    "check_states: every value is first checked against the joint bounds (NaN and infinities "
    "raise ValueError too); that pass reads all T x dof values, the main cost of a motion that "
    "fails early. check_states=False skips it, for states known to be good (from plan(), "
    "discretise() or checked before): a bad value then gives an unspecified answer. A "
    "PathSet was checked when it was made and is not checked again."};

PyObject* FirstConflict(PyObject* self, PyObject* const* args, Py_ssize_t nargs,
                        PyObject* kwnames) {
  return CallTranslatingErrors([&]() -> py::object {
    const FastArguments<3> a("first_conflict", {"paths", "backend", "check_states"}, 1, args,
                             nargs, kwnames);
    PyTeam& t = SelfAs<PyTeam>(self);
    ValidationBackend& b = t.Backend(a.Get<std::string>(1, "vamrmp"));
    const ScopedPathViews views(t, a[0], a.Get<bool>(2, true));
    const std::optional<Conflict> c = Unwrap(b.FindFirstConflict(views.paths()));
    return c.has_value() ? py::cast(*c) : py::none();
  });
}

PyMethodDef first_conflict_def = {
    "first_conflict", FAST_METHOD(FirstConflict),
    "first_conflict($self, paths, backend='vamrmp', check_states=True)\n--\n\n"
    "FindFirstConflict (Alg. 2): the earliest robot-robot collision of the paths as a "
    "Conflict(t, robot_i, robot_j), ties to the lowest (i, j), or None. Obstacles are not "
    "checked. Paths and check_states as for validate_motion."};

// A problem as Python holds it: the team (with its backends), start, goal,
// and the scenario family whose tuned planner defaults apply ("" = none).
struct PyProblem {
  std::shared_ptr<PyTeam> team;
  CompositeConfig start, goal;
  std::string family;

  PlanningProblem ToCpp() const { return {team->team, start, goal}; }
};

struct PyScenario {
  Scenario scenario;
  std::shared_ptr<PyTeam> team;
};

py::dict StatsToDict(const PlannerStats& s) {
  py::dict d;
  d["iterations"] = s.iterations;
  d["nodes"] = s.nodes;
  d["wall_seconds"] = s.wall_seconds;
  const PrimitiveStats& p = s.primitives;
  d["mv_calls"] = p.mv_calls;
  d["ffc_calls"] = p.ffc_calls;
  d["prioritized_calls"] = p.prioritized_calls;
  d["robot_motion_calls"] = p.robot_motion_calls;
  d["state_calls"] = p.state_calls;
  d["mv_seconds"] = p.mv_seconds;
  d["ffc_seconds"] = p.ffc_seconds;
  d["prioritized_seconds"] = p.prioritized_seconds;
  d["robot_motion_seconds"] = p.robot_motion_seconds;
  d["state_seconds"] = p.state_seconds;
  d["mv_ffc_seconds"] = p.mv_ffc_seconds();
  d["primitive_seconds"] = p.total_seconds();
  d["effort_executed"] = p.effort.executed;
  d["effort_available"] = p.effort.available;
  return d;
}

struct PyPlanResult {
  bool solved = false;
  std::string status;  // "OK" or the reason
  std::string code;    // absl status code name, e.g. "DEADLINE_EXCEEDED"
  py::list paths;
  py::dict stats;
  std::string planner;
};

// What plan() hands to Planner::Plan: the planner with the problem family's
// tuned parameters and the caller's overrides, the options, the backend
// and the C++ problem. Raises on a bad name, parameter or option.
struct PlanCall {
  std::unique_ptr<Planner> planner;
  PlannerOptions options;
  ValidationBackend* backend = nullptr;
  PlanningProblem problem;

  // Plans with the GIL released.
  PlanResult Run() const {
    py::gil_scoped_release release;
    return planner->Plan(problem, options, *backend);
  }
};

PlanCall MakePlanCall(const PyProblem& problem, const std::string& planner_name,
                      const std::map<std::string, double>& params, uint64_t seed,
                      double time_limit, uint64_t max_iterations,
                      const std::string& backend_name) {
  PlannerParams values;
  if (!problem.family.empty()) values = Unwrap(DefaultPlannerParams(planner_name, problem.family));
  for (const auto& [name, value] : params) values[name] = value;
  PlanCall call;
  call.planner = Unwrap(MakePlanner(planner_name, values));
  call.options.seed = seed;
  call.options.time_limit_seconds = time_limit;
  call.options.max_iterations = max_iterations;
  Check(ValidateOptions(call.options));
  call.backend = &problem.team->Backend(backend_name);
  call.problem = problem.ToCpp();
  return call;
}

PyPlanResult Plan(const PyProblem& problem, const std::string& planner_name,
                  const std::map<std::string, double>& params, uint64_t seed, double time_limit,
                  uint64_t max_iterations, const std::string& backend_name) {
  const PlanCall call =
      MakePlanCall(problem, planner_name, params, seed, time_limit, max_iterations, backend_name);
  const PlanResult r = call.Run();
  // A bad start or goal is the caller's error, raised like every other.
  if (absl::IsInvalidArgument(r.status)) Raise(r.status);
  PyPlanResult out;
  out.solved = r.solved();
  out.status = r.status.ok() ? "OK" : std::string(r.status.message());
  out.code = absl::StatusCodeToString(r.status.code());
  out.paths = PathsToList(r.paths);
  out.stats = StatsToDict(r.stats);
  out.planner = planner_name;
  return out;
}

void DefineModule(py::module_& m) {
  m.doc() =
      "VA-MRMP: vector-accelerated multi-robot motion planning (SIMD sphere collision checking, "
      "MotionValidation, FindFirstConflict and planners), on numpy float32 arrays.";

  py::class_<RobotModel>(m, "RobotModel",
                         "A robot model: dimension, joint bounds and collision spheres. Made by "
                         "load_robot(), panda(), ur5(), mobile_sphere() or flying_sphere().")
      .def_property_readonly("name", &RobotModel::name, "The model's name.")
      .def_property_readonly("dof", &RobotModel::dof, "Degrees of freedom.")
      .def_property_readonly(
          "joint_names", [](const RobotModel& r) { return r.description().joint_names; },
          "The joint (C-space coordinate) names, in order.")
      .def_property_readonly("num_spheres", &RobotModel::num_spheres,
                             "Number of collision spheres.")
      .def_property_readonly(
          "lower",
          [](const RobotModel& r) {
            return ToArray(r.description().lower, {(py::ssize_t)r.dof()});
          },
          "Lower joint (C-space) bounds, float32 array of shape (dof,).")
      .def_property_readonly(
          "upper",
          [](const RobotModel& r) {
            return ToArray(r.description().upper, {(py::ssize_t)r.dof()});
          },
          "Upper joint (C-space) bounds, float32 array of shape (dof,).")
      .def_property_readonly(
          "radii",
          [](const RobotModel& r) {
            return ToArray(std::vector<float>(r.layout().sphere_radius,
                                              r.layout().sphere_radius + r.num_spheres()),
                           {(py::ssize_t)r.num_spheres()});
          },
          "Radii of the collision spheres, float32 array of shape (num_spheres,).")
      .def_property_readonly(
          "reach",
          [](const RobotModel& r) {
            const Sphere& b = r.reach();
            return py::make_tuple(ToArray({b.center.x, b.center.y, b.center.z}, {3}), b.radius);
          },
          "(center, radius): a ball in the base frame holding every collision sphere in every "
          "configuration within the joint bounds (RobotModel::reach); a team checks only the "
          "obstacles that touch it.")
      .def(
          "check_configuration",
          [](const RobotModel& r, const py::handle& q) {
            Check(r.CheckConfiguration(ReadConfiguration(q, "q")));
          },
          py::arg("q"),
          "Raises ValueError unless q has dof finite values within the joint bounds "
          "(RobotModel::CheckConfiguration).")
      .def("__repr__", [](const RobotModel& r) {
        return absl::StrCat("<vamrmp.RobotModel ", r.name(), ": ", r.dof(), " dof, ",
                            r.num_spheres(), " spheres>");
      });

  m.def(
      "panda",
      [](const std::string& spheres) {
        return Unwrap(PandaModelOrError(Unwrap(ParsePandaSpheres(spheres))));
      },
      py::arg("spheres") = PandaSpheresName(PandaSpheres::kVamp59),
      "The Franka Emika Panda (7 DOF) from its descriptions in third_party/robots/panda. "
      "spheres: 'vamp59' (VAMP's 59-sphere model, the default, as the paper), 'own50' (our "
      "earlier 50-sphere model) or 'covering' (spheres that cover Franka's meshes). Raises if "
      "its data files are not found (set VAMRMP_ROBOTS_DIR to a copy of third_party/robots).");
  m.def(
      "ur5", [] { return Unwrap(LoadUr5()); },
      "The Universal Robots UR5 with a Robotiq 85 gripper (6 DOF; MotionBenchMaker's, from "
      "third_party/robots/ur5), planning group 'manipulator'. Raises as panda() does.");
  m.def(
      "robot_data_path",
      [](const std::string& relative) {
        absl::StatusOr<std::string> path = RobotDataPath(relative);
        if (!path.ok()) throw py::value_error(std::string(path.status().message()));
        return *std::move(path);
      },
      py::arg("relative"),
      "The path of a robot description file shipped with VA-MRMP (third_party/robots), e.g. "
      "robot_data_path('ur5/ur5.urdf'), for load_robot(). Raises ValueError naming every "
      "place looked in if it is not there.");
  m.def(
      "load_robot",
      [](const std::string& urdf, const std::string& spheres_urdf, const std::string& srdf,
         const std::string& group, const std::string& base_link, const std::string& tip_link,
         const std::string& name, int max_group_spheres) {
        RobotFiles f;
        f.urdf = urdf;
        f.spheres_urdf = spheres_urdf;
        f.srdf = srdf;
        f.group = group;
        f.base_link = base_link;
        f.tip_link = tip_link;
        f.name = name;
        f.max_group_spheres = max_group_spheres;
        absl::StatusOr<RobotModel> model = LoadRobotModel(f);
        // Every failure of the loader is about the files it was given (a
        // missing or malformed file, an unknown link or group, a bad value),
        // and its message names the file and what is wrong there.
        if (!model.ok()) throw py::value_error(std::string(model.status().message()));
        return *std::move(model);
      },
      py::arg("urdf"), py::arg("spheres_urdf") = "", py::arg("srdf") = "",
      py::arg("group") = "", py::arg("base_link") = "", py::arg("tip_link") = "",
      py::arg("name") = "", py::arg("max_group_spheres") = kDefaultMaxGroupSpheres,
      "A robot model from its descriptions (robots/robot_loader.h): the URDF (kinematics, "
      "joint limits), a spherized URDF with the collision spheres (empty: the URDF's own "
      "<collision><sphere>s) and optionally an SRDF (disabled collision pairs, groups). The "
      "planning joints: the SRDF group `group`, or the chain base_link -> tip_link, or neither "
      "(the URDF's root to its deepest chain). Revolute, continuous, prismatic, fixed and mimic "
      "joints. Raises ValueError naming the file and the link, joint or value at fault.");
  m.def(
      "mobile_sphere",
      [](float radius, std::array<float, 2> lower, std::array<float, 2> upper) {
        return Unwrap(MobileSphereModel(radius, lower, upper));
      },
      py::arg("radius"), py::arg("lower") = std::array<float, 2>{-5.0f, -5.0f},
      py::arg("upper") = std::array<float, 2>{5.0f, 5.0f},
      "A mobile disc robot in the plane: q = (x, y), one sphere of `radius` at (x, y, 0).");
  m.def(
      "flying_sphere",
      [](float radius, std::array<float, 3> lower, std::array<float, 3> upper) {
        return Unwrap(FlyingSphereModel(radius, lower, upper));
      },
      py::arg("radius"), py::arg("lower") = std::array<float, 3>{-2.0f, -0.35f, 0.2f},
      py::arg("upper") = std::array<float, 3>{2.0f, 0.35f, 1.0f},
      "A flying sphere: q = (x, y, z), one sphere of `radius` at q.");

  py::class_<Mount>(m, "Mount", "Where a robot's base stands in the world (X_WB).")
      .def(py::init<>(), "The identity: base frame = world frame.")
      .def_static(
          "floor",
          [](const py::handle& p, float yaw) {
            return Mount::Floor(ReadVector3(p, "position"), yaw);
          },
          py::arg("position"), py::arg("yaw") = 0.0f,
          "Base origin at `position`, base z up, base x rotated by `yaw` (radians) about z.")
      .def_static(
          "ceiling",
          [](const py::handle& p, float yaw) {
            return Mount::Ceiling(ReadVector3(p, "position"), yaw);
          },
          py::arg("position"), py::arg("yaw") = 0.0f,
          "Hanging from a ceiling at `position`: base z = world -z, base x = (cos yaw, sin yaw, "
          "0).")
      .def_static(
          "from_pose",
          [](const py::handle& R, const py::handle& p) {
            return Unwrap(
                Mount::FromPose(Pose(ReadRotation(R, "rotation"), ReadVector3(p, "translation"))));
          },
          py::arg("rotation"), py::arg("translation"),
          "Any rigid pose: a 3 x 3 rotation (orthonormal, det +1) and a translation.")
      .def_property_readonly(
          "pose", [](const Mount& mt) { return PoseToTuple(mt.X_WB()); },
          "(rotation 3 x 3, translation (3,)) of the base in the world, float32.");

  py::class_<Environment>(
      m, "Environment",
      "Static obstacles: spheres, capsules, cylinders and boxes, in the world "
      "frame. Each add_* validates the shape (ValueError with the C++ message).")
      .def(py::init<>(), "An empty environment.")
      .def(
          "add_sphere",
          [](Environment& e, const py::handle& c, float r) {
            Check(e.AddSphere({ReadVector3(c, "center"), r}));
          },
          py::arg("center"), py::arg("radius"), "Adds a solid ball.")
      .def(
          "add_capsule",
          [](Environment& e, const py::handle& p0, const py::handle& p1, float r) {
            Check(e.AddCapsule({ReadVector3(p0, "p0"), ReadVector3(p1, "p1"), r}));
          },
          py::arg("p0"), py::arg("p1"), py::arg("radius"),
          "Adds a capsule: all points within `radius` of the segment p0-p1.")
      .def(
          "add_cylinder",
          [](Environment& e, const py::handle& p0, const py::handle& p1, float r) {
            Check(e.AddCylinder({ReadVector3(p0, "p0"), ReadVector3(p1, "p1"), r}));
          },
          py::arg("p0"), py::arg("p1"), py::arg("radius"),
          "Adds a cylinder with flat caps on the axis p0-p1 (p0 != p1).")
      .def(
          "add_box",
          [](Environment& e, const py::handle& center, const py::handle& half_extents,
             const py::object& rotation) {
            const Rotation3 R =
                rotation.is_none() ? Rotation3::Identity() : ReadRotation(rotation, "rotation");
            Check(e.AddCuboid({Pose(R, ReadVector3(center, "center")),
                               ReadVector3(half_extents, "half_extents")}));
          },
          py::arg("center"), py::arg("half_extents"), py::arg("rotation") = py::none(),
          "Adds an oriented box: |x| <= half_extents in its own frame, placed at `center` with "
          "an optional 3 x 3 `rotation` (default: axis-aligned).")
      .def("__len__", &Environment::size, "Number of obstacles.")
      .def(
          "obstacles",
          [](const Environment& e) {
            py::list out;
            auto v = [](const Vector3& p) { return ToArray({p.x, p.y, p.z}, {3}); };
            for (const Sphere& s : e.spheres()) {
              out.append(py::dict(py::arg("type") = "sphere", py::arg("center") = v(s.center),
                                  py::arg("radius") = s.radius));
            }
            for (const Capsule& c : e.capsules()) {
              out.append(py::dict(py::arg("type") = "capsule", py::arg("p0") = v(c.p0),
                                  py::arg("p1") = v(c.p1), py::arg("radius") = c.radius));
            }
            for (const Cylinder& c : e.cylinders()) {
              out.append(py::dict(py::arg("type") = "cylinder", py::arg("p0") = v(c.p0),
                                  py::arg("p1") = v(c.p1), py::arg("radius") = c.radius));
            }
            for (const Cuboid& c : e.cuboids()) {
              py::tuple pose = PoseToTuple(c.X_WC);
              out.append(py::dict(py::arg("type") = "box", py::arg("rotation") = pose[0],
                                  py::arg("center") = pose[1],
                                  py::arg("half_extents") = v(c.half_extents)));
            }
            return out;
          },
          "The obstacles as a list of dicts (type, geometry), spheres first, then capsules, "
          "cylinders and boxes.");

  py::class_<Conflict>(m, "Conflict",
                       "The earliest robot-robot collision: timestep t, robots i < j.")
      .def_readonly("t", &Conflict::t, "The timestep.")
      .def_readonly("robot_i", &Conflict::robot_i, "The lower robot index.")
      .def_readonly("robot_j", &Conflict::robot_j, "The higher robot index.")
      .def("__eq__", [](const Conflict& a, const Conflict& b) { return a == b; })
      .def("__repr__", [](const Conflict& c) {
        return absl::StrCat("Conflict(t=", c.t, ", robot_i=", c.robot_i, ", robot_j=", c.robot_j,
                            ")");
      });

  py::class_<PyPathSet>(m, "PathSet",
                        "Paths checked once and copied: made by Team.path_set(paths). "
                        "Another team's validation calls check it again against their own "
                        "robots.")
      .def("__len__", [](const PyPathSet& s) { return s.paths.size(); }, "Number of robots.")
      .def_property_readonly(
          "paths", [](const PyPathSet& s) { return PathsToList(s.paths); },
          "Copies of the paths, one (T_i, dof_i) float32 array per robot.")
      .def_property_readonly(
          "timesteps", [](const PyPathSet& s) { return MaxTimesteps(s.paths); },
          "The longest path's number of states.")
      .def("__repr__", [](const PyPathSet& s) {
        return absl::StrCat("PathSet(", s.paths.size(), " robots, ", MaxTimesteps(s.paths),
                            " timesteps)");
      });

  py::class_<PyTeam, std::shared_ptr<PyTeam>>(
      m, "Team",
      "Robots sharing a workspace: (model, mount) pairs and the static environment. Validation "
      "calls take backend='vamrmp' (SIMD), 'ss' (scalar spheres, same answers) or 'fcl' (meshes).")
      .def(py::init([](const std::vector<std::pair<RobotModel, Mount>>& robots,
                       const Environment& environment) {
             std::vector<TeamMember> members;
             for (const auto& [model, mount] : robots) members.push_back({model, mount});
             auto t = std::make_shared<PyTeam>();
             t->team = Unwrap(Team::Create(std::move(members), environment));
             return t;
           }),
           py::arg("robots"), py::arg("environment") = Environment(),
           "A team from a list of (RobotModel, Mount) pairs and an Environment.")
      .def(
          "__len__", [](const PyTeam& t) { return t.team->size(); }, "Number of robots.")
      .def_property_readonly(
          "dimensions", [](const PyTeam& t) { return t.team->dimensions(); },
          "Degrees of freedom of every robot, in team order.")
      .def(
          "robot",
          [](const PyTeam& t, int i) {
            t.CheckRobot(i);
            return t.team->model(i);
          },
          py::arg("i"), "The model of robot i.")
      .def(
          "mount",
          [](const PyTeam& t, int i) {
            t.CheckRobot(i);
            return t.team->mount(i);
          },
          py::arg("i"), "The mount (base pose) of robot i.")
      .def_property_readonly(
          "environment", [](const PyTeam& t) { return t.team->world(); },
          "The obstacles, in the world frame.")
      .def(
          "fk",
          [](const PyTeam& t, int robot, const py::handle& q_obj) {
            t.CheckRobot(robot);
            const RobotModel& model = t.team->model(robot);
            const Mount& mount = t.team->mount(robot);
            FloatInput in = ReadFloats(q_obj, "q");
            const bool single = in.shape.size() == 1;
            if (single) in.shape.insert(in.shape.begin(), 1);
            if (in.shape.size() != 2) {
              throw py::value_error(absl::StrCat("q: expected shape (dof,) or (N, dof), got shape ",
                                                 ShapeString(in.shape)));
            }
            const std::size_t n = in.shape[0], dof = in.shape[1];
            for (std::size_t k = 0; k < n; ++k) {
              const absl::Status s =
                  model.CheckConfiguration(absl::MakeConstSpan(in.data + k * dof, dof));
              if (!s.ok()) {
                throw py::value_error(single ? std::string(s.message())
                                             : absl::StrCat("q[", k, "]: ", s.message()));
              }
            }
            const std::size_t S = model.num_spheres();
            const std::vector<float> centers =
                WorldSphereCenters(model, mount, absl::MakeConstSpan(in.data, n * dof));
            std::vector<py::ssize_t> shape = {(py::ssize_t)n, (py::ssize_t)S, 3};
            if (single) shape.erase(shape.begin());
            return py::make_tuple(ToArray(centers, shape),
                                  ToArray(std::vector<float>(model.layout().sphere_radius,
                                                             model.layout().sphere_radius + S),
                                          {(py::ssize_t)S}));
          },
          py::arg("robot"), py::arg("q"),
          "Forward kinematics of robot `robot` (batched SIMD): q of shape (dof,) or (N, dof), "
          "float32. Returns (centers, radii): sphere centres in the world frame, shape (S, 3) or "
          "(N, S, 3), and radii, shape (S,).")
      .def(
          "state_valid",
          [](PyTeam& t, int robot, const py::handle& q, const std::string& backend) {
            t.CheckRobot(robot);
            const std::vector<float> v = ReadConfiguration(q, "q");
            Check(t.team->model(robot).CheckConfiguration(v));
            return Unwrap(t.Backend(backend).StateValid(robot, v));
          },
          py::arg("robot"), py::arg("q"), py::arg("backend") = "vamrmp",
          "True iff robot `robot` at configuration q is free of the environment and itself.")
      .def(
          "validate",
          [](PyTeam& t, const py::handle& config, const std::string& backend) {
            const CompositeConfig q = ReadComposite(config, "configuration");
            Check(t.team->CheckComposite(q));
            PathSet paths;
            for (const std::vector<float>& qi : q) {
              paths.push_back(Unwrap(RobotPath::FromStates(static_cast<int>(qi.size()), qi)));
            }
            return Unwrap(t.Backend(backend).MotionValidation(paths));
          },
          py::arg("configuration"), py::arg("backend") = "vamrmp",
          "True iff the composite configuration (one (dof,) array per robot) is valid: every "
          "robot free of the environment and itself, and no two robots in contact.")
      .def(
          "_cpp_motion_validation_seconds",
          [](PyTeam& t, const py::handle& paths_obj, bool early_termination, int calls) {
            if (calls < 1) throw py::value_error("calls must be positive");
            MvOptions options;
            options.early_termination = early_termination;
            ValidationBackend& b = t.Backend("vamrmp");
            const PathSet paths = MakePathSet(t, paths_obj).paths;  // as a C++ caller holds them
            Unwrap(b.MotionValidation(paths, options));  // warm-up
            const auto start = std::chrono::steady_clock::now();
            for (int k = 0; k < calls; ++k) Unwrap(b.MotionValidation(paths, options));
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                       .count() /
                   calls;
          },
          py::arg("paths"), py::arg("early_termination") = true, py::arg("calls") = 1,
          "Benchmark support (//python:overhead_benchmark): seconds per call of the C++ "
          "MotionValidation ('vamrmp' backend, default options but early_termination) on these "
          "paths, copied once into a PathSet, over `calls` calls in this process, so Python and "
          "C++ are timed side by side under the same load.")
      .def(
          "certify",
          [](PyTeam& t, const py::handle& paths_obj) {
            if (t.certifier == nullptr) {
              t.certifier = std::make_unique<MeshCertifier>(Unwrap(MeshCertifier::Create(t.team)));
            }
            const ScopedPathViews views(t, paths_obj);
            const MeshCertificate c = Unwrap(t.certifier->Certify(views.paths()));
            return py::make_tuple(c.mesh_valid, c.ToString());
          },
          py::arg("paths"),
          "Certifies a (sphere-valid) solution on the robots' collision meshes: FCL's exhaustive "
          "MotionValidation at the same timesteps (primitives/baselines/mesh_certifier.h; "
          "obstacles checked exactly, robots without meshes as their spheres). Returns "
          "(mesh_valid, report); the report says which robots collide and the first "
          "robot-robot contact. Paths as for validate_motion.")
      .def(
          "discretise",
          [](const PyTeam& t, const py::handle& a, const py::handle& b) {
            const CompositeConfig qa = ReadComposite(a, "q_a"), qb = ReadComposite(b, "q_b");
            Check(t.team->CheckComposite(qa));
            Check(t.team->CheckComposite(qb));
            return PathsToList(Unwrap(DiscretiseCompositeMotion(qa, qb)));
          },
          py::arg("q_a"), py::arg("q_b"),
          "The composite straight-line motion q_a -> q_b on the 1/128 time grid "
          "(DiscretiseCompositeMotion): one (T + 1, dof) float32 array per robot.")
      .def("path_set", &MakePathSet, py::arg("paths"),
           "A PathSet: copies of the paths (one (T_i, dof_i) array per robot), checked once as "
           "validate_motion checks arrays. validate_motion, first_conflict, certify, "
           "check_solution and save_html take it wherever they take paths, and do not check it "
           "again, as a C++ PathSet is checked once when it is built: for paths validated more "
           "than once, e.g. with several backends or options.");
  AddFastMethod(m.attr("Team"), &validate_motion_def);
  AddFastMethod(m.attr("Team"), &first_conflict_def);

  py::class_<PyProblem>(m, "Problem",
                        "A planning problem: a team, a composite start and goal, and the "
                        "scenario family whose tuned planner parameters plan() starts from.")
      .def(py::init([](std::shared_ptr<PyTeam> team, const py::handle& start,
                       const py::handle& goal, const std::string& family) {
             PyProblem p{std::move(team), ReadComposite(start, "start"),
                         ReadComposite(goal, "goal"), family};
             Check(p.team->team->CheckComposite(p.start));
             Check(p.team->team->CheckComposite(p.goal));
             return p;
           }),
           py::arg("team"), py::arg("start"), py::arg("goal"), py::arg("family") = "",
           "start and goal: one (dof,) float32 configuration per robot. family: '' (the "
           "planner's own defaults) or 'cage' | 'cross' | 'hetero'.")
      .def_readonly("team", &PyProblem::team, "The team.")
      .def_property_readonly(
          "start", [](const PyProblem& p) { return CompositeToList(p.start); },
          "The start, one (dof,) array per robot.")
      .def_property_readonly(
          "goal", [](const PyProblem& p) { return CompositeToList(p.goal); },
          "The goal, one (dof,) array per robot.")
      .def_readonly("family", &PyProblem::family, "The scenario family ('' if none).");

  py::class_<PyScenario>(m, "Scenario",
                         "A built-in scenario (Panda cage, mobile cross, heterogeneous): the team "
                         "and a seeded sampler of valid tasks.")
      .def_property_readonly(
          "label", [](const PyScenario& s) { return s.scenario.label; },
          "e.g. 'cage-4', 'cage-8-empty', 'cross-16', 'hetero-4+8'.")
      .def_property_readonly(
          "family", [](const PyScenario& s) { return s.scenario.spec.name; },
          "'cage', 'cross' or 'hetero'.")
      .def_readonly("team", &PyScenario::team, "The team (robots, mounts, obstacles).")
      .def(
          "task",
          [](const PyScenario& s, uint64_t seed) {
            Task task = Unwrap(SampleTask(s.scenario, seed));
            return PyProblem{s.team, std::move(task.start), std::move(task.goal),
                             s.scenario.spec.name};
          },
          py::arg("seed"),
          "A Problem with a valid start and goal sampled deterministically from `seed` "
          "(SampleTask).");

  m.def(
      "scenario",
      [](const std::string& label) {
        PyScenario s;
        const ScenarioSpec spec = Unwrap(ParseScenarioLabel(label));
        // The Pandas are loaded once and a missing file would stop the
        // process inside MakeScenario: raise the loader's error first.
        if (spec.name != "cross") Unwrap(PandaModelOrError(spec.panda_spheres));
        s.scenario = Unwrap(MakeScenario(spec));
        s.team = std::make_shared<PyTeam>();
        s.team->team = s.scenario.team;
        return s;
      },
      py::arg("label"),
      "The built-in scenario of a label (ParseScenarioLabel + MakeScenario): 'cage-4', "
      "'cage-8-empty', 'cross-16', 'hetero-4', ...");

  py::class_<PyPlanResult>(m, "PlanResult", "What plan() returns.")
      .def_readonly("solved", &PyPlanResult::solved, "True iff paths hold a solution.")
      .def_readonly("status", &PyPlanResult::status, "'OK' or why it failed.")
      .def_readonly("code", &PyPlanResult::code,
                    "The status code: 'OK', 'DEADLINE_EXCEEDED', 'RESOURCE_EXHAUSTED', ...")
      .def_readonly("paths", &PyPlanResult::paths,
                    "One (T, dof) float32 array per robot on the 1/128 grid, all of one length.")
      .def_readonly("stats", &PyPlanResult::stats,
                    "Iterations, nodes, wall_seconds and per-primitive calls and seconds.")
      .def_readonly("planner", &PyPlanResult::planner, "The planner's registry name.")
      .def("__bool__", [](const PyPlanResult& r) { return r.solved; })
      .def("__repr__", [](const PyPlanResult& r) {
        return absl::StrCat("<vamrmp.PlanResult ", r.planner, ": ", r.status, ">");
      });

  m.def("plan", &Plan, py::arg("problem"), py::arg("planner") = "composite_rrt_connect",
        py::arg("params") = std::map<std::string, double>{}, py::arg("seed") = 1,
        py::arg("time_limit") = 10.0, py::arg("max_iterations") = 0, py::arg("backend") = "vamrmp",
        "Plans with a registered planner (see planners()). params: {name: value} over the "
        "problem family's tuned defaults (planner_parameters(name) lists the names). seed and "
        "time_limit (seconds) as PlannerOptions; max_iterations 0 = unlimited. A bad planner, "
        "parameter, start or goal raises ValueError; a failed search returns solved=False with "
        "the reason. The GIL is released while planning.");
  m.def(
      "_cpp_plan_seconds",
      [](const PyProblem& problem, const std::string& planner_name, uint64_t seed,
         double time_limit) {
        // What plan() does before and after the search stays out of the
        // clock: this is the C++ call a C++ user makes.
        const PlanCall call = MakePlanCall(problem, planner_name, {}, seed, time_limit,
                                           /*max_iterations=*/0, "vamrmp");
        const auto start = std::chrono::steady_clock::now();
        const PlanResult r = call.Run();
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return py::make_tuple(s, r.stats.iterations);
      },
      py::arg("problem"), py::arg("planner"), py::arg("seed"), py::arg("time_limit"),
      "Benchmark support (//python:overhead_benchmark): (seconds, iterations) of one C++ "
      "Plan() call in this process, on the problem's cached vamrmp backend, as plan() makes it.");
  m.def("planners", &PlannerNames, "The registered planners' names.");
  m.def(
      "planner_parameters",
      [](const std::string& name) { return Unwrap(FindPlanner(name))->parameters; },
      py::arg("name"), "The parameter names planner `name` accepts.");
  m.def(
      "default_planner_params",
      [](const std::string& name, const std::string& family) {
        return Unwrap(DefaultPlannerParams(name, family));
      },
      py::arg("name"), py::arg("family"),
      "The planner's tuned parameters for a scenario family ('cage', 'cross', 'hetero').");
  m.def(
      "check_solution",
      [](const PyProblem& problem, const py::handle& paths_obj, const std::string& backend) {
        ValidationBackend& b = problem.team->Backend(backend);
        const ScopedPathViews views(*problem.team, paths_obj);
        Check(CheckSolution(problem.ToCpp(), views.paths(), b));
        return true;
      },
      py::arg("problem"), py::arg("paths"), py::arg("backend") = "ss",
      "Independent check of a solution (CheckSolution): endpoints, the 1/128 speed rule, bounds "
      "and exhaustive collision checks with `backend` (default the scalar 'ss'). Returns True, "
      "or raises ValueError saying what is wrong, where.");
  m.def(
      "save_html",
      [](const std::string& file, const py::object& team_or_problem, const py::handle& paths_obj,
         const std::string& title, const std::string& description) {
        std::shared_ptr<PyTeam> team;
        if (py::isinstance<PyProblem>(team_or_problem)) {
          team = team_or_problem.cast<const PyProblem&>().team;
        } else if (py::isinstance<PyTeam>(team_or_problem)) {
          team = team_or_problem.cast<std::shared_ptr<PyTeam>>();
        } else {
          throw py::type_error("save_html: expected a Team or a Problem as the second argument");
        }
        SolutionPageOptions options;
        options.title = title;
        options.description = description;
        const ScopedPathViews views(*team, paths_obj);
        Check(WriteSolutionPage(file, team->team, views.paths(), options));
        return file;
      },
      py::arg("file"), py::arg("team"), py::arg("paths"), py::arg("title") = "VA-MRMP solution",
      py::arg("description") = "",
      "Writes a self-contained HTML page of the paths (one (T_i, dof_i) float32 array per robot, "
      "as validate_motion takes them, e.g. PlanResult.paths) to `file` and returns `file`. team: "
      "a Team or a Problem. The page inlines three.js and opens from file:// with no server or "
      "network: every robot drawn in its own colour as its collision meshes (where its model "
      "has them) and its collision spheres, the obstacles, a "
      "timeline slider with play/pause, #frame=N in the URL, and the first robot-robot conflict "
      "(first_conflict) of an invalid path set named, marked on the timeline and drawn red. "
      "A browser without WebGL shows a message saying so. Example:\n\n"
      "    vamrmp.save_html('cage.html', problem, result.paths, title='cage-4, seed 1')\n\n"
      "Bad paths raise ValueError as in validate_motion; a file that cannot be written raises "
      "RuntimeError naming it.");
  m.def("validation_backends", &ValidationBackendNames,
        "The validation backends' names ('vamrmp', 'ss', 'fcl').");
}

}  // namespace
}  // namespace python_internal
}  // namespace vamrmp

PYBIND11_MODULE(_vamrmp, m) { vamrmp::python_internal::DefineModule(m); }
