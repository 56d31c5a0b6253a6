// Methods of a pybind11 class called without pybind11's dispatcher, for the
// calls whose own work can take less than a microsecond. validate_motion of
// a motion that collides in its first batch takes 0.37 us in C++; through
// pybind11 2.10 the same call took 0.87 us with its eight parameters left at
// their defaults and 0.45 us more per keyword argument (it copies the
// keyword dict and looks every parameter up by name). As a METH_FASTCALL
// method (Python's vectorcall convention: the arguments as an array, keyword
// names as a tuple) it takes 0.53 us. Everything else keeps pybind11: its
// declarations are easier to read and its cost does not matter there.
//
//   PyObject* Fn(PyObject* self, PyObject* const* args, Py_ssize_t nargs,
//                PyObject* kwnames) {
//     return CallTranslatingErrors([&] {
//       const FastArguments<2> a("fn", {"x", "flag"}, 1, args, nargs, kwnames);
//       return Compute(SelfAs<Thing>(self), a[0], a.Get<bool>(1, true));
//     });
//   }
//   PyMethodDef def = {"fn", FAST_METHOD(Fn), "fn($self, x, flag=True)\n--\n\n..."};
//   AddFastMethod(thing_class, &def);
#ifndef VAMRMP_PYTHON_FAST_METHOD_H_
#define VAMRMP_PYTHON_FAST_METHOD_H_

#include <pybind11/pybind11.h>

#include <array>
#include <cstddef>
#include <exception>
#include <new>
#include <string>
#include <type_traits>

#include "absl/strings/str_cat.h"

namespace vamrmp {
namespace python_internal {

namespace py = pybind11;

// The function pointer and flags of a PyMethodDef for a function with the
// signature above.
#define FAST_METHOD(fn)                                                         \
  reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&(fn))), \
      METH_FASTCALL | METH_KEYWORDS

// The arguments of one call bound to the method's N parameter names as
// Python binds them: positional ones first, then keywords. A parameter not
// given is a null handle (the method applies its default).
template <std::size_t N>
class FastArguments {
 public:
  // Raises TypeError, naming the method, for too many positional arguments,
  // an unknown keyword, a parameter given twice, or one of the first
  // `required` parameters missing.
  FastArguments(const char* method, const std::array<const char*, N>& names,
                std::size_t required, PyObject* const* args, Py_ssize_t nargs,
                PyObject* kwnames)
      : method_(method), names_(names) {
    if (static_cast<std::size_t>(nargs) > N) {
      throw py::type_error(absl::StrCat(method, "() takes at most ", N, " arguments (", nargs,
                                        " given)"));
    }
    for (Py_ssize_t i = 0; i < nargs; ++i) values_[i] = args[i];
    const Py_ssize_t keywords = kwnames == nullptr ? 0 : PyTuple_GET_SIZE(kwnames);
    for (Py_ssize_t k = 0; k < keywords; ++k) {
      PyObject* name = PyTuple_GET_ITEM(kwnames, k);
      std::size_t i = 0;
      while (i < N && PyUnicode_CompareWithASCIIString(name, names[i]) != 0) ++i;
      if (i == N) {
        throw py::type_error(absl::StrCat(method, "() got an unexpected keyword argument '",
                                          py::str(name).cast<std::string>(), "'"));
      }
      if (values_[i] != nullptr) {
        throw py::type_error(
            absl::StrCat(method, "() got multiple values for argument '", names[i], "'"));
      }
      values_[i] = args[nargs + k];
    }
    for (std::size_t i = 0; i < required; ++i) {
      if (values_[i] == nullptr) {
        throw py::type_error(
            absl::StrCat(method, "() missing required argument '", names[i], "'"));
      }
    }
  }

  py::handle operator[](std::size_t i) const { return values_[i]; }

  // Argument i as a bool (True, False or a numpy bool; nothing else is
  // taken for one) or a std::string (str), or `fallback` if it was not
  // given; any other value raises TypeError naming the parameter.
  template <typename T>
  T Get(std::size_t i, T fallback) const {
    static_assert(std::is_same_v<T, bool> || std::is_same_v<T, std::string>);
    if (values_[i] == nullptr) return fallback;
    py::detail::make_caster<T> caster;
    if (!caster.load(values_[i], /*convert=*/false)) {
      throw py::type_error(absl::StrCat(method_, "(): ", names_[i], " must be ",
                                        std::is_same_v<T, bool> ? "a bool" : "a str", ", not ",
                                        Py_TYPE(values_[i])->tp_name));
    }
    return py::detail::cast_op<T>(std::move(caster));
  }

 private:
  const char* method_;
  std::array<const char*, N> names_;
  std::array<PyObject*, N> values_ = {};
};

// The C++ object of registered class T that `obj` holds, or nullptr if obj
// is not an instance of T's Python class (or of a subclass). Cheaper than
// pybind11's caster: the type's record is looked up once (the caster hashes
// the type's name on every call), and an object of another type is turned
// away by its type alone (the caster looks for an attribute on it and
// builds, then drops, an AttributeError).
template <typename T>
T* CppObject(py::handle obj) {
  static const py::detail::type_info* const info = py::detail::get_type_info(typeid(T));
  if (info == nullptr || !PyObject_TypeCheck(obj.ptr(), info->type)) return nullptr;
  py::detail::type_caster_generic caster(info);
  if (!caster.load(obj, /*convert=*/false)) return nullptr;
  return static_cast<T*>(caster.value);
}

// `self` of a method of registered class T (a method descriptor guarantees
// its type; an instance whose __init__ never ran holds no object).
template <typename T>
T& SelfAs(PyObject* self) {
  T* object = CppObject<T>(self);
  if (object == nullptr) {
    throw py::type_error(absl::StrCat("expected an initialised ", py::type_id<T>(), " as self"));
  }
  return *object;
}

// body()'s result (a py::object) as a new reference, or nullptr with the
// Python exception set that pybind11's dispatcher would set for what it
// threw (py::value_error -> ValueError, ..., other std::exception ->
// RuntimeError).
template <typename F>
PyObject* CallTranslatingErrors(F&& body) {
  try {
    return body().release().ptr();
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (py::builtin_exception& e) {
    e.set_error();
  } catch (const std::bad_alloc&) {
    PyErr_NoMemory();
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
  return nullptr;
}

// Adds `def` to the class as a method. `def` must outlive the module (a
// static): CPython keeps the pointer.
inline void AddFastMethod(py::handle cls, PyMethodDef* def) {
  PyObject* descr = PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(cls.ptr()), def);
  if (descr == nullptr) throw py::error_already_set();
  py::setattr(cls, def->ml_name, py::reinterpret_steal<py::object>(descr));
}

}  // namespace python_internal
}  // namespace vamrmp

#endif  // VAMRMP_PYTHON_FAST_METHOD_H_
