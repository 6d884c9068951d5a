"""Datasets, NetCDF files, embedded cases and plots of statics results.

Most tests use a StaticsResult built by hand from a straight-line profile (Vaz & Patel's
stationary towed cable: straight at the critical angle, tension growing linearly from the
free end), so that what comes out of the I/O layer can be compared with what was put in,
exactly.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import xarray as xr
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.io.datasets import cablebody_version, read_netcdf, write_netcdf
from cablebody.io.embedded import embedded_case, embedded_case_names, embedded_case_text
from cablebody.io.statics import statics_dataset
from cablebody.plotting.statics import end_names, plot_shape, plot_statics, plot_tension
from cablebody.statics.result import StaticsResult

from conftest import EXAMPLES

ANGLE = 1.14  # rad, about Vaz & Patel's HA cable at 0.566 m/s (Table 2)


def straight_result(case: cb.Case, angle: float = ANGLE, points: int = 11) -> StaticsResult:
    """A straight towed cable at ``angle``, top at the origin, free end at s = 0."""
    length = case.cable.length
    wet = case.cable.properties(case.fluid.density, case.fluid.gravity).weight_in_fluid

    def profile(s):
        s = np.asarray(s, float)
        return np.vstack(
            [
                (s - length) * math.cos(angle),
                (s - length) * math.sin(angle),
                wet * math.sin(angle) * s,
                np.full_like(s, angle),
            ]
        )

    s = np.linspace(0.0, length, points)
    samples = profile(s)
    return StaticsResult(
        case=case,
        ends=samples[:, [0, -1]],
        samples=samples,
        length_on_seabed=0.0,
        solver="by hand",
        iterations=3,
        residual=1.5e-11,
        profile=profile,
    )


@pytest.fixture(scope="module")
def towed_case() -> cb.Case:
    return cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")


@pytest.fixture(scope="module")
def result(towed_case) -> StaticsResult:
    return straight_result(towed_case)


# ----------------------------------------------------------------------------- datasets
@pytest.mark.parametrize(
    ("name", "units"),
    [("x", "m"), ("z", "m"), ("tension", "N"), ("wall_tension", "N"), ("angle", "rad")],
)
def test_dataset_variables_hold_the_result(result, name, units):
    ds = statics_dataset(result)
    assert ds[name].dims == ("s",)
    assert ds[name].attrs["units"] == units
    assert ds[name].attrs["long_name"]
    expected = result.wall_tension if name == "wall_tension" else getattr(result, name)
    np.testing.assert_array_equal(ds[name].values, expected)


def test_dataset_arc_length_coordinate(result):
    ds = statics_dataset(result)
    np.testing.assert_array_equal(ds["s"].values, result.arc_length)
    assert ds["s"].attrs["units"] == "m"
    assert ds.sizes == {"s": 11, "joint": 0}  # a uniform line: no joints


def test_dataset_global_attributes_say_what_it_is(result):
    ds = statics_dataset(result)
    for key, value in result.summary().items():
        assert ds.attrs[key] == value
    assert ds.attrs["configuration"] == "towed"
    assert ds.attrs["solver"] == "by hand"
    assert ds.attrs["iterations"] == 3
    assert ds.attrs["residual"] == 1.5e-11
    assert ds.attrs["cablebody_version"] == cablebody_version() != "unknown"
    assert "arc length" in ds.attrs["conventions"]


def test_dataset_case_attribute_rebuilds_the_case(result):
    rebuilt = case_from_dict(json.loads(statics_dataset(result).attrs["case"]))
    assert rebuilt == result.case


def test_wall_tension_differs_from_effective_by_the_hydrostatic_term(result):
    """T_wall = T_e + rho g A z (free surface at z = 0): 1025 * 9.81 * A * z."""
    ds = statics_dataset(result)
    area = math.pi * 0.0332**2 / 4
    np.testing.assert_allclose(
        ds["wall_tension"] - ds["tension"], 1025.0 * 9.81 * area * ds["z"], rtol=1e-12
    )


def test_netcdf_round_trip(result, tmp_path):
    ds = statics_dataset(result)
    path = write_netcdf(ds, tmp_path / "towed.nc")
    back = xr.load_dataset(path)
    xr.testing.assert_identical(back, ds)
    assert back.attrs["top_tension"] == result.top_tension
    assert case_from_dict(json.loads(back.attrs["case"])) == result.case


def test_netcdf_round_trip_with_seabed(tmp_path):
    case = cb.load_case(EXAMPLES / "mooring_two_point_seabed.toml")
    solved = cb.statics(case)
    back = xr.load_dataset(write_netcdf(statics_dataset(solved), tmp_path / "moor.nc"))
    assert back.attrs["length_on_seabed"] == solved.length_on_seabed > 0
    np.testing.assert_array_equal(back["tension"].values, solved.tension)


def test_netcdf_splits_complex_variables_and_reads_them_back(tmp_path):
    values = np.array([1 + 2j, complex(3.0, -np.inf), complex(np.nan, 0.1), -0.0 - 0.0j])
    ds = xr.Dataset({"impedance": ("omega", values, {"units": "N/m"})})
    path = write_netcdf(ds, tmp_path / "complex.nc")
    raw = xr.load_dataset(path, engine="scipy")
    assert raw["impedance"].dims == ("omega", "part") and raw["impedance"].dtype == float
    back = read_netcdf(path)
    assert back["impedance"].dtype == complex and "part" not in back.dims
    # Bit for bit, infinities, NaN and signed zeros included.
    assert back["impedance"].values.tobytes() == values.tobytes()
    assert back["impedance"].attrs == {"units": "N/m"}


def test_netcdf_refuses_a_complex_attribute(tmp_path):
    ds = xr.Dataset({"x": ("s", [1.0])}, attrs={"root": 1 + 2j})
    with pytest.raises(TypeError, match=r"attribute 'root'.*complex"):
        write_netcdf(ds, tmp_path / "complex.nc")
    assert not (tmp_path / "complex.nc").exists()


def test_to_dataset_method_is_the_same(result):
    xr.testing.assert_identical(result.to_dataset(), statics_dataset(result))


# ----------------------------------------------------------------------------- embedded
def test_embedded_cases_are_there():
    names = embedded_case_names()
    assert {"hopland_LA_0.463", "hopland_LA_1.286", "hopland_HA_0.566", "hopland_HA_1.235"} <= set(
        names
    )
    assert len(names) >= 9


@pytest.mark.parametrize("name", embedded_case_names())
def test_embedded_case_is_the_example_of_the_same_name(name):
    """Each embedded case is also in examples/ (run by test_examples), identical."""
    assert embedded_case_text(name) == (EXAMPLES / f"{name}.toml").read_text(encoding="utf-8")
    assert embedded_case(name) == cb.load_case(EXAMPLES / f"{name}.toml")


def test_unknown_embedded_case_lists_the_known_ones():
    with pytest.raises(cb.CaseError, match=r"no embedded case 'nope'.*hopland_HA_0\.566"):
        embedded_case("nope")


# ----------------------------------------------------------------------------- plots
def test_plot_shape_colours_the_cable_by_tension(result):
    ax = plot_shape(result, ax=Figure().add_subplot())
    (lines,) = [c for c in ax.collections if isinstance(c, LineCollection)]
    segments = lines.get_segments()
    assert len(segments) == len(result.x) - 1
    first = [[result.x[0], result.z[0]], [result.x[1], result.z[1]]]
    np.testing.assert_allclose(segments[0], first)
    np.testing.assert_allclose(lines.get_array(), 0.5 * (result.tension[:-1] + result.tension[1:]))
    assert lines.norm.vmin == result.tension.min() and lines.norm.vmax == result.tension.max()
    assert ax.get_aspect() == 1.0
    labels = [text.get_text() for text in ax.get_legend().get_texts()]
    assert labels == ["free surface", "free end", "towing point"]  # in water: the surface


def test_plot_shape_draws_the_seabed_at_the_anchor_depth():
    case = cb.load_case(EXAMPLES / "mooring_two_point_seabed.toml")
    ax = plot_shape(cb.statics(case), ax=Figure().add_subplot())
    (seabed,) = [line for line in ax.get_lines() if line.get_label() == "seabed"]
    assert set(seabed.get_ydata()) == {-80.0}


def test_plot_shape_without_seabed_draws_none(result):
    ax = plot_shape(result, ax=Figure().add_subplot())
    assert [line for line in ax.get_lines() if line.get_label() == "seabed"] == []


def test_plot_shape_makes_its_own_axes(result):
    import matplotlib.pyplot as plt

    ax = plot_shape(result)
    try:
        assert ax.figure is plt.gcf()
    finally:
        plt.close(ax.figure)


def test_plot_tension_draws_tension_and_angle_in_degrees(result):
    figure = Figure()
    tension_ax, angle_ax = plot_tension(result, ax=figure.subplots(2, 1))
    effective, wall, _ = tension_ax.get_lines()  # and the zero line
    np.testing.assert_array_equal(effective.get_xdata(), result.arc_length)
    np.testing.assert_array_equal(effective.get_ydata(), result.tension)
    np.testing.assert_array_equal(wall.get_ydata(), result.wall_tension)
    (angle,) = angle_ax.get_lines()
    np.testing.assert_allclose(angle.get_ydata(), math.degrees(ANGLE), rtol=1e-12)


@pytest.mark.parametrize(
    ("example", "ends"),
    [
        ("hopland_HA_0.566", ("towing point", "free end")),
        ("towed_body", ("towing point", "towed body")),
        ("kite_tethered", ("body", "anchor")),
        ("chain_catenary", ("fairlead", "anchor")),
    ],
)
def test_end_names(example, ends):
    assert end_names(straight_result(cb.load_case(EXAMPLES / f"{example}.toml"))) == ends


def test_statics_figure_writes_a_png(result, tmp_path):
    path = tmp_path / "shape.png"
    figure = Figure()
    plot_statics(result, ax=figure, title="HA at 0.566 m/s")
    assert len(figure.axes) == 4  # shape, its colour bar, tension, angle
    figure.savefig(path)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plot_method_draws_the_shape(result):
    ax = result.plot(ax=Figure().add_subplot(), colorbar=False)
    (lines,) = [c for c in ax.collections if isinstance(c, LineCollection)]
    np.testing.assert_allclose(lines.get_array(), 0.5 * (result.tension[:-1] + result.tension[1:]))
    assert len(ax.figure.axes) == 1  # no colour bar asked for
