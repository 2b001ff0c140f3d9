#!/usr/bin/python3
# Independent check of recon's shape-from-shading on the Mozart bust (docs/recon.md section 1),
# sharing no code with recon/: a numpy re-implementation of method.md's Tsai-Shah update and
# reflectance map, the images and the true depth read with oiiotool. Checks, for every image of
# ../shared/data/sfs/mozart:
#   1. conventions: the true depth rendered with R(p, q) (p along columns, q along rows,
#      ps = Sx/Sz, qs = Sy/Sz) matches the image (r >= 0.95 on the bust), and for an oblique
#      light clearly better than the negated depth (by >= 0.25);
#   2. the sign, derived: the first sweep reads Z = 0, so Z1 = (E - R0) |(ps,qs,1)| / (ps + qs)
#      is affine in E and r(Z1, depth) = sign(ps + qs) r(E, depth) exactly; the bust's
#      brightness correlates positively with its depth (r(E, depth) >= 0.3), so the expected
#      sign of r(Z, depth) is sign(ps + qs), for 1 and for 2 iterations;
#   3. with --watercast PROGRAM: `watercast sfs` (the C++ code recon runs) gives the same Z as
#      this implementation (max difference <= 1e-3 of max |Z|) and the same correlations
#      (to 2e-3), for 2 iterations (the default; also 1 when images are named).
# Exits 1 on any failed check (a missing numpy, oiiotool or data file is a failure too).
# Run: scripts/mozart_sfs_check.py [SHARED_DATA] [--watercast PROGRAM] [--gauss-seidel] [image ...]
# --gauss-seidel also prints one raster-order (Gauss-Seidel) sweep (pure Python: ~10 s an image).
import math
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError:
    sys.exit("mozart_sfs_check: error: numpy is missing (Debian: apt-get install python3-numpy; "
             "scripts/setup installs it)")

args = sys.argv[1:]
watercast = None
gauss_seidel = False
if '--watercast' in args:
    i = args.index('--watercast')
    watercast = args[i + 1]
    del args[i:i + 2]
if '--gauss-seidel' in args:
    args.remove('--gauss-seidel')
    gauss_seidel = True
shared = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                           '../../shared/data')
which = args[1:]
M = os.path.join(shared, 'sfs/mozart')
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print('FAIL: ' + what, flush=True)


def read(path):
    """An image's first channel as float64 (oiiotool --dumpdata; 8-bit images as value / 255)."""
    if not os.path.isfile(path):
        sys.exit('mozart_sfs_check: error: ' + path + ': no such file')
    try:
        out = subprocess.run(['oiiotool', '--dumpdata', path], capture_output=True, text=True,
                             check=True).stdout
    except FileNotFoundError:
        sys.exit('mozart_sfs_check: error: oiiotool is missing (Debian: openimageio-tools)')
    vals, w, h = [], 0, 0
    scale = 1.0
    for line in out.splitlines():
        if ', uint8 ' in line and 'Pixel (' not in line:
            scale = 1.0 / 255  # 8-bit: the stored value, as brightness = value / 255
        if 'Pixel (' in line:
            xy, v = line.split(':', 1)
            x, y = xy[xy.index('(') + 1:xy.index(')')].split(',')
            w, h = max(w, int(x) + 1), max(h, int(y) + 1)
            vals.append(float(v.split()[0]))
    return np.array(vals, dtype=np.float64).reshape(h, w) * scale


def corr(a, b, mask):
    return float(np.corrcoef(a[mask], b[mask])[0, 1])


def grad(Z):
    """p = Z(x) - Z(x-1), q = Z(y) - Z(y-1); 0 on the first row and column (method.md)."""
    p = np.zeros_like(Z)
    q = np.zeros_like(Z)
    p[1:, 1:] = Z[1:, 1:] - Z[1:, :-1]
    q[1:, 1:] = Z[1:, 1:] - Z[:-1, 1:]
    return p, q


def reflectance(p, q, ps, qs):
    return np.maximum(0.0, (1 + p * ps + q * qs) /
                      (np.sqrt(1 + p * p + q * q) * math.sqrt(1 + ps * ps + qs * qs)))


def tsai_shah(E, ps, qs, iterations):
    """method.md's update, Jacobi order (every pixel reads iterate n-1), in float64."""
    Z = np.zeros_like(E)
    S = np.full_like(E, 0.01)
    wn, ns = 1e-8, math.sqrt(1 + ps * ps + qs * qs)
    for _ in range(iterations):
        p, q = grad(Z)
        pq = 1 + p * p + q * q
        sp = np.sqrt(pq)
        f = E - reflectance(p, q, ps, qs)
        df = -((ps + qs) / (sp * ns) - (p + q) * (1 + p * ps + q * qs) / (pq * sp * ns))
        K = S * df / (wn + S * df * df)
        S = (1 - K * df) * S
        Z = Z + K * (-f)
    return Z


