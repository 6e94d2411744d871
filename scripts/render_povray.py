#!/usr/bin/env python3
"""Writes a POV-Ray scene of a mesh coloured by its canyon function z, with the feature lines as
thin tubes, for the manual's shaded figures (scripts/figures.sh renders it with Debian's povray).

    render_povray.py CANYON.ply LINES.polylines.txt OUT.pov

CANYON.ply is the tool's --canyon-out output (ASCII PLY with a per-vertex `canyon` property);
LINES.polylines.txt its polylines (one line per polyline: N x1 y1 z1 ... xN yN zN).
"""
import math
import sys


def read_ply(path):
    """Vertices, the per-vertex `canyon` values and the triangles of an ASCII PLY file."""
    with open(path) as f:
        if f.readline().strip() != "ply" or "ascii" not in f.readline():
            sys.exit(f"render_povray: {path} is not an ASCII PLY file")
        elements, props = [], {}
        for line in f:
            words = line.split()
            if words[0] == "element":
                elements.append((words[1], int(words[2])))
                props[words[1]] = []
            elif words[0] == "property":
                props[elements[-1][0]].append(words[-1])
            elif words[0] == "end_header":
                break
        counts = dict(elements)
        names = props["vertex"]
        ix, iz = names.index("x"), names.index("canyon")
        points, z = [], []
        for _ in range(counts["vertex"]):
            w = f.readline().split()
            points.append(tuple(float(w[ix + k]) for k in range(3)))
            z.append(float(w[iz]))
        faces = []
        for _ in range(counts["face"]):
            w = [int(t) for t in f.readline().split()]
            faces += [(w[1], w[k], w[k + 1]) for k in range(2, w[0])]  # fans for polygons
    return points, z, faces


def read_polylines(path):
    lines = []
    with open(path) as f:
        for row in f:
            w = row.split()
            if not w:
                continue
            n = int(w[0])
            lines.append([tuple(float(w[1 + 3 * i + k]) for k in range(3)) for i in range(n)])
    return lines


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def vec(p): return "<%.6g,%.6g,%.6g>" % p


def colour(z):
    """z = 0 (a feature) deep orange, z = 1 light grey: the canyon shows where the lines come from."""
    t = max(0.0, min(1.0, z))
    return (0.85 + 0.05 * t, 0.35 + 0.53 * t, 0.1 + 0.78 * t)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    points, z, faces = read_ply(sys.argv[1])
    lines = read_polylines(sys.argv[2])
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    centre = tuple(0.5 * (lo[k] + hi[k]) for k in range(3))
    diag = math.dist(lo, hi)
    normals = [[0.0, 0.0, 0.0] for _ in points]  # area-weighted vertex normals: smooth shading
    for f in faces:
        n = cross(sub(points[f[1]], points[f[0]]), sub(points[f[2]], points[f[0]]))
        for v in f:
            for k in range(3):
                normals[v][k] += n[k]
    with open(sys.argv[3], "w") as out:
        eye = (centre[0] + 1.1 * diag, centre[1] - 1.3 * diag, centre[2] + 0.9 * diag)
        out.write('#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\nbackground { rgb 1 }\n')
        out.write(f"camera {{ location {vec(eye)} look_at {vec(centre)} angle 32 sky <0,0,1> up <0,0,1> right x*image_width/image_height }}\n")
        out.write(f"light_source {{ {vec((eye[0], eye[1] - diag, eye[2] + 2 * diag))} rgb 1.0 }}\n")
        out.write(f"light_source {{ {vec((eye[0] - 3 * diag, eye[1], eye[2]))} rgb 0.35 shadowless }}\n")
        out.write("mesh2 {\n vertex_vectors { %d,\n" % len(points))
        out.write(",\n".join(vec(p) for p in points))
        out.write("\n }\n normal_vectors { %d,\n" % len(points))
        out.write(",\n".join(vec(tuple(n) if any(n) else (0.0, 0.0, 1.0)) for n in normals))
        out.write("\n }\n texture_list { %d,\n" % len(points))
        out.write(",\n".join("texture { pigment { rgb %s } finish { ambient 0.15 diffuse 0.75 } }" % vec(colour(t)) for t in z))
        out.write("\n }\n face_indices { %d,\n" % len(faces))
        out.write(",\n".join("<%d,%d,%d>,%d,%d,%d" % (f + f) for f in faces))
        out.write("\n }\n}\n")
        radius = 0.0025 * diag
        out.write("union {\n")
        for line in lines:
            for a, b in zip(line, line[1:]):
                if a != b:
                    out.write(f" cylinder {{ {vec(a)}, {vec(b)}, {radius:.6g} }}\n")
            for p in line:
                out.write(f" sphere {{ {vec(p)}, {radius:.6g} }}\n")
        out.write(" pigment { rgb <0.05,0.1,0.45> } finish { ambient 0.3 }\n}\n")


if __name__ == "__main__":
    main()
