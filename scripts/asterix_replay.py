#!/usr/bin/env python3
"""Plays a raw ASTERIX recording to a UDP socket as datagrams, one data block each.

At the recording's own rate (--speed 1), faster (--speed 100), or as fast as a datagram rate
allows (--rate N per second, the times ignored). The time of a CAT048 block is its first
record's I048/140 (time of day); a block of another category goes with the block before it
(with the first timed block, before it).

Written apart from radreg's pipeline (its own block and FSPEC walk), so that a fault shared
by the decoder and the sender cannot hide in the loopback test (tests/serve_test.cpp) and the
load bench (bench/serve_load.py).

  scripts/asterix_replay.py RECORDING 127.0.0.1:8600 [--speed 100] [--rate N] [--from-s T]
      [--to-s T] [--repeat K] [--write-sent FILE]
"""
import argparse
import socket
import sys
import time


def blocks(data):
    """(category, octets, time of day or None) of every data block, in file order."""
    pos = 0
    out = []
    while pos < len(data):
        if len(data) - pos < 3:
            raise ValueError(f"byte {pos}: a block header needs 3 octets")
        cat = data[pos]
        length = (data[pos + 1] << 8) | data[pos + 2]
        if length < 4 or pos + length > len(data):
            raise ValueError(f"byte {pos}: CAT{cat} block of length {length}")
        block = data[pos:pos + length]
        out.append((cat, block, time_of_day_048(block) if cat == 48 else None))
        pos += length
    return out


def time_of_day_048(block):
    """I048/140 of the block's first record: FRN 2, after I048/010 (FRN 1, 2 octets)."""
    i = 3
    fspec = [block[i]]
    while fspec[-1] & 1:
        i += 1
        fspec.append(block[i])
    i += 1
    if not fspec[0] & 0x40:  # no I048/140
        return None
    if fspec[0] & 0x80:
        i += 2  # I048/010
    return ((block[i] << 16) | (block[i + 1] << 8) | block[i + 2]) / 128.0


def endpoint(text):
    host, _, port = text.rpartition(":")
    return host.strip("[]"), int(port)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("recording")
    p.add_argument("to", help="ADDR:PORT")
    p.add_argument("--speed", type=float, default=1.0, help="times the recording's rate")
    p.add_argument("--rate", type=float, default=0.0,
                   help="datagrams per second instead (the recording's times ignored)")
    p.add_argument("--from-s", type=float, default=None, help="skip blocks before this time of day")
    p.add_argument("--to-s", type=float, default=None, help="stop at this time of day")
    p.add_argument("--repeat", type=int, default=1, help="play the selection this many times")
    p.add_argument("--write-sent", help="also write the blocks sent to this file (once)")
    a = p.parse_args()
    with open(a.recording, "rb") as f:
        all_blocks = blocks(f.read())
    # Blocks before the first timed one go with it.
    t = next((tod for _, _, tod in all_blocks if tod is not None), 0.0)
    chosen = []
    for cat, block, tod in all_blocks:
        t = tod if tod is not None else t
        if a.from_s is not None and t < a.from_s:
            continue
        if a.to_s is not None and t >= a.to_s:
            break
        chosen.append((t, block))
    if a.write_sent:
        with open(a.write_sent, "wb") as f:
            for _, block in chosen:
                f.write(block)
    host, port = endpoint(a.to)
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    s = socket.socket(family, socket.SOCK_DGRAM)
    sent = 0
    start = time.monotonic()
    for _ in range(a.repeat):
        t0 = chosen[0][0] if chosen else 0.0
        lap = time.monotonic()
        for t, block in chosen:
            due = lap + (sent_in_lap(sent, len(chosen)) / a.rate if a.rate > 0 else (t - t0) / a.speed)
            wait = due - time.monotonic()
            if wait > 0:
                time.sleep(wait)
            s.sendto(block, (host, port))
            sent += 1
    took = time.monotonic() - start
    span = chosen[-1][0] - chosen[0][0] if chosen else 0.0
    print(f"sent {sent} datagrams in {took:.2f} s ({sent / max(took, 1e-9):.0f} per second), "
          f"{span:.2f} s of the recording", file=sys.stderr)


def sent_in_lap(sent, n):
    return sent % n if n else 0


if __name__ == "__main__":
    main()
