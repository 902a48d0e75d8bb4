"""The fast exact path of solve_linear (seed 002 (2.17)): same solution as the general A^T A path on random,
degenerate and large inputs; the exact int64 tools it rests on reject what they must."""

from __future__ import annotations

import math
import random

import numpy as np
import pytest
from flint import fmpq, fmpz_mat

from exactchiral.errors import InputError
from exactchiral.estimation import design_integers as di
from exactchiral.estimation.linear_fundamental import (PREFIX, SMALL, first_independent_rows, solve_linear,
                                                       solve_linear_arrays, solve_linear_fast,
                                                       solve_linear_general)
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import epipole
from _exact_scenes import scene_pairs


def scene(seed: int, n: int, planar: bool = False):
    """The scenes of these tests: cameras of height 20, world points of height 50."""
    return scene_pairs(seed, n, planar, camera_height=20, point_height=50)


def same(pairs):
    """The fast path applies and agrees with the general path in every field; the certificate is valid."""
    fast, general = solve_linear_fast(pairs), solve_linear_general(pairs)
    assert fast is not None
    assert fast == general
    check_certificate(pairs, fast)
    return fast


def check_certificate(pairs, sol):
    """Independent check: the minor is nonzero (rank >= r) and every basis vector annihilates every row (rank
    <= r), over Q with Matrix."""
    rows = [[v[i] * u[j] for i in range(3) for j in range(3)] for u, v in pairs]
    if sol.rank:
        assert Matrix([[rows[i][j] for j in sol.minor_cols] for i in sol.minor_rows]).det() != 0
    for F in sol.basis:
        f = list(F.flint.entries())
        assert all(sum(a * b for a, b in zip(row, f)) == 0 for row in rows)
    assert len(sol.basis) == 9 - sol.rank


@pytest.mark.parametrize("n", [PREFIX, PREFIX + 1, 20, SMALL, SMALL + 1, 100, 400])
def test_generic_scenes_rank_8(n):
    sol = same(scene(n, n)[1])
    assert sol.rank == 8


def test_large_input():
    sol = same(scene(3, 3000)[1])
    assert sol.rank == 8 and sol.minor_rows == tuple(range(8))


def test_noise_gives_rank_9_late():
    """A perturbed match far after the first rows: the residual check must find it and add it to S (both the
    Python-int rows, N <= SMALL, and the int64 rows)."""
    for n, k in ((30, 25), (60, 50)):
        _, pairs = scene(4, n)
        u, v = pairs[k]
        pairs[k] = (u, v + Vector([1, 0, 0]))
        sol = same(pairs)
        assert sol.rank == 9 and sol.minor_rows == tuple(range(8)) + (k,) and not sol.basis


def test_coplanar_rank_6_and_rank_below_7():
    _, pairs = scene(5, 80, planar=True)
    sol = same(pairs)
    assert sol.rank == 6
    # coplanar points for the first 40 rows, generic ones of the same cameras after: rank 8 only from row 40 on
    _, tail = scene(5, 40)
    sol = same(pairs[:40] + tail)
    assert sol.rank == 8 and sol.minor_rows[:6] == tuple(range(6)) and sol.minor_rows[6] >= 40


def test_points_on_the_baseline_and_repeated_points():
    """Matches of baseline points (images: the epipoles e <-> e'), coincident copies of one match first."""
    (A, B), pairs = scene(7, 50)
    e, e2 = epipole(image=A, of=B), epipole(image=B, of=A)
    rep = [pairs[0]] * 40 + [(e, e2)] * 3 + pairs[1:12]
    sol = same(rep)
    assert sol.rank == 8 and sol.minor_rows[:2] == (0, 40)
    only_rep = [pairs[0]] * 45 + [pairs[1]] * 3
    sol = same(only_rep)
    assert sol.rank == 2 and sol.minor_rows == (0, 45)


