// swept.render and swept.render_png: pictures without a display (EGL on
// surfaceless Mesa, or a GPU), as `swept render` makes them.
#include <filesystem>
#include <mutex>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "module.h"

#if SWEPT_PYTHON_HAVE_RENDER
#include "swept/render/headless.h"
#include "swept/render/image.h"
#include "swept/render/renderer.h"
#include "swept/view/camera.h"
#include "swept/view/scene_draw.h"
#endif

namespace swept::python {

#if SWEPT_PYTHON_HAVE_RENDER
namespace {

/// What a picture shows and from where.
struct PictureSpec {
    int width = 640, height = 480;
    CameraSetup camera;
    ShowLayers show;
    int samples = 4;
};

/// The draw list of what Python passed: a Model, a Surface (its model with
/// the rest hidden), a Curve or figure (a model of it alone), or Meshes.
DrawList drawListOf(py::handle item, const PictureSpec& spec) {
    DrawOptions options;
    options.show = spec.show;
    options.up = spec.camera.up;
    options.placeProfiles = true;
    SwpModel single;
    const SwpModel* model = nullptr;
    std::shared_ptr<const ModelHandle> keep;
    if (py::isinstance<ModelHandle>(item)) {
        keep = item.cast<std::shared_ptr<ModelHandle>>();
        model = &keep->model;
    } else if (py::isinstance<SurfaceHandle>(item)) {
        const auto s = item.cast<std::shared_ptr<SurfaceHandle>>();
        keep = s->model;
        model = &keep->model;
        for (std::size_t i = 0; i < model->objects.size(); ++i)
            if (i != s->index) options.hidden.push_back(i);
    } else if (py::isinstance<CurveHandle>(item)) {
        single.objects.push_back(item.cast<const CurveHandle&>().object);
        model = &single;
    } else if (py::isinstance<FigureHandle>(item)) {
        single.objects.push_back(item.cast<const FigureHandle&>().object);
        model = &single;
    }
    if (model) {
        DrawList list;
        {
            py::gil_scoped_release release;
            list = buildSceneDraw(*model, BuildOptions{}, options).list;
        }
        return list;
    }
    // Meshes: one, or a list of them.
    std::vector<std::shared_ptr<MeshHandle>> meshes;
    if (py::isinstance<MeshHandle>(item)) {
        meshes.push_back(item.cast<std::shared_ptr<MeshHandle>>());
    } else if (py::isinstance<py::list>(item) || py::isinstance<py::tuple>(item)) {
        for (py::handle h : item) {
            if (!py::isinstance<MeshHandle>(h)) throw py::type_error("a list to render must hold swept.Mesh objects");
            meshes.push_back(h.cast<std::shared_ptr<MeshHandle>>());
        }
    } else {
        throw py::type_error("render takes a Model, Surface, Curve, figure, Mesh or a list of meshes, not " +
                             std::string(py::str(item.get_type().attr("__name__"))));
    }
    DrawList list;
    Box3 box{Point3(std::numeric_limits<double>::infinity()), Point3(-std::numeric_limits<double>::infinity())};
    for (const auto& m : meshes) {
        DrawMesh d;
        d.mesh = m->mesh;
        d.wireframe = spec.show.wireframe;
        for (const glm::vec3& p : m->mesh.positions) {
            box.lo = glm::min(box.lo, Point3(p));
            box.hi = glm::max(box.hi, Point3(p));
        }
        list.meshes.push_back(std::move(d));
    }
    if (!(box.lo.x <= box.hi.x)) box = Box3{Point3(-1.0), Point3(1.0)};
    list.bounds = box;
    list.gizmo.shown = spec.show.axes;
    return list;
}

std::mutex& renderMutex() {
    static std::mutex m;
    return m;
}

Image renderPicture(py::handle item, const PictureSpec& spec) {
    if (spec.width < 1 || spec.height < 1 || spec.width > 16384 || spec.height > 16384)
        throw py::value_error("width and height must be from 1 to 16384");
    if (spec.samples < 1 || spec.samples > 16) throw py::value_error("samples must be from 1 to 16");
    const DrawList list = drawListOf(item, spec);
    std::string error;
    Image image;
    {
        py::gil_scoped_release release;
        std::lock_guard<std::mutex> lock(renderMutex());
        const std::unique_ptr<HeadlessContext> context = HeadlessContext::create(error);
        if (context) {
            try {
                Renderer renderer;
                const OrbitCamera camera =
                    placeCamera(spec.camera, list.bounds, double(spec.width) / double(spec.height));
                image = renderImage(renderer, list, camera, spec.width, spec.height, RenderStyle{}, spec.samples);
            } catch (const RenderError& e) {
                error = std::string("rendering failed: ") + e.what();
            }
        }
    }
    if (image.empty()) throw std::runtime_error(error.empty() ? "rendering failed" : error);
    return image;
}

PictureSpec specOf(int width, int height, double azimuth, double elevation, const std::string& up, py::handle show,
                   bool orthographic, int samples) {
    PictureSpec spec;
    spec.width = width;
    spec.height = height;
    if (!std::isfinite(azimuth) || !std::isfinite(elevation)) throw py::value_error("angles must be finite");
    spec.camera.azimuthDeg = azimuth;
    spec.camera.elevationDeg = elevation;
    if (up == "z")
        spec.camera.up = UpAxis::Z;
    else if (up != "y")
        throw py::value_error("up must be 'y' or 'z', not '" + up + "'");
    spec.camera.orthographic = orthographic;
    if (!show.is_none()) {
        std::string text;
        if (py::isinstance<py::str>(show)) {
            text = show.cast<std::string>();
        } else {
            for (py::handle layer : show) {
                if (!py::isinstance<py::str>(layer)) throw py::type_error("show must name layers as strings");
                text += (text.empty() ? "" : ",") + layer.cast<std::string>();
            }
        }
        std::string why;
        const std::optional<ShowLayers> layers = parseShowLayers(text, why);
        if (!layers) throw py::value_error("show: " + why);
        spec.show = *layers;
    }
    spec.samples = samples;
    return spec;
}

}  // namespace

void bindRender(py::module_& m) {
    m.attr("HAVE_RENDER") = true;
    m.def(
        "render",
        [](py::handle item, int width, int height, double azimuth, double elevation, const std::string& up,
           py::handle show, bool orthographic, int samples) {
            auto* image = new Image(
                renderPicture(item, specOf(width, height, azimuth, elevation, up, show, orthographic, samples)));
            py::capsule owner(image, [](void* p) { delete static_cast<Image*>(p); });
            return py::array_t<std::uint8_t>({image->height, image->width, 4}, image->rgba.data(), owner);
        },
        py::arg("item"), py::arg("width") = 640, py::arg("height") = 480, py::arg("azimuth") = 30.0,
        py::arg("elevation") = 20.0, py::arg("up") = "y", py::arg("show") = py::none(), py::arg("orthographic") = false,
        py::arg("samples") = 4, R"doc(
A picture of a Model, Surface, Curve, figure, Mesh or list of meshes,
framed on its box from (azimuth, elevation) degrees, the layers of `show`
(as `swept render --show`: a comma-separated string or a list of surfaces,
wireframe, normals, curves, frames, controls, grid, axes, orientation,
shadow; by default surfaces, curves, grid, axes and shadow): an (height, width, 4)
uint8 RGBA array, rows top to bottom (the image's own memory, no copy).
Needs no display: EGL on surfaceless Mesa, or a GPU. The GIL is released.)doc");
    m.def(
        "render_png",
        [](py::handle item, const std::filesystem::path& path, int width, int height, double azimuth, double elevation,
           const std::string& up, py::handle show, bool orthographic, int samples) {
            const Image image =
                renderPicture(item, specOf(width, height, azimuth, elevation, up, show, orthographic, samples));
            std::string error;
            bool ok = false;
            {
                py::gil_scoped_release release;
                ok = writePng(path.string(), image, error);
            }
            if (!ok) {
                PyErr_SetString(PyExc_OSError, error.c_str());
                throw py::error_already_set();
            }
        },
        py::arg("item"), py::arg("path"), py::arg("width") = 640, py::arg("height") = 480, py::arg("azimuth") = 30.0,
        py::arg("elevation") = 20.0, py::arg("up") = "y", py::arg("show") = py::none(), py::arg("orthographic") = false,
        py::arg("samples") = 4, "render() written as a PNG file, whole or not at all.");
}
#else
void bindRender(py::module_& m) { m.attr("HAVE_RENDER") = false; }
#endif

}  // namespace swept::python
