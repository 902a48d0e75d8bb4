"""Seed 001 (Triggs) §9, Table 1: the Grassmann identities between the matching tensors of two and three images,
and the identities stated in the §9 text (a trace, a symmetrisation, G recovered linearly from F's and epipoles).

Each row is a claim ``triggs/table-1/T1`` .. ``T14`` (catalogue labels).  The rows are polynomial identities in
the camera entries: each claim carries a symbolic proof (``proofs/triggs_table1_Tn.py``) and is checked on rigs of
every kind (generic, non-generic minors, collinear centres, a shared centre, rational scalings of either sign)
with the tensors built by the tensors layer's reference recipes.

Errata.  (1) The epipole sign: with the paper's own definition ``e_i^{A_j} = (1/3!) eps I^{A_j A_i B_i C_i}``
(§7.9), rows T3, T6, T7, T9, T10, T11, T12, T13 are false as printed; they all hold with ``\\hat e = -e``
(``I^{A_i B_i C_i A_j}``, image-j index last), which is the corrected statement proved.  Rows T1, T2, T4, T5, T8
hold with either sign.  (2) T14: the first term is garbled (``G_{A_1}^{B_2 A_3}`` repeats A_3 and drops B_3) and,
once it is repaired to ``G_{A_1}^{B_2 B_3}``, the third term needs ``+`` instead of the printed ``-``: the only
coefficient vector making the five terms cancel is (1, -1, +1, -1, +1).
"""

from __future__ import annotations

import random
from itertools import product

from flint import fmpq

from ...numbers import Matrix, Vector
from ...tensors import grassmann_identities as gi
from ...tensors import is_generic
from ...tensors.instances import generic_cameras
from ...tensors.joint_image import JointImage
from .._shapes import checks_under, nonzero, proof_evidence, residual_outcome
from ..base import Erratum, Outcome, checks
from ._common import GOLDEN, _src, rig

ERRATUM_SIGN = "E16 seed 001 Tables 1-2: the epipole sign is opposite to the definition of §7.9"
ERRATUM_T14 = "E17 seed 001 Table 1 T14: garbled first term and wrong sign of the third term"

#: the witness of the printed rows: the catalogue's golden rig X1
GOLDEN_RIG = {"cameras": GOLDEN, "kind": "golden (catalogue X1)"}


def _tensors(cams):
    """The tensors from the tensors layer (literal epsilon sums); rigs with a common centre have zero epipoles,
    which the tensors layer refuses, so there they come from I directly (same formulas, tested elsewhere)."""
    try:
        return gi.TripleTensors.from_cameras(cams), "tensors layer"
    except ValueError:
        J = JointImage(cams)
        return gi.TripleTensors.from_I(lambda ix: J.component(*ix), zero=fmpq(0)), "I components"


def gen_triple(src):
    return rig(src, 3)


def _row_outcome(name: str, which: str, inst) -> Outcome:
    """Row ``name`` of Table 1, as printed (stated epipole, T14 literal) or corrected, on the instance's rig."""
    t, how = _tensors(inst["cameras"])
    res = (gi.printed if which == "printed" else gi.corrected)(name, t)
    return residual_outcome(f"{name} ({which})", res, {"kind": inst["kind"], "tensors_from": how})


def make_check(name: str):
    """The corrected row vanishes; for the rows whose truth does not depend on the epipole's sign (T1, T2, T4,
    T5, T8) the printed row is the same statement and is checked too."""
    def check(inst) -> Outcome:
        out = _row_outcome(name, "corrected", inst)
        if out.ok and name not in gi.E_DEPENDENT and name != "T14":
            printed = _row_outcome(name, "printed", inst)
            if not printed.ok:
                return printed
        return out
    check.__name__ = f"check_{name}"
    check.__doc__ = f"Table 1 {name}: the corrected row vanishes on the rig (and the printed row, if sign-free)."
    return check


def make_printed_check(name: str):
    def printed_check(inst) -> Outcome:
        """The row as printed (epipole as defined in §7.9; T14 read literally) vanishes on the rig."""
        return _row_outcome(name, "printed", inst)
    return printed_check


