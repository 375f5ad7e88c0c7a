"""Shared fixtures and helpers (imported by the test modules as ``from conftest import ...``). Tests that
need the external reference data (fixture ``reference_dir``) skip with a clear reason where it is absent."""

import os
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

# numpy dispatches its float64 sin, cos, exp, log... to AVX-512 kernels where the CPU has them, and these
# differ from its AVX2 kernels in the last bits; the simulator's near-chaotic responses amplify that
# (Table 3 at the search fidelity: up to 1.7 % in D's A_high). The golden values (test_golden.py) are those
# of the AVX2 kernels, so the tests run numpy without its AVX-512 targets. Must come before numpy's import.
AVX512_TARGETS = ("X86_V4", "AVX512_ICL", "AVX512_SPR")


def _cpu_has_avx512() -> bool:
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
    except OSError:
        return False
    flags = next((ln for ln in lines if ln.startswith("flags")), "")
    return "avx512f" in flags.split()


if _cpu_has_avx512():
    os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", " ".join(AVX512_TARGETS))

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from bogiesim.config import load_config  # noqa: E402
from bogiesim.vehicle.params import LAW_LINEAR_CONST, VehicleParams  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT.parent / "shared" / "reference"
if (REFERENCE / "profiles").is_dir():  # the EN 15302 reference profiles by name (bogiesim.profiles.registry)
    os.environ["BOGIESIM_PROFILE_PATH"] = os.pathsep.join(
        p for p in (str(REFERENCE / "profiles"), os.environ.get("BOGIESIM_PROFILE_PATH", "")) if p
    )


@pytest.fixture(scope="session")
def reference_dir() -> Path:
    """The shared reference folder (paper data, EN 15302 cases, CONTACT outputs)."""
    if not REFERENCE.is_dir():
        pytest.skip(
            f"reference data not found at {REFERENCE} (only CI and developers have ../shared/reference)"
        )
    return REFERENCE


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def pairs(repo_root):
    """Every configured wheel-rail pair (config/config.yaml): {name: (wheel, rail, track, contact table)}."""
    from bogiesim.config import load_config
    from bogiesim.contact.geometry import TrackGeometry, build_contact_table
    from bogiesim.profiles import build_profile

    cfg = load_config(repo_root / "config" / "config.yaml")
    out = {}
    for pair, spec in cfg["pairs"].items():
        track = TrackGeometry.from_config({**cfg["track"], **spec.get("track", {})})
        wheel = build_profile(spec["wheel"], cfg["profiles"][spec["wheel"]])
        rail = build_profile(spec["rail"], cfg["profiles"][spec["rail"]])
        out[pair] = (wheel, rail, track, build_contact_table(wheel, rail, track))
    return out


# ---- scenarios


def short_config(length=500.0, step_ms=5.0, search=None):
    """The config with short scenarios: ``length`` m measured (``search`` m at the search fidelity, default
    the same) after a 250 m lead-in, a short curve, the given step."""
    cfg = load_config(ROOT / "config" / "config.yaml")
    search = length if search is None else search
    for name in ("W_low", "A_high", "wear"):
        cfg["scenarios"][name].update(lead_in_m=250.0, length_m=length, search_length_m=search)
    cfg["scenarios"]["curve"].update(transition_m=150.0, circular_m=400.0, settle_m=100.0)
    cfg["simulation"]["step_ms"] = step_ms
    return cfg


# ---- vehicle on synthetic contact

R0, B0 = 0.46, 0.7465


def conical_table(lam, ymax=0.015, dy=5e-5):
    """Conical wheels (r = r0 +- lam y) on knife-edge rails: contact angle 0, roll (r_l - r_r) / (2 b0)."""
    y = np.arange(-ymax, ymax + dy / 2, dy)
    z = np.zeros_like(y)
    return SimpleNamespace(
        y=y,
        r_left=R0 + lam * y,
        r_right=R0 - lam * y,
        delta_left=z,
        delta_right=z,
        roll=lam * y / B0,
        z_axle=z,
        s_wheel_left=-y,
        s_wheel_right=y,
        kw_left=z,
        kw_right=z,
        kr_left=z + 1 / 0.3,
        kr_right=z + 1 / 0.3,
    )


def free_wheelsets(f=1e7):
    """Wheelsets free laterally and in yaw (no primary K_px, K_py), constant linear creep coefficients."""
    p = VehicleParams(creep_law=LAW_LINEAR_CONST, f11=f, f22=f, f23=0.0, f33=0.0)
    return replace(p, K_px=0.0, K_py=0.0)


def crossing_period(t, y):
    """Mean period (s) of the upward zero crossings of y(t), linearly interpolated."""
    zc = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    tz = t[zc] - y[zc] * (t[zc + 1] - t[zc]) / (y[zc + 1] - y[zc])
    assert tz.size >= 3, "too few oscillations to measure a period"
    return float(np.mean(np.diff(tz)))
