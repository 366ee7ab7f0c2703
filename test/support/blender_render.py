"""Renders a hairsketch USD export in Blender (the bpy module, Cycles on the CPU) from the page's camera
and under the page's lights, so a browser test can compare the two pictures (e2e/blender-compare.ts).

usage: python blender_render.py SPEC.json

SPEC (all lengths in the file's cm, +Y up, as the page works):
  usd        the .usda file the page exported
  out        folder for the pictures
  width, height, samples
  widths     "file" (the file's own widths), or [root, tip] cm: an even taper instead
  views      [{name, camera: {eye, target, up, fovY, near, far},
               lights: [{name, towards: [x, y, z], colour: [r, g, b], shadow: bool}], ambient: [r, g, b]}]
  hair, skin optional material overrides (see HAIR and SKIN below)

For each view it writes NAME.png (head and hair on a transparent background) and NAME-hair.png (the same
frame with the head as a holdout: its alpha is where the hair covers the picture), 8-bit straight-alpha
sRGB through Blender's "Standard" view transform, and prints one JSON line with what it did.
"""
import json
import math
import sys
import time

import bpy
from mathutils import Matrix, Vector

spec = json.load(open(sys.argv[-1]))
t0 = time.time()
bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.wm.usd_import(filepath=spec["usd"])
if result != {"FINISHED"}:
    raise SystemExit(f"usd_import: {result}")
hair = next(o for o in bpy.context.scene.objects if o.type == "CURVES")
head = next(o for o in bpy.context.scene.objects if o.type == "MESH")
t_import = time.time() - t0

# The importer keeps the file's cm and +Y up in the objects and puts the conversion (x 0.01, +Y up to
# +Z up) in their transform: the same matrix takes the page's camera and lights into Blender's world.
M = hair.matrix_world.copy()
R = M.to_3x3().normalized()
scale = M.to_3x3().col[0].length


def world(p):
    return M @ Vector(p)


def direction(d):
    return (R @ Vector(d)).normalized()


# Hair: Cycles' Principled Hair BSDF (Chiang) coloured directly from our per-strand displayColor (linear
# RGB, what the page shades with). The page varies each strand's lightness by +-20 % around the colour,
# and so does this (Hair Info's Random).
HAIR = {"roughness": 0.3, "radial_roughness": 0.3, "coat": 0.0, "ior": 1.55, "variation": 0.2,
        "random_roughness": 0.0, "gain": 1.0}
HAIR.update(spec.get("hair", {}))
# The head: the page's matte skin (linear RGB 0.72, 0.5, 0.4) is a wrapped diffuse with a warm band at
# the terminator (HEAD_FRAG in src/render/shaders.ts); facing the viewer under its lights it reflects
# about 1.33, 1.19 and 1.15 times what a Lambert surface of that colour does, so Cycles' skin carries
# those factors in its colour.
SKIN = {"colour": [0.96, 0.595, 0.46], "roughness": 0.6, "specular": 0.2, "subsurface": 0.0, "subsurface_cm": 0.3}
SKIN.update(spec.get("skin", {}))


def hair_material():
    m = bpy.data.materials.new("hairsketch hair")
    m.use_nodes = True
    nodes, links = m.node_tree.nodes, m.node_tree.links
    nodes.clear()
    out = nodes.new("ShaderNodeOutputMaterial")
    bsdf = nodes.new("ShaderNodeBsdfHairPrincipled")
    bsdf.model = "CHIANG"
    bsdf.parametrization = "COLOR"
    attr = nodes.new("ShaderNodeAttribute")
    attr.attribute_type = "GEOMETRY"
    attr.attribute_name = "displayColor"
    # each strand lighter or darker by up to `variation`, around the colour times `gain`
    info = nodes.new("ShaderNodeHairInfo")
    factor = nodes.new("ShaderNodeMath")
    factor.operation = "MULTIPLY_ADD"
    links.new(info.outputs["Random"], factor.inputs[0])
    factor.inputs[1].default_value = 2 * HAIR["variation"] * HAIR["gain"]
    factor.inputs[2].default_value = (1 - HAIR["variation"]) * HAIR["gain"]
    scaled = nodes.new("ShaderNodeVectorMath")
    scaled.operation = "SCALE"
    links.new(attr.outputs["Color"], scaled.inputs[0])
    links.new(factor.outputs[0], scaled.inputs["Scale"])
    links.new(scaled.outputs["Vector"], bsdf.inputs["Color"])
    bsdf.inputs["Roughness"].default_value = HAIR["roughness"]
    bsdf.inputs["Radial Roughness"].default_value = HAIR["radial_roughness"]
    bsdf.inputs["Coat"].default_value = HAIR["coat"]
    bsdf.inputs["IOR"].default_value = HAIR["ior"]
    bsdf.inputs["Random Roughness"].default_value = HAIR["random_roughness"]
    links.new(bsdf.outputs[0], out.inputs["Surface"])
    return m


def skin_material():
    m = bpy.data.materials.new("hairsketch skin")
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = tuple(SKIN["colour"]) + (1.0,)
    bsdf.inputs["Roughness"].default_value = SKIN["roughness"]
    bsdf.inputs["Specular IOR Level"].default_value = SKIN["specular"]
    bsdf.inputs["Subsurface Weight"].default_value = SKIN["subsurface"]
    bsdf.inputs["Subsurface Scale"].default_value = SKIN["subsurface_cm"] * scale
    return m


