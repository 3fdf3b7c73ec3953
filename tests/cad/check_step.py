#!/usr/bin/env python3
"""Reads a STEP file written by `hardpoint export --format step` with OpenCascade (the
`cadquery-ocp` package) and checks it against the expected geometry.

Usage: check_step.py FILE.step EXPECTED.json

EXPECTED.json: {"unit_mm": 25.4,                      # mm per unit of the file's numbers
                "points": {"LCA1": [x, y, z], ...},  # in mm, in the file's axes
                "lines": {"tie_rod": ["TR1", "TR2"], ...}}

Checks, each to 1e-6 mm: OpenCascade parses the file; every named CARTESIAN_POINT is an
expected point, at its coordinates, and every expected point is there once; every POLYLINE
is an expected member through the expected points, in order, and every member is there; the
transferred shape has one edge per member whose ends are the member's end points, and every
vertex is at an expected point. Exit code 0 when all hold, 1 with the failures listed, 3 when
OpenCascade cannot be imported.
"""
import json
import sys

try:
    from OCP.BRep import BRep_Tool
    from OCP.IFSelect import IFSelect_RetDone
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_VERTEX
    from OCP.TopExp import TopExp, TopExp_Explorer
    from OCP.TopoDS import TopoDS
except ImportError as e:
    print(f"OpenCascade (cadquery-ocp) is not importable: {e}")
    sys.exit(3)
from OCP.STEPControl import STEPControl_Reader

TOL = 1e-6


def close(a, b):
    return all(abs(x - y) <= TOL for x, y in zip(a, b))


def main(step_path, expected_path):
    with open(expected_path) as f:
        want = json.load(f)
    unit = want["unit_mm"]
    points, lines = want["points"], want["lines"]
    errors = []

    reader = STEPControl_Reader()
    if reader.ReadFile(step_path) != IFSelect_RetDone:
        print("OpenCascade could not read the file")
        return 1
    model = reader.StepModel()
    seen_points, seen_lines = {}, {}
    for i in range(1, model.NbEntities() + 1):
        e = model.Value(i)
        kind = e.DynamicType().Name()
        if kind == "StepGeom_CartesianPoint":
            name = e.Name().ToCString()
            xyz = [e.CoordinatesValue(k) * unit for k in range(1, e.NbCoordinates() + 1)]
            if name in seen_points:
                errors.append(f"point {name} twice")
            seen_points[name] = xyz
            if name not in points:
                errors.append(f"unexpected point {name}")
            elif not close(xyz, points[name]):
                errors.append(f"{name} at {xyz}, expected {points[name]}")
        elif kind == "StepGeom_Polyline":
            name = e.Name().ToCString()
            through = [e.PointsValue(k).Name().ToCString() for k in range(1, e.NbPoints() + 1)]
            seen_lines[name] = through
            if lines.get(name) != through:
                errors.append(f"line {name} through {through}, expected {lines.get(name)}")
    for name in points:
        if name not in seen_points:
            errors.append(f"point {name} missing")
    for name in lines:
        if name not in seen_lines:
            errors.append(f"line {name} missing")

    # The shape OpenCascade builds: in mm (its default unit), whatever the file's unit.
    reader.TransferRoots()
    shape = reader.OneShape()
    edges = []
    ex = TopExp_Explorer(shape, TopAbs_EDGE)
    while ex.More():
        edge = TopoDS.Edge(ex.Current())
        a, b = TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)
        pa, pb = BRep_Tool.Pnt_s(a), BRep_Tool.Pnt_s(b)
        edges.append(([pa.X(), pa.Y(), pa.Z()], [pb.X(), pb.Y(), pb.Z()]))
        ex.Next()
    if len(edges) != len(lines):
        errors.append(f"{len(edges)} edges, expected {len(lines)}")
    unmatched = dict(lines)
    for a, b in edges:
        hit = next(
            (n for n, ps in unmatched.items()
             if (close(a, points[ps[0]]) and close(b, points[ps[-1]]))
             or (close(b, points[ps[0]]) and close(a, points[ps[-1]]))),
            None,
        )
        if hit is None:
            errors.append(f"an edge from {a} to {b} joins no member's end points")
        else:
            del unmatched[hit]
    ex = TopExp_Explorer(shape, TopAbs_VERTEX)
    vertices = 0
    while ex.More():
        p = BRep_Tool.Pnt_s(TopoDS.Vertex(ex.Current()))
        xyz = [p.X(), p.Y(), p.Z()]
        if not any(close(xyz, q) for q in points.values()):
            errors.append(f"a vertex at {xyz} is no expected point")
        vertices += 1
        ex.Next()

    if errors:
        print("\n".join(errors))
        return 1
    print(f"OpenCascade: {len(seen_points)} named points, {len(seen_lines)} lines, "
          f"{len(edges)} edges, {vertices} vertices, all within {TOL} mm")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
