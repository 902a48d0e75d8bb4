"""Hypothesis strategies for exact multiview objects (public API).

Each strategy is a function with keyword parameters returning a ``SearchStrategy``, in the style of
``hypothesis.extra.numpy``.  They run the same generators as ``exactchiral verify`` (:mod:`exactchiral.generate`)
on hypothesis' draws, so failing examples shrink towards small integer entries.

>>> from hypothesis import given
>>> from exactchiral import strategies as xst
>>> @given(xst.cameras(det_sign=-1))
... def test_ray_orientation(A):
...     assert A.det_G < 0
"""

from __future__ import annotations

from hypothesis import strategies as st

from . import generate as gen

__all__ = ["rationals", "cameras", "cameras_with_center", "rotations", "euclidean_cameras", "arrangements",
           "facing_arrangements", "reconstructions",
           "points", "homographies", "HypothesisSource", "conjectures",
           "TAMPERINGS", "tamper", "tampered_vectors", "wrong_type_values", "ragged_lists",
           "euclidean_arrangements", "euclidean_reconstructions", "points_in_front", "scenes"]


class HypothesisSource:
    """A generator source drawing from hypothesis (so examples shrink)."""

    #: retry budget of the generators (exactchiral.generate._retry): small, so that hypothesis' simplest example
    #: (all draws zero, usually degenerate) stays small; a failed budget becomes hypothesis.reject()
    retries = 10

    def __init__(self, draw):
        self.draw = draw

    def integer(self, lo: int, hi: int) -> int:
        return self.draw(st.integers(lo, hi))

    def choice(self, seq):
        return self.draw(st.sampled_from(list(seq)))

    def boolean(self) -> bool:
        return self.draw(st.booleans())


def _from_generator(fn, **kwargs):
    @st.composite
    def strategy(draw):
        try:
            return fn(HypothesisSource(draw), **kwargs)
        except gen.GenerationFailed:
            from hypothesis import reject

            reject()
    return strategy()


def rationals(height: int = 10):
    """Rationals p/q with |p| <= height, 1 <= q <= height (as flint fmpq)."""
    return _from_generator(gen.rational, height=height)


def cameras(height: int = 10, det_sign: int | None = None, rational_entries: bool = False):
    """Finite cameras [G | t]; ``det_sign`` = +-1 forces the sign of det(G), None draws both."""
    return _from_generator(gen.camera, height=height, det_sign=det_sign, rational_entries=rational_entries)


def cameras_with_center(center, height: int = 10, det_sign: int | None = None):
    """Finite cameras with the given finite centre."""
    return _from_generator(gen.camera_with_center, c=center, height=height, det_sign=det_sign)


def rotations(height: int = 5):
    """Exact rational rotation matrices (quaternion parametrisation)."""
    return _from_generator(gen.rotation, height=height)


def euclidean_cameras(height: int = 5):
    """Euclidean cameras [R | t] with exact rational R."""
    return _from_generator(gen.euclidean_camera, height=height)


def arrangements(m: int | None = None, kind: str | None = None, min_m: int = 1, max_m: int = 6, height: int = 10,
                 mixed_det_signs: bool = True):
    """Arrangements of finite cameras with distinct centres.

    ``kind`` is one of :data:`exactchiral.generate.ARRANGEMENT_KINDS` (``generic``, ``collinear``,
    ``center-on-principal-plane``, ``parallel-principal-planes``); None draws a kind too.  ``m`` fixes the
    number of cameras, otherwise it is drawn from [min_m, max_m].
    """
    least = 2 if kind == "center-on-principal-plane" else 1  # that kind needs a second camera
    if m is not None and m < least:
        raise ValueError(f"kind {kind!r} needs m >= {least}")

    @st.composite
    def strategy(draw):
        mm = m if m is not None else draw(st.integers(max(min_m, least), max(max_m, least)))
        kinds = [kind] if kind is not None else [k for k in gen.ARRANGEMENT_KINDS
                                                 if not (k == "center-on-principal-plane" and mm < 2)]
        k = draw(st.sampled_from(kinds))
        try:
            return gen.arrangement(HypothesisSource(draw), m=mm, kind=k, height=height,
                                   mixed_det_signs=mixed_det_signs)
        except gen.GenerationFailed:
            from hypothesis import reject

            reject()
    return strategy()