def tsai_shah_raster(E, ps, qs):
    """One sweep solving each pixel in raster order (Gauss-Seidel), pure Python."""
    h, w = E.shape
    Z = np.zeros_like(E)
    wn, ns = 1e-8, math.sqrt(1 + ps * ps + qs * qs)
    for y in range(h):
        for x in range(w):
            p = q = 0.0
            if x and y:
                p, q = Z[y, x] - Z[y, x - 1], Z[y, x] - Z[y - 1, x]
            pq = 1 + p * p + q * q
            sp = math.sqrt(pq)
            f = E[y, x] - max(0.0, (1 + p * ps + q * qs) / (sp * ns))
            df = -((ps + qs) / (sp * ns) - (p + q) * (1 + p * ps + q * qs) / (pq * sp * ns))
            K = 0.01 * df / (wn + 0.01 * df * df)
            Z[y, x] += K * (-f)
    return Z


def watercast_sfs(image, light, iterations, tmp):
    out = os.path.join(tmp, 'z.exr')
    r = subprocess.run([watercast, '--quiet', 'sfs', image, '-o', out, '--iterations',
                        str(iterations), '--light', '%.9g,%.9g,%.9g' % light],
                       capture_output=True, text=True)
    if r.returncode != 0:
        check(False, 'watercast sfs %s: exit %d: %s' % (image, r.returncode, r.stderr.strip()))
        return None
    return read(out)


depth = read(os.path.join(M, 'depth.exr'))
bust = depth > 0
lights = {}
for line in open(os.path.join(M, 'lights.txt')):
    if line.strip() and not line.startswith('#'):
        n, a, b, c = line.split()
        lights[n[:-4]] = (float(a), float(b), float(c))
check(len(lights) == 9, 'lights.txt lists %d images, expected 9' % len(lights))
tmp = tempfile.mkdtemp(prefix='mozart_sfs_')
print('| image | ps+qs | r(render +depth, E) | r(render -depth, E) | r(E, depth) | expected sign '
      '| r(Z, depth) 1 it | 2 it | watercast 1 it | 2 it | max |dZ| / max |Z| |')
print('|---|---|---|---|---|---|---|---|---|---|---|')
for n in which or sorted(lights):
    light = lights[n]
    Sx, Sy, Sz = light
    frontal = Sx == 0 and Sy == 0
    if frontal:
        Sx = Sy = 0.01  # method.md's frontal-light rule
    ps, qs = Sx / Sz, Sy / Sz
    png = os.path.join(M, n + '.png')
    E = read(png)
    check(E.shape == depth.shape, n + ': image and depth differ in size')
    p, q = grad(depth)
    r_plus = corr(reflectance(p, q, ps, qs), E, bust)
    r_minus = corr(reflectance(-p, -q, ps, qs), E, bust)
    r_e = corr(E, depth, bust)
    check(r_plus >= 0.95, '%s: the rendered true depth matches the image with r = %.3f < 0.95'
          % (n, r_plus))
    if not frontal:
        check(r_plus - r_minus >= 0.25, '%s: +depth (r %.3f) not clearly better than -depth (%.3f)'
              % (n, r_plus, r_minus))
    check(r_e >= 0.3, '%s: r(E, depth) = %.3f < 0.3 on the bust' % (n, r_e))
    sign = 1.0 if ps + qs > 0 else -1.0
    Z = {it: tsai_shah(E, ps, qs, it) for it in (1, 2)}
    r_z = {it: corr(Z[it], depth, bust) for it in (1, 2)}
    check(abs(r_z[1] - sign * r_e) <= 1e-6,
          '%s: r(Z1, depth) = %.6f, sign(ps+qs) r(E, depth) = %.6f' % (n, r_z[1], sign * r_e))
    for it in (1, 2):
        check(sign * r_z[it] > 0.3, '%s, %d iterations: r(Z, depth) = %.3f, expected sign %+d, '
              '|r| > 0.3' % (n, it, r_z[it], sign))
    cells = ['', '', '']
    if watercast:
        worst = 0.0
        for it in (1, 2) if which else (2,):
            Zc = watercast_sfs(png, light, it, tmp)
            if Zc is None:
                continue
            check(Zc.shape == Z[it].shape, n + ': watercast sfs: wrong size')
            diff = float(np.max(np.abs(Zc - Z[it])) / np.max(np.abs(Z[it])))
            worst = max(worst, diff)
            rc = corr(Zc, depth, bust)
            cells[it - 1] = '%+.3f' % rc
            check(diff <= 1e-3, '%s, %d iterations: watercast sfs differs by %.2e of max |Z|'
                  % (n, it, diff))
            check(abs(rc - r_z[it]) <= 2e-3, '%s, %d iterations: watercast r %.4f, numpy %.4f'
                  % (n, it, rc, r_z[it]))
        cells[2] = '%.1e' % worst
    print('| %s | %+.3f | %.3f | %.3f | %+.3f | %+d | %+.3f | %+.3f | %s | %s | %s |'
          % (n, ps + qs, r_plus, r_minus, r_e, sign, r_z[1], r_z[2], *cells), flush=True)
    if gauss_seidel:
        print('  %s: one raster-order (Gauss-Seidel) sweep: r(Z, depth) = %+.3f'
              % (n, corr(tsai_shah_raster(E, ps, qs), depth, bust)), flush=True)
if failures:
    sys.exit('mozart_sfs_check: %d check(s) failed' % len(failures))
print('mozart_sfs_check: all checks passed')
