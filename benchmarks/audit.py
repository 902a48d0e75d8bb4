"""Benchmark (issue 21 item 2): ``exactchiral audit`` of a synthetic COLMAP *binary* model at scale.

Writes a model with ``--images`` images (default 10^3), ``--points`` points (10^6) and ``--track`` observations
per point (5: 5 * 10^6 observations) to a temporary directory, then times separately, in this process:

* **read**: :func:`exactchiral.sfm.read_model` (numpy; one Python iteration per image and per point record);
* **sign pass (exact)**: :func:`exactchiral.audit.signs_of` — the exact in-front sign of every observation;
* **sign pass (float64)**: the same pass as plain float64 code does it (normalise q, R from the unit formula,
  z = R_3 X + t_3, sign) on the same arrays: :meth:`SfMModel.float_front_signs`;

and, in a subprocess, the whole ``exactchiral audit MODEL --json`` (signs only: no ``--projective``), with its
wall time, CPU time and peak memory (ru_maxrss of the child).  Targets: the whole audit under 30 s and 2 GB, the
exact sign pass within 5x of the float64 pass.  Times in this process are CPU (process) times, best of
``--reps`` (on a shared machine wall time mostly measures the other processes); the subprocess reports both.

The scene: cameras on a sphere of radius 10 looking at the origin (random roll), quaternions normalised in float
(so not exactly unit: the exact reading R~(q)/|q|^2 matters), points in the ball of radius 3, each seen by
``--track`` distinct random cameras; a fraction ``--hard`` of the observations is moved onto the principal plane of
its camera (in float) plus a relative perturbation 2^-k, k = 20..60, and one image in 100 is mirrored (its
points behind it).  After timing, the exact signs are checked against an independent Fraction evaluation on every
observation the float filter did not decide and on a random sample of the others; wrong answers are printed
(the target is zero).

    nice -n 19 python benchmarks/audit.py [--images 1000] [--points 1000000] [--track 5] [--seed 0]
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import resource  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from fractions import Fraction  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from exactchiral import predicates as pr  # noqa: E402
from exactchiral.audit import signs_of  # noqa: E402
from exactchiral.sfm import model_from_arrays, read_model, write_colmap_binary  # noqa: E402
from exactchiral.sfm.model import unit_quaternion_rotation  # noqa: E402


def quaternion_of(R: np.ndarray) -> np.ndarray:
    """(w, x, y, z) of rotation matrices (m, 3, 3), float (Shepperd's method, the largest-diagonal branch)."""
    out = np.empty((len(R), 4))
    for i, M in enumerate(R):
        t = np.trace(M)
        if t > 0:
            s = 2 * np.sqrt(t + 1)
            out[i] = [s / 4, (M[2, 1] - M[1, 2]) / s, (M[0, 2] - M[2, 0]) / s, (M[1, 0] - M[0, 1]) / s]
        else:
            j = int(np.argmax(np.diag(M)))
            a, b = (j + 1) % 3, (j + 2) % 3
            s = 2 * np.sqrt(1 + M[j, j] - M[a, a] - M[b, b])
            q = np.empty(4)
            q[0] = (M[b, a] - M[a, b]) / s
            q[1 + j] = s / 4
            q[1 + a] = (M[a, j] + M[j, a]) / s
            q[1 + b] = (M[b, j] + M[j, b]) / s
            out[i] = q
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def synthetic(m: int, n: int, track: int, hard: float, seed: int):
    rng = np.random.default_rng(seed)
    centres = rng.normal(size=(m, 3))
    centres *= 10 / np.linalg.norm(centres, axis=1, keepdims=True)
    z = -centres / 10
    up = rng.normal(size=(m, 3))
    x = np.cross(up, z)
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    y = np.cross(z, x)
    R = np.stack([x, y, z], axis=1)                        # rows: camera axes in world coordinates
    mirror = np.arange(m) % 100 == 7
    R[mirror] = R[mirror] * np.array([-1, 1, -1])[:, None]  # turned by 180 degrees about y: looks away
    q = quaternion_of(R)
    Rq = unit_quaternion_rotation(q)
    t = -np.einsum("mij,mj->mi", Rq, centres)
    X = rng.normal(size=(n, 3))
    X *= (3 * rng.random(n) ** (1 / 3) / np.linalg.norm(X, axis=1))[:, None]
    obs_point = np.repeat(np.arange(n), track)
    obs_image = np.empty(n * track, dtype=np.int64)
    for k in range(track):                                  # distinct cameras per point
        obs_image[k::track] = (rng.integers(0, m, n) + k * (m // track)) % m
    h = rng.random(n) < hard / 1.0
    hp = np.flatnonzero(h)
    cam = obs_image[hp * track]                              # move point onto the plane of its first observer
    r3, t3 = Rq[cam, 2], t[cam, 2]
    d = X[hp] @ np.ones(3) * 0 + np.einsum("ij,ij->i", r3, X[hp]) + t3
    X[hp] -= d[:, None] * r3
    X[hp] += r3 * (rng.choice((-1, 1), len(hp)) * 2.0 ** -rng.integers(20, 61, len(hp)))[:, None]
    pose = np.concatenate([q, t], axis=1)
    return model_from_arrays("colmap", pose, X, obs_image, obs_point)


def best_cpu(fn, reps):
    best, out = float("inf"), None
    for _ in range(reps):
        t0 = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t0)
    return best, out


def exact_sign(model, t) -> int:
    q = model.exact_pose(int(model.obs_image[t]))
    w, x, y, z = q[:4]
    r3 = (2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z)
    P = [Fraction(float(v)) for v in model.xyz[model.obs_point[t]]]
    v = sum(a * b for a, b in zip(r3, P)) + (w * w + x * x + y * y + z * z) * q[6]
    return (v > 0) - (v < 0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--images", type=int, default=1000)
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--track", type=int, default=5)
    ap.add_argument("--hard", type=float, default=0.005, help="fraction of points moved onto a principal plane")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--sample", type=int, default=20000, help="decided observations re-checked with Fractions")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "sparse"
        t0 = time.perf_counter()
        syn = synthetic(a.images, a.points, a.track, a.hard, a.seed)
        write_colmap_binary(d, syn)
        size = sum(f.stat().st_size for f in d.iterdir())
        print(f"model: {syn.m} images, {syn.n} points, {syn.N} observations, {size / 2 ** 20:.0f} MiB binary "
              f"(written in {time.perf_counter() - t0:.1f} s)")
        del syn
        t_read, model = best_cpu(lambda: read_model(d), 1)
        stats = pr.SignStats()
        t_sign, signs = best_cpu(lambda: signs_of(model), a.reps)
        signs_of(model, stats)
        t_float, fsigns = best_cpu(lambda: model.float_front_signs(), a.reps)
        print(f"read {t_read:.2f} s | exact sign pass {t_sign:.2f} s | float64 sign pass {t_float:.2f} s | ratio "
              f"{t_sign / t_float:.2f}x (target <= 5x) | stages {stats.as_dict()} | float64 wrong "
              f"{int((fsigns != signs).sum())} | behind {int((signs < 0).sum())}, on a plane "
              f"{int((signs == 0).sum())}")
        hard = np.flatnonzero(fsigns != signs)
        rng = np.random.default_rng(a.seed + 1)
        sample = np.unique(np.concatenate([hard[:20000], rng.integers(0, model.N, a.sample)]))
        wrong = sum(exact_sign(model, int(t)) != signs[t] for t in sample)
        print(f"exact re-check (Fractions) of {len(sample)} observations (every float disagreement up to 20000, and "
              f"a random sample): {wrong} wrong")
        del model, signs, fsigns
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "exactchiral.cli", "audit", str(d), "--json"],
                              capture_output=True, text=True)
        wall = time.perf_counter() - t0
        ru = resource.getrusage(resource.RUSAGE_CHILDREN)
        ok = proc.returncode == 0
        rep = json.loads(proc.stdout) if ok else {}
        print(f"whole `exactchiral audit MODEL --json` (signs only): wall {wall:.1f} s, CPU "
              f"{ru.ru_utime + ru.ru_stime:.1f} s, peak memory {ru.ru_maxrss / 2 ** 20:.2f} GiB (targets: 30 s, 2 GB); "
              f"exit {proc.returncode}; report seconds {rep.get('seconds')}" + ("" if ok else proc.stderr[-300:]))


if __name__ == "__main__":
    main()
