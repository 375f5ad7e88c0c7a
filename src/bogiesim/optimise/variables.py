"""Design variables, objectives and constraints of the paper's optimisation problem (§4, Tables 1-2, eq. 4).

Inside the library every value is SI: stiffness in N/m, damping in N*s/m, forces in N. The config and the
human-readable Table 3 use the paper's units (kN/mm, kN*s/m). Table 1 and the objective/constraint names and
limits are the simulator's (bogiesim.vehicle.params, bogiesim.scenarios), re-exported here.

Sources: Table 1 (design variables and their optimisation ranges), Table 2 (objectives), §4.3 (constraint
limits from GB/T 5599-2019: derailment coefficient 0.8, lateral wheelset force sum H 58 kN, unloading rate
0.8).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..scenarios import CONSTRAINT_LIMITS, CONSTRAINT_NAMES, OBJECTIVE_NAMES  # noqa: F401 (re-export)
from ..vehicle.params import DESIGN_VARIABLES as _TABLE1  # (name, SI lo, SI hi, factor, unit)


@dataclass(frozen=True)
class DesignVariable:
    """One design variable: ``name``, config key (paper units in the suffix), unit factor to SI, Table 1
    range in paper units and the physical envelope (paper units) a config bound must lie inside."""

    name: str
    key: str
    unit: str
    factor: float
    table1: tuple[float, float]
    envelope: tuple[float, float]
    description: str


# Table 1 (names, SI bounds, unit factors) comes from the vehicle model's DESIGN_VARIABLES; this module adds
# the config key of each variable and its envelope: a sanity range one order of magnitude either side of
# Table 1 (values a bogie suspension element can physically take) -- a bound outside it is a unit mistake
# rather than a design choice.
_KEYS = {"K_px": "K_px_kN_per_mm", "K_py": "K_py_kN_per_mm", "C_sx": "C_sx_kNs_per_m",
         "K_ncsx": "K_ncsx_kN_per_mm", "C_sy": "C_sy_kNs_per_m"}  # fmt: skip
_DESCRIPTION = {
    "K_px": "longitudinal primary stiffness (per axle box)",
    "K_py": "lateral primary stiffness (per axle box)",
    "C_sx": "damping of the yaw damper",
    "K_ncsx": "series stiffness of the yaw damper",
    "C_sy": "damping of the lateral secondary damper",
}
DESIGN_VARIABLES: tuple[DesignVariable, ...] = tuple(
    DesignVariable(
        name=name,
        key=_KEYS[name],
        unit=unit,
        factor=factor,
        table1=(lo / factor, hi / factor),
        envelope=(0.1 * lo / factor, 10.0 * hi / factor),
        description=_DESCRIPTION[name],
    )
    for name, lo, hi, factor, unit in _TABLE1
)

VARIABLE_NAMES: tuple[str, ...] = tuple(v.name for v in DESIGN_VARIABLES)

# Names, order and limits of the objectives and constraints are the simulator's (bogiesim.scenarios); the
# units of the record columns are added here.
OBJECTIVE_UNITS = {"W_low": "-", "A_high": "m/s^2", "CSI": "1/m", "WNI": "N*s/km"}
CONSTRAINT_UNITS = {"derailment_coefficient": "-", "wheelset_lateral_force": "N", "unloading_rate": "-"}
if tuple(OBJECTIVE_UNITS) != OBJECTIVE_NAMES or tuple(CONSTRAINT_UNITS) != CONSTRAINT_NAMES:
    raise ImportError("bogiesim.optimise.variables: units out of step with bogiesim.scenarios names")


def table1_bounds_si():
    """(lower, upper) arrays of Table 1 in SI."""
    import numpy as np

    lo = np.array([v.table1[0] * v.factor for v in DESIGN_VARIABLES])
    hi = np.array([v.table1[1] * v.factor for v in DESIGN_VARIABLES])
    return lo, hi


def to_paper_units(name: str, value_si):
    """Convert an SI design-variable value to the paper's unit (kN/mm or kN*s/m)."""
    for v in DESIGN_VARIABLES:
        if v.name == name:
            return value_si / v.factor
    raise KeyError(name)
