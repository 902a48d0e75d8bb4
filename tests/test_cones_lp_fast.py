"""The fraction-free basis of the low-dimensional exact LP (exactchiral.cones.lowdim): the integer adjugate and its
row-replacement update equal flint's det and inverse, the integer lexicographic ratio test equals the rational one
it replaces, and the LP answers stay certified (check_lp) and equal to the general path's on the benchmark's
cheiral LPs (t* > 0 and the degenerate t* = 0) and on LPs of every status."""

from __future__ import annotations

import random

import pytest
from flint import fmpq, fmpq_mat, fmpz_mat

from exactchiral.cones import lowdim, solve_lp
from exactchiral.cones.certificates import check_lp
from exactchiral.cones.lowdim import _Adjugate, _DualSimplex

from test_cones_lowdim import cheiral_lp, random_lp, same_answer


def flint_adjugate(rows, n):
    """``(columns of det A^-1, det A)`` by flint, or ``None`` for a singular ``A``."""
    A = fmpz_mat([r[:n] for r in rows])
    det = int(A.det())
    if det == 0:
        return None
    inv = A.inv()
    return [[int((inv[i, q] * det).p) for i in range(n)] for q in range(n)], det


def random_rows(rng, n, bits):
    return [[rng.randint(-(2 ** bits), 2 ** bits) for _ in range(n + 1)] for _ in range(n)]


def nonsingular_bases(rng, draws: int, bits: int):
    """``(n, rows, _Adjugate)`` for each of ``draws`` random n x (n + 1) row sets (n in 1..6) whose leading n x n
    block is nonsingular (the singular draws are skipped)."""
    for _ in range(draws):
        n = rng.randint(1, 6)
        rows = random_rows(rng, n, bits)
        B = _Adjugate.of(rows, n)
        if B is not None:
            yield n, rows, B


# ---------------------------------------------------------------------------------------------------------------
# the adjugate and its update
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("bits", [1, 4, 39])
def test_adjugate_equals_flint_through_a_chain_of_row_replacements(bits):
    rng = random.Random(bits)
    seen_negative = False
    for _ in range(40):
        n = rng.randint(1, 7)
        rows = random_rows(rng, n, bits)
        B = _Adjugate.of(rows, n)
        ref = flint_adjugate(rows, n)
        if ref is None:
            assert B is None
            continue
        assert (B.cols, B.det) == ref
        for _ in range(12):  # pivots: row l becomes a, whenever the result stays nonsingular
            a = [rng.randint(-(2 ** bits), 2 ** bits) for _ in range(n + 1)]
            w = B.transposed_times(a)
            assert w == [sum(col[i] * a[i] for i in range(n)) for col in ref[0]]
            l = rng.randrange(n)
            if w[l] == 0:
                rows2 = rows[:l] + [a] + rows[l + 1:]
                assert flint_adjugate(rows2, n) is None  # det' = w_l: singular exactly when w_l = 0
                continue
            rows[l] = a
            B.replace_row(l, w)
            ref = flint_adjugate(rows, n)
            assert (B.cols, B.det) == ref
            seen_negative |= B.det < 0
    assert seen_negative  # both signs of det were exercised


def test_adjugate_solves_agree_with_flint():
    rng = random.Random(3)
    for n, rows, B in nonsingular_bases(rng, 60, 6):
        A = fmpq_mat([r[:n] for r in rows])
        b = [rng.randint(-50, 50) for _ in range(n)]
        xnum, det = B.solve(b)
        assert [fmpq(v, det) for v in xnum] == A.solve(fmpq_mat(n, 1, b)).entries()
        c = [fmpq(rng.randint(-9, 9), rng.randint(1, 5)) for _ in range(n)]
        assert B.solve_transposed(c) == A.transpose().solve(fmpq_mat(n, 1, c)).entries()
        P = [[rng.randint(-5, 5) for _ in range(n)] for _ in range(n)]  # columns of P
        G = A.transpose().solve(fmpq_mat(n, n, [P[k][i] for i in range(n) for k in range(n)]))
        assert B.lex_rows(P) == [[G[q, k] for k in range(n)] for q in range(n)]


def test_monomial_bases_use_the_closed_form_and_agree_with_flint():
    rng = random.Random(4)
    for _ in range(200):
        n = rng.randint(1, 7)
        perm = rng.sample(range(n), n)
        rows = []
        for i in range(n):
            r = [0] * (n + 1)
            r[perm[i]] = rng.choice([-7, -3, -1, 1, 2, 5])
            r[n] = rng.randint(-4, 4)
            rows.append(r)
        B = _Adjugate._monomial(rows, n)
        assert B is not None and (B.cols, B.det) == flint_adjugate(rows, n)
    assert _Adjugate._monomial([[1, 0, 0], [2, 0, 0]], 2) is None  # same column twice (singular)
    assert _Adjugate._monomial([[1, 1, 0], [0, 1, 0]], 2) is None  # two nonzeros in a row
    assert _Adjugate._monomial([[0, 0, 0], [0, 1, 0]], 2) is None  # a zero row
    assert _Adjugate.of([[0, 0, 0], [0, 1, 0]], 2) is None
    assert _Adjugate.of([[1, 2, 0], [2, 4, 0]], 2) is None


