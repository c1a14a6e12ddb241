#!/usr/bin/env python3
"""Load bench of `radreg serve` on loopback: sustained rate, latency, and memory over a soak.

  bench/serve_load.py [--build build] [--radars 16] [--targets 800] [--duration-s 3600]
                      [--rates 500,1000,2000,4000,8000] [--out DIR]

1. A grid network is generated and simulated to an ASTERIX recording (an hour of traffic by
   default), one CAT048 block per radar scan.
2. Sustained rate: for each datagram rate, a fresh `serve` takes the whole recording sent at
   that rate (scripts/asterix_replay.py's block walk); the rate is sustained when every datagram
   reached the socket, none was dropped, and the queue drained within 5 % of the sending time
   (plus 0.5 s) after the last one: the registration kept up rather than buffered the excess. Printed: plots per second at the highest sustained rate.
3. Latency: at half that rate, with --max-latency-s 0 and --publish-s 0.05, the time from
   sending a datagram to the first publication whose report time has reached it (the
   publication's own wall-clock stamp; /api/health polled every 5 ms so that none is missed):
   median and 95th percentile.
4. Soak: the whole recording at the highest sustained rate, publishing every second, without
   and with --state; the service's resident memory (VmRSS) sampled every 0.5 s: at the start,
   the largest, and the last.

Every figure is measured in this run on this machine; nothing is assumed.
"""
import argparse
import json
import os
import re
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
import asterix_replay  # noqa: E402  (the sender's own block walk, apart from pipeline/)


def make_recording(tool, work, radars, targets, duration):
    grid = os.path.join(work, "grid.yaml")
    subprocess.run([tool, "generate", "grid", "--radars", str(radars), "--targets", str(targets),
                    "--duration", str(duration), "--wgs84", "49", "9", "--out", grid],
                   check=True, capture_output=True)
    # Every radar gets a SAC/SIC (the generator writes none).
    text, n = open(grid).read(), [0]

    def sac_sic(m):
        n[0] += 1
        return m.group(0) + f"\n    sac_sic: [30, {n[0]}]"
    open(grid, "w").write(re.sub(r"  - id: G\d+", sac_sic, text))
    rec = os.path.join(work, "grid.ast")
    out = subprocess.run([tool, "simulate", grid, "--asterix", rec, "--labels"], check=True,
                         capture_output=True, text=True)
    plots = int(re.search(r"(\d+) CAT048 plots", out.stdout + out.stderr).group(1))
    return grid, rec, plots


