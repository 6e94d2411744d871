#!/usr/bin/python3
"""CAD solids with exactly known creases, meshed three ways, for cad_benchmark.

Each solid is built with OpenCASCADE through gmsh (Debian: gmsh, python3-gmsh). A crease is a model
curve between two different surfaces whose normals differ by at least CREASE_MIN_DEGREES along it
(fillet boundaries are tangent, seams have one surface: neither is a crease); no rule of the detector
takes part. Every solid is meshed
  uniform: gmsh, edge length UNIFORM_EDGE x the bounding-box diagonal;
  graded:  gmsh, edge length from curvature (CURVATURE_POINTS per 2 pi), between GRADED_MIN and
           GRADED_MAX x the diagonal: fine on curved parts, coarse on planes;
  coarse:  gmsh, edge length from curvature only (CURVATURE_POINTS per 2 pi), sizes not extended
           from the boundary into the surfaces: as an STL export, few vertices inside planar faces.
Writes NAME-MESHING.off and NAME-MESHING.creases (one crease edge "i j" per line, OFF vertex indices).
Usage: cad_cases.py OUTDIR [NAME ...]
"""
import math
import os
import sys

import gmsh

CREASE_MIN_DEGREES = 5.0   # normals of the two surfaces at the curve, median over its samples
CURVE_SAMPLES = 9
UNIFORM_EDGE = 0.01
CURVATURE_POINTS = 36      # 10 degrees per element on curved parts
GRADED_MIN, GRADED_MAX = 0.002, 0.05

occ = gmsh.model.occ


def polygon_prism(pts, z0, h):
    """A prism over the closed polygon pts (x, y) from z0 to z0 + h; returns its volume tag."""
    p = [occ.addPoint(x, y, z0) for x, y in pts]
    lines = [occ.addLine(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]
    s = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    return [t for d, t in occ.extrude([(2, s)], 0, 0, h) if d == 3][0]


def xz_profile_prism(pts, y0, depth):
    """A prism over the closed polygon pts (x, z) from y0 to y0 + depth."""
    p = [occ.addPoint(x, y0, z) for x, z in pts]
    lines = [occ.addLine(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]
    s = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    return [t for d, t in occ.extrude([(2, s)], 0, depth, 0) if d == 3][0]


def fuse(a, b):
    return occ.fuse([(3, a)], [(3, b)])[0][0][1]


def cut(a, b):
    return occ.cut([(3, a)], [(3, b)])[0][0][1]


def curves_of(volume, where):
    """The curves of `volume` whose bounding box satisfies where(xmin, ymin, zmin, xmax, ymax, zmax)."""
    occ.synchronize()
    surfaces = gmsh.model.getBoundary([(3, volume)], oriented=False)
    curves = {c for _, c in gmsh.model.getBoundary(surfaces, combined=False, oriented=False)}
    return sorted(c for c in curves if where(*gmsh.model.getBoundingBox(1, c)))


def regular_prism_on_plate(n):
    def build():
        plate = occ.addBox(-1.6, -1.6, -0.3, 3.2, 3.2, 0.3)
        ngon = [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)) for k in range(n)]
        return fuse(plate, polygon_prism(ngon, 0., 1.))
    return build


def roof_block():
    """A block with a 20 degree roof ridge and filleted vertical edges."""
    t = math.tan(math.radians(10.))
    v = xz_profile_prism([(0, 0), (2, 0), (2, 1), (1, 1 + t), (0, 1)], 0., 1.4)
    vertical = curves_of(v, lambda x0, y0, z0, x1, y1, z1: abs(x1 - x0) < 1e-4 and abs(y1 - y0) < 1e-4)
    return occ.fillet([v], vertical, [0.25])[0][1]


def shallow_gable():
    """A slab whose top is a 15 degree gable (slopes of 7.5 degrees), stepped down at 30 degrees at one
    end: creases of 15, 22.5 and 60 degrees."""
    eave = 0.3 + 0.4 * math.tan(math.radians(30.))
    ridge = eave + 1.3 * math.tan(math.radians(7.5))
    return xz_profile_prism([(0, 0), (3, 0), (3, 0.3), (2.6, eave), (1.3, ridge), (0, eave)], 0., 1.5)


