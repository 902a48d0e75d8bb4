"""A small run of the realisability table (examples/chiral_fraction.py); the full table runs outside CI."""

import importlib.util
import io
from contextlib import redirect_stdout
from pathlib import Path

import pytest

PATH = Path(__file__).resolve().parents[1] / "examples" / "chiral_fraction.py"


@pytest.fixture(scope="module")
def cf():
    spec = importlib.util.spec_from_file_location("chiral_fraction", PATH)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_wilson(cf):
    lo, hi = cf.wilson(0, 10)
    assert lo == 0 and abs(hi - 0.2775) < 1e-4
    lo, hi = cf.wilson(10, 10)
    assert abs(hi - 1) < 1e-12 and abs(lo - 0.7225) < 1e-4
    lo, hi = cf.wilson(5, 10)
    assert abs(lo - 0.2366) < 1e-4 and abs(hi - 0.7634) < 1e-4


def test_sampler_draws_the_sign_pattern(cf):
    src, rng = cf._rngs(0, 4, 5)
    stats = {"empty_cone_redraws": 0, "budget_discards": 0, "candidates": 0}
    for _ in range(5):
        rec = cf.sample_signed(src, rng, 4, 5, stats)
        assert rec.is_signed() and rec.n == 5 and rec.m == 4
        assert all(-cf.POINT_HEIGHT <= x <= cf.POINT_HEIGHT for q in rec.points for x in q)


def test_small_table(cf):
    cells = {(m, n): cf.run_cell(0, m, n, 6) for m in (2, 3) for n in (1, 2, 5)}
    for (m, n), r in cells.items():
        assert r["samples"] == 6 and 0 <= r["lo"] <= r["fraction"] <= r["hi"] <= 1
        if m == 2:
            assert r["chiral"] == 6  # Theorem 9
    assert cf.run_cell(0, 3, 5, 6) == cells[(3, 5)]  # reproducible by seed, cell by cell


def test_main_prints_the_command(cf):
    buf = io.StringIO()
    with redirect_stdout(buf):
        rc = cf.main(["--m", "2", "3", "--n", "1", "2", "--samples", "3", "--seed", "5"])
    out = buf.getvalue()
    assert rc == 0
    assert out.splitlines()[0] == "# command: python examples/chiral_fraction.py --m 2 3 --n 1 2 --samples 3 --seed 5"
    assert "float disagreements in total" in out


def test_committed_output_header():
    out = PATH.with_name("chiral_fraction_output.txt")
    assert out.exists(), "the committed table examples/chiral_fraction_output.txt is missing"
    first = out.read_text().splitlines()[0]
    assert first.startswith("# command: python examples/chiral_fraction.py")
