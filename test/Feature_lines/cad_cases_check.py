#!/usr/bin/python3
"""Checks the truth of benchmark/Feature_lines/cad_cases.py on two solids whose creases are known by
hand, on each meshing: on the regular 8-gon prism on its plate every crease edge bends by 45 degrees
(its vertical edges) or 90 (its top, its base and the plate's edges) and no other edge bends at all (the
solid is made of planes); on the filleted box the creases are the bottom outline (lines and arcs of 90
degrees), its fillets none. Every mesh must be a closed manifold. Exit 77 (skipped) without gmsh."""
import math
import os
import sys
import tempfile

try:
    import gmsh  # noqa: F401
except ImportError:
    sys.exit(77)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "benchmark", "Feature_lines"))
import cad_cases  # noqa: E402


def read_case(stem):
    words = open(stem + ".off").read().split()
    nv, nf = int(words[1]), int(words[2])
    points = [tuple(map(float, words[4 + 3 * k:7 + 3 * k])) for k in range(nv)]
    first = 4 + 3 * nv
    faces = [tuple(map(int, words[first + 4 * k + 1:first + 4 * k + 4])) for k in range(nf)]
    creases = {tuple(map(int, line.split())) for line in open(stem + ".creases")}
    return points, faces, creases


def dihedral_angles(points, faces):
    def normal(f):
        a, b, c = (points[i] for i in f)
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        length = math.sqrt(sum(x * x for x in n))
        return [x / length for x in n]
    normals = [normal(f) for f in faces]
    by_edge = {}
    for fi, f in enumerate(faces):
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            by_edge.setdefault((min(a, b), max(a, b)), []).append(fi)
    angles = {}
    for e, fs in by_edge.items():
        if len(fs) != 2:
            raise SystemExit("edge %s has %d faces: not a closed manifold" % (e, len(fs)))
        d = sum(x * y for x, y in zip(normals[fs[0]], normals[fs[1]]))
        angles[e] = math.degrees(math.acos(max(-1., min(1., d))))
    return angles


def main():
    failures = []
    with tempfile.TemporaryDirectory() as out:
        sys.argv = ["cad_cases.py", out, "prism8", "filleted_box"]
        cad_cases.main()
        for meshing in ("uniform", "graded", "coarse"):
            points, faces, creases = read_case(os.path.join(out, "prism8-" + meshing))
            angles = dihedral_angles(points, faces)
            for e, a in angles.items():
                if e in creases and not (abs(a - 45.) < 1e-3 or abs(a - 90.) < 1e-3):
                    failures.append("prism8-%s: crease edge %s bends by %.3f" % (meshing, e, a))
                if e not in creases and a > 1e-3:
                    failures.append("prism8-%s: edge %s off the creases bends by %.3f" % (meshing, e, a))
            points, faces, creases = read_case(os.path.join(out, "filleted_box-" + meshing))
            if not creases or any(abs(points[i][2]) > 1e-9 for e in creases for i in e):
                failures.append("filleted_box-%s: the creases are not the bottom outline" % meshing)
            angles = dihedral_angles(points, faces)
            if any(abs(angles[e] - 90.) > 5. for e in creases):
                failures.append("filleted_box-%s: a crease edge does not bend by about 90 degrees" % meshing)
    print("\n".join(failures[:20]) or "ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
