"""radreg.simulate, run and bound against `radreg simulate`, `run --json` and `bound --json`."""
from __future__ import annotations

import numpy as np
import pytest

import radreg
from conftest import assert_same_document, run_json


@pytest.mark.parametrize("name,labels", [("paper-4.2-L5km.yaml", True),
                                         ("network-4-short.yaml", False),
                                         ("ssr-3-flight-levels.yaml", True)])
def test_simulate_gives_the_reports_radreg_simulate_writes(cli, scenarios, tmp_path, name,
                                                           labels):
    sc = scenarios / name
    args = ["simulate", sc, "--reports", tmp_path / "r.csv", "--seed", "5"]
    import subprocess
    done = subprocess.run([cli, *map(str, args + (["--labels"] if labels else []))],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    written = radreg.read_reports(tmp_path / "r.csv", sc)
    sim = radreg.simulate(sc, seed=5, labels=labels)
    assert list(sim.reports) == list(written)
    for k in written:
        if written[k].dtype.kind == "f":
            np.testing.assert_array_equal(sim.reports[k], written[k], err_msg=k)
        else:
            assert (sim.reports[k] == written[k]).all(), k
    assert len(sim.truth["target"]) == len(written["time_s"])
    assert [r["id"] for r in sim.truth["radars"]][:2] == radreg.load_sites(sc).ids[:2]


def test_simulated_truth_is_the_scenarios_bias(scenarios):
    truth = radreg.simulate(scenarios / "paper-4.2-L5km.yaml").truth
    assert truth["radars"][1]["bias"] == {"range_m": 50.0, "azimuth_deg": -0.3,
                                          "elevation_deg": 0.3}


def test_run_equals_the_cli(cli, scenarios):
    sc = scenarios / "paper-4.2-L5km.yaml"
    doc = run_json(cli, "run", sc, "--runs", "6", "--seed", "3", "--json",
                   "--association", "truth")
    assert_same_document(radreg.run(sc, runs=6, seed=3, association="truth"), doc)


def test_run_is_the_same_on_one_and_two_threads(scenarios):
    sc = scenarios / "network-4-short.yaml"
    one = radreg.run(sc, runs=4, seed=9, threads=1, association="truth")
    two = radreg.run(sc, runs=4, seed=9, threads=2, association="truth")
    assert one == two


def test_bound_equals_the_cli(cli, scenarios):
    for name in ("paper-4.2-L5km.yaml", "ssr-3-flight-levels.yaml"):
        sc = scenarios / name
        assert_same_document(radreg.bound(sc), run_json(cli, "bound", sc, "--json"))


def test_a_scenario_as_a_dict(scenarios):
    import yaml_free_scenario as s
    assert radreg.bound(s.SCENARIO)["scenario"] == "dict-scenario"
    sim = radreg.simulate(s.SCENARIO, labels=True)
    r = radreg.register(s.SCENARIO, sim.reports)
    assert r.status == "observable"
