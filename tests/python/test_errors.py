"""Every bad input to the module is a radreg.InputError (a ValueError) naming its field and
the value."""
from __future__ import annotations

import numpy as np
import pytest

import independent
import radreg

SITES = independent.network(2)


def table(n: int = 4) -> dict:
    return {"time_s": np.arange(n, dtype=float), "radar": np.array(["R1", "R2"] * (n // 2)),
            "range_m": np.full(n, 50000.0), "azimuth_deg": np.full(n, 10.0),
            "elevation_deg": np.full(n, 2.0), "target": np.zeros(n, dtype=np.int64)}


def error_of(call) -> radreg.InputError:
    with pytest.raises(radreg.InputError) as e:
        call()
    assert isinstance(e.value, ValueError)
    return e.value


def with_(**columns) -> dict:
    t = table()
    for k, v in columns.items():
        if v is None:
            del t[k]
        else:
            t[k] = v
    return t


@pytest.mark.parametrize("columns,field,text", [
    (dict(azimuth_deg=np.array([10.0, 400.0, 10.0, 10.0])), "azimuth_deg",
     "reports[1]: azimuth_deg: must be within +-360 deg, got 400"),
    (dict(time_s=np.array([0.0, np.nan, 2.0, 3.0])), "time_s",
     "reports[1]: time_s: must be finite, got nan"),
    (dict(time_s=np.array([4.0, 1.0, 2.0, 3.0])), "time_s",
     "reports[2]: time_s: is before radar R1's previous report (4)"),
    (dict(range_m=np.full(4, np.inf)), "range_m", "reports[0]: range_m: must be finite, got inf"),
    (dict(elevation_deg=np.array([2.0, 2.0, 200.0, 2.0])), "elevation_deg",
     "reports[2]: elevation_deg: must be within +-180 deg, got 200"),
    (dict(elevation_deg=np.array([2.0, np.nan, 2.0, 2.0])), "elevation_deg",
     "reports[1]: elevation_deg: is empty; a number is required"),
    (dict(height_m=np.full(4, 100.0)), "height_m",
     "reports[0]: height_m: must be empty (NaN): radar R1 measures elevation, got 100"),
    (dict(radar=np.array(["R1", "R9", "R1", "R2"])), "radar",
     "reports[1]: radar: is not a radar of the sites file (R1, R2), got 'R9'"),
    (dict(radar=np.array([1, 2, 1, 2])), "radar", "radar: must be the radars' ids (strings)"),
    (dict(range_m=np.array(["a", "b", "c", "d"])), "range_m", "range_m: must be numbers"),
    (dict(range_m=np.zeros(3)), "range_m", "range_m: has 3 values, the columns before it 4"),
    (dict(range_m=np.zeros((4, 1))), "range_m", "range_m: must be one-dimensional"),
    (dict(range_m=None), "range_m", "reports: range_m: the reports have no range_m column"),
    (dict(speed=np.zeros(4)), "speed", "reports: speed: unknown column"),
    (dict(target=np.array([0.0, 1.5, 0.0, 0.0])), "target",
     "reports[1]: target: must be a whole number >= 0 or NaN (unknown), got 1.5"),
    (dict(target=np.array(["a", "b\x01", "a", "a"], dtype=object)), "target",
     "target: holds a control character"),
    (dict(target=np.array([1, None, 2.5, 1], dtype=object)), "target",
     "target: must be strings, got 2.5 at reports[2]"),
])
def test_bad_reports_name_the_row_column_and_value(columns, field, text):
    e = error_of(lambda: radreg.register(SITES, with_(**columns)))
    assert e.field == field
    assert text in str(e)


@pytest.mark.parametrize("kwargs,field,text", [
    (dict(estimator="kalman"), "estimator", "kalman"),
    (dict(association="psychic"), "association", "psychic"),
    (dict(fusion="best"), "fusion", "best"),
    (dict(time_stamps="sometimes"), "time_stamps", "sometimes"),
    (dict(checks="maybe"), "checks", "must be auto, on or off, got 'maybe'"),
    (dict(process_noise=2.0), "process_noise", "only the dynamic estimator"),
    (dict(estimator="dynamic", process_noise=-1.0), "process_noise", "got -1"),
    (dict(window_s=-5.0), "window_s", "-5"),
    (dict(prior={"format": "nonsense"}), "prior", "prior"),
    (dict(prior="/nonexistent/state.json"), "prior", "cannot read the state file"),
])
def test_bad_arguments_name_the_argument(kwargs, field, text):
    e = error_of(lambda: radreg.register(SITES, table(), **kwargs))
    assert e.field == field, str(e)
    assert text in str(e)


def test_labels_asked_for_without_a_target_column():
    e = error_of(lambda: radreg.register(SITES, with_(target=None), association="labels"))
    assert e.field == "association"


def test_bad_sites_and_scenarios_name_the_field(tmp_path):
    e = error_of(lambda: radreg.Sites({"radars": [{"id": "R1", "position_m": [0, 0]}]}))
    assert "position_m" in str(e)
    e = error_of(lambda: radreg.register({"radars": SITES["radars"][1:]}, table()))
    assert e.field == "sites" and "at least 2 radars" in str(e)
    e = error_of(lambda: radreg.load_sites(tmp_path / "missing.yaml"))
    assert "missing.yaml" in str(e)
    e = error_of(lambda: radreg.register(42, table()))
    assert e.field == "sites"
    e = error_of(lambda: radreg.register(SITES, [1, 2, 3]))
    assert e.field == "reports"
    e = error_of(lambda: radreg.bound({"name": "x", "radars": []}))
    assert e.field == "period_s" and "period_s: is required" in str(e)
    e = error_of(lambda: radreg.simulate({"name": "x"}))
    assert str(e)


def test_bad_run_options_name_the_option(scenarios):
    sc = scenarios / "paper-4.2-L5km.yaml"
    assert error_of(lambda: radreg.run(sc, runs=0)).field == "runs"
    assert error_of(lambda: radreg.run(sc, seed=-1)).field == "seed"
    assert error_of(lambda: radreg.run(sc, seed=2 ** 64)).field == "seed"
    assert error_of(lambda: radreg.run(sc, jacobian="exactish")).field == "jacobian"
    assert error_of(lambda: radreg.run(sc, association="oracle")).field == "association"
    assert error_of(lambda: radreg.simulate(sc, seed=-3)).field == "seed"


def test_random_tables_end_in_input_errors_or_results():
    # Arrays of random bytes viewed as every kind a column may be given as (text with any code
    # point, bytes, float64 with any bits, integers): radreg either registers them or raises
    # InputError, never anything else. Seeded; the seed and the case are printed on failure.
    seed = 31337
    rng = np.random.default_rng(seed)
    kinds = ["<U3", "S3", "<f8", "<i8", "<i4", "<f4", "?", "O"]
    for case in range(2000):
        n = int(rng.integers(0, 6))
        t = table(4) if n == 4 else {k: v[:0] for k, v in table(4).items()} if n == 0 else {}
        for name in rng.choice(["time_s", "radar", "range_m", "azimuth_deg", "elevation_deg",
                                "height_m", "flight_level", "target"], size=3, replace=False):
            kind = kinds[int(rng.integers(len(kinds)))]
            if kind == "O":
                t[name] = np.array([None, 1, "R1", 2.5][:max(n, 1)], dtype=object)
            else:
                itemsize = np.dtype(kind).itemsize
                raw = rng.integers(0, 256, size=max(n, 1) * itemsize, dtype=np.uint8)
                t[name] = raw.view(kind)
        try:
            radreg.register(SITES, t)
        except radreg.InputError:
            pass
        except Exception as e:  # noqa: BLE001
            raise AssertionError(f"seed {seed} case {case}: {type(e).__name__}: {e}") from e
