#!/usr/bin/env python3
# The small meshes of CGAL's data set, clean and noisy, end to end with the tool's defaults, for one or
# two builds of the tool alternated mesh by mesh in one run (benchmark/README.md, "Small meshes").
#
#   small_meshes.py DATA_DIR WORK_DIR TOOL [OLD_TOOL]
#
# DATA_DIR: CGAL's data/meshes; WORK_DIR receives the noisy copies (triangle OFF files with Gaussian
# vertex noise of SIGMA mean edge lengths per coordinate, seed 1). Prints one line per run, then the
# summary and the slowest meshes as markdown.
import json, math, os, random, re, statistics, subprocess, sys

MAX_FACES = 50000
SIGMA = 0.2


def read_off(path):
    words = open(path).read().split()
    if not words or words[0] != 'OFF':
        return None
    nv, nf = int(words[1]), int(words[2])
    points = [[float(x) for x in words[4 + 3 * k:7 + 3 * k]] for k in range(nv)]
    faces, i = [], 4 + 3 * nv
    for _ in range(nf):
        n = int(words[i])
        faces.append([int(x) for x in words[i + 1:i + 1 + n]])
        i += 1 + n
    return points, faces


def write_noisy(points, faces, path, sigma, seed=1):
    edges = [math.dist(points[f[k]], points[f[(k + 1) % 3]]) for f in faces for k in range(3)]
    s = sigma * sum(edges) / len(edges)
    r = random.Random(seed)
    with open(path, 'w') as o:
        o.write('OFF\n%d %d 0\n' % (len(points), len(faces)))
        for p in points:
            o.write('%.17g %.17g %.17g\n' % tuple(x + r.gauss(0, s) for x in p))
        for f in faces:
            o.write('3 %d %d %d\n' % tuple(f))


def inputs(data_dir, work_dir):
    os.makedirs(work_dir, exist_ok=True)
    for name in sorted(os.listdir(data_dir)):
        if not name.endswith('.off'):
            continue
        path = os.path.join(data_dir, name)
        try:
            mesh = read_off(path)
        except (ValueError, IndexError):
            continue
        if mesh is None or not mesh[1] or len(mesh[1]) >= MAX_FACES:
            continue
        yield 'clean', name[:-4], path
        if all(len(f) == 3 for f in mesh[1]):
            noisy = os.path.join(work_dir, name)
            if not os.path.exists(noisy):
                write_noisy(mesh[0], mesh[1], noisy, SIGMA)
            yield 'noisy', name[:-4], noisy


def run(tool, path, out):
    r = subprocess.run([tool, path, '-o', out], capture_output=True, text=True, timeout=600)
    text = r.stderr + r.stdout
    rec = {'rc': r.returncode}
    m = re.search(r'(\d+) vertices \((\d+) after (\d+) refinements\)', text)
    rec['refined'], rec['levels'] = (int(m.group(2)), int(m.group(3))) if m else (None, 0)
    m = re.search(r'regime ([a-z ,]+) \((\d+) vertices', text)
    rec['regime'], rec['vertices'] = (m.group(1), int(m.group(2))) if m else (None, None)
    m = re.search(r'(\d+) feature lines, total length ([-\d.e+]+), ([\d.e-]+) s', text)
    if m:
        rec.update(lines=int(m.group(1)), seconds=float(m.group(3)))
    return rec


def main():
    if len(sys.argv) < 4:
        sys.exit('usage: small_meshes.py DATA_DIR WORK_DIR TOOL [OLD_TOOL]')
    data_dir, work_dir, tools = sys.argv[1], sys.argv[2], {'this build': sys.argv[3]}
    if len(sys.argv) > 4:
        tools = {'before': sys.argv[4], 'after': sys.argv[3]}
    out = os.path.join(work_dir, 'lines.polylines.txt')
    rows = {}
    for kind, name, path in inputs(data_dir, work_dir):
        for label, tool in tools.items():
            rec = run(tool, path, out)
            print(json.dumps(dict(rec, input=kind, mesh=name, tool=label)), flush=True)
            if 'seconds' in rec:
                rows.setdefault((kind, name), {})[label] = rec
    labels = list(tools)
    label_of = {'clean': 'clean', 'noisy': 'σ = %g' % SIGMA}
    rows = {k: v for k, v in rows.items() if all(l in v for l in labels)}
    ref = {l: rows[('noisy', 'fandisk')][l]['seconds'] for l in labels}
    print('\n| input | meshes | ' + ' | '.join('median s, %s | slowest s, %s | over 3× noisy fandisk, %s' % (l, l, l) for l in labels) + ' |')
    print('|---|---|' + '---|---|---|' * len(labels))
    for kind in ('clean', 'noisy'):
        keys = [k for k in rows if k[0] == kind]
        cells = []
        for l in labels:
            sec = [rows[k][l]['seconds'] for k in keys]
            cells.append('%.3f | %.2f | %d' % (statistics.median(sec), max(sec), sum(s > 3 * ref[l] for s in sec)))
        print('| %s | %d | %s |' % (label_of[kind], len(keys), ' | '.join(cells)))
    print('\nnoisy fandisk: ' + ', '.join('%s %.3f s' % (l, ref[l]) for l in labels))
    print('\n| mesh | input | \\|V\\| | regime | ' + ' | '.join('refined \\|V\\| (levels), %s | seconds, %s | ratio to noisy fandisk, %s' % (l, l, l) for l in labels) + ' |')
    print('|---|---|---|---|' + '---|---|---|' * len(labels))
    slowest = sorted(rows, key=lambda k: -rows[k][labels[0]]['seconds'])[:16]
    for k in slowest + [('clean', 'fandisk'), ('noisy', 'fandisk')]:
        cells = []
        for l in labels:
            r = rows[k][l]
            size = '{:,} ({})'.format(r['refined'], r['levels']) if r['refined'] else '— (0)'
            cells.append('%s | %.3f | %.2f×' % (size, r['seconds'], r['seconds'] / ref[l]))
        after = rows[k][labels[-1]]
        print('| %s | %s | {:,} | %s | %s |'.format(after['vertices']) % (k[1], label_of[k[0]], after['regime'], ' | '.join(cells)))


if __name__ == '__main__':
    main()
