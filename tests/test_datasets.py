"""Every result as a Dataset (issue 9, item 3): one table of units, complex values complex,
NetCDF round trips, no sentinels, results that cannot be changed.

The reference for the labels is :data:`cablebody.io.variables.VARIABLES` (or, for a sweep's
outputs and swept parameters, what the sweep declares); for the values, the result the
Dataset was built from; for a file, the Dataset that was written.
"""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import cablebody as cb
from cablebody.io import VARIABLES, read_netcdf, write_netcdf
from cablebody.io.datasets import PART, labelled_dataset
from cablebody.stability import critical_value, root_locus, stability_map
from cablebody.stability.critical import CriticalPoint
from cablebody.sweep import ANALYSES, sweep

EXAMPLES = Path(__file__).parent.parent / "examples"
KINDS = (
    "statics",
    "segments",
    "stability",
    "locus",
    "critical",
    "map",
    "frequency",
    "transient",
    "sweep",
)


# --------------------------------------------------------------------------- the results
@pytest.fixture(scope="module")
def kite():
    return cb.load_case(EXAMPLES / "delaurier_kite.toml")


@pytest.fixture(scope="module")
def results(kite) -> dict:
    towed = cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")
    statics = cb.statics(towed)
    transient_case = cb.load_case(EXAMPLES / "hopland_HA_accelerating_linear.toml").replace(
        {"simulation.elements": 5, "simulation.end_time": "100 s"}
    )
    buoy = cb.load_case(EXAMPLES / "buoy_catenary_mooring.toml")
    return {
        "statics": statics,
        "segments": statics.segments(6),
        "stability": cb.stability(kite, modes=False),
        # 3 m/s cannot hold the kite up: a failed value among good ones.
        "locus": root_locus(kite, "fluid.current", [3.0, 9.0, 12.0]),
        "critical": CriticalPoint(
            "cable.length",
            "lateral",
            0.61,
            complex(0.0, 4.2),
            True,
            np.array([0.3, 0.6, 0.9]),
            np.array([-0.5, -0.1, 0.2]),
        ),
        "map": stability_map(
            kite, ("cable.length", [0.4, 0.6]), ("fluid.current", [3.0, 9.0]), progress=False
        ),
        "frequency": cb.frequency(buoy, omega=[0.3, 0.8]),
        "transient": cb.transient(transient_case, progress=False),
        "sweep": sweep(
            towed,
            {"cable.length": ["200 m", "300 m"], "tow.speed": [0.5, 1.0]},
            outputs=["top_tension", "layback"],
            executor="serial",
            progress=False,
        ),
    }


@pytest.fixture(scope="module")
def datasets(results) -> dict:
    return {kind: result.to_dataset() for kind, result in results.items()}


def _declared(kind: str, dataset: xr.Dataset) -> dict[str, str]:
    """Name -> units of the names a Dataset declares itself (not in the table)."""
    if kind in ("locus", "critical"):
        return {"value": ""}
    declared = {path: None for path in dataset.attrs.get("parameters", "").split()}
    if kind == "sweep":
        outputs = ANALYSES[dataset.attrs["analysis"]].outputs
        declared.update(
            {name: outputs[name].units for name in dataset.data_vars if name in outputs}
        )
    return declared


# --------------------------------------------------------------------------- labels
@pytest.mark.parametrize("kind", KINDS)
def test_every_variable_and_coordinate_is_labelled_from_the_table(datasets, kind):
    dataset = datasets[kind]
    declared = _declared(kind, dataset)
    for name, variable in dataset.variables.items():
        assert {"units", "long_name"} <= set(variable.attrs), name
        if name in declared:
            if declared[name] is not None:
                assert variable.attrs["units"] == declared[name], name
            continue
        assert name in VARIABLES, f"{kind}: {name!r} is neither in VARIABLES nor declared"
        assert variable.attrs == VARIABLES[name].attrs(), name


def test_a_name_missing_from_the_table_is_an_error():
    with pytest.raises(LookupError, match=r"'peak_tension' is not in .*VARIABLES"):
        labelled_dataset({"peak_tension": ("s", [1.0])})


def test_a_declared_name_is_labelled_by_its_declaration():
    from cablebody.io import Variable

    dataset = labelled_dataset(
        {"peak_tension": ("s", [1.0])}, declared={"peak_tension": Variable("N", "peak")}
    )
    assert dataset["peak_tension"].attrs == {"units": "N", "long_name": "peak"}


@pytest.mark.parametrize(
    "name", sorted({n for a in ANALYSES.values() for n in a.outputs} & set(VARIABLES))
)
def test_a_sweep_output_named_like_a_table_variable_has_its_units(name):
    for analysis in ANALYSES.values():
        if name in analysis.outputs:
            assert analysis.outputs[name].units == VARIABLES[name].units


