"""Shared helpers of the scripts that write the generated documentation pages (docs/dev/docs.md).

Provenance of a stored run:
    provenance(run_dir) -> dict with the keys of provenance.json (version, case_sha256, cpu,
    cores, threads, ranks, date_utc, command), each from RUN/provenance.json when the run has one
    (written by ibdem from 2026-12-20 on), else from what the run folder records (wall_time.txt:
    machine, threads, finished, program; log.txt's first line: the ibdem version; options.txt or
    summary.txt of the validation drivers), else "not recorded".
    provenance_cells(p) -> the table cells "version | machine | threads | date".

Templates: hand-written prose whose numbers come from the data. A template is Markdown with
`{{ expression }}` fields, each a Python expression evaluated over the names the generator
passes (its rows, and the formatting helpers below); nothing else is substituted. A field that
fails to evaluate stops the generator with the template's name and the field.

Formatting helpers (fixed formats, so that a regenerated page is byte-identical):
    f(x, nd)     x with nd decimals;          g(x, sig)  x with sig significant digits;
    pct(x, nd)   100 x with nd decimals;      spct(x, nd) the same with its sign (+1.6);
    rng(xs, nd, scale, sep)  "lo-hi" of the values xs (scaled), or one value if they agree.
"""
import csv
import hashlib
import json
import math
import os
import re

NOT_RECORDED = "not recorded"
KEYS = ["version", "case_sha256", "cpu", "cores", "threads", "ranks", "date_utc", "command"]


# --- formatting ------------------------------------------------------------------------------
def f(x, nd=2):
    x = float(x)
    return "–" if math.isnan(x) else f"{x:.{nd}f}"


def g(x, sig=3):
    x = float(x)
    return "–" if math.isnan(x) else f"{x:.{sig}g}"


def pct(x, nd=0):
    return f(100.0 * float(x), nd)


def spct(x, nd=1):
    x = float(x)
    return "–" if math.isnan(x) else f"{100.0 * x:+.{nd}f}"


def rng(xs, nd=0, scale=1.0, sep="-"):
    vals = [float(v) * scale for v in xs if not math.isnan(float(v))]
    if not vals:
        return "–"
    lo, hi = f(min(vals), nd), f(max(vals), nd)
    return lo if lo == hi else f"{lo}{sep}{hi}"


HELPERS = dict(f=f, g=g, pct=pct, spct=spct, rng=rng, min=min, max=max, abs=abs, len=len,
               sorted=sorted, round=round, sum=sum, int=int, float=float, str=str, all=all, any=any)

FIELD = re.compile(r"\{\{(.+?)\}\}", re.S)


def render(path, names):
    """The template at path with each {{ expression }} replaced by its value (str)."""
    with open(path) as fh:
        text = fh.read()
    ns = dict(HELPERS)
    ns.update(names)
    ns["__builtins__"] = {}  # the template sees only its names (globals: generator expressions)

    def one(m):
        expr = " ".join(m.group(1).split())
        try:
            return str(eval(expr, ns))  # noqa: S307 (our own templates)
        except Exception as e:  # noqa: BLE001
            raise SystemExit(f"{path}: field {{{{{expr}}}}}: {type(e).__name__}: {e}")
    return FIELD.sub(one, text)


class Row(dict):
    """A dict whose keys are also attributes (row.kept_fraction), numbers as float."""

    def __getattr__(self, k):
        try:
            return self[k]
        except KeyError as e:
            raise AttributeError(k) from e


def read_rows(path, key=None):
    """A CSV file's rows as Row objects (numeric text as float); a dict by column key if given."""
    rows = []
    with open(path, newline="") as fh:
        for r in csv.DictReader(line for line in fh if not line.startswith("#")):
            row = Row()
            for k, v in r.items():
                try:
                    row[k] = float(v)
                except (TypeError, ValueError):
                    row[k] = v
            rows.append(row)
    return {r[key]: r for r in rows} if key else rows


