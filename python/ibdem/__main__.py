"""python3 -m ibdem COMMAND ...: the package's command line (docs/python.md).

    analyze RUN [--out DIR] [--only a,b]   every analysis of docs/analysis.md (analyze_run)
    report RUN [--out FILE] [--exe IBDEM]   RUN/report.html, self-contained
    paraview-state RUN [--pvsm]            RUN/open_in_paraview.py (and .pvsm)
    engineering RUN [--water RUN2]          RUN/analysis/engineering*.csv, .png (holdup, slip, dp/dL)
    wear RUN                               RUN/analysis/wear.csv, wear.vtp, wear.png
    gradient-study RUN... --out DIR         the whole pipe's dp/dL over several runs (Gamma, U)
    run CASE --out DIR [--set K=V ...]      run a case with progress (the ibdem program)
    sweep CASE --out ROOT --grid K=V1,V2 ... one run per point of the grid, ROOT/sweep.csv
    gamma-max RUN... --out DIR, mitigation RUN   the study's multi-run analyses
"""
import argparse
import os
import sys


def _analysis_cli(module, argv):
    import importlib
    m = importlib.import_module(f"ibdem.analyses.{module}")
    sys.argv = [f"ibdem {module}"] + argv
    return m.main() or 0


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0
    cmd, rest = argv[0], argv[1:]
    if cmd == "analyze":
        return _analysis_cli("analyze_run", rest)
    if cmd in ("gamma-max", "mitigation") or cmd.replace("-", "_") in (
            "steady_state", "region_speeds", "snapshots", "void_fraction", "fluid_velocity",
            "force_network", "trajectories", "settled"):
        return _analysis_cli(cmd.replace("-", "_"), rest)
    ap = argparse.ArgumentParser(prog=f"python3 -m ibdem {cmd}")
    if cmd == "report":
        ap.add_argument("run_dir")
        ap.add_argument("--out", help="default RUN/report.html")
        ap.add_argument("--exe", help="the ibdem program, for `ibdem check` (default: IBDEM_EXE, "
                        "the repository's build, or ibdem on the PATH)")
        ap.add_argument("--no-engineering", action="store_true",
                        help="do not compute missing engineering/wear outputs")
        ap.add_argument("--analyze", action="store_true",
                        help="run the analyses first when RUN/analysis/index.csv is missing")
        a = ap.parse_args(rest)
        from ibdem import report, runner
        if a.analyze and not os.path.exists(os.path.join(a.run_dir, "analysis", "index.csv")):
            _analysis_cli("analyze_run", [a.run_dir])
        try:
            exe = runner.find_exe(a.exe)
        except FileNotFoundError:
            exe = None
        path = report.build(a.run_dir, a.out, exe, engineering=not a.no_engineering,
                            wear=not a.no_engineering)
        print(f"wrote {path}")
        return 0
    if cmd == "paraview-state":
        ap.add_argument("run_dir")
        ap.add_argument("--pvsm", action="store_true", help="also write the XML state (pvpython)")
        a = ap.parse_args(rest)
        from ibdem import paraview
        for p in paraview.write(a.run_dir, pvsm=a.pvsm):
            print(f"wrote {p}")
        return 0
    if cmd == "engineering":
        ap.add_argument("run_dir")
        ap.add_argument("--out", help="default RUN/analysis")
        ap.add_argument("--water", help="a water-only run (coupling.mode = \"fluid\") of the same "
                        "pipe and U: the reference gradient")
        a = ap.parse_args(rest)
        from ibdem import engineering, reader
        run = reader.Run(a.run_dir)
        rows = engineering.write(run, a.out or os.path.join(run.path, "analysis"), a.water)
        for r in rows:
            print(f"{r['section']:12s} H = {r['holdup']:.4g}  S = {r['slip_ratio']:.4g}  "
                  f"dp/dL = {r['dpdl_mixture']:.4g} Pa/m (water {r['dpdl_water']:.4g})")
        return 0
    if cmd == "wear":
        ap.add_argument("run_dir")
        ap.add_argument("--out", help="default RUN/analysis")
        ap.add_argument("--from", dest="t0", type=float, default=0.0, help="window start (s)")
        a = ap.parse_args(rest)
        from ibdem import reader, wear
        run = reader.Run(a.run_dir)
        for q, v, u, _ in wear.write(run, a.out or os.path.join(run.path, "analysis"), a.t0):
            print(f"{q} = {v} {u}")
        return 0
    if cmd == "gradient-study":
        ap.add_argument("runs", nargs="+")
        ap.add_argument("--out", required=True)
        ap.add_argument("--water", nargs="*", default=[],
                        help="U=DPDL pairs of the water alone (Pa/m), or pressure_drop_U*.csv "
                        "files of docs/validation/elbow_flow/")
        a = ap.parse_args(rest)
        from ibdem import study
        study.write_gradient_study(a.runs, a.out, a.water)
        return 0
    if cmd == "run":
        ap.add_argument("case")
        ap.add_argument("--out", required=True)
        ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
        ap.add_argument("--threads", type=int)
        ap.add_argument("--exe")
        a = ap.parse_args(rest)
        from ibdem import runner
        sets = dict(s.split("=", 1) for s in a.set)
        r = runner.run_case(a.case, a.out, sets, a.exe, a.threads)
        print(f"{a.out}: exit {r.returncode}, {r.seconds:.1f} s")
        return r.returncode
    if cmd == "sweep":
        ap.add_argument("case")
        ap.add_argument("--out", required=True)
        ap.add_argument("--grid", action="append", default=[], metavar="KEY=V1,V2,...")
        ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
        ap.add_argument("--threads", type=int)
        ap.add_argument("--exe")
        a = ap.parse_args(rest)
        from ibdem import runner
        grid = {}
        for g in a.grid:
            k, v = g.split("=", 1)
            grid[k] = v.split(",")
        rows = runner.sweep(a.case, a.out, grid, a.exe, a.threads,
                            fixed=dict(s.split("=", 1) for s in a.set))
        bad = [r for r in rows if r[2] != 0]
        print(f"{len(rows)} runs, {len(bad)} failed; {os.path.join(a.out, 'sweep.csv')}")
        return 1 if bad else 0
    print(f"unknown command {cmd!r}\n{__doc__}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
