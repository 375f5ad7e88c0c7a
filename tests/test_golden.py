"""Bit-identical results: Table 3 at both fidelities and a seeded quick NSGA-II front equal the stored
golden values to the last bit (tests/data/golden.json, written by tests/data/make_golden.py; the seams
refactor kept the values of the code before it bit for bit, and they were regenerated once after, when the
A_high frequency band and the CSI estimator changed on purpose; regenerate only when the physics does)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parent / "data"


def _generator():
    spec = importlib.util.spec_from_file_location("make_golden", DATA / "make_golden.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


GOLDEN = json.loads((DATA / "golden.json").read_text())


def _numpy_avx512_active() -> list:
    """numpy's AVX-512 dispatch targets in use in this process (conftest turns them off before numpy's
    import; a process that imported numpy first keeps them)."""
    try:
        from numpy._core._multiarray_umath import __cpu_features__
    except ImportError:  # another numpy layout: nothing to check
        return []
    from conftest import AVX512_TARGETS

    return [f for f in AVX512_TARGETS if __cpu_features__.get(f)]


@pytest.fixture(autouse=True)
def _avx2_kernels():
    active = _numpy_avx512_active()
    if active:
        pytest.fail(
            f"numpy runs its AVX-512 kernels ({', '.join(active)}): the golden values are those of its "
            "AVX2 kernels; set NPY_DISABLE_CPU_FEATURES before numpy is imported (tests/conftest.py)"
        )


def _assert_table3(case):
    got = _generator().compute(case)
    assert set(got) == set(GOLDEN[case]) == {"A", "B", "C", "D"}
    for name, want in GOLDEN[case].items():
        assert want["status"] == "ok", (case, name)
        assert got[name] == want, (case, name, got[name], want)


def test_table3_search_fidelity_is_bit_identical():
    _assert_table3("table3_search")


@pytest.mark.slow
def test_table3_reference_fidelity_is_bit_identical():
    _assert_table3("table3_reference")


@pytest.mark.slow
def test_seeded_quick_nsga2_front_is_bit_identical():
    got = _generator().compute("nsga2_quick")
    want = GOLDEN["nsga2_quick"]
    assert want["n_evaluations"] == 48 and len(want["K_px"]) >= 1
    assert got.keys() == want.keys()
    for col, values in want.items():
        assert got[col] == values, col