# --------------------------------------------------------------------------- complex values
COMPLEX = {
    "stability": ["longitudinal_growth_rate", "lateral_growth_rate"],
    "locus": ["longitudinal_growth_rate", "lateral_growth_rate"],
    "critical": ["lateral_critical_growth_rate"],
    "frequency": [
        "force_velocity",
        "force_displacement",
        "lateral_force_displacement",
        "dynamic_top_tension",
        "dynamic_tension",
        "dynamic_angle",
        "rao",
        "top_tension_per_wave",
    ],
}


@pytest.mark.parametrize("kind", KINDS)
def test_complex_values_are_complex_in_memory_and_not_split(datasets, kind):
    dataset = datasets[kind]
    for name in COMPLEX.get(kind, []):
        assert dataset[name].dtype == np.complex128, name
    assert PART not in dataset.dims
    assert not [n for n in dataset.variables if str(n).endswith(("_real", "_imag"))]


def test_frequency_dataset_holds_the_result_complex(results, datasets):
    result, dataset = results["frequency"], datasets["frequency"]
    np.testing.assert_array_equal(dataset["force_velocity"].values, result.velocity_operators)
    np.testing.assert_array_equal(dataset["rao"].values, result.buoy.rao)
    np.testing.assert_array_equal(dataset["dynamic_tension"].values, result.cable.tension)


def test_stability_dataset_holds_the_roots(results, datasets):
    roots = results["stability"].lateral.growth_rates
    values = datasets["stability"]["lateral_growth_rate"].values
    np.testing.assert_array_equal(values[: len(roots)], roots)
    assert np.isnan(values[len(roots) :].real).all() and np.isnan(values[len(roots) :].imag).all()


def test_a_failed_locus_value_is_nan_with_its_message(results, datasets):
    dataset = datasets["locus"]
    assert "nothing holds the cable up" in str(dataset["error"].values[0])
    growth = dataset["lateral_growth_rate"].values[0]
    assert np.isnan(growth.real).all() and np.isnan(growth.imag).all()
    assert np.isnan(dataset["lateral_margin"].values[0])
    np.testing.assert_array_equal(
        dataset["lateral_margin"].values[1:], results["locus"].margins("lateral")[1:]
    )


# --------------------------------------------------------------------------- files
@pytest.mark.parametrize("kind", KINDS)
def test_netcdf_round_trip_restores_the_dataset_bit_for_bit(datasets, kind, tmp_path):
    dataset = datasets[kind]
    back = read_netcdf(write_netcdf(dataset, tmp_path / f"{kind}.nc"))
    xr.testing.assert_identical(back, dataset)
    for name, variable in dataset.data_vars.items():
        if variable.dtype.kind in "fc":
            assert back[name].dtype == variable.dtype, name
            assert back[name].values.tobytes() == variable.values.tobytes(), name


@pytest.mark.parametrize("kind", sorted(COMPLEX))
def test_the_file_stores_complex_variables_as_real_and_imaginary_parts(datasets, kind, tmp_path):
    dataset = datasets[kind]
    path = write_netcdf(dataset, tmp_path / f"{kind}.nc")
    with xr.open_dataset(path, engine="scipy") as raw:
        for name in COMPLEX[kind]:
            assert raw[name].dims == (*dataset[name].dims, PART)
            np.testing.assert_array_equal(raw[name].sel(part="real"), dataset[name].values.real)
            np.testing.assert_array_equal(raw[name].sel(part="imag"), dataset[name].values.imag)


# --------------------------------------------------------------------------- no sentinels
def _numbers(dataset: xr.Dataset):
    for name, variable in dataset.variables.items():
        if variable.dtype.kind in "fc":
            yield name, np.asarray(variable.values).ravel()
    for key, value in dataset.attrs.items():
        if isinstance(value, (int, float, np.ndarray, list)) and not isinstance(value, bool):
            array = np.asarray(value)
            if array.dtype.kind in "fic":
                yield key, array.ravel()


@pytest.mark.parametrize("kind", KINDS)
def test_no_minus_one_stands_for_a_missing_value(datasets, kind):
    for name, values in _numbers(datasets[kind]):
        assert not np.any(values == -1), name


def test_missing_natural_frequencies_are_nan(results):
    result = dataclasses.replace(
        results["frequency"],
        natural_frequencies=np.array([math.nan, 1.5, 2.5]),
        heave_natural_frequency=None,
    )
    attrs = result.to_dataset().attrs
    assert np.isnan(attrs["natural_frequencies"][0])
    np.testing.assert_array_equal(attrs["natural_frequencies"][1:], [1.5, 2.5])
    assert math.isnan(attrs["heave_natural_frequency"])


