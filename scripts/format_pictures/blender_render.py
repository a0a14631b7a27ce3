# Renders one mesh file swept wrote, as Blender imports it, to a PNG.
#
#   blender -b --factory-startup --python blender_render.py -- IN.(glb|gltf|stl) OUT.png [ENGINE]
#
# The importer is Blender's own (glTF 2.0 or STL, with their default
# options), so the picture shows what a Blender user gets: the objects'
# names, their materials and the way up. The scene around them is fixed:
# a grid on Blender's ground plane (z = 0, or the model's lowest z where
# it reaches below; Blender is z-up), Blender's axes as arrows (x red,
# y green, z blue), a grey sky and a sun (for Cycles), and a camera from
# the front right above that frames the objects. It prints each object's
# name, triangle and vertex counts, material and bounds, for the log.
#
# ENGINE: workbench (the default: the viewport's solid look, studio
# light, the materials' viewport colours, which the glTF importer sets
# from baseColorFactor; Debian 12's Blender 3.4 renders it in the
# background with no display and no GPU, printing EGL errors on the way)
# or cycles (the CPU path tracer: slower, and grainy, since Debian's
# build has no denoiser; for where Workbench gets no OpenGL context).

import math
import sys

import bpy
import numpy
from mathutils import Vector

# Debian 12's Blender 3.4 glTF importer still uses numpy.bool, an alias
# that Debian's numpy 1.24 removed: every glTF import stops with
# AttributeError in set_poly_smoothing. Put the alias back, for this run.
if "bool" not in numpy.__dict__:
    numpy.bool = bool


def fail(message):
    print("blender_render.py: " + message, file=sys.stderr)
    sys.exit(1)


argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(argv) not in (2, 3):
    fail("usage: blender -b --python blender_render.py -- IN.(glb|gltf|stl) OUT.png [workbench|cycles]")
source, target = argv[:2]
engine = argv[2] if len(argv) == 3 else "workbench"
if engine not in ("workbench", "cycles"):
    fail("ENGINE is workbench or cycles, not " + engine)
kind = source.rsplit(".", 1)[-1].lower()

# An empty scene: --factory-startup's cube, light and camera go.
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene

before = set(bpy.data.objects)
if kind in ("glb", "gltf"):
    result = bpy.ops.import_scene.gltf(filepath=source)
elif kind == "stl":
    result = bpy.ops.import_mesh.stl(filepath=source)
else:
    fail("cannot import ." + kind + " (glb, gltf or stl)")
if "FINISHED" not in result:
    fail("the importer did not finish: " + str(result))
meshes = [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
if not meshes:
    fail("the importer made no mesh object from " + source)

# STL carries no material: give it a plain one, so it is not Blender's pink.
plain = bpy.data.materials.new("plain grey")
plain.use_nodes = True
plain.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.62, 0.66, 0.75, 1)
plain.diffuse_color = (0.62, 0.66, 0.75, 1)  # Workbench's colour

lo = Vector((math.inf,) * 3)
hi = Vector((-math.inf,) * 3)
total = 0
print("blender_render.py: %s: %d mesh object(s)" % (source.rsplit("/", 1)[-1], len(meshes)))
for o in sorted(meshes, key=lambda o: o.name):
    mesh = o.data
    mesh.calc_loop_triangles()
    triangles = len(mesh.loop_triangles)
    total += triangles
    if not mesh.materials:
        mesh.materials.append(plain)
    corners = [o.matrix_world @ Vector(c) for c in o.bound_box]
    olo = Vector(min(c[i] for c in corners) for i in range(3))
    ohi = Vector(max(c[i] for c in corners) for i in range(3))
    lo = Vector(min(lo[i], olo[i]) for i in range(3))
    hi = Vector(max(hi[i], ohi[i]) for i in range(3))
    parent = (" (parent %s)" % o.parent.name) if o.parent else ""
    print("  object %-24s mesh %-24s %7d triangles %6d vertices  material %s%s" % (
        repr(o.name), repr(mesh.name), triangles, len(mesh.vertices),
        ", ".join(repr(m.name) for m in mesh.materials if m), parent))
    print("    world bounds x %.3f..%.3f  y %.3f..%.3f  z %.3f..%.3f" % (
        olo.x, ohi.x, olo.y, ohi.y, olo.z, ohi.z))
print("  total %d triangles; together x %.3f..%.3f  y %.3f..%.3f  z %.3f..%.3f" % (
    total, lo.x, hi.x, lo.y, hi.y, lo.z, hi.z))

center = (lo + hi) / 2
radius = max((hi - lo).length / 2, 1e-6)