hair.data.materials.clear()
hair.data.materials.append(hair_material())
head.data.materials.clear()
head.data.materials.append(skin_material())

# Widths: the file's (radius = width / 2, already read by the importer), or [root, tip] in cm tapering
# evenly between them, to see what other widths would give (the files wrote 0.008 -> 0.003 before issue 21).
if spec.get("widths", "file") != "file":
    root, tip = spec["widths"]
    d = hair.data
    radii = []
    for c in d.curves:
        n = c.points_length
        radii += [0.5 * (root + (tip - root) * j / max(1, n - 1)) for j in range(n)]
    d.attributes["radius"].data.foreach_set("value", radii)
    d.update_tag()

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = spec.get("samples", 32)
scene.cycles.use_adaptive_sampling = False
# few samples, denoised (as a user would) for the picture; the mask's render needs only its alpha
scene.cycles.denoiser = "OPENIMAGEDENOISE"
# a pixel's own samples only, near the page's box of MSAA samples (Blender's default spreads 1.5 px)
scene.cycles.filter_width = 1.0
# bounces enough for light to pass through a few layers of hair, few enough to stay quick
scene.cycles.max_bounces = 8
scene.cycles.diffuse_bounces = 2
scene.cycles.glossy_bounces = 4
scene.cycles.transmission_bounces = 8
scene.cycles.transparent_max_bounces = 8
scene.cycles_curves.shape = "THICK"
scene.render.film_transparent = True
scene.render.resolution_x = spec["width"]
scene.render.resolution_y = spec["height"]
scene.render.resolution_percentage = 100
scene.render.threads_mode = "FIXED"
scene.render.threads = spec.get("threads", 2)
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGBA"
scene.render.image_settings.color_depth = "8"
# plain sRGB encoding, as the page's shaders write it (Blender's default AgX would tone-map)
scene.view_settings.view_transform = "Standard"
scene.view_settings.look = "None"
scene.view_settings.exposure = 0.0
scene.view_settings.gamma = 1.0

world_data = bpy.data.worlds.new("ambient")
world_data.use_nodes = True
background = world_data.node_tree.nodes["Background"]
scene.world = world_data

cam_data = bpy.data.cameras.new("page camera")
cam_data.sensor_fit = "VERTICAL"
cam_ob = bpy.data.objects.new("page camera", cam_data)
scene.collection.objects.link(cam_ob)
scene.camera = cam_ob
suns = {}

report = {"import_s": round(t_import, 2), "curves": len(hair.data.curves), "points": len(hair.data.points),
          "views": {}}
for view in spec["views"]:
    c = view["camera"]
    cam_data.angle_y = math.radians(c["fovY"])
    cam_data.clip_start = c["near"] * scale
    cam_data.clip_end = c["far"] * scale
    eye, target = world(c["eye"]), world(c["target"])
    f = (target - eye).normalized()
    r = f.cross(direction(c["up"])).normalized()
    u = r.cross(f)
    # a camera looks down its -Z with +Y up
    cam_ob.matrix_world = Matrix.Translation(eye) @ Matrix((r, u, -f)).transposed().to_4x4()

    # A sun per page light, shining from `towards`; the ambient is the world's colour (a uniform sky of
    # radiance A lights an open diffuse surface with A, as the page's ambient term does).
    for light in view["lights"]:
        sun = suns.get(light["name"])
        if sun is None:
            data = bpy.data.lights.new(light["name"], "SUN")
            sun = bpy.data.objects.new(light["name"], data)
            scene.collection.objects.link(sun)
            suns[light["name"]] = sun
        col = light["colour"]
        peak = max(col)
        sun.data.color = tuple(v / peak for v in col)
        # a Cycles sun of strength S lights a facing diffuse surface of albedo a to a * S / pi; the page's
        # light of strength S to a * S
        sun.data.energy = math.pi * peak * light.get("gain", 1.0)
        sun.data.angle = math.radians(light.get("angleDeg", 3.0))
        sun.data.use_shadow = light.get("shadow", True)
        sun.matrix_world = direction(light["towards"]).to_track_quat("Z", "Y").to_matrix().to_4x4()
    amb = view["ambient"]
    background.inputs["Color"].default_value = tuple(amb) + (1.0,)
    background.inputs["Strength"].default_value = 1.0

    times = {}
    for kind, holdout in (("full", False), ("hair", True)):
        head.is_holdout = holdout
        scene.cycles.use_denoising = spec.get("denoise", True) and not holdout
        # the mask is the alpha, which only the camera's rays decide: no bounces needed for it
        scene.cycles.max_bounces = 0 if holdout else 8
        scene.render.filepath = f"{spec['out']}/{view['name']}{'-hair' if holdout else ''}.png"
        t = time.time()
        bpy.ops.render.render(write_still=True)
        times[kind] = round(time.time() - t, 2)
    head.is_holdout = False
    report["views"][view["name"]] = times
report["total_s"] = round(time.time() - t0, 2)
print(json.dumps(report))
