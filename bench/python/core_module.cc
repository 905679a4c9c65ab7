// planbench._core: the extension module; planbench/__init__.py is its public face.
#include <pybind11/pybind11.h>

#include "bench/python/bindings.h"
#include "method/errors.h"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "planbench's C++ core: scenes, World, methods, environments and records";
  m.attr("__version__") = PLANBENCH_VERSION;
  // Bad input is a ValueError with the message the CLI prints (FILE:LINE: what); a failure of
  // the machine an OSError. Never a crash.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const planbench::method::ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const planbench::method::SystemError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  planbench::python::BindScenes(m);
  planbench::python::BindMethods(m);
  planbench::python::BindEnvs(m);
  planbench::python::BindVecEnvs(m);
  planbench::python::BindEvaluate(m);
}