class Serve:
    def __init__(self, tool, sites, work, extra):
        self.err_path = os.path.join(work, "serve.err")
        self.err = open(self.err_path, "w")
        self.proc = subprocess.Popen([tool, "serve", "--sites", sites, "--udp", "127.0.0.1:0",
                                      "--http", "127.0.0.1:0"] + extra,
                                     stdout=subprocess.DEVNULL, stderr=self.err)
        for _ in range(200):
            m = re.search(r"http://[^:]+:(\d+)/ ; ASTERIX on udp:(\d+)", open(self.err_path).read())
            if m:
                self.http, self.udp = int(m.group(1)), int(m.group(2))
                return
            time.sleep(0.05)
        raise RuntimeError("serve did not start: " + open(self.err_path).read())

    def get(self, path):
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{self.http}{path}", timeout=10) as r:
                return r.read().decode()
        except urllib.error.HTTPError as e:  # /api/health answers 503 while not ok
            return e.read().decode()

    def metrics(self):
        out = {}
        for line in self.get("/metrics").splitlines():
            if line and not line.startswith("#") and "{" not in line:
                k, v = line.split(" ", 1)
                out[k] = float(v)
        return out

    def rss_kb(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        return 0

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        self.proc.wait(timeout=60)
        self.err.close()


def send(blocks, port, rate, on_tick=None):
    """Sends every block at `rate` per second; returns the send time of each."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, 4 << 20)
    times = []
    start = time.monotonic()
    next_tick = start
    for k, (_, block) in enumerate(blocks):
        due = start + k / rate
        now = time.monotonic()
        if due > now:
            time.sleep(due - now)
        s.sendto(block, ("127.0.0.1", port))
        times.append(time.time())  # the wall clock, as the service stamps its publications
        if on_tick and now >= next_tick:
            on_tick()
            next_tick = now + 0.5
    return times


def timed_blocks(path):
    t, out = 0.0, []
    for _, block, tod in asterix_replay.blocks(open(path, "rb").read()):
        t = tod if tod is not None else t
        out.append((t, block))
    return out


def sustained(tool, sites, work, blocks, rate):
    serve = Serve(tool, sites, work, ["--publish-s", "0.5"])
    try:
        start = time.monotonic()
        send(blocks, serve.udp, rate)
        sent_at = time.monotonic()
        sending = sent_at - start
        m = serve.metrics()
        while time.monotonic() - sent_at < 10.0:
            m = serve.metrics()
            if m["radreg_udp_queued"] == 0 and m["radreg_udp_datagrams_total"] == len(blocks):
                break
            time.sleep(0.05)
        drained_s = time.monotonic() - sent_at
        # Kept up: the queue drains within 5 % of the sending time (plus a publication's 0.5 s
        # for the metrics to show it); one that only buffered the excess would take longer.
        ok = (m["radreg_udp_datagrams_total"] == len(blocks) and m["radreg_udp_dropped_total"] == 0
              and m["radreg_udp_queued"] == 0 and drained_s <= 0.05 * sending + 0.5)
        return ok, m, drained_s
    finally:
        serve.stop()


def latency(tool, sites, work, blocks, rate):
    serve = Serve(tool, sites, work, ["--publish-s", "0.05", "--max-latency-s", "0"])
    samples = []  # (the service's wall clock at publication, report time of the pipeline)
    try:
        import threading
        done = threading.Event()

        def poll():
            while not done.is_set():
                h = json.loads(serve.get("/api/health"))
                if h.get("time_s") is not None and (not samples or samples[-1][0] != h["published_unix_s"]):
                    samples.append((h["published_unix_s"], h["time_s"]))
                time.sleep(0.005)
        poller = threading.Thread(target=poll)
        poller.start()
        times = send(blocks, serve.udp, rate)
        time.sleep(1.0)
        done.set()
        poller.join()
    finally:
        serve.stop()
    # For each datagram, the first sample whose report time has passed the datagram's own time:
    # the pipeline decides a batch when the next one begins, so a datagram's effect shows once a
    # later time is in.
    lat, j = [], 0
    for (t, _), sent in zip(blocks, times):
        while j < len(samples) and not (samples[j][1] >= t and samples[j][0] >= sent):
            j += 1
        if j == len(samples):
            break
        lat.append(samples[j][0] - sent)
    lat.sort()
    return lat


def soak(tool, sites, work, blocks, rate, with_state):
    state = os.path.join(work, "state.json")
    if os.path.exists(state):
        os.remove(state)  # a fresh start, not a resume
    extra = ["--publish-s", "1"] + (["--state", state] if with_state else [])
    serve = Serve(tool, sites, work, extra)
    rss = [serve.rss_kb()]
    try:
        t0 = time.monotonic()
        send(blocks, serve.udp, rate, on_tick=lambda: rss.append(serve.rss_kb()))
        took = time.monotonic() - t0
        time.sleep(1.0)
        rss.append(serve.rss_kb())
        m = serve.metrics()
    finally:
        serve.stop()
    return rss, took, m, (os.path.getsize(state) if with_state else 0)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", default=os.path.join(HERE, "..", "build"))
    p.add_argument("--radars", type=int, default=16)
    p.add_argument("--targets", type=int, default=800)
    p.add_argument("--duration-s", type=float, default=3600)
    p.add_argument("--rates", default="250,500,750,1000,1500,2000,3000")
    p.add_argument("--out", default=None, help="keep the recording and logs here")
    a = p.parse_args()
    tool = os.path.join(a.build, "cli", "radreg")
    work = a.out or tempfile.mkdtemp(prefix="radreg_serve_load_")
    os.makedirs(work, exist_ok=True)
    sites, rec, plots = make_recording(tool, work, a.radars, a.targets, a.duration_s)
    blocks = timed_blocks(rec)
    per = plots / len(blocks)
    print(f"recording: {a.radars} radars, {a.targets} targets, {a.duration_s:.0f} s: {plots} plots "
          f"in {len(blocks)} datagrams ({per:.1f} plots each)")
    best = 0.0
    for rate in [float(r) for r in a.rates.split(",")]:
        ok, m, drained = sustained(tool, sites, work, blocks, rate)
        print(f"  {rate:7.0f} datagrams/s = {rate * per:8.0f} plots/s: "
              f"{'sustained' if ok else 'NOT sustained'} (received {m['radreg_udp_datagrams_total']:.0f}"
              f"/{len(blocks)}, dropped {m['radreg_udp_dropped_total']:.0f}, queue drained "
              f"{drained:.2f} s after the last)")
        if ok:
            best = rate
        else:
            break
    if best == 0.0:
        print("no rate sustained")
        return 1
    print(f"highest sustained: {best:.0f} datagrams/s = {best * per:.0f} plots/s")
    lat = latency(tool, sites, work, blocks, best / 2)
    if lat:
        p95 = lat[min(len(lat) - 1, int(0.95 * len(lat)))]
        print(f"latency at {best / 2:.0f} datagrams/s (publish 0.05 s, max latency 0): median "
              f"{1e3 * statistics.median(lat):.0f} ms, 95th percentile {1e3 * p95:.0f} ms "
              f"over {len(lat)} datagrams")
    for with_state in (False, True):
        rss, took, m, state_size = soak(tool, sites, work, blocks, best, with_state)
        what = f"with --state (a {state_size / 1e6:.1f} MB file at the end)" if with_state else "without --state"
        print(f"soak {what}, publishing every 1 s: {a.duration_s:.0f} s of traffic in {took:.0f} s at "
              f"{best:.0f} datagrams/s: RSS {rss[0] / 1024:.0f} MiB at start, largest "
              f"{max(rss) / 1024:.0f} MiB, last {rss[-1] / 1024:.0f} MiB; dropped "
              f"{m['radreg_udp_dropped_total']:.0f}; last publication took "
              f"{1e3 * m.get('radreg_publication_render_seconds', float('nan')):.0f} ms")
        print("  RSS samples every 0.5 s (MiB): " + " ".join(f"{r / 1024:.0f}" for r in rss))
    return 0


if __name__ == "__main__":
    sys.exit(main())
