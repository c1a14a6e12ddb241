"""radreg: registration of radar networks.

Estimates each radar's systematic errors (range, azimuth and elevation biases, range gains,
clock offsets) from the aircraft that several radars see at once, and says how good the
estimate is. The same engine as the ``radreg`` command line tool: ``register`` returns the
document ``radreg register --json`` prints, ``run`` and ``bound`` those of ``radreg run --json``
and ``radreg bound --json``. See docs/python.md.

Reports are a table with the columns of radreg's reports CSV, given as a dict of equal-length
numpy arrays (or a numpy structured array, or a pandas DataFrame):

    time_s         float   report time, s
    radar          str     a radar id of the sites
    range_m        float   slant range, m
    azimuth_deg    float   from North, clockwise, deg
    elevation_deg  float   from the horizontal, deg (3-D radars)
    height_m       float   height, m (radars that measure height)
    flight_level   float   barometric flight level, hundreds of ft (2-D SSR radars)
    target         int or str, optional: which aircraft (labels); -1, NaN or "" unknown

A network of several kinds has several of the last three columns, each row filling its radar's
own and NaN in the others. Rows are in time order per radar. Bad input raises InputError, a
ValueError whose message names the row, the column and the value.
"""
from __future__ import annotations

import copy
import json
import os
from collections.abc import Mapping
from typing import Any, NamedTuple, Optional, Union

import numpy as np

from . import _radreg

__version__: str = _radreg.__version__

__all__ = [
    "InputError", "Sites", "load_sites", "Scenario", "load_scenario", "Result", "register",
    "Pipeline", "read_reports", "Simulation", "simulate", "run", "bound", "__version__",
]

PathLike = Union[str, "os.PathLike[str]"]


class InputError(ValueError):
    """Bad input. The message names the field (the column and row of a report, the key of a
    sites file, the argument) and the value; ``field`` is the field's name."""

    def __init__(self, message: str, field: str = "") -> None:
        super().__init__(message)
        self.field = field


class Sites:
    """The radars of a network: ids, positions, noise sigmas, priors, as a sites file gives
    them (a scenario is a sites file too).

    Sites(spec): ``spec`` is the content of a sites file as a dict (``{"radars": [...]}``) or
    its YAML or JSON text. ``Sites.load(path)`` / ``load_sites(path)`` read a file.
    """

    def __init__(self, spec: Union[Mapping, str], *, source: str = "(sites)") -> None:
        if isinstance(spec, _radreg.Sites):
            self._sites = spec
            return
        if isinstance(spec, Mapping):
            text = json.dumps(spec)
        elif isinstance(spec, str):
            text = spec
        else:
            raise InputError(f"sites: must be a dict or the text of a sites file, got "
                             f"{type(spec).__name__}", "sites")
        self._sites = _radreg.parse_sites(text, source)

    @classmethod
    def load(cls, path: PathLike) -> "Sites":
        """Reads a sites file (.yaml, .yml or .json)."""
        return cls(_radreg.load_sites(os.fspath(path)))

    @property
    def ids(self) -> list:
        """The radars' ids, in the file's order."""
        return self._sites.ids

    def __len__(self) -> int:
        return len(self._sites)

    def __repr__(self) -> str:
        return f"Sites({', '.join(self.ids)})"


def load_sites(path: PathLike) -> Sites:
    """Reads a sites file (.yaml, .yml or .json; a scenario file is one)."""
    return Sites.load(path)


class Scenario:
    """A simulation scenario: radars with their true biases, targets, duration.

    Scenario(spec): ``spec`` is a scenario file's path, its content as a dict, or its text.
    """

    def __init__(self, spec: Union[PathLike, Mapping], *, source: str = "(scenario)") -> None:
        if isinstance(spec, _radreg.Scenario):
            self._scenario = spec
        elif isinstance(spec, Scenario):
            self._scenario = spec._scenario
        elif isinstance(spec, Mapping):
            self._scenario = _radreg.parse_scenario(json.dumps(spec), source)
        elif isinstance(spec, (str, os.PathLike)):
            self._scenario = _radreg.load_scenario(os.fspath(spec))
        else:
            raise InputError(f"scenario: must be a path or a dict, got {type(spec).__name__}",
                             "scenario")

    @property
    def name(self) -> str:
        return self._scenario.name

    @property
    def radar_ids(self) -> list:
        return self._scenario.radar_ids

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}: {', '.join(self.radar_ids)})"


