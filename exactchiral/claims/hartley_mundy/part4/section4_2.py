"""Seed 002 (Hartley & Mundy) §4:2: normalised cameras and "in front" (Definition 4.1), the cheirality chi
(Definition 4.2) and Proposition 4.3 (in front iff chi > 0)."""

from __future__ import annotations

from .... import generate as gen
from ....chirality import hartley as hm
from ....errors import PointError
from ....floating import hartley as fl
from ....geometry import Camera
from ....numbers import sign
from ..._shapes import checks_under, direction
from ...base import FloatOutcome, Outcome, checks
from ._common import _src, gen_camera_point, S42


def finite_camera_and_point(inst) -> bool:
    """The hypothesis of "in front": a finite camera (det M != 0) and a finite point (t != 0)."""
    return inst["P"].det_G != 0 and inst["x"][3] != 0


@checks_under("hartley-mundy/definition-4.1", _src(S42, "Definition 4.1"), "definition", generate=gen_camera_point,
              hypothesis=finite_camera_and_point, default_instances=30)
def check_definition_4_1(inst) -> Outcome:
    """P = [M | v] is normalised iff det M > 0; then x is in front iff P x^ = w u^ with w > 0; any P is normalised by
    multiplying by -1; [I | 0] sees points with z > 0 in front.

    Definition 4.1 (for a finite camera and point): P normalised iff det M > 0; -P is normalised when det M < 0; with
    the convention, [I | 0] sees points with z > 0 in front; and 'in front' (w > 0 for normalised P, x^) agrees with
    seed 000's depth."""
    P, x = inst["P"], inst["x"]
    Pn = hm.normalized(P)
    ok = hm.is_normalized(P) == (P.det_G > 0)
    ok = ok and hm.is_normalized(Pn) and (Pn.matrix == P.matrix or Pn.matrix == -P.matrix)
    front = hm.in_front(x, P)
    ok = ok and front == (P.depth_sign(x) > 0)
    I0 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    z = x[2] / x[3]
    if z != 0:
        ok = ok and hm.in_front(x, I0) == (z > 0)
    return Outcome(ok, "", {"front": front})


def float_chi(inst):
    P, x = inst["P"], inst["x"]
    got = fl.chi_sign(x.to_numpy(), P.to_numpy())
    exact = hm.chi_sign(x, P)
    return FloatOutcome(got == exact, f"float chi sign {got}, exact {exact}")


@checks("hartley-mundy/definition-4.2", _src(S42, "Definition 4.2"), "definition", generate=gen_camera_point,
        float_check=float_chi, default_instances=40)
def check_definition_4_2(inst) -> Outcome:
    """chi(x; P) = (det M)^{1/3} t / w is independent of the representatives of x and P; chi ≐ t det M / w; chi = 0 at
    infinity and for a camera at infinity; for normalised P and x = x^, chi ≐ w.

    Definition 4.2 and the text after Prop. 4.3: chi(x; P) = (det M)^{1/3} t / w is unchanged by x -> lam x and
    P -> k P (checked on chi^3 = det M t^3 / w^3 exactly); chi ≐ t det M / w; chi = 0 on the plane at infinity
    and for a camera at infinity; for normalised P and x = x^, chi ≐ w."""
    P, x, k, lam = inst["P"], inst["x"], inst["k"], inst["lam"]
    c3 = hm.chi_cubed(x, P)
    ok = c3 == hm.chi_cubed(x * lam, P) == hm.chi_cubed(x, Camera(P.matrix * k))
    ok = ok and sign(c3) == sign(x[3] * P.det_G / hm.camera_w(P, x)) == hm.chi_sign(x, P)
    if x[3] == 0 or P.det_G == 0:
        ok = ok and c3 == 0
    elif P.det_G > 0:
        ok = ok and sign(c3) == sign(hm.camera_w(P, x / x[3]))
    return Outcome(ok, "", {"chi_cubed": c3})


@checks_under("hartley-mundy/proposition-4.3", _src(S42, "Proposition 4.3"), "proposition", generate=gen_camera_point,
              hypothesis=finite_camera_and_point, default_instances=30, directions={"if": 7, "only_if": 7})
def check_proposition_4_3(inst) -> Outcome:
    """x lies in front of P iff chi(x; P) > 0 (chi infinite on the principal plane).

    Prop. 4.3: x (finite, camera finite) lies in front of P (Definition 4.1, decided on the normalised camera)
    iff chi(x; P) > 0 (both directions: points in front and behind); on the principal plane chi is infinite (an
    error is raised)."""
    P, x = inst["P"], inst["x"]
    front = hm.in_front(x, P)
    ok = front == (hm.chi_sign(x, P) > 0)
    on_plane = gen._finite_point_on_plane(gen.RandomSource(7), P.principal_plane, 5)
    if on_plane is not None:
        try:
            hm.chi_sign(on_plane, P)
            ok = False
        except PointError:
            pass
    return Outcome(ok, "" if ok else f"in front {front}, chi sign {hm.chi_sign(x, P)}", {"in_front": front},
                   direction=direction(front))