def chamfer_block():
    """A box whose top edges are chamfered at 15 degrees to the top face (so 75 degrees to the sides)."""
    b = occ.addBox(0, 0, 0, 2, 1.5, 1)
    occ.synchronize()
    top = [s for _, s in gmsh.model.getBoundary([(3, b)], oriented=False)
           if abs(gmsh.model.getBoundingBox(2, s)[2] - 1) < 1e-4 and abs(gmsh.model.getBoundingBox(2, s)[5] - 1) < 1e-4][0]
    edges = [c for _, c in gmsh.model.getBoundary([(2, top)], oriented=False)]
    d1 = 0.4
    d2 = d1 * math.tan(math.radians(15.))
    return occ.chamfer([b], edges, [top] * len(edges), [d1, d2] * len(edges))[0][1]


def filleted_box():
    """A box whose vertical and top edges are filleted: only the bottom outline (with arcs) is a crease."""
    b = occ.addBox(0, 0, 0, 2, 1.5, 1)
    edges = curves_of(b, lambda x0, y0, z0, x1, y1, z1: z1 > 0.5)
    return occ.fillet([b], edges, [0.3])[0][1]


def cylinder_cone_sphere():
    """A cylinder with a cone frustum on top and a spherical dimple in its base."""
    c = occ.addCylinder(0, 0, 0, 0, 0, 1.5, 1.)
    k = occ.addCone(0, 0, 1.5, 0, 0, 0.8, 1., 0.4)
    return cut(fuse(c, k), occ.addSphere(0, 0, 0, 0.6))


def gear(teeth=18):
    pts = []
    for k in range(teeth):
        a = 2 * math.pi * k / teeth
        w = 2 * math.pi / teeth
        for frac, r in ((0.0, 1.0), (0.15, 1.2), (0.45, 1.2), (0.6, 1.0)):
            pts.append((r * math.cos(a + frac * w), r * math.sin(a + frac * w)))
    return cut(polygon_prism(pts, 0., 0.4), occ.addCylinder(0, 0, -0.1, 0, 0, 0.6, 0.35))


def torus_cut():
    t = occ.addTorus(0, 0, 0, 1., 0.4)
    return cut(t, occ.addBox(-2, -2, 0.2, 4, 4, 1))


def tee_pipes():
    a = occ.addCylinder(-1.5, 0, 0, 3, 0, 0, 0.5)
    b = occ.addCylinder(0, 0, 0, 0, 0, 1.2, 0.35)
    return fuse(a, b)


def sphere_box():
    return occ.intersect([(3, occ.addBox(-1, -1, -1, 2, 2, 2))], [(3, occ.addSphere(0, 0, 0, 1.3))])[0][0][1]


def drafted_boss():
    """A plate with a drafted round boss (18 degrees) whose top rim is filleted, and a hole through."""
    plate = occ.addBox(-1.5, -1.2, -0.3, 3, 2.4, 0.3)
    boss = occ.addCone(0, 0, 0, 0, 0, 0.6, 0.8, 0.8 - 0.6 * math.tan(math.radians(18.)))
    v = fuse(plate, boss)
    rim = curves_of(v, lambda x0, y0, z0, x1, y1, z1: z0 > 0.59)
    v = occ.fillet([v], rim, [0.12])[0][1]
    return cut(v, occ.addCylinder(0, 0, -0.5, 0, 0, 1.5, 0.25))


SOLIDS = {
    "prism8": regular_prism_on_plate(8),
    "prism12": regular_prism_on_plate(12),
    "prism20": regular_prism_on_plate(20),
    "roof_block": roof_block,
    "shallow_gable": shallow_gable,
    "chamfer_block": chamfer_block,
    "filleted_box": filleted_box,
    "cylinder_cone_sphere": cylinder_cone_sphere,
    "gear": gear,
    "torus_cut": torus_cut,
    "tee_pipes": tee_pipes,
    "sphere_box": sphere_box,
    "drafted_boss": drafted_boss,
}