def points(kind: str | None = None, arrangement=None, height: int = 10):
    """Homogeneous points of P^3 with a random nonzero scale; ``kind`` in
    :data:`exactchiral.generate.POINT_KINDS` (``on-principal-plane`` and ``center`` need ``arrangement``)."""
    @st.composite
    def strategy(draw):
        kinds = [kind] if kind is not None else (list(gen.POINT_KINDS) if arrangement is not None
                                                 else ["finite", "infinity"])
        k = draw(st.sampled_from(kinds))
        try:
            return gen.point(HypothesisSource(draw), kind=k, arrangement=arrangement, height=height)
        except gen.GenerationFailed:
            from hypothesis import reject

            reject()
    return strategy()


def homographies(height: int = 5, det_sign: int | None = None):
    """Invertible 4x4 rational matrices."""
    return _from_generator(gen.homography, height=height, det_sign=det_sign)


def facing_arrangements(m: int | None = None, kind: str | None = None, min_m: int = 1, max_m: int = 5,
                        height: int = 6, euclidean: bool = False):
    """``(arrangement, x)``: arrangements whose cameras all see the finite point x in front (so D_A != {}),
    of any kind; cameras facing away from x are turned round by the half-turn diag(1, -1, -1) (same centre and
    principal plane, opposite principal ray, det G unchanged, so a Euclidean [R | t] stays Euclidean).
    ``euclidean``: the cameras are drawn as [R | t] (exact rotations; ``kind`` is then ignored)."""
    from .chirality.scene_sampling import turned_to_face

    @st.composite
    def strategy(draw):
        if euclidean:
            mm = m if m is not None else draw(st.integers(min_m, max_m))
            arr = draw(_from_generator(_euclidean_draw, m=mm, height=height))
        else:
            arr = draw(arrangements(m=m, kind=kind, min_m=min_m, max_m=max_m, height=height))
        try:
            return turned_to_face(HypothesisSource(draw), arr, height=height)
        except gen.GenerationFailed:
            from hypothesis import reject

            reject()
    return strategy()


def reconstructions(family: str = "scene", m: int = 3, n: int = 4, kind: str = "generic", height: int = 6):
    """Projective reconstructions (A, Q) (seed 000 §5.1).  family ``scene``: a chiral scene seen in a random
    projective frame with random point signs and camera scales (always projectively equivalent to a chiral one);
    ``signed``: a random sign pattern first, then points with sign(n_i^T q_k) = sigma_i; ``random``: random
    points off the principal planes."""
    from .chirality import scenes

    fn = {"scene": scenes.reconstruction_from_scene, "signed": scenes.signed_reconstruction,
          "random": scenes.random_reconstruction}[family]
    return _from_generator(fn, m=m, n=n, kind=kind, height=height)


def conjectures(fn):
    """A conjecture function ``fn(src) -> (instance, holds)`` (see :mod:`exactchiral.search.conjecture`) run on a
    hypothesis-backed draw source: the strategy yields ``(instance, holds)``, so the same function runs as a
    property test — ``@given(conjectures(fn))`` with ``assert holds`` — whose failures shrink as hypothesis
    shrinks, and as a seeded search with ``exactchiral search FILE.py:NAME``."""
    @st.composite
    def strategy(draw):
        try:
            return fn(HypothesisSource(draw))
        except gen.GenerationFailed:
            from hypothesis import reject

            reject()
    return strategy()


# ---------------------------------------------------------------------------------------------------------------
# "almost right" certificates (the checkers' adversarial tests; issue 14)
# ---------------------------------------------------------------------------------------------------------------

#: the ways :func:`tampered_vectors` changes a certificate vector (each one well-formed: same type, rational entries)
TAMPERINGS = ("zero", "zero_entry", "negate_entry", "negate_all", "last_place_up", "last_place_down", "double_entry",
              "swap", "drop", "append")


def _last_place(x, step: int):
    """The rational one unit away in the last place: p/q -> (p + step)/q (integers: p + step)."""
    from flint import fmpq

    from .parse import to_rational

    q = to_rational(x)
    return fmpq(q.p + step, q.q)


