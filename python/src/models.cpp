// swept.Model (parsed or read SWP models, their located errors as
// swept.ModelError), swept.Surface and its kinds made from curves, and the
// figures (swept.Text, swept.Svg).
#include <filesystem>
#include <sstream>

#include <pybind11/eval.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "module.h"
#include "swept/io/model_files.h"
#include "swept/io/read_file.h"
#include "swept/math/number_text.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_format.h"
#include "swept/scene/swp_parse.h"

namespace swept::python {

namespace {

py::object& modelErrorStorage() {
    static py::object type;
    return type;
}

std::string severityName(Diagnostic::Severity s) {
    switch (s) {
        case Diagnostic::Severity::Error:
            return "error";
        case Diagnostic::Severity::Warning:
            return "warning";
        case Diagnostic::Severity::Note:
            return "note";
    }
    return "error";
}

/// Raises swept.ModelError for the errors (the first is the message).
[[noreturn]] void raiseModelError(const std::vector<Diagnostic>& errors) {
    std::string message = formatDiagnostic(errors.front());
    if (errors.size() > 1)
        message += " (and " + std::to_string(errors.size() - 1) + " more error" + (errors.size() > 2 ? "s" : "") + ")";
    py::object error = modelErrorType()(message, errors);
    PyErr_SetObject(modelErrorType().ptr(), error.ptr());
    throw py::error_already_set();
}

/// A model from its text: parsed, its files read (relative to `folder`).
std::shared_ptr<ModelHandle> modelOfText(const std::string& text, const std::string& file,
                                         const std::string& folderPath) {
    ParseResult parsed = parseSwp(text, file);
    if (!parsed.model) raiseModelError(parsed.errors);
    auto handle = std::make_shared<ModelHandle>();
    handle->model = std::move(*parsed.model);
    handle->file = file;
    handle->warnings = std::move(parsed.warnings);
    ModelFileMessages files = loadModelFileMessages(handle->model, folderPath);
    if (!files.errors.empty()) raiseModelError(files.errors);
    for (Diagnostic& w : files.warnings) handle->warnings.push_back(std::move(w));
    return handle;
}

/// What Model[name] gives: a Curve, a Figure or a Surface.
py::object objectOf(const std::shared_ptr<const ModelHandle>& model, std::size_t index) {
    const SwpObject& o = model->model.objects[index];
    if (isSurface(o.kind)) return py::cast(surfaceOf(model, index));
    if (isFigure(o.kind)) return py::cast(figureOf(o));
    return py::cast(curveOf(o));
}

std::size_t indexOf(const ModelHandle& m, const std::string& name) {
    const std::optional<std::size_t> index = m.model.find(name);
    if (!index) throw py::key_error("the model has no object named '" + name + "'");
    return *index;
}

// ---- Surfaces from curves ----

/// The objects a surface of Python's is made of: each curve or figure it
/// uses (under a name not yet taken), then the surface.
struct Parts {
    std::vector<SwpObject> objects;