def test_rank_7_critical_and_degenerate_collinear():
    line = [(Vector([k, 2 * k + 1, 1]), Vector([k * k + 1, k - 3, 1])) for k in range(50)]
    sol = same(line)
    assert sol.rank < 8
    A = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    B = Matrix([[1, 0, 0, -1], [0, 1, 0, -2], [0, 0, 1, -2]])
    r = random.Random(8)
    pairs = []
    while len(pairs) < 60:
        x, y = r.randint(-9, 9), r.randint(-9, 9)
        X = Vector([x, y, x * y, 1])
        u, v = A @ X, B @ X
        if not v.is_zero() and not u.is_zero():
            pairs.append((u, v))
    assert same(pairs).rank == 7


def test_general_path_inputs_fall_back():
    """Rationals, huge integers and plain lists leave the fast path (None) and solve_linear still answers."""
    _, pairs = scene(9, 40)
    rational = [(u / 3, v) for u, v in pairs]
    assert solve_linear_fast(rational) is None
    assert solve_linear(rational) == solve_linear_general(pairs)
    huge = [(u * (1 << 40), v) for u, v in pairs]
    assert solve_linear_fast(huge) is None and solve_linear(huge).rank == 8
    lists = [(list(u), list(v)) for u, v in pairs[:10]]
    assert solve_linear_fast(lists) is None and solve_linear(lists) == solve_linear_general(pairs[:10])
    small_rational = [(u / 7, v) for u, v in pairs[:10]]
    assert solve_linear_fast(small_rational) is None


def test_zero_point_is_named_by_the_general_path():
    _, pairs = scene(10, 50)
    pairs[45] = (Vector([0, 0, 0]), pairs[45][1])
    assert solve_linear_fast(pairs) is None
    with pytest.raises(InputError, match="zero vector"):
        solve_linear(pairs)
    with pytest.raises(InputError, match="zero vector"):
        solve_linear(pairs[40:])


def test_integer_coordinates_exact_and_refusing():
    vals = [fmpq(x) for x in (0, 1, -1, (1 << 55) - 1, -(1 << 55) + 1, 5, -7)] * 500
    got = di.integer_coordinates(vals)
    assert got.tolist() == [int(x) for x in vals]
    assert di.integer_coordinates(vals + [fmpq(1, 2)]) is None
    for edge in ((1 << 63) - 1, -(1 << 63) + 1):                     # alone in a chunk: its square < 2^126
        assert di.integer_coordinates([fmpq(edge)]).tolist() == [edge]
    assert di.integer_coordinates([fmpq(1 << 63)]) is None          # one bit too many
    assert di.integer_coordinates([fmpq(-(1 << 63))]) is None
    # a value that would alias in the packing (2^64 - 1 next to -1) is refused by the bound, not mis-decoded
    assert di.integer_coordinates([fmpq((1 << 64) - 1), fmpq(-1)]) is None
    assert di.words_to_ints(di.integer_words([fmpq(3), fmpq(-4)]))[:2] == [3, -4]


def test_nonzero_residual_rows_rejects_wrong_null_vectors():
    r = random.Random(11)
    A = np.array([[r.randint(-10 ** 6, 10 ** 6) for _ in range(9)] for _ in range(200)], dtype=np.int64)
    Z = fmpz_mat(8, 9, A[:8].ravel().tolist())
    X, nullity = Z.nullspace()
    f = [int(X[i, 0]) for i in range(9)]
    assert nullity == 1 and any(abs(x) > 1 << 100 for x in f)     # many limbs
    bad = di.nonzero_residual_rows(A, [f])
    assert not bad[:8].any() and bad[8:].all()
    A2 = A.copy()
    A2[8:] = A[:8].sum(axis=0)      # rows in the span: annihilated exactly
    assert not di.nonzero_residual_rows(A2, [f]).any()
    # wrong certificates: off by one in one entry, a sign flipped, the zero vector is not a null vector claim
    g = list(f)
    g[0] += 1
    assert di.nonzero_residual_rows(A2[:8], [g]).any()
    h = [-x if k == 3 else x for k, x in enumerate(f)]
    assert di.nonzero_residual_rows(A2[:8], [h]).any()
    # a residual that is exactly 2^b times something (passes the lowest limb) is still caught by the carries
    big = [x * (1 << 200) for x in f]
    big[5] += 1 << 200
    assert di.nonzero_residual_rows(A2[:8], [big]).any()