def _t14_terms(t):
    """The five terms of corrected T14, separately, as 729-vectors (the free index tuples in product order), to
    show that the sign pattern is forced."""
    R3 = range(3)
    G1, G2, G3, F = t.G[0, 1, 2], t.G[1, 0, 2], t.G[2, 0, 1], t.F[0, 1]
    EPS = gi.EPS
    terms = [[], [], [], [], []]
    for A1, A2, B1, B2, A3, B3 in product(R3, R3, R3, R3, R3, R3):
        terms[0].append(G2[A2][B1][A3] * G1[A1][B2][B3])
        terms[1].append(G2[A2][B1][B3] * G1[A1][B2][A3])
        terms[2].append(F[A1][A2] * sum((EPS[C3][A3][B3] * G3[C3][B1][B2] for C3 in R3), fmpq(0)))
        terms[3].append(sum((G2[C2][B1][A3] * G1[A1][C2][B3] for C2 in R3), fmpq(0)) if B2 == A2 else fmpq(0))
        terms[4].append(sum((G2[A2][C1][B3] * G1[C1][B2][A3] for C1 in R3), fmpq(0)) if B1 == A1 else fmpq(0))
    return terms


def t14_evidence() -> Outcome:
    """Beyond the literal row (the witness): with only its first term repaired T14 still fails on the golden rig;
    the null space of the five repaired terms (as 729-vectors, over two rigs) is spanned by (1, -1, +1, -1, +1);
    and the corrected row is proved symbolically."""
    t = gi.TripleTensors.from_cameras(GOLDEN)
    half = nonzero(gi.t14_first_term_fixed(t, t.e))
    cols, cols2 = _t14_terms(t), _t14_terms(gi.TripleTensors.from_cameras(generic_cameras(random.Random(14), 3)))
    M = Matrix([[cols[k][r] for k in range(5)] for r in range(729)] +
               [[cols2[k][r] for k in range(5)] for r in range(729)])
    null = M.nullspace()
    ok_null = len(null) == 1 and Matrix.from_rows([null[0], Vector([1, -1, 1, -1, 1])]).rank() == 1
    pr = proof_evidence("triggs_table1_T14")()
    ok = bool(half) and ok_null and pr.ok
    return Outcome(ok, "T14 with its first term repaired still fails; the sign pattern (1,-1,+1,-1,+1) is the only "
                       "one; the corrected row is proved", dict(pr.evidence, **{
                           "first_term_fixed_nonzero": len(half),
                           "first_term_fixed_example": {"index": list(half[0][0]), "value": half[0][1]}
                           if half else None,
                           "coefficient_null_space": [list(v) for v in null]}))


_PRINTED_TEXT = {
    "T1": "0_{A1} = F_{A1A2} e_1^{A2}",
    "T2": "0_{A1A2} = F_{B1B2} F_{C1C2} eps^{B1C1A1} eps^{B2C2A2} + 2 e_2^{A1} e_1^{A2}",
    "T3": "0_{A3} = F_{A2A3} e_1^{A2} - eps_{A3B3C3} e_1^{B3} e_2^{C3}",
    "T4": "0_{A1A2}^{A3} = eps_{A2B2C2} e_1^{B2} G_{A1}^{C2A3} + e_1^{A3} F_{A1A2}",
    "T5": "0_{A2A3}^{A1} = eps_{A2B2C2} e_1^{B2} G_{A3}^{A1C2} + eps_{A3B3C3} e_1^{B3} G_{A2}^{A1C3}",
    "T6": "0_{B2}^{A1A2A3} = F_{B1B2} G_{C1}^{A2A3} eps^{B1C1A1} - e_1^{A2} G_{B2}^{A1A3} + delta^{A2}_{B2} "
          "e_1^{C2} G_{C2}^{A1A3}",
    "T7": "0_{A1B1A3}^{A2B2} = eps_{A3B3C3} G_{A1}^{A2B3} G_{B1}^{B2C3} - e_1^{A2} eps_{A1B1C1} G_{A3}^{C1B2} "
          "- F_{A1C2} eps^{C2A2B2} F_{B1A3}",
    "T8": "0_{A1B1}^{A2} = F_{A1A3} G_{B1}^{A2A3} + eps_{A1B1C1} e_3^{C1} e_1^{A2}",
    "T9": "0_{A1A2A3}^{B1B2} = eps_{A3B3C3} G_{A1}^{B2B3} G_{A2}^{B1C3} - F_{A1A2} G_{A3}^{B1B2} + delta^{B2}_{A2} "
          "F_{A1C2} G_{A3}^{B1C2} + delta^{B1}_{A1} e_1^{B2} F_{A2A3}",
    "T10": "0_{A1}^{B1A2B2} = G_{C3}^{B1B2} G_{A1}^{A2C3} + e_3^{B1} F_{A1C2} eps^{C2A2B2} + delta^{B1}_{A1} "
           "e_1^{A2} e_3^{B2}",
    "T11": "0_{A1A3}^{A2} = eps_{A3B3C3} e_2^{B3} G_{A1}^{A2C3} - F_{A1B2} F_{C2A3} eps^{B2C2A2}",
    "T12": "0_{A1A2}^{B2} = F_{A2A3} G_{A1}^{B2A3} + F_{A1A2} e_3^{B2} - delta^{B2}_{A2} F_{A1C2} e_3^{C2}",
    "T13": "0_{A1A2B2A3B3} = G_{B1}^{A2A3} G_{C1}^{B2B3} eps^{B1C1A1} - G_{C2}^{A1A3} eps^{C2A2B2} e_1^{B3} "
           "- G_{C3}^{A1A2} eps^{C3A3B3} e_1^{B2}",
    "T14": "0_{A1A2}^{B1B2A3B3} = G_{A2}^{B1A3} G_{A1}^{B2A3} - G_{A2}^{B1B3} G_{A1}^{B2A3} - F_{A1A2} G_{C3}^{B1B2} "
           "eps^{C3A3B3} - delta^{B2}_{A2} G_{C2}^{B1A3} G_{A1}^{C2B3} + delta^{B1}_{A1} G_{A2}^{C1B3} G_{C1}^{B2A3}",
}