# ---------------------------------------------------------------------------------------------------------------
# the integer lexicographic ratio test equals the rational one
# ---------------------------------------------------------------------------------------------------------------

def rational_leaving(ABT, yB, u, P):
    """The ratio test as it was written in rationals (flint solves), for comparison: ``(q, y_q / u_q)``."""
    ratio, tied = None, []
    for q, uq in enumerate(u):
        if uq > 0:
            r = yB[q] / uq
            if ratio is None or r < ratio:
                ratio, tied = r, [q]
            elif r == ratio:
                tied.append(q)
    if len(tied) > 1:
        G = ABT.solve(P)
        for k in range(len(u)):
            vals = [G[q, k] / u[q] for q in tied]
            best = min(vals)
            tied = [q for q, v in zip(tied, vals) if v == best]
            if len(tied) == 1:
                break
    return (tied[0] if tied else None), ratio


class _Stub:
    def __init__(self, P, P0=None):
        self.P, self.P0, self.stats = P, P0, {}


@pytest.mark.parametrize("seed", range(4))
def test_integer_ratio_test_equals_the_rational_one(seed):
    rng = random.Random(seed)
    cases = {"none": 0, "tie": 0, "nonzero": 0}
    for n, rows, B in nonsingular_bases(rng, 300, 3):
        # the first basis B0 (P = A_B0^T: its columns are the rows of B0): fresh rows, or some rows of the current
        # basis (whose columns of G are unit vectors, a shortcut of _leaving)
        basis = list(range(n))
        B0 = [rng.choice([q, n + q]) for q in range(n)]
        rows0 = [rows[i] if i < n else random_rows(rng, n, 2)[0] for i in B0]
        rng.shuffle(B0_order := list(range(n)))
        B0 = [B0[k] for k in B0_order]
        P = [rows0[k][:n] for k in B0_order]
        # y_B >= 0 with many zeros (degenerate) or few; u from a random entering row
        yB = [fmpq(0) if rng.random() < 0.5 else fmpq(rng.randint(1, 6), rng.randint(1, 3)) for _ in range(n)]
        a = [rng.randint(-4, 4) for _ in range(n + 1)]
        unum = B.transposed_times(a)
        ABT = fmpq_mat([r[:n] for r in rows]).transpose()
        u = [fmpq(w, B.det) for w in unum]
        Pm = fmpq_mat(n, n, [P[k][i] for i in range(n) for k in range(n)])
        want = rational_leaving(ABT, yB, u, Pm)
        assert _DualSimplex._leaving(_Stub(P), B, yB, unum) == want, (rows, yB, a)
        assert _DualSimplex._leaving(_Stub(P, B0), B, yB, unum, basis) == want, (rows, yB, a, B0)
        cases["none" if want[0] is None else "tie" if sum(1 for v in u if v > 0) > 1 and want[1] == 0
              else "nonzero"] += 1
    assert min(cases.values()) > 5, cases


# ---------------------------------------------------------------------------------------------------------------
# the LP: certified, and the same answers as the general path
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("d", [4, 5])
@pytest.mark.parametrize("noisy", [False, True])
def test_benchmark_lps_are_certified_and_match_the_general_path(d, noisy):
    """The benchmark's family at n = 1000 (t* = 0 when noisy: the degenerate optimum every row passes through)."""
    for seed in range(3):
        q = cheiral_lp(1000, d, noisy, seed=100 * seed + 10 * d + noisy)
        r = solve_lp(**q)
        same_answer(q, r)
        assert (r.value == 0) == noisy
        assert r.stats.get("degenerate", 0) > 0  # the bound start is dual degenerate: ties were broken
        assert len(r.y_ub) == 1000 and sum(1 for v in r.y_ub if v != 0) <= d + 1  # a basic dual


@pytest.mark.parametrize("status", ["optimal", "infeasible", "unbounded"])
def test_lps_of_every_status_without_bounds_or_with_rational_bounds(status):
    """No closed-form start (bounds=None: the general simplex provides the first basis, whose adjugate is
    computed by flint) and rational bounds (scaled bound rows); every certificate re-checked."""
    rng = random.Random(len(status))
    for k in range(3):
        q = random_lp(rng, 1000 + 150 * k, rng.randint(2, 6), status)
        if k == 0 and status == "optimal":
            q["bounds"] = None
        r = solve_lp(**q)
        same_answer(q, r)
        assert r.status == status
        assert check_lp(q, r)


def test_a_wrong_certificate_of_the_fast_path_is_rejected():
    """The checker still rejects a tampered answer of this path (so the tests above can fail)."""
    q = cheiral_lp(1000, 5, True, seed=7)
    r = solve_lp(**q)
    assert check_lp(q, r)
    j = next(i for i, v in enumerate(r.y_ub) if v != 0)
    for bad in (0, 2 * r.y_ub[j], -r.y_ub[j]):
        y = list(r.y_ub)
        y[j] = bad
        t = type(r)(r.status, x=r.x, value=r.value, y_ub=y, y_eq=r.y_eq, y_lower=r.y_lower, y_upper=r.y_upper)
        assert not check_lp(q, t)


def test_lowdim_path_is_taken():
    q = cheiral_lp(1000, 4, False, seed=1)
    assert lowdim.applicable(q["A_ub"], None, 5)
    assert solve_lp(**q).stats.get("lowdim")
