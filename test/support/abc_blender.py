"""Opens an .abc file in Blender (the bpy module) and prints what Blender made of it, one JSON line:
every curves object with its curve and point counts, points back in the file's own axes (Blender
turns the file's +Y up into its +Z up), radii, curve types, and the names of all attributes read.
usage: python abc_blender.py FILE.abc"""
import json
import sys

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.wm.alembic_import(filepath=sys.argv[1])
out = {"result": sorted(result), "objects": {}}
for ob in bpy.context.scene.objects:
    entry = {"type": ob.type, "parent": ob.parent.name if ob.parent else None}
    m = ob.matrix_world
    entry["identity"] = all(abs(m[i][j] - (1.0 if i == j else 0.0)) < 1e-9 for i in range(4) for j in range(4))
    if ob.type == "CURVES":
        d = ob.data
        entry["curves"] = len(d.curves)
        entry["points"] = len(d.points)
        entry["counts"] = [c.points_length for c in d.curves]
        pts = []
        for p in d.points:
            x, y, z = p.position
            pts += [x, z, -y]
        entry["positions"] = pts
        entry["radius"] = [p.radius for p in d.points]
        ct = d.attributes.get("curve_type")
        entry["curveTypes"] = sorted({a.value for a in ct.data}) if ct else None
        entry["attributes"] = sorted(a.name for a in d.attributes)
    out["objects"][ob.name] = entry
print(json.dumps(out))
