// What the parts of the Python module share: the handles it gives Python
// (a curve, a surface, a mesh) and the checks every constructor goes through.
//
// A curve or surface made from Python is an SWP object, checked by the same
// parser as a model file (formatSwp, then parseSwp): every rule of the
// format holds for it, with the format's messages, and a curve means the
// same thing in Python as in a model.
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <pybind11/pybind11.h>

#include "swept/curve/bezier_chain.h"
#include "swept/curve/bspline.h"
#include "swept/curve/nurbs.h"
#include "swept/mesh/mesh.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"

namespace swept::python {

namespace py = pybind11;

/// A curve: its SWP object (checked), its exact form for evaluation, and its
/// Bézier pieces for what works piece by piece (joints, box, split).
struct CurveHandle {
    virtual ~CurveHandle() = default;
    SwpObject object;
    int dims = 3;  ///< 2 for the planar kinds: arrays in and out have 2 columns
    std::variant<BSpline, Nurbs, BezierChain> exact;
    BezierChain chain;
};

// One C++ type per Python class of a kind, so that a curve of a model comes
// to Python as its kind's class (pybind11 takes the most derived type).
struct CourseBezierCurve final : CurveHandle {};
struct CourseBSplineCurve final : CurveHandle {};
struct CircleCurve final : CurveHandle {};
struct BezierCurveHandle final : CurveHandle {};
struct BSplineCurve final : CurveHandle {};
struct NurbsCurve final : CurveHandle {};
struct HermiteCurve final : CurveHandle {};
struct CatmullRomCurve final : CurveHandle {};
struct NaturalSplineCurve final : CurveHandle {};
struct ConicCurve final : CurveHandle {};

/// A curve from an object the parser has checked, of its kind's type.
std::shared_ptr<CurveHandle> curveOf(SwpObject object);

/// A chain as a curve like `like` (its name, steps, tolerance, frames):
/// a B-spline (a NURBS where weights differ from 1) on explicit knots, the
/// same parameter.
std::shared_ptr<CurveHandle> curveOfChain(const BezierChain& chain, const SwpObject& like, int dims);

/// A figure (text, svg): its object, with the paths read from the font or file.
struct FigureHandle {
    virtual ~FigureHandle() = default;
    SwpObject object;
};
struct TextFigure final : FigureHandle {};
struct SvgFigure final : FigureHandle {};

/// A figure of an object the parser has checked (its paths read), of its kind's type.
std::shared_ptr<FigureHandle> figureOf(SwpObject object);

/// A model (read, parsed, or made from Python objects): the objects, with
/// their files read, and the warnings.
struct ModelHandle {
    SwpModel model;
    std::string file;  ///< as messages name it
    std::vector<Diagnostic> warnings;
};

/// A surface: an object of a model, built on request.
struct SurfaceHandle {
    virtual ~SurfaceHandle() = default;
    std::shared_ptr<const ModelHandle> model;
    std::size_t index = 0;
    [[nodiscard]] const SwpObject& object() const { return model->model.objects[index]; }
};
struct RevolutionSurface final : SurfaceHandle {};
struct SweepSurface final : SurfaceHandle {};
struct LoftSurface final : SurfaceHandle {};
struct ExtrusionSurface final : SurfaceHandle {};
struct PatchSurface final : SurfaceHandle {};
struct SplineSurfaceHandle final : SurfaceHandle {};
struct PatchFileSurface final : SurfaceHandle {};

/// Object `index` of a model (a surface), of its kind's type.
std::shared_ptr<SurfaceHandle> surfaceOf(std::shared_ptr<const ModelHandle> model, std::size_t index);

/// `p` as the derived type H that the object's kind made it.
template <class H, class B>
std::shared_ptr<H> asKind(std::shared_ptr<B> p) {
    std::shared_ptr<H> h = std::dynamic_pointer_cast<H>(std::move(p));
    if (!h) throw py::type_error("the object is not of the kind asked for");
    return h;
}

/// A mesh, with whether it is meant to enclose a volume; NumPy arrays view
/// its vectors.
struct MeshHandle {
    Mesh mesh;
    bool closed = false;
    std::string name = "mesh";
};

/// The model's parser on these objects, as one model: the checked model,
/// or a ValueError with the parser's messages (the first few). Then the
/// files its objects name are read (relative to the current folder).
std::shared_ptr<ModelHandle> checkedModel(std::vector<SwpObject> objects, const std::string& what);

/// A name Python gave an object: a word the format can hold; ValueError otherwise.
void checkName(const std::string& name);

/// Options every builder call takes: a tolerance and a convention.
BuildOptions buildOptions(const std::optional<double>& tolerance, const std::string& convention);

/// Runs `work` on another thread with the GIL released, checking for a
/// signal (Ctrl-C) every 20 ms: on KeyboardInterrupt `cancel` is set, the
/// work is waited for (it stops at its next check of `cancel`), and the
/// exception is raised. An exception of `work` is raised here.
void runInterruptible(const std::function<void(const std::atomic<bool>& cancel)>& work);

/// The Python ModelError class (a ValueError), made in bindModel.
py::object modelErrorType();

void bindCurves(py::module_& m);
void bindModel(py::module_& m);
void bindMeshes(py::module_& m);
void bindRender(py::module_& m);

/// A Python Mesh of a surface's mesh.
py::object meshObject(SurfaceMesh<float> mesh, const std::string& name);

}  // namespace swept::python
