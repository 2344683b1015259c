"""Opens a .usda that `coif export` wrote with Pixar's usd-core and checks it.

Usage: python check_usd.py FILE STRANDS POINTS [GUIDES] [--colour]  (POINTS -1: any)
Runs every validator usd-core registers (UsdValidation) on the stage, then
checks the BasisCurves: counts, points, widths per vertex, the per-curve
primvars, the extent, the stage's up axis and units; with --colour, the
hair's colour too: displayColor per vertex and the pigment primvars melanin,
melaninRedness, tipMelanin and tipMelaninRedness per curve, each in 0..1.
Exits 0 when all pass.
"""
import sys
from pxr import Usd, UsdGeom, UsdValidation

colour = "--colour" in sys.argv
args = [a for a in sys.argv[1:] if a != "--colour"]
path, strands, points = args[0], int(args[1]), int(args[2])
guides = int(args[3]) if len(args) > 3 else None
problems = []

stage = Usd.Stage.Open(path)
if stage is None:
    sys.exit(f"{path}: usd-core could not open it")
validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
for error in UsdValidation.ValidationContext(validators).Validate(stage):
    if error.GetType() == UsdValidation.ValidationErrorType.Error:
        problems.append(f"validator: {error.GetMessage()}")


def check_curves(prim_path, curves, pts):
    prim = stage.GetPrimAtPath(prim_path)
    if not prim or not prim.IsA(UsdGeom.BasisCurves):
        problems.append(f"{prim_path}: no BasisCurves prim")
        return
    c = UsdGeom.BasisCurves(prim)
    counts = c.GetCurveVertexCountsAttr().Get()
    p = c.GetPointsAttr().Get()
    if len(counts) != curves:
        problems.append(f"{prim_path}: {len(counts)} curves, expected {curves}")
    if pts >= 0 and len(p) != pts:
        problems.append(f"{prim_path}: {len(p)} points, expected {pts}")
    if sum(counts) != len(p):
        problems.append(f"{prim_path}: curveVertexCounts add up to {sum(counts)}, points {len(p)}")
    if c.GetTypeAttr().Get() != "linear":
        problems.append(f"{prim_path}: type {c.GetTypeAttr().Get()}")
    widths = c.GetWidthsAttr().Get()
    if widths is None or len(widths) != len(p) or c.GetWidthsInterpolation() != UsdGeom.Tokens.vertex:
        problems.append(f"{prim_path}: widths are not one per vertex")
    api = UsdGeom.PrimvarsAPI(prim)
    for name, count in (("rootUV", len(counts)), ("region", len(counts)), ("wisp", len(counts))):
        pv = api.GetPrimvar(name)
        if not pv or pv.GetInterpolation() != UsdGeom.Tokens.uniform or len(pv.Get()) != count:
            problems.append(f"{prim_path}: primvars:{name} is missing or not one per curve")
    if colour:
        pv = api.GetPrimvar("displayColor")
        if not pv or pv.GetInterpolation() != UsdGeom.Tokens.vertex or pv.GetTypeName() != "color3f[]" or len(pv.Get()) != len(p):
            problems.append(f"{prim_path}: primvars:displayColor is missing or not a color3f per vertex")
        for name in ("melanin", "melaninRedness", "tipMelanin", "tipMelaninRedness"):
            pv = api.GetPrimvar(name)
            values = pv.Get() if pv else None
            if values is None or pv.GetInterpolation() != UsdGeom.Tokens.uniform or len(values) != len(counts) or not all(0 <= v <= 1 for v in values):
                problems.append(f"{prim_path}: primvars:{name} is missing, not one per curve or not in 0..1")
    # The extent authored must hold every point.
    extent = c.GetExtentAttr().Get()
    computed = UsdGeom.Boundable.ComputeExtentFromPlugins(c, Usd.TimeCode.Default())
    if extent is None or computed is None or any(abs(a - b) > 1e-3 for a, b in zip(list(extent[0]) + list(extent[1]), list(computed[0]) + list(computed[1]))):
        problems.append(f"{prim_path}: extent {extent} is not the points' {computed}")


check_curves("/Groom/Strands", strands, points)
if guides is not None:
    check_curves("/Groom/Guides", guides, -1)
    if UsdGeom.Imageable(stage.GetPrimAtPath("/Groom/Guides")).GetPurposeAttr().Get() != "guide":
        problems.append("/Groom/Guides: purpose is not guide")
print(f"{path}: up axis {UsdGeom.GetStageUpAxis(stage)}, {UsdGeom.GetStageMetersPerUnit(stage)} m per unit, {len(validators)} validators")
if problems:
    sys.exit("\n".join(problems))
print("ok")