def tamper(v, how: str, i: int = 0) -> list:
    """``v`` (a sequence of rationals) changed in one of the :data:`TAMPERINGS` ways at index ``i`` (mod len):
    all zero, entry i zero, entry i (or all) negated, entry i one unit up / down in the last place, entry i
    doubled, entries i and i+1 swapped, the last entry dropped, a zero appended.  The result may still be a valid
    certificate (e.g. negating a zero entry, or raising every Motzkin multiplier when the rows sum to zero):
    decide validity independently before asserting rejection."""
    from .parse import to_rational

    v = [to_rational(x) for x in v]
    if how not in TAMPERINGS:
        raise ValueError(f"unknown tampering {how!r}; one of {TAMPERINGS}")
    if not v:
        return [to_rational(0)] if how == "append" else []
    i %= len(v)
    out = list(v)
    if how == "zero":
        out = [to_rational(0)] * len(v)
    elif how == "zero_entry":
        out[i] = to_rational(0)
    elif how == "negate_entry":
        out[i] = -out[i]
    elif how == "negate_all":
        out = [-x for x in out]
    elif how == "last_place_up":
        out[i] = _last_place(out[i], 1)
    elif how == "last_place_down":
        out[i] = _last_place(out[i], -1)
    elif how == "double_entry":
        out[i] = 2 * out[i]
    elif how == "swap":
        j = (i + 1) % len(v)
        out[i], out[j] = out[j], out[i]
    elif how == "drop":
        out = out[:-1]
    elif how == "append":
        out = out + [to_rational(0)]
    return out


def tampered_vectors(v, ways=TAMPERINGS):
    """``(how, tampered)`` pairs: one certificate vector ``v`` changed in one of ``ways`` at a drawn index."""
    v = list(v)

    @st.composite
    def strategy(draw):
        how = draw(st.sampled_from(list(ways)))
        i = draw(st.integers(0, max(len(v) - 1, 0)))
        return how, tamper(v, how, i)

    return strategy()


def wrong_type_values(huge_digits: int = 10 ** 6):
    """Values no checker may read as a certificate number or vector: bools, NaN and infinities, non-numeric
    strings, a ``huge_digits``-digit integer (built once), None, mappings and sets.  A checker must raise the
    certificate-format error at once on each (never crash, never hang)."""
    huge = 10 ** huge_digits if huge_digits else 1
    return st.sampled_from([True, False, float("nan"), float("inf"), -float("inf"), "abc", "1/0", "", None,
                            huge, -huge, {"a": 1}, {1, 2}, object()])


def ragged_lists(height: int = 5):
    """Nested lists of numbers whose rows have different lengths (a ragged matrix, or a vector with a list inside)."""
    ints = st.integers(-height, height)

    @st.composite
    def strategy(draw):
        r0 = draw(st.lists(ints, min_size=1, max_size=4))
        r1 = draw(st.lists(ints, min_size=0, max_size=4).filter(lambda r: len(r) != len(r0)))
        return draw(st.sampled_from([[r0, r1], [*r0, r1], [r1, *r0] if r1 else [r0, [r0]]]))

    return strategy()


# ---------------------------------------------------------------------------------------------------------------
# Euclidean scenes for property tests of structure-from-motion code (issue 29; generators in
# exactchiral.chirality.scene_sampling, whose docstring states every construction)
# ---------------------------------------------------------------------------------------------------------------

def _euclidean_draw(src, m: int, height: int):
    """m cameras [R | t] drawn at random, distinct centres (the input of facing_arrangements(euclidean=True))."""
    from .geometry import Arrangement

    def draw():
        try:
            return Arrangement([gen.euclidean_camera(src, height) for _ in range(m)])
        except ValueError:  # coinciding centres
            return None
    return gen._retry(draw, f"{m} Euclidean cameras with distinct centres", src)


def euclidean_arrangements(m: int | None = 2, kind: str | None = "facing", min_m: int = 2, max_m: int = 4,
                           height: int = 5, normalised: bool = True):
    """Arrangements of Euclidean cameras [R | t] (R an exact rational rotation), A_1 = [I | 0] when
    ``normalised`` (OpenCV's two-view frame).  ``kind`` in
    :data:`exactchiral.chirality.scene_sampling.EUCLIDEAN_KINDS`: ``facing`` (all look at a common point),
    ``forward`` (centres on camera 1's optical axis, all looking along it: the focus of expansion is in view),
    ``sideways`` (camera 2's centre on camera 1's principal plane), ``collinear`` (m >= 3), ``random`` (no
    common point in front guaranteed); None draws a kind.  ``m`` None draws it from [min_m, max_m]."""
    from .chirality import scene_sampling as ss

    @st.composite
    def strategy(draw):
        mm = m if m is not None else draw(st.integers(min_m, max_m))
        kinds = [kind] if kind is not None else [k for k in ss.EUCLIDEAN_KINDS if not (k == "collinear" and mm < 3)]
        k = draw(st.sampled_from(kinds))
        try:
            return ss.euclidean_arrangement(HypothesisSource(draw), m=mm, kind=k, height=height,
                                            normalised=normalised)
        except gen.GenerationFailed:
            from hypothesis import reject

            reject()
    return strategy()


