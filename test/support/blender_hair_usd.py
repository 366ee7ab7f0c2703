"""Makes a USD text file the way an artist's Blender 5.0 would: a head sphere (radius 0.1 m at 1.5 m up)
and a hair curves object with two Catmull-Rom curves rooted on it, exported by Blender's own USD exporter
(metres, +Z up, object transforms). usage: python blender_hair_usd.py OUT.usda"""
import sys

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.mesh.primitive_uv_sphere_add(radius=0.1, location=(0, 0, 1.5))
bpy.context.active_object.name = "head"
data = bpy.data.hair_curves.new("hair")
ob = bpy.data.objects.new("hair", data)
bpy.context.scene.collection.objects.link(ob)
ob.location = (0, 0, 1.5)
data.add_curves([4, 5])
points = [(0, 0, 0.1), (0, 0.01, 0.12), (0, 0.02, 0.14), (0, 0.03, 0.16),
          (0.1, 0, 0), (0.12, 0, -0.01), (0.14, 0, -0.03), (0.16, 0, -0.05), (0.17, 0, -0.07)]
for p, xyz in zip(data.points, points):
    p.position = xyz
result = bpy.ops.wm.usd_export(filepath=sys.argv[-1], export_materials=False)
sys.exit(0 if result == {"FINISHED"} else 1)