    /// Adds a curve or a figure; returns the name it goes under.
    std::string add(py::handle item, const char* what) {
        SwpObject o;
        if (py::isinstance<CurveHandle>(item))
            o = item.cast<const CurveHandle&>().object;
        else if (py::isinstance<FigureHandle>(item))
            o = item.cast<const FigureHandle&>().object;
        else
            throw py::type_error(std::string(what) +
                                 " must be a swept.Curve or a figure (swept.Text, swept.Svg), not " +
                                 std::string(py::str(item.get_type().attr("__name__"))));
        // A curve left with its class's default name goes under its role.
        const bool byRole = o.anonymous() || o.name == "curve";
        const std::string stem = byRole ? std::string(what) : o.name;
        std::string name = stem;
        for (int k = 2; taken(name); ++k) name = stem + "_" + std::to_string(k);
        o.name = name;
        objects.push_back(std::move(o));
        return name;
    }
    [[nodiscard]] bool taken(const std::string& name) const {
        for (const SwpObject& o : objects)
            if (o.name == name) return true;
        return false;
    }
    std::shared_ptr<ModelHandle> finish(SwpObject surface) {
        checkName(surface.name);
        for (int k = 2; taken(surface.name); ++k) surface.name += "_" + std::to_string(k);
        objects.push_back(std::move(surface));
        return checkedModel(std::move(objects), "<python>");
    }
};

/// The last object of a model made from Python: its surface.
template <class H>
std::shared_ptr<H> lastSurface(std::shared_ptr<ModelHandle> model) {
    const std::size_t index = model->model.objects.size() - 1;
    return asKind<H>(surfaceOf(std::move(model), index));
}

SwpObject surfaceObject(ObjectKind kind, const std::string& name, std::uint32_t steps,
                        const std::optional<double>& tolerance) {
    SwpObject o;
    o.kind = kind;
    o.name = name;
    if (steps < 1) throw py::value_error("steps must be at least 1");
    o.steps = steps;
    if (tolerance) {
        if (!(*tolerance > 0.0) || !std::isfinite(*tolerance)) throw py::value_error("tolerance must be positive");
        o.tolerance = tolerance;
    }
    return o;
}

UvMode uvMode(const std::string& uv) {
    if (uv == "arclength") return UvMode::ArcLength;
    if (uv == "unit") return UvMode::Unit;
    throw py::value_error("uv must be 'arclength' or 'unit', not '" + uv + "'");
}

std::string reprOf(py::object self) {
    const SurfaceHandle& s = self.cast<const SurfaceHandle&>();
    const SwpObject& o = s.object();
    return "<swept." + std::string(py::str(self.get_type().attr("__name__"))) + " '" + o.name +
           "': " + std::string(keywordOf(o.kind)) + ">";
}

}  // namespace

std::shared_ptr<SurfaceHandle> surfaceOf(std::shared_ptr<const ModelHandle> model, std::size_t index) {
    std::shared_ptr<SurfaceHandle> s;
    switch (familyOf(model->model.objects[index].kind)) {
        case KindFamily::Revolution:
            s = std::make_shared<RevolutionSurface>();
            break;
        case KindFamily::Cylinder:
            s = std::make_shared<SweepSurface>();
            break;
        case KindFamily::Lofted:
            s = std::make_shared<LoftSurface>();
            break;
        case KindFamily::Extruded:
            s = std::make_shared<ExtrusionSurface>();
            break;
        case KindFamily::PatchSet:
            s = std::make_shared<PatchSurface>();
            break;
        case KindFamily::SplineSurface:
            s = std::make_shared<SplineSurfaceHandle>();
            break;
        case KindFamily::PatchFile:
            s = std::make_shared<PatchFileSurface>();
            break;
        default:
            throw py::type_error("object '" + model->model.objects[index].name + "' is not a surface");
    }
    s->model = std::move(model);
    s->index = index;
    return s;
}

std::shared_ptr<FigureHandle> figureOf(SwpObject object) {
    std::shared_ptr<FigureHandle> f;
    if (object.kind == ObjectKind::Text)
        f = std::make_shared<TextFigure>();
    else if (object.kind == ObjectKind::Svg)
        f = std::make_shared<SvgFigure>();
    else
        throw py::type_error("object '" + object.name + "' is not a figure");
    f->object = std::move(object);
    return f;
}

py::object modelErrorType() { return modelErrorStorage(); }

void bindModel(py::module_& m) {
    py::class_<Diagnostic>(m, "Diagnostic", "A message about a model, at a place in it.")
        .def_property_readonly("severity", [](const Diagnostic& d) { return severityName(d.severity); })
        .def_readonly("file", &Diagnostic::file)
        .def_property_readonly("line", [](const Diagnostic& d) { return d.loc.line; })
        .def_property_readonly("column", [](const Diagnostic& d) { return d.loc.column; })
        .def_readonly("message", &Diagnostic::message)
        .def("__str__", &formatDiagnostic)
        .def("__repr__", [](const Diagnostic& d) { return "<swept.Diagnostic " + formatDiagnostic(d) + ">"; });

    // ModelError(ValueError): the first error's place and message, and every
    // error of the model in .errors.
    py::dict scope;
    scope["__builtins__"] = py::module_::import("builtins");
    py::exec(R"(
class ModelError(ValueError):
    """A model that cannot be read: its errors, each with file, line, column
    and message. The attributes are the first error's; .errors lists them all."""

    def __init__(self, message, errors):
        super().__init__(message)
        self.errors = list(errors)
        first = self.errors[0]
        self.file = first.file
        self.line = first.line
        self.column = first.column
        self.message = first.message
)",
             scope);
    py::object error = scope["ModelError"];
    error.attr("__module__") = "swept";
    modelErrorStorage() = error;
    m.attr("ModelError") = error;