def test_a_critical_point_without_a_crossing_is_nan():
    point = CriticalPoint(
        "cable.length",
        "lateral",
        None,
        None,
        False,
        np.array([0.3, 0.6]),
        np.array([-0.5, -0.1]),
        ("stable",),
    )
    dataset = point.to_dataset()
    assert math.isnan(dataset.attrs["critical_value"])
    assert math.isnan(dataset.attrs["critical_frequency_hz"])
    root = complex(dataset["lateral_critical_growth_rate"].values)
    assert math.isnan(root.real) and math.isnan(root.imag)


def test_critical_point_dataset_holds_the_samples(datasets, results):
    dataset, point = datasets["critical"], results["critical"]
    np.testing.assert_array_equal(dataset["value"].values, point.values)
    np.testing.assert_array_equal(dataset["lateral_margin"].values, point.margins)
    assert dataset.attrs["critical_value"] == point.value
    assert complex(dataset["lateral_critical_growth_rate"].values) == point.growth_rate
    assert dataset["value"].attrs["long_name"].startswith("cable.length")


def test_critical_value_result_gives_a_dataset(kite):
    """A real critical point (DeLaurier's kite over its length, a coarse bracket)."""
    point = critical_value(kite, "cable.length", (0.3, 3.0), points=4)
    dataset = point.to_dataset()
    assert dataset.sizes == {"value": 4}
    np.testing.assert_array_equal(dataset["lateral_margin"].values, point.margins)


# --------------------------------------------------------------------------- values
ARRAY_FIELDS = [
    ("statics", "x"),
    ("statics", "tension"),
    ("statics", "arc_length"),
    ("segments", "mean_tension"),
    ("critical", "margins"),
    ("critical", "values"),
    ("locus", "values"),
    ("frequency", "natural_frequencies"),
    ("frequency", "cable.impedance"),
    ("frequency", "cable.omega"),
    ("frequency", "buoy.rao"),
    ("transient", "time"),
    ("transient", "tension"),
    ("transient", "x"),
]


def _field(result, path: str):
    for key in path.split("."):
        result = getattr(result, key)
    return result


@pytest.mark.parametrize(("kind", "path"), ARRAY_FIELDS)
def test_result_arrays_are_read_only(results, kind, path):
    array = _field(results[kind], path)
    assert isinstance(array, np.ndarray) and not array.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        array[(0,) * array.ndim] = 0.0


def test_mode_shapes_are_read_only(kite):
    root = cb.stability(kite).lateral[0]
    with pytest.raises(ValueError, match="read-only"):
        root.mode.body[0] = 0.0


def test_building_a_result_does_not_freeze_or_share_the_arrays_given(results):
    statics = results["statics"]
    samples = np.vstack([statics.x, statics.z, statics.tension, statics.angle])
    rebuilt = dataclasses.replace(statics, samples=samples)
    assert samples.flags.writeable and not rebuilt.x.flags.writeable
    samples[0, 0] += 1.0  # the caller's array changes; the result does not
    assert rebuilt.x[0] == statics.x[0]


@pytest.mark.parametrize("kind", KINDS)
def test_the_dataset_of_a_result_is_a_writable_copy(results, datasets, kind):
    dataset = results[kind].to_dataset()
    name = next(n for n, v in dataset.data_vars.items() if v.dtype.kind in "fc")
    before = datasets[kind][name].values.copy()
    dataset[name].values[...] = 0.0
    np.testing.assert_array_equal(results[kind].to_dataset()[name].values, before)


@pytest.mark.parametrize("kind", ["sweep", "map"])
def test_grid_results_read_like_their_dataset(results, kind):
    result = results[kind]
    name = "top_tension" if kind == "sweep" else "margin_lateral"
    np.testing.assert_array_equal(result[name].values, result.dataset[name].values)
    assert name in result
    with pytest.raises(ValueError, match="read-only"):
        result[name].values[0, 0] = 0.0
    summary = result.summary()
    json.dumps(summary)
    assert summary["dims"] == list(result.parameters)
    assert summary["sizes"] == dict(zip(result.parameters, result[name].shape, strict=True))
    assert summary["failed"] == sum(bool(e) for e in np.ravel(result["error"].values))
    assert summary["failed"] == sum(summary["failures"].values())


def test_the_map_records_the_point_that_cannot_fly(results):
    summary = results["map"].summary()
    assert summary["failed"] == 2  # 3 m/s at both lengths
    (message,) = summary["failures"]
    assert "nothing holds the cable up" in message


def test_importing_cablebody_does_not_import_xarray():
    code = (
        "import sys, cablebody, cablebody.io, cablebody.sweep, cablebody.stability\n"
        "assert 'xarray' not in sys.modules, 'xarray imported'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
