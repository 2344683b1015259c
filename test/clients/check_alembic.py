"""Checks an Alembic groom with the Alembic library itself (PyPI alembic3d).

Run as: python test/clients/check_alembic.py FILE STRANDS POINTS [--colour]
FILE's ICurves objects (strands and guides) must hold STRANDS curves and POINTS points in all, with
widths, and carry Unreal's groom attributes ("Alembic for Grooms" 1.5) with
their types and scopes: groom_version_major/minor (int16 scalars, 1 and 5, in
the ICurves' .userProperties, where Unreal reads groom-wide values) and, in
.arbGeomParams, groom_guide (int16/int32, uniform, 0 or 1), groom_group_id
(int32, uniform), groom_clumpid (int32, uniform: the wisps), groom_root_uv
(float32[2], uniform); with --colour, groom_color too (float32[3], vertex,
one a point, each channel in 0..1). Exits 0 when all hold,
1 with the failures listed otherwise.
"""
import sys

from alembic3d import Abc, AbcGeom, Util


def curves_objects(obj):
    for child in obj.children:
        if AbcGeom.ICurves.matches(child.getMetaData()):
            yield AbcGeom.ICurves(child, Abc.WrapExistingFlag.kWrapExisting)
        yield from curves_objects(child)


def check(path, strands, points, colour=False):
    problems = []
    curves = list(curves_objects(Abc.IArchive(path).getTop()))
    if not curves:
        return ["no ICurves object"]
    total_curves = total_points = 0
    for c in curves:
        name, schema = c.getName(), c.getSchema()
        sample = schema.getValue()
        n, p = len(sample.getCurvesNumVertices()), len(sample.getPositions())
        total_curves, total_points = total_curves + n, total_points + p
        if not schema.getWidthsParam().valid():
            problems.append(f"{name}: no widths")
        elif len(schema.getWidthsParam().getExpandedValue().getVals()) != p:
            problems.append(f"{name}: widths are not one a point")

        user = schema.getUserProperties()
        for prop, value in (("groom_version_major", 1), ("groom_version_minor", 5)):
            h = user.getPropertyHeader(prop) if user.valid() else None
            if h is None or not h.isScalar() or h.getDataType().getPod() != Util.POD.kInt16POD:
                problems.append(f"{name}: .userProperties lacks the int16 scalar {prop}")
            elif Abc.IInt16Property(user, prop).getValue() != value:
                problems.append(f"{name}: {prop} is not {value}")

        arb = schema.getArbGeomParams()
        expected = {
            "groom_guide": ((Util.POD.kInt16POD, Util.POD.kInt32POD), 1),
            "groom_group_id": ((Util.POD.kInt32POD,), 1),
            "groom_clumpid": ((Util.POD.kInt32POD,), 1),
            "groom_root_uv": ((Util.POD.kFloat32POD,), 2),
        }
        for prop, (pods, extent) in expected.items():
            h = arb.getPropertyHeader(prop) if arb.valid() else None
            if h is None or not h.isArray():
                problems.append(f"{name}: .arbGeomParams lacks the array {prop}")
                continue
            dt = h.getDataType()
            if dt.getPod() not in pods or dt.getExtent() != extent:
                problems.append(f"{name}: {prop} is {dt}, expected {extent} of {pods}")
            if h.getMetaData().get("geoScope") != "uni":
                problems.append(f"{name}: {prop} is not uniform (geoScope {h.getMetaData().get('geoScope')!r})")
            count = len(Abc.IArrayProperty(arb, prop).getValue())  # elements, whatever their extent
            if count != n:
                problems.append(f"{name}: {prop} holds {count} values for {n} curves")
        if colour:
            h = arb.getPropertyHeader("groom_color") if arb.valid() else None
            if h is None or not h.isArray() or h.getDataType().getPod() != Util.POD.kFloat32POD or h.getDataType().getExtent() != 3:
                problems.append(f"{name}: .arbGeomParams lacks groom_color as float32[3]")
            elif h.getMetaData().get("geoScope") != "vtx":
                problems.append(f"{name}: groom_color is not per vertex (geoScope {h.getMetaData().get('geoScope')!r})")
            else:
                rgb = list(Abc.IC3fArrayProperty(arb, "groom_color").getValue())
                if len(rgb) != p or not all(0 <= c[k] <= 1 for c in rgb for k in range(3)):
                    problems.append(f"{name}: groom_color holds {len(rgb)} colours for {p} points, or one outside 0..1")
        if arb.valid() and arb.getPropertyHeader("groom_guide") is not None:
            guides = set(Abc.IArrayProperty(arb, "groom_guide").getValue())
            if not guides <= {0, 1}:
                problems.append(f"{name}: groom_guide holds {sorted(guides)}, expected 0 or 1")

    if total_curves != strands:
        problems.append(f"{total_curves} curves, expected {strands}")
    if total_points != points:
        problems.append(f"{total_points} points, expected {points}")
    return problems


if __name__ == "__main__":
    colour = sys.argv[4:] == ["--colour"]
    if len(sys.argv) != 4 and not colour:
        sys.exit("usage: check_alembic.py FILE STRANDS POINTS [--colour]")
    try:
        found = check(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), colour)
    except Exception as e:  # the library refusing the file is a failure like any other
        found = [f"alembic3d could not read it: {e}"]
    for line in found:
        print(f"check_alembic: {sys.argv[1]}: {line}", file=sys.stderr)
    if found:
        sys.exit(1)
    print(f"check_alembic: {sys.argv[1]}: ok ({sys.argv[2]} curves, {sys.argv[3]} points, groom attributes present)")