def test_first_independent_rows_is_the_greedy_choice():
    ents = [1, 0, 0, 0, 0, 0, 0, 0, 0] * 2 + [0, 1, 0, 0, 0, 0, 0, 0, 0] + [1, 1, 0, 0, 0, 0, 0, 0, 0]
    assert first_independent_rows(ents, 4, 2) == (0, 2)


def arrays(pairs, dtype=np.int64):
    return (np.array([[int(x) for x in u] for u, _ in pairs], dtype=dtype),
            np.array([[int(x) for x in v] for _, v in pairs], dtype=dtype))


def test_integer_arrays_give_the_vectors_solution():
    """solve_linear_arrays on the integer arrays of the same points: the same solution as solve_linear (general
    path as the reference) on generic, noisy (rank 9), coplanar (rank 6), baseline and repeated inputs, both below
    and above SMALL, and for unsigned and narrower integer dtypes."""
    cases = [scene(n, n)[1] for n in (PREFIX, 20, SMALL, SMALL + 1, 300)]
    _, noisy = scene(4, 60)
    noisy[50] = (noisy[50][0], noisy[50][1] + Vector([1, 0, 0]))
    (A, B), base = scene(7, 50)
    e, e2 = epipole(image=A, of=B), epipole(image=B, of=A)
    cases += [noisy, scene(5, 80, planar=True)[1], [base[0]] * 40 + [(e, e2)] * 3 + base[1:12]]
    assert all(x.q == 1 for pairs in cases for u, v in pairs for x in (*u, *v))
    for pairs in cases:
        sol = solve_linear_arrays(*arrays(pairs))
        assert sol == solve_linear_general(pairs)
        check_certificate(pairs, sol)
    assert solve_linear_arrays(*arrays(noisy)).rank == 9
    positive = [(Vector([k + 1, 2 * k + 3, 1]), Vector([k * k + 1, k + 5, 1])) for k in range(40)]
    for dt in (np.uint16, np.int32, np.uint64):
        assert solve_linear_arrays(*arrays(positive, dt)) == solve_linear_general(positive)


def test_integer_arrays_outside_the_int64_path_still_answer():
    """Large points (max|u| max|u'| >= 2^50) and zero points leave the int64 path; the general path answers
    (and names the zero point)."""
    _, pairs = scene(9, 60)
    U1, U2 = arrays(pairs)
    big = U1 * (1 << 30)
    assert solve_linear_arrays(big, U2) == solve_linear_general([(u * (1 << 30), v) for u, v in pairs])
    extreme = U1.copy()
    extreme[3] = [np.iinfo(np.int64).min, 1, 1]
    ref = [(Vector([int(x) for x in a]), v) for a, (_, v) in zip(extreme.tolist(), pairs)]
    assert solve_linear_arrays(extreme, U2) == solve_linear_general(ref)
    for n in (10, 60):
        Z = U1[:n].copy()
        Z[n - 2] = 0
        with pytest.raises(InputError, match="zero vector"):
            solve_linear_arrays(Z, U2[:n])


@pytest.mark.parametrize("u1, u2, match", [
    (np.zeros((5, 3)), np.zeros((5, 3), dtype=int), "u1 must be an integer numpy array"),
    ([[1, 2, 3]] * 8, np.ones((8, 3), dtype=int), "u1 must be an integer numpy array"),
    (np.ones((8, 3), dtype=int), np.ones((8, 4), dtype=int), r"u2 must have shape \(N, 3\) or \(N, 2\)"),
    (np.ones((8, 3), dtype=int), np.ones(8, dtype=int), r"u2 must have shape \(N, 3\) or \(N, 2\)"),
    (np.ones((0, 3), dtype=int), np.ones((0, 3), dtype=int), "N >= 1"),
    (np.ones((8, 3), dtype=int), np.ones((9, 3), dtype=int), "u1 has 8 points and u2 has 9"),
    (np.full((8, 3), 1 << 63, dtype=np.uint64), np.ones((8, 3), dtype=int), "2\\^63 or more"),
    (np.ones((8, 3), dtype=object), np.ones((8, 3), dtype=int), "u1 must be an integer numpy array"),
])
def test_integer_arrays_bad_input_is_named(u1, u2, match):
    with pytest.raises(InputError, match=match):
        solve_linear_arrays(u1, u2)


