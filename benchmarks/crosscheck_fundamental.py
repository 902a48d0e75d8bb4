"""External cross-check (issue 9, optional ``crosscheck`` extra, not run in CI): our exact fundamental matrix
against float libraries nobody here wrote.

    pip install opencv-python-headless      # the crosscheck extra
    python benchmarks/crosscheck_fundamental.py [--rigs 20] [--seed 9]

For random integer camera pairs (every 4x4 minor of the stacked cameras nonzero) and exact correspondences
u_i = A X_i, u'_i = B X_i (converted to float only at the very end), compare

* ``exactchiral.tensors.fundamental_matrix(A, B)`` in the **"hartley-mundy"** convention, seed 002 (5.18)/(5.19):
  ``u'^T F u = 0`` with u in view 1 (A), u' in view 2 (B);
* ``cv2.findFundamentalMat(points1, points2, cv2.FM_8POINT)``, whose documented equation is
  ``[p2; 1]^T F [p1; 1] = 0`` with p1 in the first image.

So OpenCV's F with points1 = view 1 is our "hartley-mundy" F; our "triggs" F (seed 001 §7.1, ``x_1^T F x_2 = 0``,
``F_triggs = F_hm^T / 24``) is its transpose.  Both are compared up to scale: each matrix is divided by its
Frobenius norm and the sign is chosen to minimise the difference; the printed number is
``min_s || F_cv / |F_cv| - s F / |F| ||_F`` (s = +-1).  The transposed comparison is printed as a control (it must
be large: otherwise the check could not tell the conventions apart).

pycolmap is used too when it is importable (``pycolmap.estimate_fundamental_matrix`` is RANSAC-based; with exact
data every point is an inlier).  kornia needs torch; it is skipped unless already importable.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from exactchiral.tensors import fundamental_matrix  # noqa: E402
from exactchiral.tensors.constraints import epipolar  # noqa: E402
from exactchiral.tensors.instances import generic_cameras, images, world_point  # noqa: E402


def _unit(F: np.ndarray) -> np.ndarray:
    return F / np.linalg.norm(F)


def projective_difference(F_ext: np.ndarray, F_ours: np.ndarray) -> float:
    """min over s = +-1 of || F_ext/|F_ext| - s F_ours/|F_ours| ||_F."""
    a, b = _unit(F_ext), _unit(F_ours)
    return float(min(np.linalg.norm(a - b), np.linalg.norm(a + b)))


def exact_instance(rng, n: int):
    A, B = generic_cameras(rng, 2, height=20)
    pairs = [images([A, B], world_point(rng, [A, B], height=50)) for _ in range(n)]
    F = fundamental_matrix(A, B, convention="hartley-mundy")
    Ft = fundamental_matrix(A, B, convention="triggs")
    # the exact conventions, checked exactly before any float is involved
    assert all(epipolar(F, u, v) == 0 for u, v in pairs)                      # u'^T F u = 0
    assert all(epipolar(Ft, u, v, "triggs") == 0 for u, v in pairs)          # x_1^T F x_2 = 0
    assert Ft == F.T / 24
    p1 = np.array([[float(u[0] / u[2]), float(u[1] / u[2])] for u, _ in pairs])
    p2 = np.array([[float(v[0] / v[2]), float(v[1] / v[2])] for _, v in pairs])
    return F.to_numpy(), Ft.to_numpy(), p1, p2


def opencv_F(p1, p2):
    import cv2

    F, mask = cv2.findFundamentalMat(p1, p2, cv2.FM_8POINT)
    return None if F is None else F[:3, :3]


def pycolmap_F(p1, p2):
    import pycolmap

    fn = getattr(pycolmap, "estimate_fundamental_matrix", None)
    if fn is None:
        return None
    res = fn(p1, p2)
    if not res:
        return None
    return np.asarray(res["F"])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rigs", type=int, default=20)
    ap.add_argument("--seed", type=int, default=9)
    args = ap.parse_args(argv)
    libs = {}
    try:
        import cv2
        libs["opencv " + cv2.__version__ + " FM_8POINT"] = opencv_F
    except ImportError:
        print("opencv not importable: pip install opencv-python-headless (the crosscheck extra)")
    try:
        import pycolmap
        libs["pycolmap " + getattr(pycolmap, "__version__", "?")] = pycolmap_F
    except ImportError:
        print("pycolmap not importable: skipped")
    try:
        import kornia  # noqa: F401
        print("kornia importable but not wired in (needs torch tensors); skipped")
    except ImportError:
        print("kornia not importable (needs torch): skipped")
    if not libs:
        return 1
    rng = random.Random(args.seed)
    print()
    print("exact F (ours) vs float libraries, exact correspondences converted to float; relative difference "
          "up to scale and sign")
    print(f"{'library':<28} {'n':>4} {'rigs':>5} {'median diff':>12} {'max diff':>10} "
          f"{'vs triggs^T':>12} {'transposed (control)':>21}")
    worst = 0.0
    for n in (8, 20, 100):
        insts = [exact_instance(rng, n) for _ in range(args.rigs)]
        for name, fn in libs.items():
            d, dt, dtr = [], [], []
            for F, Ft, p1, p2 in insts:
                Fx = fn(p1, p2)
                if Fx is None:
                    continue
                d.append(projective_difference(Fx, F))        # hartley-mundy: same orientation
                dt.append(projective_difference(Fx, Ft.T))    # triggs, transposed back
                dtr.append(projective_difference(Fx, F.T))    # wrong orientation: must be large
            if not d:
                print(f"{name:<28} {n:>4} {'0':>5}  (no estimate returned)")
                continue
            worst = max(worst, max(d))
            print(f"{name:<28} {n:>4} {len(d):>5} {statistics.median(d):>12.2e} {max(d):>10.2e} "
                  f"{max(dt):>12.2e} {min(dtr):>21.2e}")
    print()
    print("convention: the library's F (x2^T F x1 = 0, x1 in the first image) = our 'hartley-mundy' F "
          "(u'^T F u = 0) = our 'triggs' F transposed (x_1^T F x_2 = 0)")
    print(f"worst relative difference: {worst:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
