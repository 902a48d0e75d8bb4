"""The README's Python examples, extracted from README.md and run: the tour (whose comments state values, checked
here against independent computations) and the property-test block (run as a hypothesis test)."""

import ast
import re
from pathlib import Path

import pytest
import sympy
from hypothesis import Phase, settings
from flint import fmpq

from exactchiral.numbers import Matrix, Vector

README = (Path(__file__).resolve().parents[1] / "README.md").read_text()


def python_blocks():
    return re.findall(r"```python\n(.*?)```", README, re.S)


def block_containing(text):
    hits = [b for b in python_blocks() if text in b]
    assert len(hits) == 1, f"expected one README python block containing {text!r}"
    return hits[0]


#: what the tour's expression lines evaluate to, worked out by hand from seed 000 §3 (Fig. 4):
#: A_2 = [[1,0,0,0],[0,-1,0,1],[0,0,-1,0]], G = diag(1,-1,-1), t = (0,1,0), det G = 1.
TOUR_VALUES = {
    "A2.cramer_center": Vector([0, 1, 0, 1]),                  # c_4 = det G = 1
    "A2.center": Vector([0, 1, 0, 1]),                         # -G^{-1} t = (0, 1, 0)
    "A2.principal_ray": Vector([0, 0, -1, 0]),                 # det(G) A_3 = (0, 0, -1, 0)
    "A2.depth_sign([0, 0, 1, 1])": -1,                         # n^T q = -1, q_4 = 1
    "A2.depth_expr([1, 2, 3, 1])": sympy.Integer(-3),          # -3 / (1 * 1 * 1)
    # A_3: G = [[1,0,0],[0,1,0],[0,1,1]], det G = 1, w = A_3,. q = 2 + 3 + 1 = 6, |G_3,.| = sqrt 2: 6 / sqrt 2
    "A3.depth_expr([1, 2, 3, 1])": 3 * sympy.sqrt(2),
    "arr.N": Matrix([[0, 0, 0], [0, 0, 0], [1, -1, 0], [0, 0, 1]]),
    "to_rational(0.1)": fmpq(3602879701896397, 36028797018963968),
    'to_rational("0.1")': fmpq(1, 10),
    "to_rational(0.1, approximate=1000)": fmpq(1, 10),
}


def test_tour_block_runs_and_its_stated_values_hold():
    block = block_containing("from exactchiral import Camera")
    tree = ast.parse(block)
    ns = {}
    seen = set()
    for node in tree.body:
        src = ast.get_source_segment(block, node)
        if isinstance(node, ast.Expr):
            value = eval(compile(ast.Expression(node.value), "<README tour>", "eval"), ns)
            assert src in TOUR_VALUES, f"README tour line {src!r} has no expected value in this test"
            assert value == TOUR_VALUES[src], (src, value)
            seen.add(src)
        else:
            exec(compile(ast.Module([node], []), "<README tour>", "exec"), ns)
    assert seen == set(TOUR_VALUES)
    # the values the comments print
    for line in block.splitlines():
        if "#" in line and "Vector(" in line.split("#", 1)[1]:
            stated = re.search(r"Vector\(\[[^\]]*\]\)", line.split("#", 1)[1]).group(0)
            assert repr(eval(line.split("#", 1)[0].strip(), ns)) == stated
    assert "3602879701896397/36028797018963968" in block and str(ns["to_rational"](0.1)) in block


def test_property_test_block_runs():
    block = block_containing("def test_depth_sign_ignores_camera_scale")
    ns = {}
    exec(compile(block, "<README property test>", "exec"), ns)
    tests = [v for k, v in ns.items() if k.startswith("test_") and callable(v)]
    assert len(tests) == 1
    tests[0]()  # a hypothesis test: runs its examples (the profile of conftest.py)


def test_property_test_block_can_fail():
    """The README's property is not vacuous: the same test with the sign of the claim flipped fails."""
    block = block_containing("def test_depth_sign_ignores_camera_scale")
    block = block.replace("A.scaled(-3).depth_sign(q) == A.depth_sign(q)",
                          "A.scaled(-3).depth_sign(q) == -A.depth_sign(q)")
    assert "== -A.depth_sign(q)" in block
    ns = {}
    exec(compile(block, "<README property test, broken>", "exec"), ns)
    test = next(v for k, v in ns.items() if k.startswith("test_"))
    test = settings(phases=[Phase.generate], database=None)(test)  # no shrinking: only that it fails matters
    with pytest.raises(AssertionError):
        test()


def test_readme_names_every_strategy_and_kind():
    from exactchiral import generate as gen
    from exactchiral import strategies as xst

    for name in ("rationals", "cameras", "cameras_with_center", "rotations", "euclidean_cameras", "arrangements",
                 "points", "homographies"):
        assert f"`{name}`" in README and callable(getattr(xst, name))
    for kind in gen.ARRANGEMENT_KINDS:
        assert f"`{kind}`" in README
    for kind in ("finite", "infinity", "on-principal-plane", "center"):
        assert f"`{kind}`" in README and kind in gen.POINT_KINDS


def test_chirality_block_runs_and_its_stated_values_hold():
    """The README's chirality block (seed 000 Fig. 4 and Example 3 as printed): each stated value holds."""
    tour = block_containing("from exactchiral import Camera")
    block = block_containing("make_chiral(rec)")
    ns = {}
    exec(compile(tour, "<README tour>", "exec"), ns)
    expected = {"nonempty(tracks).nonempty": False, "decide_definition_1([1, 0, 0, 0], tracks).inside": False,
                "ans.possible": True, "certify.check_yes(rec.cameras, rec.points, ans.H)": True}
    seen = set()
    tree = ast.parse(block)
    for node in tree.body:
        src = ast.get_source_segment(block, node)
        if isinstance(node, ast.Expr):
            assert src in expected, f"README chirality line {src!r} has no expected value in this test"
            assert eval(compile(ast.Expression(node.value), "<README chirality>", "eval"), ns) == expected[src]
            seen.add(src)
        else:
            exec(compile(ast.Module([node], []), "<README chirality>", "exec"), ns)
    assert seen == set(expected)


def test_the_worked_claim_example_registers_and_runs():
    """The architecture guide's example claim: the block registers a claim, which the runner verifies."""
    from exactchiral.claims import base, runner

    block = block_containing("@checks(")
    cid = "chiral-domain/example/depth-sign-scale"
    base.all_claims()
    try:
        exec(compile(block, "<README claim example>", "exec"), {})
        c = base.REGISTRY[cid]
        rec = runner.run_claim(c, instances=20)
        assert rec["status"] == "verified" and rec["checked"] >= 10, rec
        # and it can fail: the same check with the sign flipped is refuted
        flipped = base.claim(id="x/flipped", source=c.source, kind=c.kind, statement="flipped",
                             generate=c.generate, hypothesis=c.hypothesis,
                             check=lambda inst: base.Outcome(inst["A"].scaled(-3).depth_sign(inst["q"])
                                                             == -inst["A"].depth_sign(inst["q"])))
        assert runner.run_claim(flipped, instances=5)["status"] == "refuted"
    finally:
        base.REGISTRY.pop(cid, None)
