"""Opens a scene stage that `coif export --scene` wrote with Pixar's usd-core.

Usage: python check_scene_usd.py FILE
Runs every validator usd-core registers and prints one JSON object of what a
renderer traversing the stage finds: the cameras (position, view direction,
up, vertical field of view, in the stage's frame), the distant lights
(direction toward each, intensity, colour), the curves drawn (with their
primvars and interpolation), the meshes, the stage's up axis and units, and
the validators' errors. The test compares it with what it asked for.
"""
import json
import sys
from pxr import Gf, Usd, UsdGeom, UsdLux, UsdRender, UsdValidation

path = sys.argv[1]
stage = Usd.Stage.Open(path)
if stage is None:
    sys.exit(f"{path}: usd-core could not open it")
validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
errors = [e.GetMessage() for e in UsdValidation.ValidationContext(validators).Validate(stage)
          if e.GetType() == UsdValidation.ValidationErrorType.Error]
xf = UsdGeom.XformCache(Usd.TimeCode.Default())
unit = lambda v: list(Gf.Vec3d(v).GetNormalized())
cameras, lights, curves, meshes = [], [], [], []
# The default traversal is what a renderer draws: defined, active, not abstract (a class is left out).
for prim in stage.Traverse():
    world = xf.GetLocalToWorldTransform(prim)
    if prim.IsA(UsdGeom.Camera):
        cam = UsdGeom.Camera(prim).GetCamera(Usd.TimeCode.Default())
        cameras.append({
            "path": str(prim.GetPath()), "position": list(world.ExtractTranslation()),
            "view": unit(cam.frustum.ComputeViewDirection()), "up": unit(cam.frustum.ComputeUpVector()),
            "fov": cam.GetFieldOfView(Gf.Camera.FOVVertical), "aspect": cam.aspectRatio,
        })
    elif prim.IsA(UsdLux.DistantLight):
        api = UsdLux.LightAPI(prim)
        lights.append({
            "path": str(prim.GetPath()), "toward": unit(world.TransformDir(Gf.Vec3d(0, 0, 1))),
            "intensity": api.GetIntensityAttr().Get(), "color": list(api.GetColorAttr().Get()),
            "normalize": api.GetNormalizeAttr().Get(), "shadow": UsdLux.ShadowAPI(prim).GetShadowEnableAttr().Get(),
        })
    elif prim.IsA(UsdGeom.BasisCurves):
        c = UsdGeom.BasisCurves(prim)
        primvars = {}
        for pv in UsdGeom.PrimvarsAPI(prim).GetPrimvars():
            v = pv.Get()
            primvars[pv.GetPrimvarName()] = {"interpolation": str(pv.GetInterpolation()), "count": 0 if v is None else len(v) if hasattr(v, "__len__") else 1,
                                             "first": None if v is None else float(v[0][0] if hasattr(v[0], "__len__") else v[0]) if hasattr(v, "__len__") else float(v)}
        curves.append({"path": str(prim.GetPath()), "purpose": UsdGeom.Imageable(prim).GetPurposeAttr().Get(),
                       "curves": len(c.GetCurveVertexCountsAttr().Get()), "points": len(c.GetPointsAttr().Get()),
                       "widths": len(c.GetWidthsAttr().Get() or []), "primvars": primvars})
    elif prim.IsA(UsdGeom.Mesh):
        m = UsdGeom.Mesh(prim)
        meshes.append({"path": str(prim.GetPath()), "points": len(m.GetPointsAttr().Get()), "normals": len(m.GetNormalsAttr().Get() or []),
                       "faces": len(m.GetFaceVertexCountsAttr().Get())})
settings = UsdRender.Settings.GetStageRenderSettings(stage)
print(json.dumps({
    "upAxis": UsdGeom.GetStageUpAxis(stage), "metersPerUnit": UsdGeom.GetStageMetersPerUnit(stage),
    "cameras": cameras, "lights": lights, "curves": curves, "meshes": meshes, "errors": errors, "validators": len(validators),
    "renderSettings": settings and {"camera": [str(t) for t in settings.GetCameraRel().GetTargets()], "resolution": list(settings.GetResolutionAttr().Get())},
}))
