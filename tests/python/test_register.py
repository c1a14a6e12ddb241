"""radreg.register against `radreg register --json` on the same files, from reports of the
independent generator (tests/python/independent.py), and the inputs it takes."""
from __future__ import annotations

import numpy as np
import pytest

import independent
import radreg
from conftest import assert_same_document, run_json

SEED = 20261225


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("register")
    sites = independent.network(3)
    cols, truth = independent.reports(sites, SEED)
    independent.write_csv(d / "reports.csv", cols)
    independent.write_csv(d / "unlabelled.csv", cols, labels=False)
    independent.write_sites(d / "sites.json", sites)
    return d, sites, truth


def load_csv(path) -> dict:
    """The CSV loaded with numpy alone, as an analyst would."""
    t = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="ascii")
    return {name: t[name] for name in t.dtype.names}


@pytest.mark.parametrize("estimator", ["pseudo", "dynamic"])
def test_equals_the_cli_on_the_same_file(files, cli, estimator):
    d, _, _ = files
    doc = run_json(cli, "register", "--sites", d / "sites.json", d / "reports.csv", "--json",
                   "--estimator", estimator)
    result = radreg.register(radreg.load_sites(d / "sites.json"), load_csv(d / "reports.csv"),
                             estimator=estimator)
    assert_same_document(result.to_dict(), doc)
    assert result.to_dict()["intake"]["received"] == 3 * 120 * 8


def test_equals_the_cli_with_estimated_association(files, cli):
    d, _, _ = files
    doc = run_json(cli, "register", "--sites", d / "sites.json", d / "unlabelled.csv", "--json")
    result = radreg.register(d / "sites.json", load_csv(d / "unlabelled.csv"))
    assert result.to_dict()["association"] == doc["association"]
    assert_same_document(result.to_dict(), doc)


def test_the_estimate_is_within_its_sigma_of_the_truth(files):
    # One run, a fixed seed: each component's error within 5 sigma (a false alarm has
    # probability about 6 x 6e-7).
    d, sites, truth = files
    result = radreg.register(sites, load_csv(d / "reports.csv"))
    assert result.status == "observable"
    for rid in ("R2", "R3"):
        for key, value in result.estimate[rid].items():
            z = (value - truth[rid][key]) / result.sigma[rid][key]
            assert abs(z) < 5.0, f"seed {SEED}: {rid} {key}: z = {z:.2f}"


def test_structured_arrays_dicts_and_string_labels_give_the_same_document(files):
    d, sites, _ = files
    cols = load_csv(d / "reports.csv")
    want = radreg.register(sites, cols).to_dict()
    table = np.zeros(len(cols["time_s"]), dtype=[("time_s", "f8"), ("radar", "U3"),
                                                  ("range_m", "f8"), ("azimuth_deg", "f8"),
                                                  ("elevation_deg", "f8"), ("target", "i8")])
    for name in table.dtype.names:
        table[name] = cols[name]
    assert radreg.register(sites, table).to_dict() == want
    # The same columns as Python lists, bytes, objects; the labels as text.
    alt = {k: v.tolist() for k, v in cols.items()}
    alt["radar"] = np.asarray(cols["radar"], dtype="S3")
    alt["target"] = np.asarray([str(t) for t in cols["target"]], dtype=object)
    assert radreg.register(sites, alt).to_dict() == want


def test_result_views_follow_the_document(files):
    d, sites, _ = files
    r = radreg.register(sites, load_csv(d / "reports.csv"))
    doc = r.to_dict()
    assert r.radars == ["R1", "R2", "R3"]
    assert r.estimate["R2"] == doc["radars"][1]["estimate"]
    assert r.applied["R2"]["range"] is True
    assert r.components == doc["covariance"][0]["components"]
    cov = r.covariance
    assert np.array_equal(cov, np.asarray(doc["covariance"][0]["matrix"]))
    i = r.components.index("R2.range_m")
    assert np.sqrt(cov[i, i]) == pytest.approx(r.sigma["R2"]["range_m"], rel=1e-12)
    assert r.intake["received"] == len(load_csv(d / "reports.csv")["time_s"])
    assert "R2" in repr(r)


def test_float64_columns_are_not_copied(files):
    # numpy's allocations are traced by tracemalloc; radreg's own (C++) are not. A copy of a
    # float64 column of 2880 values (23 kB) would show; the documents (a few kB) do.
    import tracemalloc
    d, sites, _ = files
    cols = load_csv(d / "reports.csv")
    big = {k: np.tile(v, 50) for k, v in cols.items()}  # 144000 rows, 1.1 MB a column
    big["time_s"] = np.repeat(np.arange(len(big["time_s"]) // 24, dtype=float), 24)
    tracemalloc.start()
    radreg.register(sites, big)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 0.25 * big["range_m"].nbytes, f"peak {peak} bytes"
