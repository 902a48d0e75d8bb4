"""OpenCV's ``cv2.correctMatches`` (the Polynomial method of seed 002 §2:4.3 in floating point, Hartley-Sturm as in
Hartley & Zisserman Alg. 12.1) against the certified global minimum of (2.22).

For each family of correspondences below, every answer of OpenCV is read exactly (each double is the rational it
denotes) and its cost d(u1, x1)^2 + d(u2, x2)^2 is compared with the certified minimum (cost interval of width
<= 1e-30 relative, :func:`exactchiral.estimation.triangulation.optimal_correction`).  A correspondence counts as
"not the global minimum" when OpenCV's cost exceeds the certified minimum by more than 1e-9 relative (and 1e-12
px^2 absolute); OpenCV raising an error or returning NaN counts separately.  OpenCV's epipolar residual
x2^T F x1 of its own answer is reported too.

Families (seeded).  ``pixels/*``: a 640 x 480 image, K = [[700, 0, 320], [0, 700, 240], [0, 0, 1]], integer
cameras so that F is exactly of rank 2 in float64:
  random          points of a random scene, 1 px Gaussian noise;
  near-epipole    points within 2^-k px (k = 0..40) of the epipole in image 1, noise in image 2;
  at-epipole      the image-1 point at the epipole rounded to float64;
  perfect         noise-free projections (cost 0 up to the rounding of the projections);
  epipole-at-inf  a pure sideways translation (the epipoles at infinity), 1 px noise;
  two-minima      the seed's normal form (a, b, c, d) = (2, 3, 3, 4) with f = f' = 1/300 (two tied minima), u'
                  perturbed by 1e-3.
``generator/*``: the correspondence kinds of ``exactchiral verify`` (small rationals; F scaled to integers and
the image points rounded to doubles, and the certified minimum computed for exactly what OpenCV is given): noisy camera pairs, random F, epipoles at infinity, image points at one or both epipoles, near
them (2^-k), perfect matches, matches on the line t = oo, the seed's normal form, the constant-cost
configuration.

The worst cases of each family are written to examples/instances/triangulation/opencv_*.json (instance files for
``exactchiral check FILE -q optimal-triangulation``), and a summary to
examples/triangulation_opencv_crosscheck_output.txt.

    python examples/triangulation_opencv_crosscheck.py [--n 300] [--seed 0]
"""

from __future__ import annotations

import argparse
import json
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np

from exactchiral.estimation import triangulation as tri
from exactchiral.estimation import triangulation_float as tfl
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, to_rational
from exactchiral.optional import optional_module
from exactchiral.tensors import fundamental_matrix

HERE = Path(__file__).resolve().parent
OUT_DIR = HERE / "instances" / "triangulation"
K = [[700, 0, 320], [0, 700, 240], [0, 0, 1]]


