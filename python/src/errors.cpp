// C++ exceptions to Python's at the module boundary: bad input (fingergait::InputError, and
// the PNG writer's PngError, which the CLI reports the same way) becomes
// fingergait.InputError, a ValueError carrying the CLI's one-line message (control bytes
// escaped as the CLI prints them, core/io.h: escape_control); the environment
// (fingergait::EnvironmentError: no GL context, a disk that is full; the CLI's exit 5)
// becomes fingergait.errors.EnvironmentFailure, an OSError, the same way; anything else
// that a C++ call throws becomes a RuntimeError "internal error: …", as the CLI's exit 1.
// pybind11's own translations (std::bad_alloc to MemoryError, error_already_set passing a
// Python exception through) come first.
#include <exception>
#include <string>

#include "bindings.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/render/png_writer.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

// fingergait.errors.CLS_NAME (InputError, EnvironmentFailure), defined in Python
// (fingergait/errors.py) so that it can subclass ValueError or OSError with a docstring;
// looked up when raised.
void raise_error(const char* cls_name, const char* what) {
  const py::object cls = py::module_::import("fingergait.errors").attr(cls_name);
  PyErr_SetString(cls.ptr(), escape_control(what).c_str());
}

}  // namespace

void bind_errors(py::module_& /*m*/) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;  // already a Python exception: pybind11 restores it
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (type_error, value_error, …)
    } catch (const InputError& e) {
      raise_error("InputError", e.what());
    } catch (const render::PngError& e) {
      raise_error("InputError", e.what());
    } catch (const EnvironmentError& e) {
      raise_error("EnvironmentFailure", e.what());
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
    }
  });
}

}  // namespace fingergait::python
