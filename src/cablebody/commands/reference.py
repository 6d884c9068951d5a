"""The published numbers the demo report puts beside ours, read from the package data
``cablebody/data/reference/*.toml`` (the one copy; the tests read the same files).

Each file keeps the source's units and says how sure each reading is; the functions here
convert to SI.
"""

from __future__ import annotations

import tomllib
from functools import cache
from importlib import resources

__all__ = ["FOOT", "breslin_nylon", "delaurier_critical_lengths", "reference", "vaz_patel_table2"]

#: The international foot, m.
FOOT = 0.3048


@cache
def reference(name: str) -> dict:
    """The reference file ``name`` (e.g. ``"vaz_patel_1995"``) as a dict."""
    entry = resources.files("cablebody") / "data" / "reference" / f"{name}.toml"
    return tomllib.loads(entry.read_text(encoding="utf-8"))


def vaz_patel_table2() -> dict[tuple[str, float], tuple[float, float]]:
    """Vaz & Patel (1995) Table 2: ``(cable, speed in m/s) -> (angle from the horizontal
    in rad, top tension in N)`` of each stationary state (before and after each
    manoeuvre)."""
    table: dict[tuple[str, float], tuple[float, float]] = {}
    for row in reference("vaz_patel_1995")["manoeuvres"]:
        for when in ("initial", "final"):
            key = (row["cable"], row[f"speed_{when}_m_s"])
            table[key] = (row[f"angle_{when}_rad"], float(row[f"top_tension_{when}_N"]))
    return table


def delaurier_critical_lengths() -> tuple[float, list[tuple[float, float]]]:
    """DeLaurier CR-2021 section 4.4, theory: ``(speed, [(attachment R_a, critical length
    L_cr), ...])``, SI (m/s, m), converted from his ft (the readings are "unsure but
    consistent")."""
    results = reference("delaurier_kite")["results"]
    pairs = zip(results["critical_length_attachment_ft"], results["critical_length_ft"],
                strict=True)  # fmt: skip
    return results["critical_length_speed_ft_s"] * FOOT, [(a * FOOT, l * FOOT) for a, l in pairs]


def breslin_nylon() -> dict[str, float]:
    """Breslin (1974), his nylon line: where the heave rate changes sign and where the
    surge rate first does, rad/s."""
    line = reference("breslin_1974")["nylon_vertical_line"]
    return {
        "heave": line["heave_stiffness_sign_change_rad_s"],
        "surge": line["surge_negative_band_rad_s"][0],
    }