def integer_rotation(rng):
    q = [20] + [int(x) for x in rng.integers(-6, 7, size=3)]
    a, b, c, d = q
    n = a * a + b * b + c * c + d * d
    M = [[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
         [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
         [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]]
    return M, n


def cameras(rng, sideways=False):
    """Integer cameras P1 = K [I | 0], P2 = K [n R | n t] (R an exact rational rotation, n its denominator)."""
    if sideways:
        M, n, t = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 1, [int(rng.integers(1, 5)), int(rng.integers(-2, 3)), 0]
    else:
        M, n = integer_rotation(rng)
        t = [int(x) for x in rng.integers(-5, 6, size=3)]
    Rt = [M[i] + [n * t[i]] for i in range(3)]
    P1 = Camera([[K[i][0], K[i][1], K[i][2], 0] for i in range(3)])
    P2 = Camera([[sum(K[i][k] * Rt[k][j] for k in range(3)) for j in range(4)] for i in range(3)])
    return P1, P2


def primitive_F(P1, P2) -> Matrix:
    from math import gcd

    F = fundamental_matrix(P1, P2)
    g = 0
    for x in F.entries():
        g = gcd(g, int(x))
    return F / g


def project(P, X):
    x = X @ P.to_numpy().T
    return x[:, :2] / x[:, 2:]


def scene_points(rng, n):
    return np.hstack([rng.normal(size=(n, 3)) * [1.5, 1.0, 1.0] + [0, 0, 8], np.ones((n, 1))])


def family(name, rng, n):
    """(F exact, pts1, pts2) of one family."""
    if name == "epipole-at-inf":
        P1, P2 = cameras(rng, sideways=True)
    else:
        P1, P2 = cameras(rng)
    F = primitive_F(P1, P2)
    X = scene_points(rng, n)
    p1, p2 = project(P1, X), project(P2, X)
    if name in ("random", "epipole-at-inf"):
        return F, p1 + rng.normal(size=p1.shape), p2 + rng.normal(size=p2.shape)
    if name == "perfect":
        return F, p1, p2
    e1 = F.nullspace()[0]
    e = np.array([float(e1[0] / e1[2]), float(e1[1] / e1[2])])
    if name == "near-epipole":
        k = rng.integers(0, 41, size=n)
        d = rng.normal(size=(n, 2)) * (2.0 ** -k)[:, None]
        return F, e[None, :] + d, p2 + rng.normal(size=p2.shape)
    if name == "at-epipole":
        return F, np.repeat(e[None, :], n, axis=0), p2 + rng.normal(size=p2.shape)
    if name == "two-minima":
        # the seed's normal form with (a, b, c, d) = (2, 3, 3, 4): two tied minima; perturb u' to split them
        F = tri.special_form(2, 3, 3, 4, Fraction(1, 300), Fraction(1, 300))
        p1 = np.zeros((n, 2))
        p2 = rng.normal(size=(n, 2)) * 1e-3
        return F, p1, p2
    raise ValueError(name)


PIXEL_FAMILIES = ("random", "near-epipole", "at-epipole", "perfect", "epipole-at-inf", "two-minima")
#: the correspondence kinds of `exactchiral verify` (small rationals: normal forms, epipoles, constant cost, ...)
GENERATOR_KINDS = ("cameras-noisy", "random", "epipole-infinity", "at-epipole-1", "at-epipole-2", "both-epipoles",
                   "near-epipole", "perfect-match", "match-at-infinity", "normal-form", "constant")
THRESHOLD = to_rational("1e-9")
FLOOR = to_rational("1e-12")


def generator_family(kind, seed, n):
    from exactchiral.claims.hartley_mundy.part2_4 import gen_correspondence
    from exactchiral.generate import RandomSource

    out = []
    for i in range(n):
        inst = gen_correspondence(RandomSource(f"{seed}|{kind}|{i}"), kind)
        out.append((inst["F"], inst["u1"][:2], inst["u2"][:2]))
    return out


def pixel_family(name, seed, n):
    rng = np.random.default_rng([seed, PIXEL_FAMILIES.index(name)])
    F, p1, p2 = family(name, rng, n)
    return [(F, [to_rational(float(v)) for v in p1[i]], [to_rational(float(v)) for v in p2[i]]) for i in range(n)]


def exact_cost(F, u1, u2):
    return tri.optimal_correction(F, u1, u2)


def cv_cost(u1, u2, c1, c2) -> Fraction:
    vals = list(u1) + list(u2)
    got = [to_rational(float(v)) for v in (*c1, *c2)]
    return sum(((x - y) ** 2 for x, y in zip(vals, got)), to_rational(0))


def _num(x):
    return int(x.p) if x.q == 1 else f"{x.p}/{x.q}"


def integer_F(F) -> Matrix:
    """F scaled to coprime integers (the same projective F; exactly representable in float64 here)."""
    from math import gcd, lcm

    den = 1
    for x in F.entries():
        den = lcm(den, int(x.q))
    ints = [int(x * den) for x in F.entries()]
    g = 0
    for v in ints:
        g = gcd(g, v)
    return Matrix([[ints[3 * i + j] // g for j in range(3)] for i in range(3)])


def as_doubles(F, u1, u2):
    """The instance OpenCV sees: integer F (float64-exact, checked), and the image points rounded to doubles,
    read back exactly, so that both methods solve the same problem."""
    F = integer_F(F)
    if any(abs(int(x)) >= 2 ** 53 for x in F.entries()):
        raise ValueError("F does not fit float64 exactly")
    u1 = [to_rational(float(v)) for v in u1]
    u2 = [to_rational(float(v)) for v in u2]
    return F, u1, u2


def compare(F, u1, u2):
    """(status, relative excess, note, residual): status 'ok', 'not-global', 'raised' or 'nan'."""
    F, u1, u2 = as_doubles(F, u1, u2)
    Ff = F.to_numpy()
    a = np.array([[float(u1[0]), float(u1[1])]])
    b = np.array([[float(u2[0]), float(u2[1])]])
    try:
        c1, c2 = tfl.opencv_correct_matches(Ff, a, b)
    except Exception as exc:
        return "raised", float("inf"), f"OpenCV raised: {str(exc).strip().splitlines()[-1][:110]}", None
    if not (np.all(np.isfinite(c1)) and np.all(np.isfinite(c2))):
        return "nan", float("inf"), "OpenCV returned NaN", None
    res = abs(float(tfl.epipolar_residual(Ff, c1, c2)[0]))
    oc = exact_cost(F, u1, u2)
    lo = oc.cost[0]
    got = cv_cost(u1, u2, c1[0], c2[0])
    excess = got - lo
    rel = float(excess / max(lo, FLOOR))
    note = (f"OpenCV cost {float(got):.17g}, certified minimum {float(lo):.17g} (local minima {oc.local_minima}), "
            f"relative excess {rel:.3g}")
    return ("not-global" if excess > THRESHOLD * max(lo, FLOOR) else "ok"), rel, note, res


def run(n: int, seed: int):
    cv2 = optional_module("cv2")
    if cv2 is None:
        sys.exit("cv2 (opencv-python-headless) is not installed: pip install -e '.[crosscheck]'")
    lines = [f"OpenCV {cv2.__version__} cv2.correctMatches vs the certified global minimum of (2.22); n = {n} per "
             f"family, seed {seed}",
             "not-global: OpenCV's cost exceeds the certified minimum by more than 1e-9 * max(minimum, 1e-12)",
             "",
             f"{'family':26s} {'n':>5s} {'not-global':>10s} {'raised':>7s} {'NaN':>5s} {'worst rel. excess':>18s} "
             f"{'max |x2^T F x1|':>16s}"]
    summary = {}
    fams = [(f"pixels/{f}", lambda f=f: pixel_family(f, seed, n)) for f in PIXEL_FAMILIES]
    fams += [(f"generator/{k}", lambda k=k: generator_family(k, seed, n)) for k in GENERATOR_KINDS]
    kept = []
    for name, make in fams:
        counts = {"ok": 0, "not-global": 0, "raised": 0, "nan": 0}
        worst, residual = [], 0.0
        for i, (F, u1, u2) in enumerate(make()):
            F, u1, u2 = as_doubles(F, u1, u2)
            status, rel, note, res = compare(F, u1, u2)
            counts[status] += 1
            if res is not None:
                residual = max(residual, res)
            if status != "ok":
                worst.append((rel, i, status, note, F, u1, u2))
        worst.sort(key=lambda w: -w[0])
        finite = [w[0] for w in worst if w[2] == "not-global"]
        top = f"{max(finite):.3g}" if finite else "-"
        lines.append(f"{name:26s} {n:5d} {counts['not-global']:10d} {counts['raised']:7d} {counts['nan']:5d} "
                     f"{top:>18s} {residual:16.3g}")
        summary[name] = counts
        picks = [w for w in worst if w[2] == "not-global"][:2] + [w for w in worst if w[2] != "not-global"][:1]
        for rel, i, status, note, F, u1, u2 in picks:
            fname = f"opencv_{name.replace('/', '_')}_{i}.json"
            inst = {"schema": "exactchiral-instance/1",
                    "comment": f"OpenCV {cv2.__version__} correctMatches regression ({name}, seed {seed}, index {i}, "
                               f"{status}): {note}",
                    "F": [[_num(x) for x in F.row(r)] for r in range(3)],
                    "image_points": [[[_num(u1[0]), _num(u1[1]), 1], [_num(u2[0]), _num(u2[1]), 1]]]}
            (OUT_DIR / fname).write_text(json.dumps(inst, indent=1) + "\n")
            kept.append(f"  {fname}: {status}; {note}")
    lines += ["", "kept as regression instances (examples/instances/triangulation/):"] + kept
    text = "\n".join(lines) + "\n"
    (HERE / "triangulation_opencv_crosscheck_output.txt").write_text(text)
    print(text)
    return summary


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    run(a.n, a.seed)


if __name__ == "__main__":
    main()
