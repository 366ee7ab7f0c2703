"""Takes a USD file through Blender (the bpy module) as an artist would: imports it with Blender's
USD importer and exports the scene again with its USD exporter, both with their default options
(materials left out). usage: python blender_usd_round_trip.py IN.usda OUT.usda"""
import sys

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
if bpy.ops.wm.usd_import(filepath=sys.argv[-2]) != {"FINISHED"}:
    sys.exit(1)
result = bpy.ops.wm.usd_export(filepath=sys.argv[-1], export_materials=False)
sys.exit(0 if result == {"FINISHED"} else 1)
