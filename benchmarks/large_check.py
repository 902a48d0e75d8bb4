"""`exactchiral check FILE --question in-chiral-domain` on a large instance file (issue 16 item 9).

Writes an instance with 10^6 points (decimals with 6 digits, about 40 MB; a tenth of them within 1e-6 of a
principal plane) and 10 cameras, then times the whole command (parse, the batch predicate with exact fallback, the
independent integer re-check, JSON output) in a subprocess, and the phases in process.  Target: under 30 s here.

    python benchmarks/large_check.py [--points N] [--cameras M]
"""

from __future__ import annotations

import argparse
import json
import os
import random
import resource
import subprocess
import sys
import tempfile
import time


def write_instance(path, n: int, m: int, seed: int = 0) -> None:
    rng = random.Random(seed)
    cams = []
    for _ in range(m):
        while True:
            G = [[rng.randint(-5, 5) for _ in range(3)] for _ in range(3)]
            det = (G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) - G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0])
                   + G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]))
            if det:
                break
        cams.append([G[r] + [rng.randint(-5, 5)] for r in range(3)])
    with open(path, "w") as f:
        f.write('{"cameras": %s, "points": [' % json.dumps(cams))
        for k in range(n):
            if k % 10 == 0:  # near camera 0's principal plane: the last coordinate adjusted to within 1e-6
                row = cams[0][2]
                x, y = round(rng.uniform(-9, 9), 6), round(rng.uniform(-9, 9), 6)
                z = round(-(row[0] * x + row[1] * y + row[3]) / row[2], 6) if row[2] else round(rng.uniform(-9, 9), 6)
                p = [x, y, z, 1]
            else:
                p = [round(rng.uniform(-9, 9), 6) for _ in range(3)] + [1]
            f.write(("," if k else "") + json.dumps(p))
        f.write("]}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--cameras", type=int, default=10)
    args = ap.parse_args(argv)
    d = tempfile.mkdtemp()
    path = os.path.join(d, "large.json")
    write_instance(path, args.points, args.cameras)
    size = os.path.getsize(path) / 1e6
    print(f"instance: {args.points} points, {args.cameras} cameras, {size:.1f} MB; load average {os.getloadavg()}")
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "exactchiral.cli", "check", path, "-q", "in-chiral-domain", "--json"],
                       capture_output=True, text=True)
    wall = time.perf_counter() - t0
    child = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = json.loads(p.stdout)
    print(f"whole command: {wall:.1f} s wall, {child.ru_utime + child.ru_stime:.1f} s CPU, peak "
          f"{child.ru_maxrss / 1024:.0f} MiB; exit {p.returncode}; checked {out['checked']}; exact {out['exact']}; "
          f"inside {sum(out['answer'])} of {len(out['answer'])}; stages {out['signs_by_stage']}")
    from exactchiral.check import ask
    from exactchiral.io import load_instance

    t = time.perf_counter()
    inst = load_instance(path, points_as_array=True)
    t_load = time.perf_counter() - t
    t = time.perf_counter()
    ask(inst, "in-chiral-domain")
    t_ask = time.perf_counter() - t
    print(f"phases in process: parse {t_load:.1f} s, batch predicate + integer re-check {t_ask:.1f} s")
    print(f"target: the whole command under 30 s -> {'met' if wall < 30 else 'MISSED'} ({wall:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