def load_scenario(path: PathLike) -> Scenario:
    """Reads a scenario file (.yaml or .json)."""
    return Scenario(path)


def _sites(sites: Any) -> Any:
    if isinstance(sites, Sites):
        return sites._sites
    if isinstance(sites, (str, os.PathLike)):
        return _radreg.load_sites(os.fspath(sites))
    if isinstance(sites, Mapping):
        return Sites(sites)._sites
    raise InputError(f"sites: must be Sites, a sites file's path or a dict, got "
                     f"{type(sites).__name__}", "sites")


def _table(reports: Any) -> dict:
    """The reports as a dict of column name to array: structured arrays and frames are taken
    apart into their columns (views, not copies)."""
    if isinstance(reports, np.ndarray):
        if reports.dtype.names is None:
            raise InputError("reports: an array of reports must be a structured array with the "
                             "reports' column names as its fields", "reports")
        return {name: reports[name] for name in reports.dtype.names}
    if isinstance(reports, Mapping):
        return dict(reports)
    if hasattr(reports, "columns") and hasattr(reports, "__getitem__"):  # a pandas DataFrame
        return {str(c): np.asarray(reports[c]) for c in reports.columns}
    raise InputError(f"reports: must be a dict of arrays, a structured array or a DataFrame, "
                     f"got {type(reports).__name__}", "reports")


def _state_text(state: Any, field: str) -> Optional[str]:
    """A saved state as JSON text: a dict (Pipeline.state()), the JSON text, or a state file's
    path (radreg register --state-out)."""
    if state is None:
        return None
    if isinstance(state, Mapping):
        return json.dumps(state)
    if isinstance(state, str) and state.lstrip().startswith("{"):
        return state
    if isinstance(state, (str, os.PathLike)):
        try:
            with open(os.fspath(state), encoding="utf-8") as f:
                return f.read()
        except OSError as e:
            raise InputError(f"{field}: cannot read the state file '{os.fspath(state)}': "
                             f"{e.strerror}", field) from None
    raise InputError(f"{field}: must be a state (a dict), its JSON text or a state file's path, "
                     f"got {type(state).__name__}", field)