def _row_erratum(name: str):
    if name in gi.E_DEPENDENT:
        return Erratum(
            printed=_PRINTED_TEXT[name] + "  (with e_i^{A_j} = (1/3!) eps_{A_iB_iC_i} I^{A_j A_i B_i C_i}, §7.9)",
            corrected=_PRINTED_TEXT[name] + "  with e replaced by hat e = -e = (1/3!) eps_{A_iB_iC_i} "
                      "I^{A_i B_i C_i A_j} (equivalently: flip the sign of the terms with an odd number of e's)",
            errata_id=ERRATUM_SIGN, kind="error", printed_check=make_printed_check(name), witness=GOLDEN_RIG,
            evidence=proof_evidence(f"triggs_table1_{name}"))
    if name == "T14":
        return Erratum(
            printed=_PRINTED_TEXT["T14"],
            corrected="0_{A1A2}^{B1B2A3B3} = G_{A2}^{B1A3} G_{A1}^{B2B3} - G_{A2}^{B1B3} G_{A1}^{B2A3} + F_{A1A2} "
                      "G_{C3}^{B1B2} eps^{C3A3B3} - delta^{B2}_{A2} G_{C2}^{B1A3} G_{A1}^{C2B3} + delta^{B1}_{A1} "
                      "G_{A2}^{C1B3} G_{C1}^{B2A3}",
            errata_id=ERRATUM_T14, kind="error", printed_check=make_printed_check("T14"), witness=GOLDEN_RIG,
            evidence=t14_evidence)
    return None


for _name in gi.row_names():
    checks(f"triggs/table-1/{_name}", _src("§9, Table 1", f"{_name} {gi.LABELS[_name]}"), "table",
           f"Table 1 {_name} {gi.LABELS[_name]}: {_PRINTED_TEXT[_name]} (images 1, 2, 3; F, G normalised as in "
           "§7.1-7.2, e as in §7.9), for the tensors of any rig with one choice of scales.",
           generate=gen_triple, proof=f"triggs_table1_{_name}", erratum=_row_erratum(_name), expected="proved",
           default_instances=12)(make_check(_name))


# ---------------------------------------------------------------------------------------------------------------
# §9 text
# ---------------------------------------------------------------------------------------------------------------

