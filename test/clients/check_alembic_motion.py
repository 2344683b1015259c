"""Reads an animated Alembic groom with the Alembic library itself (PyPI alembic3d).

Usage: python check_alembic_motion.py FILE
Prints one JSON object of what the library makes of FILE's motion: the
archive's time samplings (time per cycle, first time, most samples), its
start and end time (Abc's GetArchiveStartAndEndTime, which Unreal's and
Blender's importers follow), and for each ICurves object its sample count and,
per sample (selected by its time, as importers select them), the point count,
the first point and whether the sample's .selfBnds is the box of its points.
"""
import json
import sys

from alembic3d import Abc, AbcGeom


def curves_objects(obj):
    for child in obj.children:
        if AbcGeom.ICurves.matches(child.getMetaData()):
            yield AbcGeom.ICurves(child, Abc.WrapExistingFlag.kWrapExisting)
        yield from curves_objects(child)


def bounds_hold(box, points):
    lo, hi = box.min(), box.max()
    return all(min(p[a] for p in points) == lo[a] and max(p[a] for p in points) == hi[a] for a in range(3))


archive = Abc.IArchive(sys.argv[1])
start, end = Abc.GetArchiveStartAndEndTime(archive)
out = {
    "samplings": [
        {
            "timePerCycle": archive.getTimeSampling(i).getTimeSamplingType().getTimePerCycle(),
            "startTime": archive.getTimeSampling(i).getSampleTime(0),
            "maxSamples": archive.getMaxNumSamplesForTimeSamplingIndex(i),
        }
        for i in range(archive.getNumTimeSamplings())
    ],
    "start": start,
    "end": end,
    "objects": {},
}
for c in curves_objects(archive.getTop()):
    schema = c.getSchema()
    ts = schema.getTimeSampling()
    frames = []
    for k in range(schema.getNumSamples()):
        # By time, not index: boost.python takes a Python int for a time anyway.
        sample = schema.getValue(Abc.ISampleSelector(ts.getSampleTime(k)))
        points = sample.getPositions()
        frames.append({
            "time": ts.getSampleTime(k),
            "points": len(points),
            "first": list(points[0]) if len(points) else None,
            "boundsHold": bounds_hold(sample.getSelfBounds(), points) if len(points) else None,
        })
    out["objects"][c.getName()] = {"samples": schema.getNumSamples(), "constant": schema.isConstant(), "frames": frames}
print(json.dumps(out))