# --- provenance ------------------------------------------------------------------------------
def read_kv(path, sep="="):
    out = {}
    if os.path.exists(path):
        with open(path) as fh:
            for line in fh:
                if sep in line:
                    k, v = line.split(sep, 1)
                    out[k.strip()] = v.strip()
    return out


def provenance(run_dir):
    """The provenance of a stored run folder (module docstring)."""
    p = {k: NOT_RECORDED for k in KEYS}
    pj = os.path.join(run_dir, "provenance.json")
    if os.path.exists(pj):
        with open(pj) as fh:
            data = json.load(fh)
        for k, v in data.items():
            if k != "restarts" and v not in (None, ""):
                p[k] = str(v)
        restarts = data.get("restarts") or []
        if restarts:  # each continuation of the run appends its own record
            vs = [str(r.get("version", NOT_RECORDED)) for r in restarts]
            p["version"] += (f" (restarted {len(restarts)}x"
                             + ("" if set(vs) == {p["version"]} else ": " + ", ".join(vs)) + ")")
        p["source"] = "provenance.json"
        return p
    src = []
    wt = read_kv(os.path.join(run_dir, "wall_time.txt"))
    if wt:
        src.append("wall_time.txt")
        if "machine" in wt:
            p["cpu"] = wt["machine"]
        if "threads" in wt:
            p["threads"] = wt["threads"]
        if "finished" in wt:
            p["date_utc"] = wt["finished"]
        if "program" in wt:
            p["version"] = wt["program"]
    log = os.path.join(run_dir, "log.txt")
    if os.path.exists(log):
        with open(log) as fh:
            first = fh.readline().strip()
        if first:
            p["version"] = first
            src.append("log.txt")
    case = os.path.join(run_dir, "case.toml")
    if os.path.exists(case) and p["case_sha256"] == NOT_RECORDED:
        with open(case, "rb") as fh:
            p["case_sha256"] = hashlib.sha256(fh.read()).hexdigest()
    p["source"] = ", ".join(src) if src else NOT_RECORDED
    return p


PROVENANCE_HEADER = "| version / program | machine | threads | finished (UTC) |"


def provenance_cells(p):
    cpu = p["cpu"]
    if p["cores"] != NOT_RECORDED and "cores" not in cpu:
        cpu = f"{cpu}, {p['cores']} cores"
    return " | ".join(str(v).replace("|", "\\|") for v in
                      (p["version"], cpu, p["threads"], p["date_utc"]))


# --- the provenance of a stored results table (validation pages) --------------------------------
def results_provenance(run_dirs, machine, dates):
    """For a table written from run folders that are not stored: a dict (version, machine,
    threads, dates, command) from the runs' provenance.json where present, else the given
    machine (the machine summarizing: the validation scripts run and summarize on one machine)
    and dates; "not recorded" for what neither says."""
    provs = [provenance(d) for d in run_dirs]
    pj = [p for p in provs if p.get("source") == "provenance.json"]

    def join(key):
        vals = sorted({p[key] for p in pj if p[key] != NOT_RECORDED})
        return "; ".join(vals) if vals else NOT_RECORDED
    out = dict(version=join("version"), machine=machine, threads=join("threads"),
               dates=dates, command=join("command"))
    if pj:
        cpu = join("cpu")
        if cpu != NOT_RECORDED:
            out["machine"] = cpu + ("" if join("cores") == NOT_RECORDED
                                    else f", {join('cores')} cores")
        out["runs_with_provenance_json"] = f"{len(pj)} of {len(provs)}"
    return out


def write_kv(path, d):
    with open(path, "w") as fh:
        for k, v in d.items():
            fh.write(f"{k} = {v}\n")


def provenance_line(d):
    """One sentence for a page header from a results_provenance dict (or a stored .provenance
    file read with read_kv)."""
    get = lambda k: d.get(k, NOT_RECORDED) or NOT_RECORDED  # noqa: E731
    s = (f"Data provenance: program version {get('version')}; machine {get('machine')}; "
         f"threads per run {get('threads')}; run dates {get('dates')}")
    if d.get("note"):
        s += f" ({d['note']})"
    return s + "."