def test_one_limb_residuals_are_exact_and_reject_wrong_vectors():
    """The one-limb route (every |f_j| < 2^b: A f exact in int64) on rows built to be annihilated by a small f:
    no row is flagged for f; off-by-one, sign-flipped and scaled-past-the-limb vectors are caught, the last by
    the limb route, and both routes agree."""
    r = random.Random(12)
    f = [3, -2, 5, 0, 7, -1, 4, 2, 1]
    rows = []
    for _ in range(300):
        a = [r.randint(-10 ** 6, 10 ** 6) for _ in range(8)]
        rows.append(a + [-sum(x * y for x, y in zip(a, f[:8]))])
    A = np.array(rows, dtype=np.int64)
    amax = int(np.abs(A).max())
    b = 61 - (9 * amax).bit_length()
    assert not di.nonzero_residual_rows(A, [f]).any()
    assert not di.nonzero_residual_rows(A, [f], amax).any()
    g = list(f)
    g[3] = 1                                              # A g = A[:, 3]: flagged exactly where that is nonzero
    assert (di.nonzero_residual_rows(A, [f, g], amax) == (A[:, 3] != 0)).all()
    h = [-x if k == 0 else x for k, x in enumerate(f)]
    assert (di.nonzero_residual_rows(A, [h], amax) == (A[:, 0] != 0)).all()
    for e in ((1 << (b - 1)) - 1, 1 << (b - 1)):         # the largest one-limb entry, the smallest two-limb one
        assert (di.nonzero_residual_rows(A, [[e] + [0] * 8], amax) == (A[:, 0] != 0)).all()
        assert (di.nonzero_residual_rows(A, [[x * e for x in f]], amax) == 0).all()
    past = [x << b for x in f]                            # two limbs, still a null vector
    assert not di.nonzero_residual_rows(A, [past], amax).any()
    past[8] += 1 << b
    assert (di.nonzero_residual_rows(A, [past], amax) == (A[:, 8] != 0)).all()


def test_null_basis_is_primitive_and_spans_the_null_space():
    from exactchiral.estimation.linear_fundamental import null_basis, primitive
    assert primitive([6, -4, 0, 2]) == [3, -2, 0, 1] and primitive([0, -5]) == [0, -1] and primitive([1, 7]) == [1, 7]
    r = random.Random(13)
    for rows, rank in ((8, 8), (5, 5), (12, 3)):
        base = [[r.randint(-9, 9) for _ in range(9)] for _ in range(rank)]
        ents = [sum(r.randint(-3, 3) * x for x in col) for _ in range(rows) for col in zip(*base)]
        Z = fmpz_mat(rows, 9, ents)
        got_rank, pivots, basis = null_basis(Z)
        assert got_rank == Z.rank() and len(basis) == 9 - got_rank and len(pivots) == got_rank
        for v in basis:
            assert math.gcd(*v) == 1 and all(x == 0 for x in (Z * fmpz_mat(9, 1, v)).entries())
        assert fmpz_mat(len(basis), 9, [x for v in basis for x in v]).rank() == len(basis)


