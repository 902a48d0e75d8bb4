"""The cheiral question on *observed* pairs: can a homography make every point in front of the cameras that observe
it?  (seed 000 Lemma 4 and Theorem 6; Hartley's cheiral inequalities, seed 002 §4:7), for any rank-3 cameras,
rigs and panoramas (coincident centres) included: no :class:`~exactchiral.geometry.Arrangement` is built.

**Reduction.**  Let A_i q_k = w_ik p_ik (w_ik = (A_i q_k)_3) for every observed pair (i, k), c_i the Cramer centre
of A_i (c_i4 = det G_i), and H in GL_4 with last row h and delta = det(H^{-1}).  The Cramer centre is multilinear
in the rows of the camera: c(A H^{-1}) = det(H^{-1}) H c(A) = delta H c_i, so det G'_i = c(A H^{-1})_4 =
delta h^T c_i; A_i H^{-1} H q_k = A_i q_k keeps w_ik; (H q_k)_4 = h^T q_k.  Hence the depth sign of H q_k in
A_i H^{-1} (seed 000 eq. (2): sign(det G' w' q'_4)) is

    sign(delta w_ik (h^T c_i)(h^T q_k))                                         (Lemma 4 (3), with c_i = det G_i c_A)

and the transformed pair is finite and in front iff that sign is +1 (h^T c_i != 0: the camera stays finite;
h^T q_k != 0: the point stays finite).  A pair with w_ik = 0 (the point on the principal plane) stays there under
every H: it is a certificate of "no" by itself.  Otherwise write s_i = sign(h^T c_i), t_k = sign(h^T q_k) and
sigma_ik = sign(w_ik): the model can be made chiral iff there are signs with s_i t_k = delta sigma_ik on every
observed pair *and* an h realising them, i.e. the strict homogeneous system s_i c_i^T h > 0, t_k q_k^T h > 0 is
feasible.

**Signs: a 2-colouring.**  In the bipartite observation graph (cameras and points, an edge per observed pair
labelled sigma_ik), around any cycle i_1 k_1 i_2 k_2 ... i_L k_L i_1 the product of the s_i t_k is 1 (each node
twice), so the product of the delta sigma's, which is the product of the sigma's (2L edges), must be 1.  A cycle
with product -1 (an "odd" cycle) is therefore a certificate of impossibility for every H.  If there is none, a
breadth-first labelling x (x_u x_v = sigma on every edge) exists, and the solutions are exactly s = eps_C x,
t = delta eps_C x on each connected component C, eps_C = +-1.  Flipping every eps is h -> -h, so 2^(C-1) flip
patterns per delta remain; they are enumerated up to ``max_patterns`` (default 64: seven components) — beyond
that bound a "yes" is still reported if found, but a "no" is reported as undecided, and said so.

**Decisions.**  Each system is decided exactly by :func:`exactchiral.cones.feasible` (a witness h, or a Gordan /
Motzkin vector y >= 0 with sum_r y_r row_r = 0 over the strict rows).  A "yes" carries H (last row h,
det H^{-1} = delta, :func:`~.cheiral.complete_to_homography`); a "no" carries the odd cycle, or the plane pair,
or the labelling with the components and one Gordan vector per (delta, flip pattern).  Both are re-checked by
:func:`check_observed_yes` / :func:`check_observed_no`, which use only Python integers and Fractions, rebuild
centres, w's and rows from the cameras and points themselves, and share no code with the solver.

Cameras or points that take part in no observation are unconstrained and are left out of the systems (their
images after H are not required to be finite).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from itertools import product

import numpy as np
from flint import fmpq

from ..cones import feasible
from .cheiral import complete_to_homography

__all__ = ["ObservedAnswer", "cramer_center", "observation_labels", "observed_cheirality", "check_observed_yes",
           "check_observed_no", "MAX_PATTERNS"]

#: flip patterns tried per delta (2^(components - 1) are needed for a complete "no")
MAX_PATTERNS = 64


def _F(x) -> Fraction:
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int):
        return Fraction(x)
    if hasattr(x, "p") and hasattr(x, "q"):
        return Fraction(int(x.p), int(x.q))
    return Fraction(x)


def _det3(M) -> Fraction:
    (a, b, c), (d, e, f), (g, h, k) = M
    return a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)


def cramer_center(A) -> list:
    """c_j = (-1)^j det(A without column j) (j = 1..4), so c_4 = det G (seed 000 §7), as Fractions."""
    A = [[_F(x) for x in row] for row in A]
    out = []
    for j in range(4):
        minor = _det3([[row[c] for c in range(4) if c != j] for row in A])
        out.append(minor if j % 2 == 1 else -minor)
    return out


def _w_sign(A, q) -> int:
    v = sum(_F(a) * _F(b) for a, b in zip(A[2], q))
    return (v > 0) - (v < 0)


@dataclass
class ObservedAnswer:
    """``possible``: True (``H``, ``h``, ``delta``, ``pattern``), False (``certificate``) or None (undecided:
    more flip patterns than ``max_patterns``; ``reason``).  ``components``: connected components of the
    observation graph; ``patterns_tried``."""

    possible: bool | None
    H: object = None
    h: list | None = None
    delta: int | None = None
    certificate: dict | None = None
    components: int = 0
    patterns_tried: int = 0
    reason: str = ""
    pattern: dict = field(default_factory=dict)


def observation_labels(n_cams: int, n_pts: int, obs_cam: np.ndarray, obs_pt: np.ndarray, sigma: np.ndarray):
    """Breadth-first labelling of the bipartite graph (cameras 0..n_cams-1, points n_cams + k), vectorised per
    level.  Returns (x, comp, parent, odd) with x in {-1, 0, +1} per node (0: in no observation), comp the
    component index (-1: none), parent (node, edge) arrays, and ``odd`` an edge index violating
    x_u x_v = sigma (None if the labelling is consistent)."""
    V = n_cams + n_pts
    u = np.asarray(obs_cam, dtype=np.int64)
    v = n_cams + np.asarray(obs_pt, dtype=np.int64)
    lab = np.asarray(sigma, dtype=np.int8)
    src = np.concatenate([u, v])
    dst = np.concatenate([v, u])
    eid = np.concatenate([np.arange(len(u)), np.arange(len(u))])
    order = np.argsort(src, kind="stable")
    src, dst, eid = src[order], dst[order], eid[order]
    elab = lab[eid]
    indptr = np.searchsorted(src, np.arange(V + 1))
    x = np.zeros(V, dtype=np.int8)
    comp = np.full(V, -1, dtype=np.int64)
    pnode = np.full(V, -1, dtype=np.int64)
    pedge = np.full(V, -1, dtype=np.int64)
    present = np.zeros(V, dtype=bool)
    present[u] = True
    present[v] = True
    todo = np.flatnonzero(present)
    ptr, c = 0, 0
    while True:
        while ptr < len(todo) and x[todo[ptr]] != 0:
            ptr += 1
        if ptr == len(todo):
            break
        seed = todo[ptr]
        x[seed], comp[seed] = 1, c
        frontier = np.array([seed])
        while len(frontier):
            lo, hi = indptr[frontier], indptr[frontier + 1]
            cnt = hi - lo
            idx = np.repeat(lo - np.cumsum(cnt) + cnt, cnt) + np.arange(int(cnt.sum()))
            nb = dst[idx]
            new = x[nb] == 0
            if not new.any():
                break
            nbn, first = np.unique(nb[new], return_index=True)
            sel = idx[new][first]
            x[nbn] = elab[sel] * x[src[sel]]
            comp[nbn] = c
            pnode[nbn] = src[sel]
            pedge[nbn] = eid[sel]
            frontier = nbn
        c += 1
    bad = x[u] * x[v] != lab
    odd = int(np.argmax(bad)) if bad.any() else None
    return x, comp, (pnode, pedge), odd


def _cycle(odd: int, n_cams: int, obs_cam, obs_pt, parent) -> list:
    """The closed walk through the violating edge: tree path from one end to the common ancestor, back down to the
    other end, as a list of observation indices."""
    pnode, pedge = parent
    a, b = int(obs_cam[odd]), n_cams + int(obs_pt[odd])

    def path(z):
        nodes, edges = [z], []
        while pnode[z] >= 0:
            edges.append(int(pedge[z]))
            z = int(pnode[z])
            nodes.append(z)
        return nodes, edges

    na, ea = path(a)
    nb, eb = path(b)
    sa = {z: i for i, z in enumerate(na)}
    j = next(j for j, z in enumerate(nb) if z in sa)
    i = sa[nb[j]]
    return [odd] + eb[:j] + list(reversed(ea[:i]))


def _rows(centres, points, x, comp, n_cams, cams_used, pts_used, delta, eps):
    rows = []
    for i in cams_used:
        s = int(x[i]) * eps[comp[i]]
        rows.append([fmpq(v.numerator, v.denominator) * s for v in centres[i]])
    for k in pts_used:
        t = delta * int(x[n_cams + k]) * eps[comp[n_cams + k]]
        rows.append([fmpq(v.numerator, v.denominator) * t for v in points[k]])
    return rows


def _observations(cameras, points, obs_cam, obs_pt, w_signs) -> tuple:
    """(obs_cam, obs_pt, w_signs, answer): the observation arrays, the exact signs of w_ik (computed when not
    given), and the "no" answer of a pair on its principal plane (w = 0 stays 0 under every H), or None."""
    obs_cam = np.asarray(obs_cam, dtype=np.int64)
    obs_pt = np.asarray(obs_pt, dtype=np.int64)
    if w_signs is None:
        w_signs = np.array([_w_sign(cameras[i], points[k]) for i, k in zip(obs_cam.tolist(), obs_pt.tolist())],
                           dtype=np.int8)
    w_signs = np.asarray(w_signs, dtype=np.int8)
    plane = None
    if (w_signs == 0).any():
        t = int(np.argmax(w_signs == 0))
        plane = ObservedAnswer(False, certificate={"kind": "principal_plane", "pair": [int(obs_cam[t]),
                                                                                           int(obs_pt[t])]})
    return obs_cam, obs_pt, w_signs, plane


def observed_cheirality(cameras, points, obs_cam, obs_pt, w_signs=None, max_patterns: int = MAX_PATTERNS
                        ) -> ObservedAnswer:
    """Decide whether a homography makes every observed pair (obs_cam[t], obs_pt[t]) finite and in front.

    ``cameras``: exact 3x4 matrices (rank 3), ``points``: exact 4-vectors; ``w_signs``: the exact signs of
    w_ik = (A_i q_k)_3 per observation when already known (else computed here)."""
    obs_cam, obs_pt, w_signs, plane = _observations(cameras, points, obs_cam, obs_pt, w_signs)
    if plane is not None:
        return plane
    m, n = len(cameras), len(points)
    x, comp, parent, odd = observation_labels(m, n, obs_cam, obs_pt, w_signs)
    C = int(comp.max()) + 1 if len(comp) else 0
    if odd is not None:
        cyc = _cycle(odd, m, obs_cam, obs_pt, parent)
        return ObservedAnswer(False, certificate={"kind": "odd_cycle", "pairs": [[int(obs_cam[t]), int(obs_pt[t])]
                                                                                 for t in cyc]}, components=C)
    cams_used = np.flatnonzero(x[:m] != 0).tolist()
    pts_used = np.flatnonzero(x[m:] != 0).tolist()
    centres = {i: cramer_center(cameras[i]) for i in cams_used}
    pts = {k: [_F(v) for v in points[k]] for k in pts_used}
    pats = [(1,) + p for p in product((1, -1), repeat=max(C - 1, 0))]
    complete = len(pats) <= max_patterns
    pats = pats[:max_patterns]
    certs, tried = [], 0
    for delta in (1, -1):
        for eps in pats:
            tried += 1
            rows = _rows(centres, pts, x, comp, m, cams_used, pts_used, delta, eps)
            res = feasible(strict=rows, n=4)
            if res.feasible:
                h = list(res.witness)
                H = complete_to_homography(h, delta)
                return ObservedAnswer(True, H=H, h=[_F(v) for v in h], delta=delta, components=C,
                                      patterns_tried=tried, pattern={"delta": delta, "flips": list(eps)})
            y = res.certificate.y_strict
            support = [(r, _F(y[r])) for r in range(len(rows)) if y[r] != 0]
            certs.append({"delta": delta, "flips": list(eps),
                          "gordan": [[("camera", cams_used[r]) if r < len(cams_used) else
                                      ("point", pts_used[r - len(cams_used)]), v] for r, v in support]})
    if not complete:
        return ObservedAnswer(None, components=C, patterns_tried=tried,
                              reason=f"the observation graph has {C} components: {2 ** (C - 1)} flip patterns per "
                                     f"delta, only {max_patterns} tried (all infeasible)")
    labels = {"cameras": {int(i): int(x[i]) for i in cams_used}, "points": {int(k): int(x[m + k]) for k in pts_used},
              "components": {"cameras": {int(i): int(comp[i]) for i in cams_used},
                             "points": {int(k): int(comp[m + k]) for k in pts_used}}}
    return ObservedAnswer(False, certificate={"kind": "gordan", "labels": labels, "systems": certs},
                          components=C, patterns_tried=tried)


# --- the independent checkers (Python integers and Fractions only) ---------------------------------------------

def _mat(M) -> list:
    return [[_F(x) for x in row] for row in M]


def _inverse4(M) -> list | None:
    A = [row[:] + [Fraction(int(i == j)) for j in range(4)] for i, row in enumerate(M)]
    for c in range(4):
        p = next((r for r in range(c, 4) if A[r][c] != 0), None)
        if p is None:
            return None
        A[c], A[p] = A[p], A[c]
        piv = A[c][c]
        A[c] = [a / piv for a in A[c]]
        for r in range(4):
            if r != c and A[r][c] != 0:
                f = A[r][c]
                A[r] = [a - f * b for a, b in zip(A[r], A[c])]
    return [row[4:] for row in A]


def _sign(v) -> int:
    return (v > 0) - (v < 0)


def _ints(v) -> list:
    """A positive multiple of the exact vector v with integer entries (lcm of the denominators): every sign in the
    checkers is invariant under positive scalings of cameras, points and H (each enters an even power or a
    positive factor), so they work with Python integers."""
    fs = [_F(x) for x in v]
    den = 1
    for x in fs:
        den = den * x.denominator // _gcd(den, x.denominator)
    return [x.numerator * (den // x.denominator) for x in fs]


def _gcd(a: int, b: int) -> int:
    while b:
        a, b = b, a % b
    return a


def _int_rows(M, r: int) -> list:
    flat = _ints([x for row in list(M)[:r] for x in row])
    c = len(flat) // r
    return [flat[i * c:(i + 1) * c] for i in range(r)]


def _adjugate4(M) -> list:
    """adj(M) = det(M) M^{-1} for an integer 4x4 matrix (cofactors transposed)."""
    out = [[0] * 4 for _ in range(4)]
    for r in range(4):
        for c in range(4):
            minor = [[M[i][j] for j in range(4) if j != c] for i in range(4) if i != r]
            out[c][r] = (-1) ** (r + c) * _det3(minor)
    return out


class _IntPairs:
    """sign(w_ik) = sign((A_i q_k)_3) with the camera and the point as integer multiples (cached per index)."""

    def __init__(self, cameras, points):
        self.cams, self.pts, self.c, self.p = cameras, points, {}, {}

    def __call__(self, i: int, k: int) -> int:
        if i not in self.c:
            self.c[i] = _int_rows(self.cams[i], 3)[2]
        if k not in self.p:
            self.p[k] = _ints(self.pts[k])
        return _sign(sum(a * b for a, b in zip(self.c[i], self.p[k])))


def check_observed_yes(cameras, points, obs_cam, obs_pt, H) -> bool:
    """(A H^{-1}, H Q) checked from scratch on every observed pair: H invertible, every observing camera A_i H^{-1}
    finite (det G' != 0), every observed H q_k finite, and sign(det G' (A' q')_3 q'_4) = +1.  Computed with Python
    integers: H, the cameras and the points are replaced by positive integer multiples and H^{-1} by adj(H) =
    det(H) H^{-1} (a scaling of every new camera by det H, which changes no sign: det G' (A' q')_3 scales by its
    fourth power); (A' q')_3 is evaluated as (A'_3 H) q."""
    Hz = _int_rows([[_F(v) for v in row] for row in H], 4)
    if _det4([[Fraction(v) for v in row] for row in Hz]) == 0:
        return False
    adj = _adjugate4(Hz)
    det_new, rows3 = {}, {}
    for i in set(int(a) for a in obs_cam):
        A = _int_rows(cameras[i], 3)
        Ap = [[sum(A[r][k] * adj[k][c] for k in range(4)) for c in range(4)] for r in range(3)]
        d = _det3([row[:3] for row in Ap])
        if d == 0:
            return False
        # (A' q')_3 = Ap_3 (Hz q) = (Ap_3 Hz) q: the row times Hz once per camera, divided by the gcd of its
        # entries (a positive factor), so that each pair costs one dot product of small integers
        r3 = [sum(Ap[2][k] * Hz[k][c] for k in range(4)) for c in range(4)]
        g = 0
        for v in r3:
            g = _gcd(g, abs(v))
        det_new[i], rows3[i] = _sign(d), [v // g for v in r3] if g else r3
    newq = {}
    for k in set(int(b) for b in obs_pt):
        q = _ints(points[k])
        q4 = sum(Hz[3][c] * q[c] for c in range(4))
        if q4 == 0:
            return False
        newq[k] = (q, _sign(q4))
    for i, k in zip((int(a) for a in obs_cam), (int(b) for b in obs_pt)):
        q, s4 = newq[k]
        w = sum(a * b for a, b in zip(rows3[i], q))
        if det_new[i] * _sign(w) * s4 != 1:
            return False
    return True


def _connected(nodes: set, edges: list) -> bool:
    """Union-find: the nodes (tuples) form one connected set under the edges (pairs of nodes)."""
    parent = {z: z for z in nodes}

    def find(z):
        while parent[z] != z:
            parent[z] = parent[parent[z]]
            z = parent[z]
        return z

    for a, b in edges:
        if a in parent and b in parent:
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[ra] = rb
    return len({find(z) for z in nodes}) <= 1


def check_observed_no(cameras, points, obs_cam, obs_pt, certificate: dict) -> bool:
    """Re-check a "no" from the instance: a pair on its principal plane (w = 0), an odd cycle of observed pairs
    (product of sign(w) = -1), or a labelling consistent on every observed pair, with connected components, and
    for every delta and flip pattern a Gordan vector y >= 0, y != 0 with sum_r y_r row_r = 0 over the rows built
    from the cameras' Cramer centres and the points."""
    obs = list(zip((int(a) for a in obs_cam), (int(b) for b in obs_pt)))
    wsign = _IntPairs(cameras, points)
    kind = certificate.get("kind")
    if kind == "principal_plane":
        i, k = certificate["pair"]
        return (i, k) in set(obs) and wsign(i, k) == 0
    if kind == "odd_cycle":
        pairs = [tuple(p) for p in certificate["pairs"]]
        observed = set(obs)
        if not pairs or any(p not in observed for p in pairs):
            return False
        # a closed walk alternating cameras and points: consecutive pairs share a camera or a point, in turn
        walk = [("c", pairs[0][0])]
        for i, k in pairs:
            last = walk[-1]
            if last == ("c", i):
                walk.append(("p", k))
            elif last == ("p", k):
                walk.append(("c", i))
            else:
                return False
        if walk[-1] != walk[0]:
            return False
        prod = 1
        for i, k in pairs:
            prod *= wsign(i, k)
        return prod == -1
    if kind != "gordan":
        return False
    lab = certificate["labels"]
    xc, xp = lab["cameras"], lab["points"]
    cc, cp = lab["components"]["cameras"], lab["components"]["points"]
    if set(xc) != {i for i, _ in obs} or set(xp) != {k for _, k in obs}:
        return False
    for i, k in obs:
        s = wsign(i, k)
        if s == 0 or xc[i] * xp[k] != s:
            return False
    comps = sorted(set(cc.values()) | set(cp.values()))
    for c in comps:
        nodes = {("c", i) for i, v in cc.items() if v == c} | {("p", k) for k, v in cp.items() if v == c}
        if not _connected(nodes, [(("c", i), ("p", k)) for i, k in obs]):
            return False
    need = {(d, (1,) + p) for d in (1, -1) for p in product((1, -1), repeat=max(len(comps) - 1, 0))}
    seen = set()
    centres = {}
    for sysc in certificate["systems"]:
        d, flips = sysc["delta"], tuple(sysc["flips"])
        if len(flips) != len(comps) or flips[0] != 1:
            return False
        eps = dict(zip(comps, flips))
        total = [Fraction(0)] * 4
        any_pos = False
        for (what, idx), y in sysc["gordan"]:
            y = _F(y)
            if y < 0:
                return False
            any_pos |= y > 0
            if what == "camera":
                if idx not in centres:
                    centres[idx] = cramer_center(cameras[idx])
                s = xc[idx] * eps[cc[idx]]
                row = [s * v for v in centres[idx]]
            else:
                t = d * xp[idx] * eps[cp[idx]]
                row = [t * _F(v) for v in points[idx]]
            total = [a + y * b for a, b in zip(total, row)]
        if not any_pos or any(v != 0 for v in total):
            return False
        seen.add((d, flips))
    return need <= seen


# --- the Euclidean question (seed 000 §5.2) on observed pairs -------------------------------------------------

def _frac_matrix(M, r: int, c: int) -> list:
    return [[_F(M[i, j]) for j in range(c)] for i in range(r)]


def _pair_signs_after(H, cameras, points, obs_cam, obs_pt, w_signs):
    """Per observed pair, sign(delta w (h^T c_i)(h^T q_k)) after H (Lemma 4, module docstring)."""
    Hm = [[_F(v) for v in row] for row in H]
    h = Hm[3]
    Hi = _inverse4(Hm)
    delta = _sign(_det4(Hi))
    hz = _ints(h)
    hc = {i: _sign(sum(a * b for a, b in zip(h, cramer_center(cameras[i])))) for i in set(obs_cam.tolist())}
    hq = {k: _sign(sum(a * b for a, b in zip(hz, _ints(points[k])))) for k in set(obs_pt.tolist())}
    return np.array([delta * int(w) * hc[i] * hq[k] for i, k, w in zip(obs_cam.tolist(), obs_pt.tolist(),
                                                                        w_signs.tolist())], dtype=np.int8)


def _det4(M) -> Fraction:
    return sum((-1) ** j * M[0][j] * _det3([[M[r][c] for c in range(4) if c != j] for r in range(1, 4)])
               for j in range(4))


def euclidean_observed(cameras, points, obs_cam, obs_pt, w_signs=None) -> ObservedAnswer:
    """Can a Euclidean-preserving homography (seed 000 §5.2: the choices (58)-(61), in the user's frame
    H = S^{-1} H_j S) make every observed pair in front?  ``cameras`` exactly [R_i | t_i], R_i in SO(3).  When
    every centre coincides (a panorama) every v is admissible and the question is a strict linear system in v."""
    from ..numbers import Matrix
    from .euclidean import admissible_choices_for_cameras

    obs_cam, obs_pt, w_signs, plane = _observations(cameras, points, obs_cam, obs_pt, w_signs)
    if plane is not None:
        return plane
    S, choices, free = admissible_choices_for_cameras([Matrix([[v for v in row] for row in A]) for A in cameras])
    Sinv = S.inverse()
    if not free:
        failing = {}
        for ch in choices:
            H = Sinv @ ch.H @ S
            Hf = _frac_matrix(H, 4, 4)
            signs = _pair_signs_after(Hf, cameras, points, obs_cam, obs_pt, w_signs)
            if (signs == 1).all():
                return ObservedAnswer(True, H=Hf, h=Hf[3], delta=int(ch.delta), pattern={"choice": ch.name,
                                                                                         "description": ch.description})
            t = int(np.argmax(signs != 1))
            failing[ch.name] = [int(obs_cam[t]), int(obs_pt[t])]
        return ObservedAnswer(False, certificate={"kind": "choices", "failing": failing})
    # a panorama: in the frame of camera 1 every camera is [R_i | 0]; sign = sign(delta w_ik (q'_4 - v^T X'_k))
    Sf = _frac_matrix(S, 4, 4)
    sig = {}
    for t, (i, k) in enumerate(zip(obs_cam.tolist(), obs_pt.tolist())):
        if sig.setdefault(k, (int(w_signs[t]), i))[0] != int(w_signs[t]):
            return ObservedAnswer(False, certificate={"kind": "panorama_point", "point": k,
                                                      "cameras": [sig[k][1], i]})
    gordan = {}
    for delta in (1, -1):
        rows = []
        for k, (s, _) in sig.items():
            q = [sum(Sf[r][c] * _F(points[k][c]) for c in range(4)) for r in range(4)]
            rows.append([fmpq(v.numerator, v.denominator) * (delta * s) for v in (-q[0], -q[1], -q[2], q[3])])
        rows.append([fmpq(0), fmpq(0), fmpq(0), fmpq(1)])
        res = feasible(strict=rows, n=4)
        if res.feasible:
            w = [_F(v) for v in res.witness]
            v = [x / w[3] for x in w[:3]]
            Hn_inv = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [*v, delta]]
            Hn = _inverse4([[_F(x) for x in row] for row in Hn_inv])
            Sinvf = _frac_matrix(Sinv, 4, 4)
            H = [[sum(Sinvf[r][a] * sum(Hn[a][b] * Sf[b][c] for b in range(4)) for a in range(4))
                  for c in range(4)] for r in range(4)]
            return ObservedAnswer(True, H=H, h=H[3], delta=delta, pattern={"choice": "panorama",
                                                                           "description": "all centres coincide: "
                                                                           "the plane v^T X = 1 is sent to infinity"})
        y = res.certificate.y_strict
        keys = list(sig)
        gordan[str(delta)] = [[keys[r] if r < len(keys) else "v0", _F(y[r])] for r in range(len(rows)) if y[r] != 0]
    return ObservedAnswer(False, certificate={"kind": "panorama_infeasible", "gordan": gordan},
                          reason="every centre coincides and the strict systems in v are infeasible for delta = +1 "
                                 "and -1")


def check_euclidean_yes(cameras, points, obs_cam, obs_pt, H) -> bool:
    """Every observing camera times the sign of its new det is exactly [R' | t'] with R' in SO(3), and every
    observed pair is finite and in front (:func:`check_observed_yes`)."""
    Hm = [[_F(v) for v in row] for row in H]
    Hi = _inverse4(Hm)
    if Hi is None:
        return False
    for i in set(int(a) for a in obs_cam):
        A = _mat(cameras[i])
        Ap = [[sum(A[r][k] * Hi[k][c] for k in range(4)) for c in range(3)] for r in range(3)]
        s = _sign(_det3(Ap))
        R = [[s * x for x in row] for row in Ap]
        if any(sum(R[a][k] * R[b][k] for k in range(3)) != (1 if a == b else 0) for a in range(3) for b in range(3)):
            return False
    return check_observed_yes(cameras, points, obs_cam, obs_pt, Hm)


def _normalised(cameras) -> tuple:
    """(S, S^{-1}, cameras A_i S^{-1}) with S = [[R_1, t_1], [0, 1]] (Fractions only)."""
    A1 = _mat(cameras[0])
    S = [A1[0][:], A1[1][:], A1[2][:], [Fraction(0), Fraction(0), Fraction(0), Fraction(1)]]
    Si = _inverse4(S)
    cams = [[[sum(A[r][k] * Si[k][c] for k in range(4)) for c in range(4)] for r in range(3)]
            for A in (_mat(B) for B in cameras)]
    return S, Si, cams


def _mul4(A, B) -> list:
    return [[sum(A[r][k] * B[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def check_euclidean_no(cameras, points, obs_cam, obs_pt, certificate: dict) -> bool:
    """Re-check a Euclidean "no" from the instance: a pair on its principal plane; or, recomputing the admissible
    v (0 and the common v* = -2 R^T t / ||t||^2 of the cameras whose centre differs from camera 1's, in camera 1's
    frame), that every choice (v, delta = +-1) leaves its named pair not finite-and-in-front; or, when every centre
    coincides, a point whose observers disagree on sign(w), or for each delta a Gordan vector of the strict
    system in v."""
    kind = certificate.get("kind")
    obs = list(zip((int(a) for a in obs_cam), (int(b) for b in obs_pt)))
    observed = set(obs)
    wsign = _IntPairs(cameras, points)
    if kind == "principal_plane":
        return check_observed_no(cameras, points, obs_cam, obs_pt, certificate)
    S, Si, cams = _normalised(cameras)
    moved = [A for A in cams[1:] if any(A[r][3] != 0 for r in range(3))]
    if kind in ("panorama_point", "panorama_infeasible"):
        if moved:
            return False
        if kind == "panorama_point":
            k = certificate["point"]
            i, j = certificate["cameras"]
            if (i, k) not in observed or (j, k) not in observed:
                return False
            q = [_F(v) for v in points[k]]
            return wsign(i, k) * wsign(j, k) == -1
        sig = {}
        for i, k in obs:
            s = wsign(i, k)
            if s == 0 or sig.setdefault(k, s) != s:
                return False
        for delta in (1, -1):
            total, anyp = [Fraction(0)] * 4, False
            for key, y in certificate["gordan"].get(str(delta), []):
                y = _F(y)
                if y < 0:
                    return False
                anyp |= y > 0
                if key == "v0":
                    row = [0, 0, 0, 1]
                else:
                    q = [sum(S[r][c] * _F(points[key][c]) for c in range(4)) for r in range(4)]
                    row = [delta * sig[key] * v for v in (-q[0], -q[1], -q[2], q[3])]
                total = [a + y * b for a, b in zip(total, row)]
            if not anyp or any(total):
                return False
        return True
    if kind != "choices":
        return False
    vstar = []
    for A in moved:
        R = [row[:3] for row in A]
        t = [row[3] for row in A]
        tt = sum(x * x for x in t)
        vstar.append(tuple(-2 * sum(R[r][c] * t[r] for r in range(3)) / tt for c in range(3)))
    cands = [(Fraction(0),) * 3] + ([vstar[0]] if all(v == vstar[0] for v in vstar) else [])
    fails = certificate.get("failing", {})
    pairs = list(fails.values())
    if len(pairs) < 2 * len(cands):
        return False
    used = set()
    for v in cands:
        for delta in (1, -1):
            Hn_inv = [[Fraction(int(r == c)) for c in range(4)] for r in range(3)] + [[*v, Fraction(delta)]]
            H = _mul4(Si, _mul4(_inverse4(Hn_inv), S))
            ok = False
            for name, (i, k) in fails.items():
                if name in used or (i, k) not in observed:
                    continue
                if not check_observed_yes(cameras, points, [i], [k], H):
                    used.add(name)
                    ok = True
                    break
            if not ok:
                return False
    return True
