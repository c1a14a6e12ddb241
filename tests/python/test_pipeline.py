"""radreg.Pipeline: reports added as they come, and its saved state's round trips."""
from __future__ import annotations

import json

import numpy as np
import pytest

import independent
import radreg
from conftest import assert_same_document, run_json

SEED = 77


@pytest.fixture(scope="module")
def data():
    sites = independent.network(3)
    cols, _ = independent.reports(sites, SEED, scans=80)
    return sites, cols


def part(cols: dict, lo: int, hi: int) -> dict:
    return {k: v[lo:hi] for k, v in cols.items()}


def test_adding_in_parts_equals_adding_at_once(data):
    sites, cols = data
    whole = radreg.Pipeline(sites, estimator="dynamic")
    whole.add(cols)
    parts = radreg.Pipeline(sites, estimator="dynamic")
    n = len(cols["time_s"])
    for lo in range(0, n, n // 7 + 1):  # cuts inside a scan time too
        parts.add(part(cols, lo, min(n, lo + n // 7 + 1)))
    assert parts.finish().to_dict() == whole.finish().to_dict()


@pytest.mark.parametrize("estimator", ["pseudo", "dynamic"])
def test_a_restored_state_continues_as_the_run_itself(data, estimator, tmp_path):
    sites, cols = data
    half = len(cols["time_s"]) // 2
    run = radreg.Pipeline(sites, estimator=estimator)
    run.add(part(cols, 0, half))
    state = run.state()
    json.dumps(state)  # a plain document
    (tmp_path / "state.json").write_text(json.dumps(state))
    for given in (state, json.dumps(state), tmp_path / "state.json"):
        resumed = radreg.Pipeline(sites, estimator=estimator, state=given)
        # The estimate is the saved one; the network checks' statistics are computed again
        # from the saved sums (rounding: 3e-12 relative seen).
        assert resumed.estimate().estimate == run.estimate().estimate
        assert_same_document(resumed.estimate().to_dict(), run.estimate().to_dict(), rel=1e-9)
        later = radreg.Pipeline(sites, estimator=estimator)
        later.restore(given)
        assert later.state() == state
    rest = part(cols, half, len(cols["time_s"]))
    run.add(rest)
    resumed = radreg.Pipeline(sites, estimator=estimator, state=state)
    resumed.add(rest)
    assert_same_document(resumed.finish().to_dict(), run.finish().to_dict(), rel=1e-9)


def test_a_state_of_the_cli_resumes_in_python(data, cli, tmp_path):
    sites, cols = data
    half = len(cols["time_s"]) // 2
    independent.write_sites(tmp_path / "sites.json", sites)
    independent.write_csv(tmp_path / "a.csv", part(cols, 0, half))
    run_json(cli, "register", "--sites", tmp_path / "sites.json", tmp_path / "a.csv", "--json",
             "--estimator", "dynamic", "--follow", "1000", "--state-out", tmp_path / "s.json")
    p = radreg.Pipeline(sites, estimator="dynamic", state=tmp_path / "s.json")
    assert p.time == pytest.approx(float(cols["time_s"][half - 1]))
    assert p.estimate().intake["received"] == half


def test_reports_before_the_decided_time_are_counted_not_lost(data):
    sites, cols = data
    p = radreg.Pipeline(sites)
    n = len(cols["time_s"])
    p.add(part(cols, n // 2, n))
    p.add(part(cols, 0, n // 2))  # older than everything decided
    intake = p.finish().intake
    assert intake["received"] == n
    assert intake["rejected_out_of_order"] >= n // 2 - 3 * 8  # one scan time may be taken


def test_a_state_of_other_sites_is_refused(data):
    sites, cols = data
    p = radreg.Pipeline(sites)
    p.add(cols)
    other = independent.network(4)
    with pytest.raises(radreg.InputError) as e:
        radreg.Pipeline(other, state=p.state())
    assert e.value.field == "state"


def test_an_unlabelled_pipeline_ignores_a_target_column(data):
    sites, cols = data
    with_labels = radreg.Pipeline(sites, labelled=False)
    with_labels.add(cols)
    without = radreg.Pipeline(sites, labelled=False)
    without.add({k: v for k, v in cols.items() if k != "target"})
    assert with_labels.finish().to_dict() == without.finish().to_dict()
    labelled = radreg.Pipeline(sites)
    with pytest.raises(radreg.InputError) as e:
        labelled.add({k: v for k, v in cols.items() if k != "target"})
    assert e.value.field == "target"