class Result:
    """What a registration found: the document ``radreg register --json`` prints, with views.

    ``to_dict()`` is the whole document. The views are in the document's units (metres,
    degrees; ppm and ms for a range gain and a time offset):
    ``estimate[radar][key]``, ``sigma[radar][key]`` (keys like ``"range_m"``,
    ``"azimuth_deg"``), ``applied[radar][name]`` and ``observable[radar][name]`` (names like
    ``"range"``), ``components`` and ``covariance`` (numpy, over the estimated components),
    ``intake`` (what became of every report), ``network`` (the network checks), ``status``.
    """

    def __init__(self, document: Union[str, Mapping]) -> None:
        self._doc = json.loads(document) if isinstance(document, str) else dict(document)
        components: list = []
        blocks = []
        for block in self._doc.get("covariance", []):
            blocks.append((len(components), np.asarray(block["matrix"], dtype=float)))
            components += block["components"]
        cov = np.zeros((len(components), len(components)))
        for start, m in blocks:
            n = m.shape[0]
            cov[start:start + n, start:start + n] = m
        self._components = components
        self._covariance = cov

    def to_dict(self) -> dict:
        """The ``radreg register --json`` document (a copy)."""
        return copy.deepcopy(self._doc)

    def _per_radar(self, key: str) -> dict:
        return {r["id"]: dict(r.get(key, {})) for r in self._doc.get("radars", [])}

    @property
    def status(self) -> str:
        return self._doc.get("status", "")

    @property
    def radars(self) -> list:
        return [r["id"] for r in self._doc.get("radars", [])]

    @property
    def estimate(self) -> dict:
        return self._per_radar("estimate")

    @property
    def sigma(self) -> dict:
        return self._per_radar("sigma")

    @property
    def applied(self) -> dict:
        return self._per_radar("applied")

    @property
    def observable(self) -> dict:
        return self._per_radar("observable")

    @property
    def components(self) -> list:
        """The covariance's rows: ``"<radar>.<key>"``."""
        return list(self._components)

    @property
    def covariance(self) -> np.ndarray:
        """The estimate's covariance over ``components`` (zero between parts of the network
        that share no aircraft)."""
        return self._covariance.copy()

    @property
    def intake(self) -> dict:
        return copy.deepcopy(self._doc.get("intake", {}))

    @property
    def network(self) -> Optional[dict]:
        return copy.deepcopy(self._doc.get("network"))

    @property
    def warnings(self) -> list:
        return list(self._doc.get("warnings", []))

    def __repr__(self) -> str:
        received = self._doc.get("intake", {}).get("received", "?")
        return (f"Result(status={self.status}, radars={self.radars}, "
                f"reports received={received})")


def register(sites: Union[Sites, PathLike, Mapping], reports: Any, *, estimator: str = "pseudo",
             association: Optional[str] = None, fusion: str = "auto", window_s: float = 0.0,
             time_stamps: str = "auto", checks: str = "auto",
             process_noise: Optional[float] = None, prior: Any = None) -> Result:
    """Registers a network on a table of reports, as ``radreg register --json`` does.

    Arguments:
      sites: the radars (Sites, a sites file's path, or its content as a dict).
      reports: the reports table (see the module's help): a dict of arrays, a structured
        array or a DataFrame. float64 columns are read in place, without a copy.
      estimator: "pseudo" (pseudo-measurements) or "dynamic" (with the motion model).
      association: who decides which reports are one aircraft: "labels" (the target column),
        "estimated" (local trackers and track-to-track association) or "nearest" (the naive
        baseline); None: labels when the reports have a target column, else estimated.
      fusion: pseudo estimator only: "auto", "pairwise", "exact", "graph" or "naive".
      window_s: information older than about this many seconds stops counting (drifting
        biases); 0: everything counts.
      time_stamps: how the radars stamp their reports: "auto", "scan" or "plot".
      checks: the network checks: "auto" (on for three radars or more), "on" or "off".
      process_noise: dynamic estimator: every target's horizontal white acceleration std,
        m/s^2 (default 1).
      prior: a saved state (Pipeline.state(), its JSON text or a state file) whose estimate
        starts this run, as ``--prior-from``.

    Returns a Result. Raises InputError (a ValueError) naming the field for bad input.
    The GIL is released while radreg works.
    """
    return Result(_radreg.register(_sites(sites), _table(reports), estimator,
                                   association or "", fusion, float(window_s), time_stamps,
                                   checks, process_noise, _state_text(prior, "prior")))


