"""Record the planar statics answers of the solvers before the 3D solver (issue 10).

Run once, from the repository root, with the solvers of commit 83aafca (the last planar
ones): ``.venv/bin/python tests/data/make_statics_2d_reference.py``. It writes
``tests/data/statics_2d_reference.json``: for every example case that ``cb.statics`` solves
and for the planar cases built by ``tests/test_statics_*.py`` (copied here, so that the
record does not move when those tests do), the ``ends`` array (4, 2) and the profile
``(x, z, T, phi)`` at 11 equally spaced arc lengths (4, 11). ``tests/test_statics_solver3d.py``
holds the 3D solver to these numbers ("a 2D case gives exactly today's answers").
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np

import cablebody as cb

ROOT = Path(__file__).resolve().parents[2]
OUT = Path(__file__).with_name("statics_2d_reference.json")

# Vaz & Patel (1995) Table 1 (src/cablebody/data/reference/vaz_patel_1995.toml).
HOPLAND = {
    "LA": dict(length=360.0, diameter=0.0264, weight_in_air=16.09, weight_in_water=10.59, cd=2.054),
    "HA": dict(length=300.0, diameter=0.0332, weight_in_air=26.49, weight_in_water=17.76, cd=1.649),
}
LAWS = {
    "normal-tangential": {"law": "normal-tangential", "normal": 1.6, "tangential": 0.01},
    "hoerner": {"law": "hoerner", "C_a0": 0.035, "K": 1.15},
    "breslin": {"law": "breslin", "normal": 1.6},
}
DRAG = {"law": "normal-tangential", "normal": 1.2, "tangential": 0.01}
BODY = {"mass": 400.0, "volume": 0.1, "drag_coefficient": 1.0, "reference_area": 0.3}
KITE = {"mass": 1.2, "lift_coefficient": 0.9, "drag_coefficient": 0.15, "reference_area": 3.0}


def towed(cable: str, speed: float, drag=None, current=0.0, body=None, ea=None) -> dict:
    """tests/test_statics_towed.py's ``towed_case``."""
    c = HOPLAND[cable]
    data = {
        "fluid": {"density": 1025.0, "current": current},
        "cable": {
            "length": c["length"],
            "diameter": c["diameter"],
            "weight_in_air": c["weight_in_air"],
            "weight_in_water": c["weight_in_water"],
            "drag": drag or {"law": "normal-tangential", "normal": c["cd"]},
        },
        "tow": {"speed": speed},
    }
    if ea is not None:
        data["cable"]["axial_stiffness"] = ea
    if body is not None:
        data["body"] = body
    return data


def two_point(anchor, fairlead, current=0.0, ea=None, seabed=None, drag=None, **statics) -> dict:
    """tests/test_statics_two_point.py's ``line``."""
    cable = {"length": 250.0, "diameter": 0.1, "mass_per_length": 30.0}
    if ea is not None:
        cable["axial_stiffness"] = ea
    if drag is not None:
        cable["drag"] = drag
    data = {
        "fluid": {"density": 1025.0, "gravity": 9.81, "current": current},
        "cable": cable,
        "ends": {"anchor": anchor, "fairlead": fairlead},
        "statics": statics,
    }
    if seabed is not None:
        data["seabed"] = {"friction": seabed}
    return data


def tethered(body: dict, fluid: dict, drag=None) -> dict:
    """tests/test_statics_tethered.py's ``tethered_case``."""
    cable = {"length": 150.0, "diameter": 0.004, "mass_per_length": 0.012}
    if drag is not None:
        cable["drag"] = drag
    return {"fluid": fluid, "cable": cable, "body": body, "tether": {"anchor": [10.0, 5.0]}}


