"""Reads an LCM event log and the few sphlcm payload fields the reliability
tests check, without LCM's Python module. Usage as a module, or:
    python3 lcmlog.py LOG            # one line per channel: count, first/last utime
"""
import struct
import sys

SYNC = 0xEDA1DA01


def events(path):
    """(event_number, utime_us, channel, payload) for each whole event; a
    truncated tail (a killed writer) just ends the list."""
    with open(path, "rb") as f:
        data = f.read()
    pos, out = 0, []
    while pos + 28 <= len(data):
        sync, num, utime, clen, dlen = struct.unpack_from(">IqqII", data, pos)
        if sync != SYNC:
            break
        end = pos + 28 + clen + dlen
        if end > len(data):
            break
        ch = data[pos + 28:pos + 28 + clen].decode("utf-8", "replace")
        out.append((num, utime, ch, data[pos + 28 + clen:end]))
        pos = end
    return out


def _string(b, pos):
    (n,) = struct.unpack_from(">i", b, pos)
    return b[pos + 4:pos + 4 + n - 1].decode("utf-8", "replace"), pos + 4 + n


def state_chunk(b):
    utime, run_id, step, t, idx, count, off, total, n = struct.unpack_from(">qqqdiiiii", b, 8)
    return dict(utime=utime, run_id=run_id, step=step, t=t, chunk_index=idx, chunk_count=count, n=n)


def diagnostics(b):
    names = ["utime", "run_id", "step", "t", "t_end", "dt", "kinetic_energy", "max_speed", "rho_min",
             "rho_max", "max_density_variation"]
    vals = struct.unpack_from(">qqqdddddddd", b, 8)
    return dict(zip(names, vals))


def heartbeat(b):
    (utime,) = struct.unpack_from(">q", b, 8)
    node, pos = _string(b, 16)
    pid, state = struct.unpack_from(">ib", b, pos)
    text, pos = _string(b, pos + 5)
    return dict(utime=utime, node=node, pid=pid, state=state, text=text)


def complete_snapshots(evs, channel="SPH_STATE"):
    """{step: (last chunk's event utime, t)} for snapshots whose every chunk is in the log."""
    chunks, meta = {}, {}
    for _, utime, ch, b in evs:
        if ch != channel:
            continue
        c = state_chunk(b)
        chunks.setdefault(c["step"], set()).add(c["chunk_index"])
        meta[c["step"]] = (c["chunk_count"], utime, c["t"])
    return {s: (meta[s][1], meta[s][2]) for s, got in chunks.items() if len(got) == meta[s][0]}


if __name__ == "__main__":
    evs = events(sys.argv[1])
    per = {}
    for _, u, ch, _b in evs:
        c = per.setdefault(ch, [0, u, u])
        c[0] += 1
        c[2] = u
    for ch, (n, a, b) in sorted(per.items()):
        print(f"{ch}: {n} events, utime {a} .. {b}")
