"""The traced grains of an ibdem run and the run's log, for the validation post-processing.

A run with `output.traces = [ids]` writes traces.csv (docs/case-file.md, [output]): one row per
traced grain every `output.trace_every` s (or every DEM step), with the columns

    time, id, x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz, tx, ty, tz,
    fluid_fx, fluid_fy, fluid_fz, fluid_tx, fluid_ty, fluid_tz

(f*, t*: the total force and torque on the grain; fluid_*: their hydrodynamic part). Every
number is written with all its digits, so a value read here is the double the run held.

    from ibdem.traces import read_traces, read_run_log, read_case, window_mean
    tr = read_traces("runs/E4_N6/traces.csv")[0]   # grain 0: dict column -> numpy array
    tr["time"], tr["z"], tr["fluid_fz"]
    log = read_run_log("runs/E4_N6/log.txt")       # wall time, stop condition, step timings
    case = read_case("runs/E4_N6")                 # the resolved case.toml (every key)
    m = window_mean(tr["time"], cd, 0.18)          # dt-weighted mean over the last 0.18 s

Used by validation/ten_cate/post.py and validation/drag_sphere/post.py; needs numpy.
"""
import csv
import os
import re
import tomllib

import numpy as np


def read_traces(path):
    """traces.csv as {grain id: {column: numpy array}}, rows in time order (the file's order).

    A cut-short last line (a run killed while writing) is dropped."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header = rows[0]
    if "id" not in header or "time" not in header:
        raise ValueError(f"{path}: not a traces.csv (no time and id columns)")
    jid = header.index("id")
    per = {}
    for r in rows[1:]:
        if len(r) != len(header):
            continue
        per.setdefault(int(float(r[jid])), []).append(r)
    out = {}
    for gid, rs in per.items():
        out[gid] = {name: np.array([float(r[j]) for r in rs], dtype=float)
                    for j, name in enumerate(header) if name != "id"}
    return out


def read_case(run_dir):
    """The resolved case of a run folder (case.toml: every key, defaults filled) as a dict."""
    with open(os.path.join(run_dir, "case.toml"), "rb") as f:
        return tomllib.load(f)


_STAMP = re.compile(r"^\[\s*([0-9.]+) s\] (.*)$")
_TIMING = re.compile(r"coupled step, mean wall time over (\d+) steps: fluid ([0-9.]+) ms, "
                     r"IB ([0-9.]+) ms, DEM \((\d+) sub-steps\) ([0-9.]+) ms")
_STOP = re.compile(r"stop condition at t = (\S+) s: (.*)$")


def read_run_log(path):
    """What log.txt says about a run: a dict with
      wall_s        the last line's time stamp (s since the start; 0.1 s resolution),
      wall_s_loop   from the first progress line ("t = ...") to the "done" line,
      steps_timed, fluid_ms, ib_ms, dem_ms, dem_substeps
                    the mean wall time per coupled step ("coupled step, mean wall time over
                    N steps: ..."; absent: None),
      stop_time, stop_reason
                    the stop condition that ended the run (None: it ran to time.end),
      finished      whether the run finished (the "finished" line)."""
    out = {"wall_s": 0.0, "wall_s_loop": 0.0, "steps_timed": None, "fluid_ms": None,
           "ib_ms": None, "dem_ms": None, "dem_substeps": None, "stop_time": None,
           "stop_reason": None, "finished": False}
    first_step = done = None
    with open(path) as f:
        for line in f:
            m = _STAMP.match(line.rstrip("\n"))
            if not m:
                continue
            ts, text = float(m.group(1)), m.group(2)
            out["wall_s"] = ts
            if first_step is None and text.startswith("t = "):
                first_step = ts
            if text.startswith("done:"):
                done = ts
            if text.startswith("finished"):
                out["finished"] = True
            t = _TIMING.search(text)
            if t:
                out["steps_timed"] = int(t.group(1))
                out["fluid_ms"] = float(t.group(2))
                out["ib_ms"] = float(t.group(3))
                out["dem_substeps"] = int(t.group(4))
                out["dem_ms"] = float(t.group(5))
            s = _STOP.search(text)
            if s:
                out["stop_time"] = float(s.group(1))
                out["stop_reason"] = s.group(2)
    if first_step is not None and done is not None:
        out["wall_s_loop"] = done - first_step
    return out


def window_mean(t, y, span):
    """The time average of y over the last `span` of t, each sample weighted by the step that
    ends at it (y[k] (t[k] - t[k-1]) for the samples with t[k] >= t[-1] - span, k >= 1), with
    the minimum, maximum and standard deviation there: dict mean, min, max, std, weight."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    t0 = t[-1] - span
    sw = s1 = s2 = 0.0
    lo, hi = float("inf"), float("-inf")
    for k in range(1, len(t)):
        if t[k] < t0:
            continue
        w = t[k] - t[k - 1]
        sw += w
        s1 += w * y[k]
        s2 += w * y[k] * y[k]
        lo = min(lo, y[k])
        hi = max(hi, y[k])
    mean = s1 / sw if sw > 0 else float("nan")
    std = (max(0.0, s2 / sw - mean * mean)) ** 0.5 if sw > 0 else float("nan")
    return {"mean": mean, "min": lo, "max": hi, "std": std, "weight": sw}