    py::class_<ModelHandle, std::shared_ptr<ModelHandle>>(m, "Model", R"doc(
An SWP model: curves, figures and surfaces by name, in file order.
Model.parse(text) and Model.load(path) raise swept.ModelError (a ValueError)
with the file, line and column of the first error, and every error in .errors.)doc")
        .def_static(
            "parse",
            [](const std::string& text, const std::string& file, std::optional<std::filesystem::path> folder) {
                const std::string base = folder ? (*folder / "model.swp").string() : file;
                return modelOfText(text, file, base);
            },
            py::arg("text"), py::arg("file") = "<string>", py::arg("folder") = py::none(),
            "The model of SWP text; files it names (bpt, svg) are read from `folder` (by default the current one).")
        .def_static(
            "load",
            [](const std::filesystem::path& path) {
                const std::string name = path.string();
                if (std::filesystem::is_directory(path))
                    throw py::value_error("cannot read '" + name + "': it is a folder");
                const auto text = readFile(name);
                if (!text) {
                    PyErr_SetString(text.error().opened ? PyExc_OSError : PyExc_FileNotFoundError,
                                    text.error().message.c_str());
                    throw py::error_already_set();
                }
                return modelOfText(*text, name, name);
            },
            py::arg("path"), "The model in an SWP file; the files it names are read from the model's folder.")
        .def_property_readonly("file", [](const ModelHandle& h) { return h.file; })
        .def_property_readonly("warnings", [](const ModelHandle& h) { return h.warnings; })
        .def_property_readonly(
            "names",
            [](const ModelHandle& h) {
                std::vector<std::string> names;
                for (const SwpObject& o : h.model.objects)
                    if (!o.anonymous()) names.push_back(o.name);
                return names;
            },
            "The named objects, in file order.")
        .def("__len__", [](const ModelHandle& h) { return h.model.objects.size(); })
        .def(
            "__iter__",
            [](const ModelHandle& h) {
                py::list names;
                for (const SwpObject& o : h.model.objects)
                    if (!o.anonymous()) names.append(py::str(o.name));
                return py::iter(names);
            },
            "The names of the named objects, in file order.")
        .def(
            "__contains__",
            [](const ModelHandle& h, const std::string& name) { return h.model.find(name).has_value(); },
            py::arg("name"))
        .def(
            "__getitem__",
            [](const std::shared_ptr<ModelHandle>& h, const std::string& name) {
                return objectOf(h, indexOf(*h, name));
            },
            py::arg("name"), "The object of that name: a Curve, a figure or a Surface.")
        .def_property_readonly(
            "curves",
            [](const std::shared_ptr<ModelHandle>& h) {
                py::dict d;
                for (std::size_t i = 0; i < h->model.objects.size(); ++i) {
                    const SwpObject& o = h->model.objects[i];
                    if (isCurve(o.kind) && !o.anonymous()) d[py::str(o.name)] = objectOf(h, i);
                }
                return d;
            },
            "The named curves, by name.")
        .def_property_readonly(
            "surfaces",
            [](const std::shared_ptr<ModelHandle>& h) {
                py::dict d;
                for (std::size_t i = 0; i < h->model.objects.size(); ++i) {
                    const SwpObject& o = h->model.objects[i];
                    if (isSurface(o.kind) && !o.anonymous()) d[py::str(o.name)] = objectOf(h, i);
                }
                return d;
            },
            "The named surfaces, by name.")
        .def(
            "build",
            [](const std::shared_ptr<ModelHandle>& h, std::optional<double> tolerance, const std::string& convention,
               double maxMemory) {
                BuildOptions options = buildOptions(tolerance, convention);
                if (!(maxMemory > 0.0)) throw py::value_error("max_memory must be positive");
                options.maxMemoryBytes = static_cast<std::uint64_t>(std::min(maxMemory, 1.8e19));
                const std::vector<Diagnostic> budget = checkMemoryBudget(h->model, h->file, options);
                if (!budget.empty()) {
                    PyErr_SetString(PyExc_MemoryError, formatDiagnostic(budget.front()).c_str());
                    throw py::error_already_set();
                }
                std::vector<std::pair<std::string, SurfaceMesh<float>>> built;
                runInterruptible([&](const std::atomic<bool>& cancel) {
                    for (std::size_t i = 0; i < h->model.objects.size() && !cancel; ++i) {
                        const SwpObject& o = h->model.objects[i];
                        if (!isSurface(o.kind) || o.anonymous()) continue;
                        built.emplace_back(o.name, buildSurface<float>(h->model, i, options));
                    }
                });
                py::dict d;
                for (auto& [name, mesh] : built) d[py::str(name)] = meshObject(std::move(mesh), name);
                return d;
            },
            py::arg("tolerance") = py::none(), py::arg("convention") = "swept", py::arg("max_memory") = 2147483648.0,
            R"doc(
Every named surface as a Mesh, by name. tolerance: mesh every surface within
this distance (as --tolerance); convention: 'swept' or 'mit6837' (the
course's meshes, vertex for vertex); max_memory: bytes the build may take at
its peak, estimated before anything is built (MemoryError above it).
Ctrl-C stops it between surfaces.)doc")
        .def(
            "to_swp", [](const ModelHandle& h) { return formatSwp(h.model); }, "The model as canonical SWP text.")
        .def("__repr__", [](const ModelHandle& h) {
            std::size_t curves = 0, surfaces = 0;
            for (const SwpObject& o : h.model.objects) (isSurface(o.kind) ? surfaces : curves)++;
            return "<swept.Model '" + h.file + "': " + std::to_string(curves) + " curves and figures, " +
                   std::to_string(surfaces) + " surfaces>";
        });

    py::class_<FigureHandle, std::shared_ptr<FigureHandle>> figure(m, "Figure", R"doc(
A figure: the outlines of a text in a font (swept.Text) or the shapes of an
SVG file (swept.Svg), in the xy-plane. Usable wherever a profile is (Revolution,
Sweep, Extrusion) and as the paths of a Sweep.)doc");
    figure.def_property_readonly("name", [](const FigureHandle& f) { return f.object.name; })
        .def_property_readonly("kind", [](const FigureHandle& f) { return std::string(keywordOf(f.object.kind)); })
        .def_property_readonly("font_file", [](const FigureHandle& f) { return f.object.fontFile; })
        .def_property_readonly(
            "paths",
            [](const FigureHandle& f) {
                py::list paths;
                for (const FigurePath& p : f.object.figure.paths) paths.append(curveOfChain(p.chain, f.object, 2));
                return paths;
            },
            "Its paths, each a planar Curve (a B-spline or NURBS of the path's exact pieces).")
        .def_property_readonly(
            "closed",
            [](const FigureHandle& f) {
                std::vector<bool> closed;
                for (const FigurePath& p : f.object.figure.paths) closed.push_back(p.closed);
                return closed;
            },
            "Whether each path is closed.")
        .def("to_swp",
             [](const FigureHandle& f) {
                 SwpModel model;
                 model.objects.push_back(f.object);
                 return formatSwp(model);
             })
        .def("__repr__", [](const FigureHandle& f) {
            return "<swept.Figure " + std::string(keywordOf(f.object.kind)) + " '" + f.object.name +
                   "': " + std::to_string(f.object.figure.paths.size()) + " paths>";
        });
    py::class_<TextFigure, FigureHandle, std::shared_ptr<TextFigure>>(m, "Text").def(
        py::init([](const std::string& text, std::uint32_t steps, const std::string& font, double size,
                    const std::string& align, double spacing, double line, std::optional<double> tolerance,
                    const std::string& name) {
            SwpObject o = surfaceObject(ObjectKind::Text, name, steps, tolerance);
            checkName(name);
            o.text = text;
            o.font = font;
            o.size = size;
            if (align == "left")
                o.align = TextAlign::Left;
            else if (align == "center")
                o.align = TextAlign::Center;
            else if (align == "right")
                o.align = TextAlign::Right;
            else
                throw py::value_error("align must be 'left', 'center' or 'right', not '" + align + "'");
            o.spacing = spacing;
            o.lineSpacing = line;
            return asKind<TextFigure>(figureOf(checkedModel({o}, "<python>")->model.objects[0]));
        }),
        py::arg("text"), py::arg("steps") = 8, py::arg("font") = "sans", py::arg("size") = 1.0,
        py::arg("align") = "left", py::arg("spacing") = 0.0, py::arg("line") = 1.2, py::arg("tolerance") = py::none(),
        py::arg("name") = "lettering",
        "A text's outlines in a font (a file or a fontconfig name), shaped by HarfBuzz: a Figure, em = size.");
    py::class_<SvgFigure, FigureHandle, std::shared_ptr<SvgFigure>>(m, "Svg").def(
        py::init([](const std::filesystem::path& file, std::uint32_t steps, const std::string& id, double scale,
                    std::optional<double> tolerance, const std::string& name) {
            SwpObject o = surfaceObject(ObjectKind::Svg, name, steps, tolerance);
            checkName(name);
            o.file = std::filesystem::absolute(file).string();
            o.id = id;
            if (!(scale > 0.0) || !std::isfinite(scale)) throw py::value_error("scale must be positive");
            o.scale = {scale};
            return asKind<SvgFigure>(figureOf(checkedModel({o}, "<python>")->model.objects[0]));
        }),
        py::arg("file"), py::arg("steps") = 8, py::arg("id") = "", py::arg("scale") = 1.0,
        py::arg("tolerance") = py::none(), py::arg("name") = "drawing",
        "The shapes of an SVG file (id= one element), y up, `scale` model units per SVG unit: a Figure.");

    py::class_<SurfaceHandle, std::shared_ptr<SurfaceHandle>> surface(m, "Surface", R"doc(
A surface of a model, or one made from curves by Revolution, Sweep, Loft,
Extrusion, BezierPatches, SplineSurface or PatchFile. build() meshes it.)doc");
    surface.def_property_readonly("name", [](const SurfaceHandle& s) { return s.object().name; })
        .def_property_readonly("kind", [](const SurfaceHandle& s) { return std::string(keywordOf(s.object().kind)); })
        .def_property_readonly(
            "model", [](const SurfaceHandle& s) { return std::const_pointer_cast<ModelHandle>(s.model); },
            "The model it belongs to (for one made from curves: those curves and it).")
        .def(
            "build",
            [](const SurfaceHandle& s, std::optional<double> tolerance, const std::string& convention) {
                const BuildOptions options = buildOptions(tolerance, convention);
                const std::vector<Diagnostic> budget = checkMemoryBudget(s.model->model, s.model->file, options);
                for (const Diagnostic& d : budget)
                    if (d.loc.line == s.object().nameLoc.line && d.loc.column == s.object().nameLoc.column) {
                        PyErr_SetString(PyExc_MemoryError, formatDiagnostic(d).c_str());
                        throw py::error_already_set();
                    }
                SurfaceMesh<float> mesh;
                runInterruptible(
                    [&](const std::atomic<bool>&) { mesh = buildSurface<float>(s.model->model, s.index, options); });
                return meshObject(std::move(mesh), s.object().name);
            },
            py::arg("tolerance") = py::none(), py::arg("convention") = "swept",
            "The surface's Mesh (tolerance: within this distance of the true surface).")
        .def(
            "fold_warnings",
            [](const SurfaceHandle& s, std::optional<double> tolerance) {
                return foldingWarnings(s.model->model, s.index, buildOptions(tolerance, "swept"));
            },
            py::arg("tolerance") = py::none(),
            "Where the surface passes through itself, found from its curves: a sentence each, with the numbers.")
        .def(
            "to_swp", [](const SurfaceHandle& s) { return formatSwp(s.model->model); },
            "The SWP text of the model the surface belongs to.")
        .def("__repr__", &reprOf);

    // ---- Surfaces from curves ----
    py::class_<RevolutionSurface, SurfaceHandle, std::shared_ptr<RevolutionSurface>>(m, "Revolution")
        .def(py::init([](py::handle profile, std::uint32_t steps, py::handle axis, std::optional<double> angle,
                         std::optional<double> turns, double pitch, bool caps, const std::string& uv,
                         std::optional<double> tolerance, const std::string& name) {
                 Parts parts;
                 SwpObject o = surfaceObject(ObjectKind::Srev, name, steps, tolerance);
                 o.profile.name = parts.add(profile, "profile");
                 if (py::isinstance<py::str>(axis)) {
                     const std::string a = axis.cast<std::string>();
                     if (a == "x")
                         o.axis = Axis::X;
                     else if (a == "y")
                         o.axis = Axis::Y;
                     else if (a == "z")
                         o.axis = Axis::Z;
                     else
                         throw py::value_error("axis must be 'x', 'y', 'z' or a direction (dx, dy, dz), not '" + a +
                                               "'");
                 } else {
                     int dims = 3;
                     const Point3 d = onePoint(axis, "axis", dims);
                     if (dims != 3) throw py::value_error("axis must be a 3D direction");
                     o.axis = Axis::Z;
                     o.axisDirection = Vec3(d);
                 }
                 if (angle && turns) throw py::value_error("give angle or turns, not both");
                 if (angle) o.turns = *angle / 360.0;
                 if (turns) o.turns = *turns;
                 o.pitch = pitch;
                 o.caps = caps;
                 o.uv = uvMode(uv);
                 return lastSurface<RevolutionSurface>(parts.finish(std::move(o)));
             }),
             py::arg("profile"), py::arg("steps") = 32, py::arg("axis") = "y", py::arg("angle") = py::none(),
             py::arg("turns") = py::none(), py::arg("pitch") = 0.0, py::arg("caps") = true, py::arg("uv") = "arclength",
             py::arg("tolerance") = py::none(), py::arg("name") = "surface",
             "The surface of revolution of a planar profile (srev): `steps` rings a turn, about axis 'x', 'y', 'z' or "
             "a direction; angle= (degrees) or turns= for part of a turn (capped), pitch= for a screw.");
    py::class_<SweepSurface, SurfaceHandle, std::shared_ptr<SweepSurface>>(m, "Sweep")
        .def(py::init([](py::handle profile, py::handle path, std::optional<std::string> frames, py::handle up,
                         py::handle scale, double twist, double twistRate, const std::string& along, bool caps,
                         py::handle holes, const std::string& uv, std::optional<double> tolerance,
                         const std::string& name) {
                 Parts parts;
                 SwpObject o = surfaceObject(ObjectKind::Gcyl, name, 1, tolerance);
                 o.profile.name = parts.add(profile, "profile");
                 o.sweep.name = parts.add(path, "path");
                 for (py::handle hole : holes) o.holes.push_back(NameRef{parts.add(hole, "hole"), {}, 0});
                 if (frames) {
                     o.frames = parseFrameMode(*frames);
                     if (!o.frames)
                         throw py::value_error("frames must be 'rmf', 'frenet' or 'mit', not '" + *frames + "'");
                 }
                 if (!up.is_none()) {
                     int dims = 3;
                     o.up = Vec3(onePoint(up, "up", dims));
                 }
                 if (py::isinstance<CurveHandle>(scale)) {
                     o.scaleCurve.name = parts.add(scale, "scale");
                 } else if (!scale.is_none()) {
                     const Doubles a = realArray(scale, "scale");
                     if (a.ndim() == 0)
                         o.scale = {a.data()[0]};
                     else
                         o.scale = numberList(scale, "scale", 1);
                 }
                 o.twist = twist;
                 o.twistRate = twistRate;
                 if (along == "parameter")
                     o.alongParameter = true;
                 else if (along != "length")
                     throw py::value_error("along must be 'length' or 'parameter', not '" + along + "'");
                 o.caps = caps;
                 o.uv = uvMode(uv);
                 return lastSurface<SweepSurface>(parts.finish(std::move(o)));
             }),
             py::arg("profile"), py::arg("path"), py::arg("frames") = py::none(), py::arg("up") = py::none(),
             py::arg("scale") = py::none(), py::arg("twist") = 0.0, py::arg("twist_rate") = 0.0,
             py::arg("along") = "length", py::arg("caps") = true, py::arg("holes") = py::tuple(),
             py::arg("uv") = "arclength", py::arg("tolerance") = py::none(), py::arg("name") = "surface",
             "A generalized cylinder (gcyl): the planar profile swept along a path, in its frames; scale= (a number, a "
             "list of numbers along the sweep, or a planar curve's y), twist= (degrees over the sweep), twist_rate= "
             "(degrees per unit length), holes= (closed planar curves cut out of the profile).");
    py::class_<LoftSurface, SurfaceHandle, std::shared_ptr<LoftSurface>>(m, "Loft").def(
        py::init([](py::handle sections, std::uint32_t degree, std::uint32_t steps, bool closed, bool caps,
                    std::optional<double> tolerance, const std::string& name) {
            Parts parts;
            SwpObject o = surfaceObject(ObjectKind::Loft, name, steps, tolerance);
            for (py::handle s : sections) o.sections.push_back(NameRef{parts.add(s, "section"), {}, 0});
            o.degree = degree;
            o.closed = closed;
            o.caps = caps;
            return lastSurface<LoftSurface>(parts.finish(std::move(o)));
        }),
        py::arg("sections"), py::arg("degree") = 3, py::arg("steps") = 16, py::arg("closed") = false,
        py::arg("caps") = true, py::arg("tolerance") = py::none(), py::arg("name") = "surface",
        "The surface through section curves in order (skinning, The NURBS Book 10.3), of `degree` across them; "
        "closed=True for a ring.");
    py::class_<ExtrusionSurface, SurfaceHandle, std::shared_ptr<ExtrusionSurface>>(m, "Extrusion")
        .def(py::init([](py::handle curves, double depth, double z, double bevel, bool caps, std::uint32_t steps,
                         std::optional<double> tolerance, const std::string& name) {
                 Parts parts;
                 SwpObject o = surfaceObject(ObjectKind::Extrude, name, steps, tolerance);
                 if (py::isinstance<CurveHandle>(curves) || py::isinstance<FigureHandle>(curves))
                     o.sections.push_back(NameRef{parts.add(curves, "contour"), {}, 0});
                 else
                     for (py::handle c : curves) o.sections.push_back(NameRef{parts.add(c, "contour"), {}, 0});
                 o.depth = depth;
                 o.base = z;
                 o.bevel = bevel;
                 o.caps = caps;
                 return lastSurface<ExtrusionSurface>(parts.finish(std::move(o)));
             }),
             py::arg("curves"), py::arg("depth"), py::arg("z") = 0.0, py::arg("bevel") = 0.0, py::arg("caps") = true,
             py::arg("steps") = 16, py::arg("tolerance") = py::none(), py::arg("name") = "surface",
             "The region closed planar curves (or a figure) bound, from z to z + depth, with walls and caps; bevel= "
             "chamfers the top edge.");
    py::class_<PatchSurface, SurfaceHandle, std::shared_ptr<PatchSurface>>(m, "BezierPatches")
        .def(py::init([](py::handle patches, std::uint32_t steps, py::handle weights, std::optional<double> tolerance,
                         const std::string& name) {
                 SwpObject o = surfaceObject(ObjectKind::Patch, name, steps, tolerance);
                 const Doubles a = realArray(patches, "patches");
                 if (a.ndim() == 3) {
                     // One patch: (m + 1, n + 1, 3).
                 } else if (a.ndim() != 4) {
                     throw py::value_error("patches must have shape (k, m + 1, n + 1, 3) or (m + 1, n + 1, 3), not " +
                                           shapeText(a));
                 }
                 const py::ssize_t off = a.ndim() == 4 ? 1 : 0;
                 if (a.shape(off + 2) != 3 || a.shape(off) < 2 || a.shape(off + 1) < 2)
                     throw py::value_error("patches must have shape (k, m + 1, n + 1, 3) with m, n >= 1, not " +
                                           shapeText(a));
                 o.degree = static_cast<std::uint32_t>(a.shape(off) - 1);
                 o.degreeV = static_cast<std::uint32_t>(a.shape(off + 1) - 1);
                 for (py::ssize_t i = 0; i < a.size(); i += 3)
                     o.points.emplace_back(a.data()[i], a.data()[i + 1], a.data()[i + 2]);
                 if (!weights.is_none()) o.weights = numberList(weights, "weights", 1);
                 return lastSurface<PatchSurface>(checkedModel({o}, "<python>"));
             }),
             py::arg("patches"), py::arg("steps") = 16, py::arg("weights") = py::none(),
             py::arg("tolerance") = py::none(), py::arg("name") = "surface",
             "Bézier patches of degrees m x n (patch), welded along shared edges: an array (k, m + 1, n + 1, 3), "
             "row i along u; weights= one per point for rational patches.");
    py::class_<SplineSurfaceHandle, SurfaceHandle, std::shared_ptr<SplineSurfaceHandle>>(m, "SplineSurface")
        .def(py::init([](py::handle net, std::uint32_t degreeU, std::uint32_t degreeV, py::handle knotsU,
                         py::handle knotsV, py::handle weights, std::uint32_t steps, std::optional<double> tolerance,
                         const std::string& name) {
                 SwpObject o = surfaceObject(ObjectKind::Nsurf, name, steps, tolerance);
                 const Doubles a = realArray(net, "net");
                 if (a.ndim() != 3 || a.shape(2) != 3)
                     throw py::value_error("net must have shape (count_u, count_v, 3), not " + shapeText(a));
                 o.countU = static_cast<std::uint32_t>(a.shape(0));
                 o.countV = static_cast<std::uint32_t>(a.shape(1));
                 o.degree = degreeU;
                 o.degreeV = degreeV;
                 for (py::ssize_t i = 0; i < a.size(); i += 3)
                     o.points.emplace_back(a.data()[i], a.data()[i + 1], a.data()[i + 2]);
                 const auto knots = [](py::handle k, const char* what, std::vector<double>& list) {
                     if (py::isinstance<py::str>(k)) {
                         const std::string mode = k.cast<std::string>();
                         if (mode == "clamped") return KnotMode::Clamped;
                         if (mode == "uniform") return KnotMode::Uniform;
                         throw py::value_error(std::string(what) + " must be 'clamped', 'uniform' or a knot vector");
                     }
                     list = numberList(k, what, 1);
                     return KnotMode::Explicit;
                 };
                 o.knotModeU = knots(knotsU, "knots_u", o.knotsU);
                 o.knotModeV = knots(knotsV, "knots_v", o.knotsV);
                 if (!weights.is_none()) {
                     const Doubles w = realArray(weights, "weights");
                     o.weights.assign(w.data(), w.data() + w.size());
                 }
                 return lastSurface<SplineSurfaceHandle>(checkedModel({o}, "<python>"));
             }),
             py::arg("net"), py::arg("degree_u") = 3, py::arg("degree_v") = 3, py::arg("knots_u") = "clamped",
             py::arg("knots_v") = "clamped", py::arg("weights") = py::none(), py::arg("steps") = 16,
             py::arg("tolerance") = py::none(), py::arg("name") = "surface",
             "A B-spline surface (NURBS with weights=, shape (count_u, count_v)) on a net (count_u, count_v, 3).");
    py::class_<PatchFileSurface, SurfaceHandle, std::shared_ptr<PatchFileSurface>>(m, "PatchFile")
        .def(py::init([](const std::filesystem::path& file, std::uint32_t steps, std::optional<double> tolerance,
                         const std::string& name) {
                 SwpObject o = surfaceObject(ObjectKind::Bpt, name, steps, tolerance);
                 o.file = std::filesystem::absolute(file).string();
                 return lastSurface<PatchFileSurface>(checkedModel({o}, "<python>"));
             }),
             py::arg("file"), py::arg("steps") = 8, py::arg("tolerance") = py::none(), py::arg("name") = "surface",
             "The Bézier patches of a BPT file (Newell's teapot format), welded into one mesh.");
}

}  // namespace swept::python
