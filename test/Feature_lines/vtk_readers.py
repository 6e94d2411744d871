#!/usr/bin/env python3
# Opens the feature_lines tool's outputs with VTK's own readers (ParaView's; Debian: python3-vtk9):
# the .obj and .vtk lines must have the points and lines of the .polylines.txt output, the .ply lines its
# points, and the --canyon-out meshes must carry z per vertex. Exits with 77 (ctest's SKIP_RETURN_CODE) without VTK.
#
#   python3 vtk_readers.py FEATURE_LINES_TOOL
import math
import os
import subprocess
import sys
import tempfile

SKIPPED = 77
try:
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    from vtkmodules.vtkIOPLY import vtkPLYReader
except ImportError:
    print("VTK's Python modules (Debian: python3-vtk9) are not installed: skipped")
    sys.exit(SKIPPED)

# A box of 8 vertices and 12 triangles: its 12 edges are creases.
BOX_OFF = """OFF
8 12 0
0 0 0
2 0 0
2 1 0
0 1 0
0 0 1
2 0 1
2 1 1
0 1 1
3 0 2 1
3 0 3 2
3 4 5 6
3 4 6 7
3 0 1 5
3 0 5 4
3 1 2 6
3 1 6 5
3 2 3 7
3 2 7 6
3 3 0 4
3 3 4 7
"""


def read_with(reader_class, path):
    reader = reader_class()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def polylines(path):
    """The point count of each polyline, and whether it is closed (first point == last)."""
    result = []
    with open(path) as f:
        for line in f:
            numbers = line.split()
            if numbers:
                n = int(numbers[0])
                result.append((n, numbers[1:4] == numbers[3 * n - 2:3 * n + 1]))
    return result


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)


def main():
    tool = sys.argv[1]
    with tempfile.TemporaryDirectory() as folder:
        mesh = os.path.join(folder, "box.off")
        with open(mesh, "w") as f:
            f.write(BOX_OFF)
        out = {ext: os.path.join(folder, "box" + ext) for ext in (".polylines.txt", ".obj", ".ply", ".vtk")}
        for ext, path in out.items():
            canyon = os.path.join(folder, "box_z" + (".ply" if ext == ".ply" else ".vtk"))
            subprocess.run([tool, mesh, "-o", path, "--canyon-out", canyon, "--quiet"], check=True)
        lines = polylines(out[".polylines.txt"])
        check(len(lines) >= 12, "expected the 12 creases of the box, got %d polylines" % len(lines))
        points = sum(n - closed for n, closed in lines)  # a closed polyline stores its first point once

        obj = read_with(vtkOBJReader, out[".obj"])
        check(obj.GetNumberOfPoints() == points, "OBJ: %d points, expected %d" % (obj.GetNumberOfPoints(), points))
        check(obj.GetNumberOfLines() == len(lines), "OBJ: %d lines, expected %d" % (obj.GetNumberOfLines(), len(lines)))

        vtk = read_with(vtkPolyDataReader, out[".vtk"])
        check(vtk.GetNumberOfPoints() == points, "VTK: %d points, expected %d" % (vtk.GetNumberOfPoints(), points))
        check(vtk.GetNumberOfLines() == len(lines), "VTK: %d lines, expected %d" % (vtk.GetNumberOfLines(), len(lines)))
        sizes = sorted(vtk.GetCell(i).GetNumberOfPoints() for i in range(vtk.GetNumberOfCells()))
        check(sizes == sorted(n for n, _ in lines), "VTK: the cells do not have the polylines' point counts")

        # VTK 9.1's PLY reader reads the vertex element and skips edge elements: the points are checked here,
        # the edges by the package's reader (test_detect's Tool tests).
        ply = read_with(vtkPLYReader, out[".ply"])
        check(ply.GetNumberOfPoints() == points, "PLY: %d points, expected %d" % (ply.GetNumberOfPoints(), points))

        z = read_with(vtkPolyDataReader, os.path.join(folder, "box_z.vtk"))
        scalars = z.GetPointData().GetScalars()
        check(scalars is not None and scalars.GetName() == "canyon", "canyon VTK: no point scalars 'canyon'")
        check(scalars.GetNumberOfTuples() == z.GetNumberOfPoints() == 8, "canyon VTK: not one scalar per vertex")
        check(z.GetNumberOfPolys() == 12, "canyon VTK: %d triangles, expected 12" % z.GetNumberOfPolys())
        low, high = scalars.GetRange()
        check(math.isfinite(low) and math.isfinite(high), "canyon VTK: z is not finite: %g..%g" % (low, high))

        z_ply = read_with(vtkPLYReader, os.path.join(folder, "box_z.ply"))
        check(z_ply.GetNumberOfPoints() == 8 and z_ply.GetNumberOfPolys() == 12, "canyon PLY: not the box")
    print("VTK read %d points and %d polylines from the OBJ and VTK files, the points from the PLY file" % (points, len(lines)))


main()