def _trace(t, e):
    """F_{A2A3} G_{A1}^{A2A3} - 2 F_{A1A2} e_3^{A2} (a covector over A1)."""
    F23, F12, G = t.F[1, 2], t.F[0, 1], t.G[0, 1, 2]
    out = {}
    for A1 in range(3):
        a = sum((F23[A2][A3] * G[A1][A2][A3] for A2 in range(3) for A3 in range(3)), fmpq(0))
        b = sum((F12[A1][A2] * e[2, 1][A2] for A2 in range(3)), fmpq(0))
        out[(A1,)] = a - 2 * b
    return out


def printed_trace(inst) -> Outcome:
    """F_{A2A3} G_{A1}^{A2A3} = 2 F_{A1A2} e_3^{A2} follows from tracing [112, 22233] (e as in §7.9)

    As printed: F_{A2A3} G_{A1}^{A2A3} = 2 F_{A1A2} e_3^{A2} with the stated e (the printed label
    [112, 22233] is T11, whose free indices A1 A3 (lower) and A2 (upper) have no image-2 lower index to trace)."""
    t, how = _tensors(inst["cameras"])
    return residual_outcome("the printed trace identity", _trace(t, t.e),
                            {"kind": inst["kind"], "T11_free": gi.FREE["T11"]})


@checks("triggs/section-9/trace-identity", _src("§9 text", "C41"), "text claim", generate=gen_triple,
        default_instances=10,
        erratum=Erratum(
            corrected="F_{A2A3} G_{A1}^{A2A3} = 2 F_{A1A2} hat e_3^{A2} = -2 F_{A1A2} e_3^{A2}: the trace B2 = A2 of "
                      "T12 [112, 22333]",
            errata_id=ERRATUM_SIGN, kind="error", printed_check=printed_trace, witness=GOLDEN_RIG))
def check_trace(inst) -> Outcome:
    """F_{A2A3} G_{A1}^{A2A3} = 2 F_{A1A2} e_3^{A2}, which follows by tracing [112, 22233].

    Corrected: F_{A2A3} G_{A1}^{A2A3} = 2 F_{A1A2} hat e_3^{A2}, and it is the trace B2 = A2 of T12
    [112, 22333] (checked: the trace of the T12 residual is this residual)."""
    t, how = _tensors(inst["cameras"])
    r = _trace(t, t.ehat)
    R12 = gi.corrected("T12", t)
    tr = {(A1,): sum((R12[A1, A2, A2] for A2 in range(3)), fmpq(0)) for A1 in range(3)}
    out = residual_outcome("the corrected trace identity", r, {"kind": inst["kind"]})
    if out.ok and tr != r:
        return Outcome(False, f"the trace of the T12 residual {tr} is not the trace identity's {r}", out.evidence)
    return out


def _symmetrised_T8(t) -> dict:
    F13, G = t.F[0, 2], t.G[0, 1, 2]
    return {(A1, B1, A2): sum((F13[A1][A3] * G[B1][A2][A3] + F13[B1][A3] * G[A1][A2][A3] for A3 in range(3)),
                              fmpq(0)) for A1, B1, A2 in product(range(3), repeat=3)}


@checks("triggs/section-9/symmetrised-T8", _src("§9 text", "C42"), "text claim", generate=gen_triple,
        default_instances=10)
def check_symmetrised(inst) -> Outcome:
    """F_{A3(A1} G_{B1)}^{A2A3} = 0, from symmetrising [112, 11333].

    F_{A3(A1} G_{B1)}^{A2A3} = 0: the symmetrisation over A1 B1 of T8 [112, 11333] (the epsilon term is
    antisymmetric); independent of the epipole sign."""
    t, _ = _tensors(inst["cameras"])
    return residual_outcome("F_{A3(A1} G_{B1)}^{A2A3}", _symmetrised_T8(t), {"kind": inst["kind"]})