GEOMETRIES = {
    "suspended": dict(anchor=[-200.0, -80.0], fairlead=[0.0, -2.0]),
    "suspended-elastic": dict(anchor=[-200.0, -80.0], fairlead=[0.0, -2.0], ea=2e7),
    "u-shape": dict(anchor=[-100.0, -50.0], fairlead=[0.0, -40.0]),
    "mirrored": dict(anchor=[200.0, -80.0], fairlead=[0.0, -2.0], ea=2e7),
    "seabed-frictionless": dict(anchor=[-200.0, -80.0], fairlead=[0.0, -2.0], seabed=0.0),
    "seabed-friction-elastic": dict(
        anchor=[-220.0, -80.0], fairlead=[0.0, -2.0], seabed=0.3, ea=5e6
    ),
    "nearly-taut": dict(anchor=[-230.0, -80.0], fairlead=[0.0, -2.0], ea=1e9),
}
SHEAR = {"depth": [0.0, 100.0, 300.0], "speed": [0.5, 0.2, 0.0]}


def built_cases() -> dict[str, dict]:
    cases = {}
    for cable in HOPLAND:
        for speed in (0.463, 1.286):
            cases[f"towed-{cable}-{speed}"] = towed(cable, speed)
    for law, drag in LAWS.items():
        for current in (0.0, 0.3, -0.4):
            cases[f"towed-HA-{law}-current-{current}"] = towed("HA", 1.0, drag, current)
    cases["towed-HA-body"] = towed("HA", 1.0, body=BODY)
    cases["towed-HA-body-elastic-shear"] = towed("HA", 1.0, current=SHEAR, body=BODY, ea=5e6)
    cases["towed-LA-shear"] = towed(
        "LA", 1.0, current={"depth": [0.0, 50.0, 300.0], "speed": [0.6, 0.1, -0.1]}
    )
    cases["towed-LA-elastic"] = towed("LA", 1.235, ea=2e5)
    for name, geometry in GEOMETRIES.items():
        cases[f"two-point-{name}-shooting"] = two_point(**geometry, method="shooting")
        for current in (0.4, -0.8):
            cases[f"two-point-{name}-current-{current}"] = two_point(
                **geometry, current=current, drag=DRAG
            )
    cases["two-point-seabed-shear"] = two_point(
        **GEOMETRIES["seabed-frictionless"],
        drag=DRAG,
        current={"depth": [0.0, 40.0, 80.0], "speed": [1.0, 0.4, 0.0]},
    )
    cases["tethered-balloon"] = tethered({"buoyancy": 400.0, "mass": 10.0}, {"density": 1.225})
    cases["tethered-kite-dragless"] = tethered(
        KITE, {"density": 1.225, "current": 8.0}, {"law": "normal-tangential", "normal": 0.0}
    )
    for wind, label in (
        (8.0, "uniform"),
        ({"z": [0.0, 50.0, 200.0], "speed": [4.0, 8.0, 10.0]}, "shear"),
    ):
        cases[f"tethered-kite-{label}"] = tethered(
            KITE, {"density": 1.225, "current": wind}, {"law": "hoerner", "C_a0": 0.035, "K": 1.15}
        )
    return cases


def record(case: cb.Case) -> dict:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = cb.statics(case)
    s = np.linspace(0.0, case.cable.length, 11)
    return {
        "solver": result.solver,
        "length_on_seabed": result.length_on_seabed,
        "ends": result.ends.tolist(),
        "arc_length": s.tolist(),
        "profile": result.at(s).tolist(),
    }


def main() -> None:
    entries = {}
    for path in sorted((ROOT / "examples").glob("*.toml")):
        if path.name.startswith("sweep_"):
            continue
        try:
            entries[f"example-{path.stem}"] = {"example": path.name} | record(cb.load_case(path))
        except cb.StaticsError as error:
            print(f"skipped {path.name}: {error}")
    for name, data in built_cases().items():
        entries[name] = {"case": data} | record(cb.Case.model_validate(data))
    OUT.write_text(json.dumps(entries, indent=1) + "\n")
    print(f"{len(entries)} cases written to {OUT}")


if __name__ == "__main__":
    main()
