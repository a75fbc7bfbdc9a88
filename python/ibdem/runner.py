"""Run a case or a sweep of cases with the `ibdem` program (a subprocess), with progress.

    from ibdem import runner
    r = runner.run_case("cases/elbow_dem.toml", "runs/a", sets={"time.end": 2})
    rows = runner.sweep("cases/elbow_dem.toml", "runs/sweep",
                        {"insertion.rate": [25, 50], "inlet.velocity": [0.06, 0.08]})

`sets` are `--set KEY=VALUE` overrides (docs/case-file.md); a value is written as TOML: numbers
and booleans as they are, strings quoted, lists as [a, b]. The program is IBDEM_EXE, else
<repo>/build/src/app/ibdem, else `ibdem` on the PATH. Its progress lines (time, %, steps/s, ETA)
are passed through (callback or stderr); the whole output goes to OUT/runner.log.
"""
import csv
import itertools
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def find_exe(exe=None):
    for cand in (exe, os.environ.get("IBDEM_EXE"), os.path.join(ROOT, "build", "src", "app", "ibdem"),
                 shutil.which("ibdem")):
        if cand and os.path.isfile(cand) and os.access(cand, os.X_OK):
            return os.path.abspath(cand)
    raise FileNotFoundError("no ibdem program: set IBDEM_EXE or build it (cmake --build build)")


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    v = str(v)
    if re.fullmatch(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?|true|false|\[.*\]|\".*\"", v):
        return v  # already TOML text
    return '"' + v.replace('"', '\\"') + '"'


def set_args(sets):
    out = []
    for k, v in (sets or {}).items():
        out += ["--set", f"{k}={toml_value(v)}"]
    return out


PERCENT = re.compile(r"(\d+(?:\.\d+)?)\s*%")


@dataclass
class RunResult:
    out: str
    returncode: int
    seconds: float
    command: list


def run_case(case, out, sets=None, exe=None, threads=None, extra=(), progress=True,
             on_line=None):
    """Run `ibdem run CASE --out OUT [--set ...]`; returns RunResult. progress: print the
    program's progress lines to stderr (on a terminal in place); on_line(line, percent) is called
    for every output line (percent None when the line has none)."""
    exe = find_exe(exe)
    cmd = [exe, "run", case, "--out", out] + set_args(sets) + list(extra)
    if threads:
        cmd += ["--threads", str(threads)]
    os.makedirs(out, exist_ok=True)
    t0 = time.time()
    tty = sys.stderr.isatty()
    with open(os.path.join(out, "runner.log"), "w") as log:
        log.write("$ " + " ".join(cmd) + "\n")
        with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              bufsize=1) as p:
            rc = _follow(p, log, out, progress, on_line, tty)
    if progress and tty:
        sys.stderr.write("\n")
    return RunResult(out, rc, time.time() - t0, cmd)


def _follow(p, log, out, progress, on_line, tty):
    last = -10.0
    for line in p.stdout:
        log.write(line)
        m = PERCENT.search(line)
        pct = float(m.group(1)) if m else None
        if on_line:
            on_line(line.rstrip("\n"), pct)
        if progress and pct is not None and (tty or pct - last >= 10 or pct >= 100):
            last = pct
            sys.stderr.write(f"[{os.path.basename(out)}] {line.strip()}" + ("\r" if tty else "\n"))
            sys.stderr.flush()
    return p.wait()


def sweep_points(grid):
    """The cartesian product of {key: [values]} as a list of {key: value}."""
    keys = list(grid)
    return [dict(zip(keys, vals)) for vals in itertools.product(*(grid[k] for k in keys))]


def point_name(sets):
    return "_".join(f"{k.split('.')[-1]}={v}" for k, v in sets.items()).replace("/", "-").replace('"', "")


def sweep(case, root, grid, exe=None, threads=None, fixed=None, progress=True, skip_done=True):
    """One run per point of the grid into root/<key=value_...>; writes root/sweep.csv (the sets,
    out, returncode, seconds); skip_done skips points whose folder holds a series.csv that
    reached time.end (the log says "finished")."""
    os.makedirs(root, exist_ok=True)
    rows = []
    points = sweep_points(grid)
    for k, pt in enumerate(points):
        sets = dict(fixed or {})
        sets.update(pt)
        out = os.path.join(root, point_name(pt))
        if progress:
            sys.stderr.write(f"sweep: run {k + 1} of {len(points)}: {out}\n")
        done = skip_done and os.path.exists(os.path.join(out, "runner.log")) and \
            "rc=0" in open(os.path.join(out, "runner.log")).read()[-200:]
        if done:
            rows.append((pt, out, 0, 0.0))
            continue
        r = run_case(case, out, sets, exe, threads, progress=progress)
        with open(os.path.join(out, "runner.log"), "a") as log:
            log.write(f"rc={r.returncode}\n")
        rows.append((pt, out, r.returncode, r.seconds))
    with open(os.path.join(root, "sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(grid) + ["out", "returncode", "seconds"])
        for pt, out, rc, sec in rows:
            w.writerow([pt[k] for k in grid] + [out, rc, round(sec, 3)])
    return rows