def _linear_system_for_G(t, use_F23: bool):
    """The equations of T8 and T12 (corrected) as linear equations in the 27 unknowns G_{A1}^{A2A3}:
    rows = components, columns = G entries, plus the constant column."""
    rows = []
    R3 = range(3)
    F13, F12 = t.F[0, 2], t.F[0, 1]
    F23 = t.F[1, 2] if use_F23 else [[fmpq(0)] * 3 for _ in R3]
    eh = t.ehat
    idx = {(A, B, C): n for n, (A, B, C) in enumerate(product(R3, R3, R3))}
    for A1, B1, A2 in product(R3, R3, R3):  # T8: F_{A1A3} G_{B1}^{A2A3} + eps_{A1B1C1} e3^{C1} e1^{A2} = 0
        row = [fmpq(0)] * 28
        for A3 in R3:
            row[idx[B1, A2, A3]] += F13[A1][A3]
        row[27] = sum((gi.EPS[A1][B1][C1] * eh[2, 0][C1] * eh[0, 1][A2] for C1 in R3), fmpq(0))
        rows.append(row)
    for A1, A2, B2 in product(R3, R3, R3):  # T12
        row = [fmpq(0)] * 28
        for A3 in R3:
            row[idx[A1, B2, A3]] += F23[A2][A3]
        row[27] = F12[A1][A2] * eh[2, 1][B2] - (sum((F12[A1][C2] * eh[2, 1][C2] for C2 in R3), fmpq(0))
                                                   if A2 == B2 else 0)
        rows.append(row)
    return Matrix(rows)


def _G_ranks(t, use_F23: bool) -> tuple:
    """(rank of the 54 equations in the 27 G unknowns, rank of the T8 block alone, the equations and their
    right-hand side)."""
    M = _linear_system_for_G(t, use_F23)
    A = Matrix([[M[r, c] for c in range(27)] for r in range(M.nrows)])
    b = Vector([-M[r, 27] for r in range(M.nrows)])
    rT8 = Matrix([[M[r, c] for c in range(27)] for r in range(27)]).rank()
    return A.rank(), rT8, A, b


def _generic_rig(inst) -> bool:
    return is_generic(inst["cameras"])


def printed_linear_G(inst) -> Outcome:
    """G_{A1}^{A2A3} follows linearly from F_{A1A2}, F_{A1A3} and the corresponding epipoles e_1^{A2}, e_3^{A1} and
    e_3^{A2} by applying [112, 11333] and [112, 22333]

    As printed: F_12, F_13 and the epipoles (no F_23) determine G through [112, 11333] and [112, 22333]: the 54
    equations have rank 27 in the G entries (with F_23 absent T12 contains no G at all; its G coefficients are
    exactly the entries of F_{A2A3})."""
    t, _ = _tensors(inst["cameras"])
    rank, rT8, _, _ = _G_ranks(t, False)
    return Outcome(rank == 27, f"rank {rank} without F_23 (T8 alone {rT8})" + ("" if rank == 27 else " < 27"),
                   {"rank_without_F23": rank, "rank_T8": rT8})


@checks_under("triggs/section-9/G-from-F-and-epipoles", _src("§9 text", "C43"), "text claim",
              generate=lambda src: rig(src, 3, "generic"), hypothesis=_generic_rig, default_instances=6,
              erratum=Erratum(corrected="the relation [112, 22333] (T12) has F_{A2A3} as the coefficients of G, so "
                                        "the inputs are F_12, F_13, F_23 and hat e_3^{A1}, hat e_1^{A2}, hat "
                                        "e_3^{A2}; the 54 equations then have rank 27 and determine G",
                              errata_id="E18 seed 001 §9: G from F's and epipoles needs F_23", kind="error",
                              printed_check=printed_linear_G,
                              witness=lambda: {"cameras": generic_cameras(random.Random(43), 3), "kind": "generic"}))
def check_linear_G(inst) -> Outcome:
    """G_{A1}^{A2A3} follows linearly from F_{A1A2}, F_{A1A3} and the epipoles e_1^{A2}, e_3^{A1}, e_3^{A2} by applying
    [112, 11333] and [112, 22333].

    Corrected statement: with F_12, F_13, F_23 and hat e_3^{(1)}, hat e_1^{(2)}, hat e_3^{(2)} (one coherent
    scaling), the 54 equations of [112, 11333] (T8) and [112, 22333] (T12) are linear in G_{A1}^{A2A3}, have rank
    27 and their unique solution is G.  Hypothesis: a generic rig (the rank drops on special configurations)."""
    t, _ = _tensors(inst["cameras"])
    rank, rT8, A, b = _G_ranks(t, True)
    G = Vector([t.G[0, 1, 2][a][bb][c] for a in range(3) for bb in range(3) for c in range(3)])
    ok = rank == 27 and (A @ G) == b and rT8 == 18
    return Outcome(ok, "" if ok else f"rank {rank} (T8 alone {rT8})", {"rank": rank, "rank_T8": rT8})
