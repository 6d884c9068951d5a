"""Write the example notebooks of this folder (stored without outputs).

Run ``python examples/notebooks/make_notebooks.py`` after changing a notebook's cells here;
``tests/test_notebooks.py`` executes every ``*.ipynb`` of the folder. Each notebook keeps
to seconds of compute: few elements, short end times, a few dozen frequencies.
"""

from __future__ import annotations

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = Path(__file__).parent

NOTEBOOKS: dict[str, list[tuple[str, str]]] = {
    "statics.ipynb": [
        ("md", """# Statics of a towed cable and of a mooring line

`cb.statics(case)` solves the equilibrium of a cable in the vertical plane of the stream.
Two cases from `examples/`: Hopland's heavy armoured cable towed at 0.566 m/s (Vaz & Patel
1995, Table 2: top angle 1.140 rad, top tension 4841 N), and a chain mooring resting
partly on a seabed with friction."""),
        ("code", """import cablebody as cb

towed = cb.load_case("../hopland_HA_0.566.toml")
towed"""),
        ("code", """eq = cb.statics(towed)
eq"""),
        ("code", """print(f"top tension {eq.top_tension:.1f} N (Vaz & Patel 4841 N)")
print(f"top angle   {eq.top_angle:.4f} rad (Vaz & Patel 1.140 rad)")
assert abs(eq.top_tension - 4841) / 4841 < 2e-3"""),
        ("code", """axes = eq.plot()   # shape coloured by tension"""),
        ("md", """DeLaurier's segmented cable: the mean angle and tension of equal segments."""),
        ("code", """eq.segments(4).to_dataset().to_dataframe()"""),
        ("md", """## A mooring line on the seabed

A two-point line in still water is solved in closed form (the elastic catenary); part of
the line lies on the seabed."""),
        ("code", """mooring = cb.statics(cb.load_case("../mooring_two_point_seabed.toml"))
print(mooring.solver, f"{mooring.length_on_seabed:.1f} m on the seabed")
mooring"""),
        ("code", """axes = mooring.plot()"""),
    ],
    "stability_kite.ipynb": [
        ("md", """# Stability of DeLaurier's kite, and its critical length

`cb.stability(case)` finds every root of the linearised body-and-cable equations in a
region of the complex plane (perturbations ~ exp(lambda t); a root with a positive real
part grows). The case is DeLaurier's kite (NASA CR-2021) at 30 ft/s on 1.5 ft of cable,
written in the report's units."""),
        ("code", """import cablebody as cb

kite = cb.load_case("../delaurier_kite.toml")
res = cb.stability(kite)
res"""),
        ("code", """for root in res.lateral:
    print(f"{root.growth_rate:.3f} 1/s, {root.frequency_hz:.2f} Hz, "
          f"zeta = {root.damping_ratio:.3f}")
ax = res.plot()"""),
        ("md", """## Critical length

On a long enough cable the kite loses its lateral stability. DeLaurier's theory gives
1.82 ft at 25 ft/s for this attachment; this reconstruction of his kite gives about 1.9 ft
at 30 ft/s (docs/theory/stability.md, section 8)."""),
        ("code", """critical = res.critical_length(family="lateral")
print(f"critical length {critical.value:.3f} m = {critical.value / 0.3048:.2f} ft")
critical"""),
        ("code", """lengths = ["1 ft", "1.5 ft", "2 ft", "2.5 ft", "3 ft"]
locus = cb.root_locus(kite, "cable.length", lengths)
print(locus.margins("lateral"))   # largest real part, 1/s: the sign changes near 1.9 ft
ax = locus.plot(family="lateral")"""),
    ],
    "frequency_breslin.ipynb": [
        ("md", """# Frequency response of Breslin's nylon line

`cb.frequency(case)` gives Breslin's force operators: the force of a moored cable on its
top support per unit top motion, at each angular frequency. The case is Breslin's (1974)
taut vertical nylon line, 5000 ft long with a 2000 lb pretension. Breslin found the heave
spring rate changing sign at 0.84 rad/s and the surge spring rate at 0.16 rad/s."""),
        ("code", """import numpy as np

import cablebody as cb

line = cb.load_case("../breslin_nylon_vertical.toml")
fr = cb.frequency(line, count=40)   # 40 frequencies over the case's range
print(fr.omega.shape, fr.velocity_operators.shape)"""),
        ("code", """heave_rate = fr.impedance[:, 1, 1].real   # N/m
sign_change = fr.omega[np.nonzero(np.diff(np.sign(heave_rate)))[0]]
print("heave spring rate changes sign near", np.round(sign_change, 3), "rad/s")
print("Breslin: 0.84 rad/s")"""),
        ("code", """axes = fr.plot()   # amplitude and phase of the force operators"""),
        ("code", """axes = fr.plot(kind="spring_rates")   # Breslin's Fig. 2"""),
        ("code", """cb.frequency(line, omega=[0.16, 0.84])"""),
    ],
    "transient_manoeuvre.ipynb": [
        ("md", """# A transient manoeuvre: the ship accelerates

`cb.transient(case)` integrates Vaz & Patel's linked-element model of a towed cable while
the ship changes speed. Hopland's heavy cable; the ship accelerates linearly from 0.566 to
1.235 m/s between t = 60 s and 180 s. The case file asks for 20 elements over 1200 s; 8
elements over 600 s keep this notebook to a second or two."""),
        ("code", """import cablebody as cb

case = cb.load_case("../hopland_HA_accelerating_linear.toml")
run = cb.transient(case, elements=8, end_time="600 s", output_interval="5 s")
run"""),
        ("code", """final = cb.statics(case.replace({"tow.speed": "1.235 m/s"}))
print(f"statics at the final speed: {final.top_tension:.0f} N, {final.top_angle:.3f} rad")
print(f"transient at {run.time[-1]:.0f} s:      {run.top_tension[-1]:.0f} N, "
      f"{run.top_angle[-1]:.3f} rad")
print("Vaz & Patel Table 2:          3096 N, 0.620 rad")"""),
        ("code", """axes = run.plot()   # top tension, angles and shapes"""),
        ("code", """ds = run.to_dataset()
ds["top_tension"]"""),
    ],
}


def build(cells: list[tuple[str, str]]) -> nbformat.NotebookNode:
    notebook = new_notebook(
        cells=[new_markdown_cell(text) if kind == "md" else new_code_cell(text)
               for kind, text in cells],
        metadata={
            "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
            "language_info": {"name": "python"},
        },
    )
    for index, cell in enumerate(notebook.cells):
        cell["id"] = f"cell-{index}"  # stable ids: no diff when regenerated
    return notebook


def main() -> None:
    for name, cells in NOTEBOOKS.items():
        nbformat.write(build(cells), HERE / name)


if __name__ == "__main__":
    main()