def normal_angle_degrees(c, s1, s2):
    """Median over the samples of curve c of the angle between the normals of s1 and s2, in [0, 90]
    (an orientation-free angle: a crease sharper than 90 degrees counts as 180 minus it, still a crease)."""
    lo, hi = gmsh.model.getParametrizationBounds(1, c)
    angles = []
    for k in range(1, CURVE_SAMPLES + 1):
        t = lo[0] + (hi[0] - lo[0]) * k / (CURVE_SAMPLES + 1)
        p = gmsh.model.getValue(1, c, [t])
        n = [gmsh.model.getNormal(s, gmsh.model.getParametrization(2, s, p)) for s in (s1, s2)]
        d = abs(sum(a * b for a, b in zip(n[0], n[1]))) / math.sqrt(sum(a * a for a in n[0]) * sum(b * b for b in n[1]))
        angles.append(math.degrees(math.acos(min(1., d))))
    return sorted(angles)[len(angles) // 2]


def crease_curves():
    """{curve: (surface, surface)} of the creases of the model."""
    creases = {}
    for _, c in gmsh.model.getEntities(1):
        surfaces = sorted(set(gmsh.model.getAdjacencies(1, c)[0]))
        if len(surfaces) == 2 and normal_angle_degrees(c, *surfaces) >= CREASE_MIN_DEGREES:
            creases[c] = tuple(surfaces)
    return creases


def oriented(triangles, points):
    """The triangles oriented consistently (propagated across edges) and outwards (positive volume)."""
    by_edge = {}
    for f, t in enumerate(triangles):
        for k in range(3):
            by_edge.setdefault(frozenset((t[k], t[(k + 1) % 3])), []).append(f)
    tris = [list(t) for t in triangles]
    seen = [False] * len(tris)

    def has_directed(t, a, b):
        return any(t[k] == a and t[(k + 1) % 3] == b for k in range(3))

    for root in range(len(tris)):
        if seen[root]:
            continue
        seen[root] = True
        stack = [root]
        component = [root]
        while stack:
            f = stack.pop()
            t = tris[f]
            for k in range(3):
                a, b = t[k], t[(k + 1) % 3]
                for g in by_edge[frozenset((a, b))]:
                    if g == f or seen[g]:
                        continue
                    if has_directed(tris[g], a, b):
                        tris[g].reverse()
                    seen[g] = True
                    stack.append(g)
                    component.append(g)
        volume = 0.
        for f in component:
            a, b, c = (points[i] for i in tris[f])
            volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]))
        if volume < 0:
            for f in component:
                tris[f].reverse()
    return tris


def write_case(path, points, triangles, crease_edges):
    tris = oriented(triangles, points)
    with open(path + ".off", "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(tris)))
        for p in points:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in tris:
            f.write("3 %d %d %d\n" % tuple(t))
    with open(path + ".creases", "w") as f:
        for a, b in sorted(crease_edges):
            f.write("%d %d\n" % (a, b))


def gmsh_mesh(creases):
    """Points, triangles and crease edges of the current gmsh mesh."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index, points = {}, []
    triangles = []
    for _, s in gmsh.model.getEntities(2):
        _, _, nodes = gmsh.model.mesh.getElements(2, s)
        for n in nodes:
            for k in range(0, len(n), 3):
                triangles.append(tuple(n[k:k + 3]))
    coord_of = {int(t): coords[3 * i:3 * i + 3] for i, t in enumerate(tags)}
    used = sorted({int(v) for t in triangles for v in t})
    for t in used:
        index[t] = len(points)
        points.append(list(coord_of[t]))
    triangles = [tuple(index[int(v)] for v in t) for t in triangles]
    edges = set()
    for c in creases:
        _, _, nodes = gmsh.model.mesh.getElements(1, c)
        for n in nodes:
            for k in range(0, len(n), 2):
                a, b = index[int(n[k])], index[int(n[k + 1])]
                edges.add((min(a, b), max(a, b)))
    return points, triangles, edges


def main():
    out = sys.argv[1]
    names = sys.argv[2:] or list(SOLIDS)
    os.makedirs(out, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for name in names:
        for meshing in ("uniform", "graded", "coarse"):
            gmsh.model.add(name)
            SOLIDS[name]()
            occ.synchronize()
            box = gmsh.model.getBoundingBox(-1, -1)
            diagonal = math.dist(box[:3], box[3:])
            creases = crease_curves()
            size_min, size_max, curvature, extend = {
                "uniform": (UNIFORM_EDGE, UNIFORM_EDGE, 0, 1),
                "graded": (GRADED_MIN, GRADED_MAX, CURVATURE_POINTS, 1),
                "coarse": (0., 1., CURVATURE_POINTS, 0)}[meshing]
            gmsh.option.setNumber("Mesh.MeshSizeMin", size_min * diagonal)
            gmsh.option.setNumber("Mesh.MeshSizeMax", size_max * diagonal)
            gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", curvature)
            gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", extend)
            gmsh.model.mesh.generate(2)
            mesh = gmsh_mesh(creases)
            write_case(os.path.join(out, "%s-%s" % (name, meshing)), *mesh)
            print("%-22s %-8s %7d vertices %4d crease curves %6d crease edges" %
                  (name, meshing, len(mesh[0]), len(creases), len(mesh[2])), flush=True)
            gmsh.model.remove()
    gmsh.finalize()


if __name__ == "__main__":
    main()
