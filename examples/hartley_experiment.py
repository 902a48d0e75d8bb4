"""The experiment of seed 002 §4:11 on a synthetic scene (the report's block-house images are not available).

Two block houses (13 labelled vertices, like the report's), three real cameras K R [I | -c] (exact rationals).
The six 6-point sets are the report's S1..S6 of §3:4.2.

1. Exact: for each set, the cheiral sequence is computed from views (1, 2) and from views (2, 3) by the four
   steps of §4:10.3 (F estimated linearly from the exact matches, normal-form reconstruction with P = [I | 0],
   quasi-affine reconstruction by the swap of §4:7.1, map to the basis, eta), and compared with the truth.
2. Noise: Gaussian pixel noise of standard deviation sigma is added to the image points and the same pipeline is
   run in float64 (normalised 8-point F, the same factorisation and triangulation, least squares).  Each sign
   of eta_i is compared with the exact one; flips are tallied against the exact margin m_i, the distance of
   x_i from the plane pi_inf(g) that g sends to infinity (eta_i changes sign exactly when x_i crosses it).

Run:  python examples/hartley_experiment.py [--trials N] [--seed S]
"""

from __future__ import annotations

import argparse
import math

import numpy as np
from flint import fmpq

from exactchiral.chirality import cheiral_sequences as cs
from exactchiral.chirality import hartley as hm
from exactchiral.chirality import realizations as rz
from exactchiral.floating import eight_point as ep
from exactchiral.floating import hartley as fh
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors.estimation import estimate_fundamental

#: 13 vertices (1-based labels as in the report): house 1 (a box with a ridge roof), house 2 (a lower box with a
#: ridge), in the world frame (units: decimetres), both in front of all three cameras.
VERTICES = [
    (0, 0, 0), (4, 0, 0), (4, 3, 0), (0, 3, 0),            # 1-4: house 1 ground corners
    (0, 0, 3), (4, 0, 3), (4, 3, 3),                       # 5-7: house 1 eaves (one hidden corner omitted)
    (2, 0, fmpq(9, 2)), (2, 3, fmpq(9, 2)),                # 8-9: house 1 ridge
    (6, 1, 0), (9, 1, 0), (9, 4, 2), (fmpq(15, 2), fmpq(5, 2), fmpq(7, 2)),  # 10-13: house 2
]
#: the houses are hand-made wooden blocks: vertices are off their nominal planes by a few millimetres (exact
#: rational offsets), so that no four of a set's first five points are coplanar (the cheiral sequence needs a basis)
JITTER = [(fmpq((7 * i) % 5 - 2, 20), fmpq((3 * i) % 5 - 2, 20), fmpq((11 * i) % 5 - 2, 20)) for i in range(13)]
SETS = {"S1": (1, 2, 3, 6, 9, 10), "S2": (2, 4, 6, 8, 10, 12), "S3": (1, 3, 5, 7, 9, 11),
        "S4": (1, 2, 3, 6, 7, 8), "S5": (1, 4, 7, 10, 13, 12), "S6": (2, 5, 8, 11, 12, 13)}