class Pipeline:
    """An incremental registration: reports added as they come, the estimate at any time.

    The reports of each ``add`` go through the engine as a live feed's do (``radreg register
    --follow``): the radars are not taken to scan at the same times. Reports older than what
    the pipeline has already decided are counted as out of order (``intake``), not used.

    Arguments as register()'s, and:
      labelled: the reports carry a target column (labels); False: association is estimated.
      state: a saved state to resume from (as ``restore``).
    """

    def __init__(self, sites: Union[Sites, PathLike, Mapping], *, labelled: bool = True,
                 estimator: str = "pseudo", association: Optional[str] = None,
                 fusion: str = "auto", window_s: float = 0.0, time_stamps: str = "auto",
                 checks: str = "auto", process_noise: Optional[float] = None,
                 prior: Any = None, state: Any = None) -> None:
        self._p = _radreg.Pipeline(_sites(sites), estimator, association or "", fusion,
                                   float(window_s), time_stamps, checks, process_noise,
                                   _state_text(prior, "prior"), bool(labelled),
                                   _state_text(state, "state"))

    def add(self, reports: Any) -> None:
        """Adds a table of reports (as register() takes them)."""
        self._p.add(_table(reports))

    def estimate(self) -> Result:
        """The estimate now (what ``register --follow`` prints), without deciding the reports
        of the last time added."""
        return Result(self._p.estimate())

    def finish(self) -> Result:
        """Decides every report added, and returns the final estimate (as ``register``)."""
        return Result(self._p.finish())

    def state(self) -> dict:
        """The pipeline's state (``register --state-out``'s document), to resume from."""
        return json.loads(self._p.state())

    def restore(self, state: Any) -> None:
        """Continues from a saved state (a dict, its JSON text or a state file), made with the
        same sites and options, in place of everything added so far."""
        self._p.restore(_state_text(state, "state"))

    @property
    def time(self) -> float:
        """The time of the latest report decided, s."""
        return self._p.time


def read_reports(path: PathLike, sites: Union[Sites, PathLike, Mapping]) -> dict:
    """Reads a reports CSV (radreg's format) into a dict of numpy arrays, with radreg's reader:
    the same rows and values ``radreg register`` reads, in time order."""
    return _radreg.read_reports(os.fspath(path), _sites(sites))


class Simulation(NamedTuple):
    """A simulated run: ``reports`` (a dict of arrays, as register() takes them) and
    ``truth``: ``{"scenario", "radars": [{"id", "bias": {...}}], "target": array}``, the true
    biases in the document's units and each report's true target (-1 for clutter)."""
    reports: dict
    truth: dict


def _scenario(scenario: Any) -> Any:
    return Scenario(scenario)._scenario


def simulate(scenario: Union[Scenario, PathLike, Mapping], *, seed: Optional[int] = None,
             labels: bool = False) -> Simulation:
    """The reports of run 0 of a scenario, as ``radreg simulate`` writes them.

    Arguments:
      scenario: a Scenario, a scenario file's path or its content as a dict.
      seed: the study's seed, 0 .. 2^64-1 (default the scenario's).
      labels: give the reports a target column (the truth), as ``--labels``.
    """
    arrays, truth = _radreg.simulate(_scenario(scenario), seed, bool(labels))
    truth = json.loads(truth)
    target = arrays.pop("target")
    truth["target"] = target
    if labels:
        arrays["target"] = target.copy()
    return Simulation(arrays, truth)


def run(scenario: Union[Scenario, PathLike, Mapping], *, runs: int = 100,
        seed: Optional[int] = None, threads: int = 0, estimator: str = "pseudo",
        association: str = "estimated", fusion: str = "auto", jacobian: str = "fused",
        process_noise: Optional[float] = None, process_noise_scale: float = 1.0,
        window_s: float = 0.0) -> dict:
    """A Monte Carlo study of a scenario: the ``radreg run --json`` document.

    Arguments as ``radreg run``'s options: runs, seed (default the scenario's), threads (0:
    all cores), estimator ("pseudo", "dynamic", "askf"), association ("estimated", "truth",
    "nearest"), fusion, jacobian ("fused" or "measured", the seed paper's recipe),
    process_noise (m/s^2; default each target's true motion), process_noise_scale, window_s.
    The GIL is released while the runs go.
    """
    return json.loads(_radreg.run(_scenario(scenario), int(runs), seed, int(threads), jacobian,
                                  fusion, estimator, association, process_noise,
                                  float(process_noise_scale), float(window_s)))


def bound(scenario: Union[Scenario, PathLike, Mapping]) -> dict:
    """The Cramer-Rao bounds of a scenario's biases: the ``radreg bound --json`` document."""
    return json.loads(_radreg.bound(_scenario(scenario)))
