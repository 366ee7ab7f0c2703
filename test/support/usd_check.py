"""Opens a hairsketch .usda export with Pixar's USD library, runs every registered validator,
and checks what the stage holds against the counts the exporter promised.

usage: usd_check.py FILE.usda EXPECTED_JSON
EXPECTED_JSON: {"meshPoints": n, "meshFaces": n, "curvesPrim": "/hairsketch/hair" or null,
                "curves": n, "curvePoints": n}
Prints one JSON line (what was found); exits 1 when a validator reports an error or a count
or setting is wrong.
"""
import json
import sys

from pxr import Usd, UsdGeom, UsdValidation


def main() -> int:
    path, expected = sys.argv[1], json.loads(sys.argv[2])
    stage = Usd.Stage.Open(path)
    problems = []

    registry = UsdValidation.ValidationRegistry()
    validators = registry.GetOrLoadAllValidators()
    context = UsdValidation.ValidationContext(validators)
    errors = context.Validate(stage)
    found = {"validators": len(validators), "validationErrors": [], "validationWarnings": []}
    for e in errors:
        text = f"{e.GetName()}: {e.GetMessage()}"
        if e.GetType() == UsdValidation.ValidationErrorType.Error:
            found["validationErrors"].append(text)
        else:
            found["validationWarnings"].append(text)
    if found["validationErrors"]:
        problems.append("validation errors")

    found["metersPerUnit"] = UsdGeom.GetStageMetersPerUnit(stage)
    found["upAxis"] = str(UsdGeom.GetStageUpAxis(stage))
    found["defaultPrim"] = str(stage.GetDefaultPrim().GetPath())
    authored = UsdGeom.StageHasAuthoredMetersPerUnit(stage) and stage.HasAuthoredMetadata("upAxis")
    if not authored or found["metersPerUnit"] != 0.01 or found["upAxis"] != "Y":
        problems.append("stage units or up axis")

    mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/hairsketch/surface"))
    if not mesh:
        problems.append("no Mesh at /hairsketch/surface")
    else:
        found["meshPoints"] = len(mesh.GetPointsAttr().Get())
        counts = mesh.GetFaceVertexCountsAttr().Get()
        found["meshFaces"] = len(counts)
        found["meshIndices"] = len(mesh.GetFaceVertexIndicesAttr().Get())
        normals = mesh.GetNormalsAttr().Get()
        found["meshNormals"] = len(normals) if normals else 0
        if found["meshNormals"] != found["meshPoints"] or mesh.GetNormalsInterpolation() != "vertex":
            problems.append("mesh normals (one per point)")
        elif any(abs(n.GetLength() - 1) > 1e-3 for n in normals):
            problems.append("mesh normals not unit length")
    root = stage.GetPrimAtPath("/hairsketch")
    found["kind"] = str(Usd.ModelAPI(root).GetKind()) if root else None
    if found["kind"] != "component":
        problems.append("root prim kind")
        if found["meshPoints"] != expected["meshPoints"] or found["meshFaces"] != expected["meshFaces"]:
            problems.append("mesh counts")
        if found["meshIndices"] != sum(counts) or max(mesh.GetFaceVertexIndicesAttr().Get()) >= found["meshPoints"]:
            problems.append("mesh indices")

    if expected["curvesPrim"] is None:
        kinds = [p.GetTypeName() for p in stage.Traverse()]
        if "BasisCurves" in kinds:
            problems.append("unexpected curves")
    else:
        curves = UsdGeom.BasisCurves(stage.GetPrimAtPath(expected["curvesPrim"]))
        if not curves:
            problems.append(f"no BasisCurves at {expected['curvesPrim']}")
        else:
            vc = curves.GetCurveVertexCountsAttr().Get()
            pts = curves.GetPointsAttr().Get()
            widths = curves.GetWidthsAttr().Get()
            api = UsdGeom.PrimvarsAPI(curves)
            colour = api.GetPrimvar("displayColor")
            index = api.GetPrimvar("clusterIndex")
            found.update(
                type=curves.GetTypeAttr().Get(),
                basis=curves.GetBasisAttr().Get(),
                wrap=curves.GetWrapAttr().Get(),
                curves=len(vc),
                curvePoints=len(pts),
                sumVertexCounts=int(sum(vc)),
                widths=len(widths),
                widthsInterpolation=curves.GetWidthsInterpolation(),
                displayColors=len(colour.Get()),
                displayColorInterpolation=colour.GetInterpolation(),
                clusterIndices=len(index.Get()),
                clusterIndexInterpolation=index.GetInterpolation(),
                minVertexCount=int(min(vc)) if len(vc) else 0,
            )
            if (found["type"], found["basis"], found["wrap"]) != ("cubic", "catmullRom", "pinned"):
                problems.append("curve type")
            if found["curves"] != expected["curves"] or found["curvePoints"] != expected["curvePoints"]:
                problems.append("curve counts")
            if found["sumVertexCounts"] != found["curvePoints"] or found["minVertexCount"] < 2:
                problems.append("curveVertexCounts")
            if found["widths"] != found["curvePoints"] or found["widthsInterpolation"] != "vertex":
                problems.append("widths")
            if found["displayColors"] != found["curves"] or found["displayColorInterpolation"] != "uniform":
                problems.append("displayColor")
            if found["clusterIndices"] != found["curves"] or found["clusterIndexInterpolation"] != "uniform":
                problems.append("clusterIndex")
            # The authored extent must hold every point.
            ext = curves.GetExtentAttr().Get()
            lo, hi = ext[0], ext[1]
            if any(p[k] < lo[k] or p[k] > hi[k] for p in pts for k in range(3)):
                problems.append("extent")

    found["problems"] = problems
    print(json.dumps(found))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
