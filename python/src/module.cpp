// The swept module: curves, models, surfaces, meshes, writers and pictures
// (docs/python.md). The package's __init__.py re-exports it.
#include <pybind11/numpy.h>

#include "module.h"
#include "swept/math/parallel.h"
#include "swept/version.h"

PYBIND11_MODULE(_swept, m) {
    namespace python = swept::python;
    m.doc() = "swept: parametric curves and the surfaces swept from them (docs/python.md)";
    m.attr("__version__") = SWEPT_VERSION_STRING;
    python::bindCurves(m);
    python::bindModel(m);
    python::bindMeshes(m);
    python::bindRender(m);
    m.def(
        "set_threads", [](unsigned threads) { swept::setThreadCount(threads); }, pybind11::arg("threads"),
        "Sets the number of threads that large surfaces are built and OBJ files are written on; 0 returns to the "
        "default (the SWEPT_THREADS environment variable, else every core). The results are the same, bit for bit, "
        "at any count.");
    m.def(
        "threads", [] { return swept::threadCount(); },
        "The number of threads that large surfaces are built and OBJ files are written on.");
}
