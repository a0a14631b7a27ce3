"""swept: parametric curves and the surfaces swept from them.

Curves (BSpline, Nurbs, Bezier, CourseBezier, CourseBSpline, Hermite,
CatmullRom, NaturalSpline, Circle, Conic) are made from NumPy arrays and
evaluated at arrays of parameters; models are parsed from SWP text or read
from files, with their errors raised as ModelError; surfaces are built into
Meshes whose arrays are NumPy views of their memory; meshes and models are
written in every format the command line writes, and rendered without a
display. The tutorial is docs/python.md.
"""

from ._swept import (  # noqa: F401
    HAVE_RENDER,
    BezierPatches,
    Bezier,
    BSpline,
    CatmullRom,
    Circle,
    Conic,
    CourseBezier,
    CourseBSpline,
    Curve,
    Diagnostic,
    Easing,
    Extrusion,
    Figure,
    Frames,
    Hermite,
    Joint,
    JointContinuity,
    Loft,
    Mesh,
    MeshCheck,
    Model,
    ModelError,
    NaturalSpline,
    Nurbs,
    PatchFile,
    Revolution,
    SplineSurface,
    Surface,
    Svg,
    Sweep,
    Text,
    __version__,
    set_threads,
    threads,
    write_meshes,
    write_svg,
)

if HAVE_RENDER:
    from ._swept import render, render_png  # noqa: F401

# The classes and functions say they are swept's (help(), reprs, tracebacks),
# not the extension module's.
for _value in list(globals().values()):
    if getattr(_value, "__module__", None) == "swept._swept":
        try:
            _value.__module__ = __name__
        except (AttributeError, TypeError):
            pass
del _value

__all__ = [name for name in dir() if not name.startswith("_") and name != "HAVE_RENDER"] + ["HAVE_RENDER"]