# The floor: a grid of lines on Blender's ground plane (z = 0), or just
# under the model where it reaches below it.
floor_z = min(0.0, lo.z)
size = 1.0 * radius
bpy.ops.mesh.primitive_grid_add(x_subdivisions=11, y_subdivisions=11, size=2 * size,
                                location=(center.x, center.y, floor_z))
grid = bpy.context.active_object
grid.name = "floor grid"
wire = grid.modifiers.new("wire", "WIREFRAME")
wire.thickness = 0.006 * size
floor_material = bpy.data.materials.new("floor lines")
floor_material.use_nodes = True
floor_material.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.5, 0.5, 0.55, 1)
floor_material.diffuse_color = (0.5, 0.5, 0.55, 1)
grid.data.materials.append(floor_material)

# Blender's axes at the model's front left corner, as arrows of a third of the
# model's size: x red, y green, z blue (up).
axis_base = Vector((lo.x - 0.25 * radius, lo.y - 0.25 * radius, floor_z))
axis_length = 0.35 * radius


def arrow(axis, colour):
    direction = Vector([1.0 if i == axis else 0.0 for i in range(3)])
    material = bpy.data.materials.new("axis %d" % axis)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = colour
    bsdf.inputs["Emission"].default_value = colour
    bsdf.inputs["Emission Strength"].default_value = 0.6
    material.diffuse_color = colour
    rotation = Vector((0, 0, 1)).rotation_difference(direction)
    parts = ((bpy.ops.mesh.primitive_cylinder_add, dict(radius=0.025 * radius, depth=axis_length), 0.5),
             (bpy.ops.mesh.primitive_cone_add, dict(radius1=0.06 * radius, depth=0.12 * radius), 1.0))
    for add, shape, along in parts:
        add(location=axis_base + direction * (axis_length * along), **shape)
        part = bpy.context.active_object
        part.rotation_mode = "QUATERNION"
        part.rotation_quaternion = rotation
        part.data.materials.append(material)


arrow(0, (0.85, 0.12, 0.1, 1))
arrow(1, (0.1, 0.7, 0.15, 1))
arrow(2, (0.15, 0.3, 0.95, 1))

# The sky: flat grey light from all around, so the shadow side is not black.
world = bpy.data.worlds.new("grey sky")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.16, 0.17, 0.2, 1)
world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.9
world.color = (0.16, 0.17, 0.2)  # Workbench's background
scene.world = world

sun_data = bpy.data.lights.new("sun", "SUN")
sun_data.energy = 2.2
sun_data.angle = math.radians(2)
sun = bpy.data.objects.new("sun", sun_data)
scene.collection.objects.link(sun)
sun.rotation_euler = (math.radians(40), 0, math.radians(30))

# The camera: from the front (-y) right (+x) and above, looking at the
# centre; the distance fits the bounding sphere into the narrower view.
camera_data = bpy.data.cameras.new("camera")
camera_data.lens = 50
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
scene.camera = camera
view = Vector((0.55, -1.0, 0.55)).normalized()
frame_lo = Vector(min(lo[i], axis_base[i]) for i in range(3))
frame_hi = Vector(max(hi[i], axis_base[i]) for i in range(3))
center = (frame_lo + frame_hi) / 2
radius = (frame_hi - frame_lo).length / 2
half_angle = min(camera_data.angle_x, camera_data.angle_y) / 2
distance = radius / math.sin(half_angle) * 0.98
camera.location = center + view * distance
camera.rotation_euler = (-view).to_track_quat("-Z", "Y").to_euler()
camera_data.clip_end = distance * 10

if engine == "workbench":
    scene.render.engine = "BLENDER_WORKBENCH"
    shading = scene.display.shading
    shading.light = "STUDIO"
    shading.color_type = "MATERIAL"
    shading.show_shadows = False  # its stencil shadows streak the thread's shadow over the core
    shading.show_cavity = False
    shading.show_specular_highlight = True
    scene.display.render_aa = "16"
    print("blender_render.py: Workbench, studio light, the materials' viewport colours")
else:
    import _cycles  # Cycles' own module says whether it has the denoiser (Debian's has not)

    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.use_denoising = bool(getattr(_cycles, "with_openimagedenoise", False))
    scene.cycles.samples = 24 if scene.cycles.use_denoising else 128
    scene.cycles.max_bounces = 3
    print("blender_render.py: Cycles on the CPU, %d samples, %s" % (
        scene.cycles.samples, "denoised" if scene.cycles.use_denoising else "no denoiser in this Blender"))
scene.view_settings.view_transform = "Standard"
scene.render.resolution_x = 960
scene.render.resolution_y = 720
scene.render.resolution_percentage = 100
scene.render.dither_intensity = 0  # dither noise would triple the PNG's size
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGB"
scene.render.image_settings.compression = 90
scene.render.filepath = target
bpy.ops.render.render(write_still=True)
print("blender_render.py: wrote " + target)
