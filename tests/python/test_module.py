"""The module itself: version, documentation, where it is imported from, the GIL."""
from __future__ import annotations

import os
import subprocess
import sys
import threading
import time

import radreg


def test_version_and_import_from_another_folder(tmp_path):
    assert radreg.__version__.count(".") == 2
    done = subprocess.run([sys.executable, "-c", "import radreg; print(radreg.__version__)"],
                          cwd=tmp_path, capture_output=True, text=True, env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == radreg.__version__


def test_help_says_what_each_argument_is():
    doc = radreg.register.__doc__
    for arg in ("sites:", "reports:", "estimator:", "association:", "fusion:", "window_s:",
                "time_stamps:", "checks:", "process_noise:", "prior:"):
        assert arg in doc, arg
    for f in (radreg.Pipeline, radreg.Pipeline.add, radreg.simulate, radreg.run, radreg.bound,
              radreg.read_reports, radreg.load_sites, radreg.Result):
        assert f.__doc__ and len(f.__doc__) > 40, f
    stubs = os.path.join(os.path.dirname(radreg.__file__), "__init__.pyi")
    text = open(stubs, encoding="utf-8").read()
    for name in radreg.__all__:
        if name != "__version__":
            assert name in text, name


def test_the_gil_is_released_while_radreg_works(scenarios):
    # Another Python thread runs while a Monte Carlo study goes: some of its ticks fall well
    # inside the call. With the GIL held it could not tick at all then.
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    start = time.monotonic()
    radreg.run(scenarios / "network-4-short.yaml", runs=20, seed=1, threads=1,
               association="truth")
    end = time.monotonic()
    stop.set()
    t.join()
    assert end - start > 0.05, "the study was too short to tell"
    inside = [x for x in ticks if start + 0.2 * (end - start) < x < end - 0.2 * (end - start)]
    assert inside, f"no tick during the {end - start:.2f} s call"
