# Renders the default head in Blender Cycles with eyetooth's default camera, the built-in studio
# environment and light0, for docs/LOOKS.md's side-by-side comparison. For looking only: never
# part of the product or the tests. Run through scripts/blender-compare.sh.
#   blender -b --python-expr "import numpy; numpy.bool = bool" --python scripts/blender-compare.py -- \
#       HEAD.glb STUDIO.exr OUT.exr WIDTH HEIGHT SAMPLES
import math
import os
import sys

import bpy
from mathutils import Vector

head, studio, out, width, height, samples = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=head)

# eyetooth frames (mm, +y up) -> Blender (m, +z up): (x, y, z) -> (x, -z, y) / 1000.
def blender(p):
    return (p[0] / 1000.0, -p[2] / 1000.0, p[1] / 1000.0)

# The default look's blendshapes (render/core/params.cpp defaultBlendshapes).
smile = {"jawOpen": 0.12, "mouthLowerDown_L": 0.45, "mouthLowerDown_R": 0.45, "mouthSmile_L": 0.7,
         "mouthSmile_R": 0.7, "mouthUpperUp_L": 0.5, "mouthUpperUp_R": 0.5}

def principled(name, color, roughness, subsurface=0.0, radius=(1.0, 0.4, 0.2), alpha=1.0, ior=1.4):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    b = m.node_tree.nodes["Principled BSDF"]
    b.inputs["Base Color"].default_value = (*color, 1.0)
    b.inputs["Roughness"].default_value = roughness
    b.inputs["Subsurface"].default_value = subsurface
    b.inputs["Subsurface Radius"].default_value = radius
    b.inputs["Subsurface Color"].default_value = (*color, 1.0)
    b.inputs["IOR"].default_value = ior
    b.inputs["Alpha"].default_value = alpha
    if alpha < 1.0:
        m.blend_method = "BLEND"
    return m

# Albedos from eyetooth's defaults (look_params.inc). Skin: the melanin model's colour at 0.05, as
# measured through a first Cycles render (its forehead radiance ratio to eyetooth's per channel).
# Blender 3.4 scales Subsurface Radius by Subsurface (metres): 0.001 gives radii in mm (skin: Jensen 2001's
# mean free paths, about 3.7, 1.4, 0.7 mm for red, green, blue).
skin = principled("skin", (0.49, 0.27, 0.22), 0.45, subsurface=0.001, radius=(3.7, 1.4, 0.7), ior=1.38)
materials = {
    "M_Face": skin, "M_BackHead": skin,
    "M_Teeth": principled("teeth", (0.56, 0.51, 0.41), 0.25, subsurface=0.0005, ior=1.6),
    "M_GumsTongue": principled("gums", (0.40, 0.10, 0.095), 0.3, subsurface=0.0005),
    "M_ScleraLeft": principled("sclera", (0.75, 0.70, 0.66), 0.2, subsurface=0.0005),
    "M_ScleraRight": None,
    "M_IrisLeft": principled("iris", (0.30, 0.15, 0.06), 0.4), "M_IrisRight": None,
}
materials["M_ScleraRight"] = materials["M_ScleraLeft"]
materials["M_IrisRight"] = materials["M_IrisLeft"]
hidden = {"M_EyeOcclusion", "M_EyeBlend", "M_LacrimalFluid", "M_EyeLashes"}

for obj in bpy.context.scene.objects:
    if obj.type != "MESH":
        continue
    keys = obj.data.shape_keys
    if keys:
        for kb in keys.key_blocks:
            kb.value = smile.get(kb.name, 0.0)
    for slot in obj.material_slots:
        name = slot.material.name if slot.material else ""
        if name in hidden:
            slot.material.blend_method = "CLIP"
            slot.material.use_nodes = True
            nodes = slot.material.node_tree.nodes
            for n in list(nodes):
                if n.type != "OUTPUT_MATERIAL":
                    nodes.remove(n)
            t = nodes.new("ShaderNodeBsdfTransparent")
            slot.material.node_tree.links.new(t.outputs[0], nodes["Material Output"].inputs[0])
        elif name in materials:
            slot.material = materials[name]