def euclidean_reconstructions(m: int = 2, n: int = 4, sigma=None, normalised: bool = True, height: int = 4,
                              modes: dict | None = None, infinite: bool | None = None):
    """Signed Euclidean reconstructions of seed 000 §5.2 (exact rotations, A_1 = [I | 0] when ``normalised``):
    the sign pattern ``sigma`` (drawn when None) first, then points with those signs; ``modes`` and
    ``infinite`` as in :func:`exactchiral.chirality.euclidean.euclidean_signed_reconstruction` (reaching both
    sides of Theorems 10 and 11).  Not necessarily chiral: that is what they test."""
    from .chirality.euclidean import euclidean_signed_reconstruction

    return _from_generator(euclidean_signed_reconstruction, m=m, n=n, sigma=sigma, normalised=normalised,
                           height=height, modes=modes, infinite=infinite)


def _scene_points(src, arr, n, kw):
    from .chirality import scene_sampling as ss

    return ss.points_in_front(src, arr, n, **kw)


def points_in_front(arrangement, n: int | None = None, min_n: int = 1, max_n: int = 8, depth=(0.5, 32),
                    image_bound=None, boundary: str | None = None, camera: int | None = None,
                    distance=(2.0 ** -40, 2.0 ** -20), avoid_centres=None, on_baseline: bool = False,
                    exact_doubles: bool = False):
    """Lists of finite points (homogeneous 4-vectors, w > 0), each strictly in front of every camera of the
    given ``arrangement`` (no rejection; hit-and-run inside the region, so they spread over it):

    * ``depth=(near, far)``: the depth range in every camera; ``image_bound``: |affine image coordinates| below
      it in every camera (default 2^10);
    * ``boundary="principal-plane"`` / ``"infinity"``: points near that boundary of camera ``camera`` (drawn
      when None), the distance to the principal plane (resp. 1 / depth) log-uniform in ``distance``;
    * ``avoid_centres=r``: distance >= r from every centre; ``on_baseline``: some points on the baseline of
      cameras 1 and 2 (their images are the epipoles); ``exact_doubles`` (two cameras): every image coordinate
      is a double exactly, so what OpenCV receives is the exact scene.

    For an arrangement that is itself drawn, use :func:`scenes` (no ``st.data()`` needed)."""
    if isinstance(arrangement, st.SearchStrategy):
        raise TypeError("points_in_front takes an Arrangement; for a drawn arrangement use scenes(arrangements=...)")
    kw = dict(depth=depth, image_bound=image_bound, boundary=boundary, camera=camera, distance=distance,
              avoid_centres=avoid_centres, on_baseline=on_baseline, exact_doubles=exact_doubles)

    @st.composite
    def strategy(draw):
        nn = n if n is not None else draw(st.integers(min_n, max_n))
        try:
            return _scene_points(HypothesisSource(draw), arrangement, nn, kw)
        except gen.GenerationFailed:
            from hypothesis import reject

            reject()
    return strategy()


def scenes(arrangements=None, n: int | None = None, min_n: int = 1, max_n: int = 8, **kw):
    """``(arrangement, points)``: an arrangement drawn from the strategy ``arrangements`` (default
    :func:`euclidean_arrangements`: two cameras, A_1 = [I | 0], facing a common point) and points in front of
    every camera drawn for it, with the keywords of :func:`points_in_front`."""
    arrs = arrangements if arrangements is not None else euclidean_arrangements()

    @st.composite
    def strategy(draw):
        arr = draw(arrs)
        return arr, draw(points_in_front(arr, n=n, min_n=min_n, max_n=max_n, **kw))
    return strategy()
