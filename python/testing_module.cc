// `_vamrmp_testing`: the C++ scalar references the Python tests compare the
// module against (test-only: not part of the package or the wheel).
//
//   import _vamrmp_testing
//   centers_B = _vamrmp_testing.panda_spheres_scalar(q)   # (S, 3), base frame
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <vector>

#include "geometry/pose.h"
#include "robots/panda.h"
#include "robots/scalar_kinematics.h"

namespace py = pybind11;

namespace vamrmp {
namespace python_internal {
namespace {

// The Panda's scalar FK (RobotSpheresScalar: no SIMD; the scalar sin/cos
// that give the bits of the kernels) for one float32 configuration of 7 values: sphere centres in
// the base frame.
py::array_t<float> PandaSpheresScalarPy(
    py::array_t<float, py::array::c_style | py::array::forcecast> q) {
  if (q.ndim() != 1 || q.shape(0) != static_cast<py::ssize_t>(kPandaDof)) {
    throw std::invalid_argument("q: expected 7 values");
  }
  const RobotModel panda = PandaModel();
  std::vector<Vector3> spheres(panda.num_spheres()), groups(panda.num_groups());
  RobotSpheresScalar(panda, q.data(), spheres.data(), groups.data());
  py::array_t<float> out({static_cast<py::ssize_t>(spheres.size()), py::ssize_t{3}});
  float* o = out.mutable_data();
  for (const Vector3& p : spheres) {
    *o++ = p.x;
    *o++ = p.y;
    *o++ = p.z;
  }
  return out;
}

}  // namespace
}  // namespace python_internal
}  // namespace vamrmp

PYBIND11_MODULE(_vamrmp_testing, m) {
  m.doc() = "Scalar C++ references for the vamrmp module's tests.";
  m.def("panda_spheres_scalar", &vamrmp::python_internal::PandaSpheresScalarPy, py::arg("q"),
        "The Panda's scalar reference FK: sphere centres (S, 3) in the base frame.");
}