def _rotation(a, b, c, d) -> Matrix:
    n = a * a + b * b + c * c + d * d
    M = [[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
         [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
         [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]]
    return Matrix([[fmpq(x, n) for x in row] for row in M])


def cameras() -> list:
    """Three cameras looking at the houses from the front-left, front and front-right (focal 800 px)."""
    K = Matrix([[800, 0, 320], [0, 800, 240], [0, 0, 1]])
    # optical axis (third row of R) roughly towards the houses (+y, slightly down): rotations by quaternions
    specs = [((4, 3, -1, 1), (-4, -14, 6)), ((5, 4, 0, 0), (4, -16, 7)), ((4, 3, 1, -1), (12, -14, 6))]
    out = []
    for q, c in specs:
        R = _rotation(*q)
        M = K @ R
        t = -(M @ Vector(c))
        out.append(Camera(Matrix([list(M.row(i)) + [t[i]] for i in range(3)])))
    return out


def exact_sequences(cams, pts) -> dict:
    res = {}
    for name, idx in SETS.items():
        idx0 = [i - 1 for i in idx]
        truth = cs.cheiral_sequence([pts[i] for i in idx0]).signs
        seqs = []
        for a, b in ((0, 1), (1, 2)):
            us = [cams[a].matrix @ x for x in pts]
            vs = [cams[b].matrix @ x for x in pts]
            F = estimate_fundamental(list(zip(us, vs))).tensor
            P, P2, xs, _ = rz.normal_form_realization(F, us, vs)
            _, ys = rz.swap_reconstruction([P, P2], xs)
            seqs.append(cs.cheiral_sequence([hm.hat(ys[i]) for i in idx0]).signs)
        res[name] = (truth, seqs[0], seqs[1])
    return res


# --- float pipeline ---------------------------------------------------------------------------------------------

def float_sequence(u, v, idx0):
    """The float pipeline (library functions): normalised 8-point F, the normal-form realization and the swap of
    §4:7.1, then the signs of eta_i = (G x_i)_4 for the basis map G of the set's first five points."""
    F = ep.eight_point(u, v, "isotropic", scale=False)
    _, _, xs = fh.normal_form_realization(F, u, v)
    X = fh.swap_points(xs)
    X = X / X[:, 3:4]
    G = fh.projective_basis_map(X[idx0[:5]], fh.canonical_basis(3))
    return np.sign(np.array([(G @ X[i])[3] for i in idx0]))


def _plane_distance(p, a, b, c) -> float:
    a, b, c, p = (Vector(list(q)[:3]) for q in (a, b, c, p))
    nrm = (b - a).cross(c - a)
    return math.sqrt(float(nrm.dot(p - a) ** 2 / nrm.dot(nrm)))


def margins(pts, idx0) -> list:
    """The exact margin of each eta_i (scene units, dm).  For a point beyond the basis (i > 5) eta_i changes sign
    exactly when x_i crosses pi_inf(g) = {g_4^T x^ = 0}: its margin is its distance from that plane.  For a basis
    point eta_i = mu_i / lambda_i (module docstring of cheiral_sequences) changes sign only when lambda_i does,
    i.e. when the other four basis points become coplanar: its margin is the least distance of one of them from
    the plane of the other three."""
    P = [pts[i] for i in idx0]
    s = cs.cheiral_sequence(P)
    g = s.G.row(3)
    n2 = sum(c * c for c in list(g)[:3])
    out = []
    for k in range(len(P)):
        if k >= 5:
            out.append(math.sqrt(float(g.dot(P[k]) ** 2 / n2)))
        else:
            four = [P[j] for j in range(5) if j != k]
            out.append(min(_plane_distance(four[j], *[four[i] for i in range(4) if i != j]) for j in range(4)))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    cams = cameras()
    pts = [hm.homogeneous([a + b for a, b in zip(v, j)]) for v, j in zip(VERTICES, JITTER)]
    assert all(A.depth_sign(x) > 0 for A in cams for x in pts), "every vertex is in front of every camera"
    print("exact cheiral sequences (binary display of §4:11: 0 = same side as the first point)")
    print(f"{'set':4} {'truth':8} {'views 1-2':10} {'views 2-3':10} value(4.5)")
    ex = exact_sequences(cams, pts)
    for name, (t, a, b) in ex.items():
        print(f"{name:4} {cs.binary_string(t):8} {cs.binary_string(a):10} {cs.binary_string(b):10} "
              f"{cs.sequence_value(t)}   {'agree' if t == a == b else 'DISAGREE'}")
    groups = {}
    for name, (t, _, _) in ex.items():
        groups.setdefault(t, []).append(name)
    print("sets sharing a sequence:", [g for g in groups.values() if len(g) > 1] or "none")

    rng = np.random.default_rng(args.seed)
    U = [np.array([[float(c) for c in hm.hat(A.matrix @ x)] for x in pts]) for A in cams]
    bins = [(0, 0.25), (0.25, 0.5), (0.5, 1), (1, 2), (2, math.inf)]
    print("\nsign flips of eta_i under Gaussian pixel noise (views 1-2) against the exact margin m_i (dm);")
    print("rate = flips / trials in each margin bin (basis points and the sixth points together)")
    print("sigma(px)  " + "  ".join(f"{f'm in [{a:g},{b:g})':>14}" for a, b in bins) + "   whole sequence wrong")
    all_m = {name: margins(pts, [i - 1 for i in idx]) for name, idx in SETS.items()}
    for sigma in (0.1, 0.5, 1.0, 2.0, 4.0):
        flips = {b: [0, 0] for b in bins}
        wrong = 0
        for _ in range(args.trials):
            u, v = (Ui.copy() for Ui in U[:2])
            u[:, :2] += rng.normal(0, sigma, u[:, :2].shape)
            v[:, :2] += rng.normal(0, sigma, v[:, :2].shape)
            for name, idx in SETS.items():
                idx0 = [i - 1 for i in idx]
                fl = float_sequence(u, v, idx0)
                exact = np.array(ex[name][0])
                if np.sum(fl != exact) > np.sum(fl != -exact):
                    fl = -fl
                wrong += bool(np.any(fl != exact))
                for m, f, e in zip(all_m[name], fl, exact):
                    for b in bins:
                        if b[0] <= m < b[1]:
                            flips[b][0] += f != e
                            flips[b][1] += 1
        row = "  ".join(f"{(f / n if n else float('nan')):>14.4f}" for f, n in flips.values())
        print(f"{sigma:8.2f}  {row}   {wrong / (args.trials * len(SETS)):.4f}")
    counts = "  ".join(f"{n:>14d}" for _, n in flips.values())
    print(f"{'(n/trial)':8}  {counts}")


if __name__ == "__main__":
    main()