def test_bilinear_residuals_exact_and_refusing_past_int64():
    """u'^T F u = 0 at every match of the cameras' F, and not for a wrong F; None when 9 m max|f| reaches 2^63
    (int64 could wrap); point_bound reads the most negative int64 as 2^63."""
    from exactchiral.tensors import fundamental_matrix
    (A, B), pairs = scene(14, 200)
    U1, U2 = arrays(pairs)
    F = fundamental_matrix(A, B)
    f = di.integer_vector(list(F.flint.entries()))
    m = di.point_bound(U1, U2)
    assert m == max(abs(x) for x in U1.ravel().tolist()) * max(abs(x) for x in U2.ravel().tolist())
    assert di.bilinear_residuals_vanish(U1, U2, f, m) is True
    for k in range(9):
        g = list(f)
        g[k] += 1
        assert di.bilinear_residuals_vanish(U1, U2, g, m) is False
    assert di.bilinear_residuals_vanish(U1, U2, [-x for x in f], m) is True
    edge = ((1 << 63) - 1) // (9 * max(map(abs, f)))        # the largest m with 9 m max|f| < 2^63
    assert di.bilinear_residuals_vanish(U1, U2, f, edge) is True
    assert di.bilinear_residuals_vanish(U1, U2, f, edge + 1) is None
    lo = np.array([[np.iinfo(np.int64).min, 1, 1]], dtype=np.int64)
    assert di.point_bound(lo, np.ones((1, 3), dtype=np.int64)) == 1 << 63


def test_large_points_take_the_limb_route_and_agree():
    """Points large enough that the int64 residual check refuses (9 m max|f| >= 2^63, m < 2^50): the rows and
    the limb arithmetic answer, the same solution as the general path."""
    _, pairs = scene(15, 60)
    big = [(u * (1 << 25), v) for u, v in pairs]
    U1, U2 = arrays(big)
    m = di.point_bound(U1, U2)
    f = di.integer_vector(list(solve_linear_general(big).basis[0].flint.entries()))
    assert m < 1 << 50 and di.bilinear_residuals_vanish(U1, U2, f, m) is None
    sol = solve_linear_arrays(U1, U2)
    assert sol == solve_linear_general(big) and sol.rank == 8


def test_point_bound_names_zero_points_and_only_refuses_huge_ones_otherwise():
    one = np.ones((2, 3), dtype=np.int64)
    z = one.copy()
    z[1] = 0
    assert di.point_bound(z, one) is None and di.point_bound(one, z) is None
    assert di.point_bound(one * 3, one * -5) == 15
    lo = np.iinfo(np.int64).min
    wrap = np.array([[lo, lo, 0], [1, 2, 3]], dtype=np.int64)     # moduli 2^63 + 2^63: 0 mod 2^64
    assert di.point_bound(wrap, one) is None                       # refused: the general path answers
    _, pairs = scene(16, 60)
    U1, U2 = arrays(pairs)
    U1[7] = [lo, lo, 0]
    ref = [(Vector([int(x) for x in a]), v) for a, (_, v) in zip(U1.tolist(), pairs)]
    assert solve_linear_arrays(U1, U2) == solve_linear_general(ref)


def test_pixel_arrays_get_w_1():
    """N x 2 integer pixel coordinates: the solution of the homogeneous rows (x, y, 1), alone or beside an N x 3
    array (random matches: rank 8 at N = 8, rank 9 beyond, found by the residual check), and of true matches of a
    plane z = 1 under a translation (a degenerate rank: the homography case)."""
    r = random.Random(17)
    for n in (8, 20, 60):
        P1, P2 = (np.array([[r.randint(-500, 500), r.randint(-500, 500)] for _ in range(n)], dtype=np.int64)
                  for _ in range(2))
        H1, H2 = (np.hstack([P, np.ones((n, 1), dtype=np.int64)]) for P in (P1, P2))
        ref = solve_linear_general([(Vector(a), Vector(b)) for a, b in zip(H1.tolist(), H2.tolist())])
        assert solve_linear_arrays(P1, P2) == ref == solve_linear_arrays(H1, P2.astype(np.int32))
        assert ref.rank == min(n, 9)
    A = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    B = Matrix([[1, 0, 0, 3], [0, 1, 0, -2], [0, 0, 1, 0]])           # a pure translation: w = 1 in both images
    X = [Vector([x, y, 1, 1]) for x in range(-4, 5) for y in range(-3, 4)]
    U1 = np.array([[int(c) for c in (A @ x)[:2]] for x in X], dtype=np.int64)
    U2 = np.array([[int(c) for c in (B @ x)[:2]] for x in X], dtype=np.int64)
    sol = solve_linear_arrays(U1, U2)
    assert sol == solve_linear_general([(A @ x, B @ x) for x in X]) and sol.rank < 8