# Camera: eyetooth's default (camera.position / target, 30 deg vertical field of view).
cam = bpy.data.cameras.new("camera")
cam.sensor_fit = "VERTICAL"
cam.sensor_height = 24.0
cam.lens = 12.0 / math.tan(math.radians(15.0))
cam.clip_start = 0.01
cam_obj = bpy.data.objects.new("camera", cam)
bpy.context.scene.collection.objects.link(cam_obj)
cam_obj.location = blender((0.0, 5.2, 468.0))
target = bpy.data.objects.new("target", None)
target.location = blender((0.0, 5.2, 96.5))
bpy.context.scene.collection.objects.link(target)
track = cam_obj.constraints.new("TRACK_TO")
track.target = target
track.track_axis = "TRACK_NEGATIVE_Z"
track.up_axis = "UP_Y"
bpy.context.scene.camera = cam_obj

# light0: directional towards (1, 1, 1) (eyetooth frame), intensity 1. eyetooth's lights give
# D = albedo E (n.l) without the Lambert 1/pi (docs/ENVIRONMENT.md), so Blender's sun, in W/m^2
# of irradiance, is pi times as strong. Angle: light0.softness.
sun = bpy.data.lights.new("light0", "SUN")
sun.energy = math.pi
sun.angle = math.radians(2.0)
sun_obj = bpy.data.objects.new("light0", sun)
bpy.context.scene.collection.objects.link(sun_obj)
d = blender((1.0, 1.0, 1.0))
sun_obj.rotation_mode = "QUATERNION"
sun_obj.rotation_quaternion = Vector(d).normalized().to_track_quat("Z", "Y")

# World: the studio map. eyetooth's equirect has +y up and the image centre at -z (its frame),
# i.e. Blender's +Y; Cycles puts the centre of an equirect at +X: the lookup turns -90 deg about Z (+Y to +X).
world = bpy.data.worlds.new("studio")
bpy.context.scene.world = world
world.use_nodes = True
nt = world.node_tree
env = nt.nodes.new("ShaderNodeTexEnvironment")
env.image = bpy.data.images.load(studio)
mapping = nt.nodes.new("ShaderNodeMapping")
coord = nt.nodes.new("ShaderNodeTexCoord")
mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(float(os.environ.get("ET_ENV_ROT", "-90"))))
nt.links.new(coord.outputs["Generated"], mapping.inputs["Vector"])
nt.links.new(mapping.outputs["Vector"], env.inputs["Vector"])
nt.links.new(env.outputs["Color"], nt.nodes["Background"].inputs["Color"])

scene = bpy.context.scene
# ET_ENGINE=eevee: EEVEE at SAMPLES TAA samples instead (issue 14's speed comparison; needs a
# display: run under Xvfb), with soft shadows, subsurface and screen-space reflections as a
# look developer would leave them on.
engine = os.environ.get("ET_ENGINE", "cycles")
if engine == "eevee":
    scene.render.engine = "BLENDER_EEVEE"
    scene.eevee.taa_render_samples = int(samples)
    scene.eevee.use_soft_shadows = True
    scene.eevee.use_ssr = True
    scene.eevee.use_gtao = True
else:
    scene.render.engine = "CYCLES"
    scene.cycles.samples = int(samples)
    scene.cycles.use_denoising = bool(int(os.environ.get("ET_DENOISE", "1")))
scene.render.resolution_x = int(width)
scene.render.resolution_y = int(height)
scene.render.resolution_percentage = 100
scene.render.film_transparent = False
scene.view_settings.view_transform = "Standard"
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "16"
scene.render.filepath = out
# ET_FRAMES=N: a turntable of N frames (the head turning about the vertical axis, 360/N deg a
# frame, as `eyetooth turntable`), each frame's render and write timed ("frame K: S s"); frame 1
# includes EEVEE's shader compiles.
frames = int(os.environ.get("ET_FRAMES", "0"))
if frames <= 0:
    bpy.ops.render.render(write_still=True)
else:
    import time
    parts = [o for o in scene.objects if o.type == "MESH"]
    pivot = bpy.data.objects.new("turntable", None)
    scene.collection.objects.link(pivot)
    for o in parts:
        if o.parent is None:
            o.parent = pivot
    base, ext = os.path.splitext(out)
    for k in range(frames):
        pivot.rotation_euler = (0.0, 0.0, 2.0 * math.pi * k / frames)
        scene.render.filepath = "%s_%04d%s" % (base, k + 1, ext)
        t0 = time.time()
        bpy.ops.render.render(write_still=True)
        print("frame %d: %.3f s" % (k + 1, time.time() - t0), flush=True)
