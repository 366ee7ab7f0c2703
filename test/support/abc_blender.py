"""Opens an .abc or .usda file in Blender (the bpy module) and prints what Blender made of it, one JSON line:
every curves object with its curve and point counts, points in the file's own axes and units, radii, curve types, and the names of all attributes read.
Meshes report their vertex and face counts. usage: python abc_blender.py FILE.abc|FILE.usda"""
import json
import sys

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
path = sys.argv[1]
if path.endswith(".abc"):
    result = bpy.ops.wm.alembic_import(filepath=path)
else:
    result = bpy.ops.wm.usd_import(filepath=path)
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
        # Alembic: Blender turns the points themselves to +Z up; USD: it leaves them and turns
        # the root object instead
        abc = path.endswith(".abc")
        for p in d.points:
            x, y, z = p.position
            pts += [x, z, -y] if abc else [x, y, z]
        entry["positions"] = pts
        entry["radius"] = [p.radius for p in d.points]
        ct = d.attributes.get("curve_type")
        entry["curveTypes"] = sorted({a.value for a in ct.data}) if ct else None
        entry["attributes"] = sorted(a.name for a in d.attributes)
        roots = d.attributes.get("rootPosition")
        if roots:
            entry["rootPosition"] = {"domain": roots.domain, "type": roots.data_type,
                                     "values": [c for v in roots.data for c in v.vector]}
    elif ob.type == "MESH":
        entry["vertices"] = len(ob.data.vertices)
        entry["faces"] = len(ob.data.polygons)
    out["objects"][ob.name] = entry
print(json.dumps(out))
