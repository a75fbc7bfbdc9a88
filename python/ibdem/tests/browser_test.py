"""The run report in headless Chromium (ctest Python.ReportInBrowser): the page loads with no
console message at all (the page logs nothing, so any CONSOLE line is an error or a warning,
Chromium prints them all as INFO:CONSOLE), its script finishes (body data-status = ok, no
window error: data-errors = 0), the 3-D view shows the grains of the frame selected by the URL
(#frame=0: 3 grains of the synthetic run of fixture.py, #frame=last: 6), and the slider's
frame changes the picture (the two screenshots differ).

    /usr/bin/python3 -m ibdem.tests.browser_test [--run RUN] [--keep-screenshot PNG]

--run uses a real run folder (its report is rebuilt into a temporary copy; the expected grain
counts are its first and last particle frames); --keep-screenshot copies the last-frame
screenshot (docs/python_report.png is made this way). Exit 77 (ctest SKIP_RETURN_CODE) when
chromium is not installed (apt-get install chromium).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("IBDEM_PROGRESS", "0")

from ibdem import reader, report  # noqa: E402
from ibdem.tests import fixture  # noqa: E402

SKIP = 77


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        p = shutil.which(name)
        if p:
            return p
    return None


def browse(exe, url, tmp, *extra):
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           "--enable-logging=stderr", "--v=0", f"--user-data-dir={tmp}/profile", *extra, url]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    console = [ln for ln in p.stderr.splitlines() if "CONSOLE" in ln]
    return p.stdout, console, p.returncode


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run")
    ap.add_argument("--keep-screenshot")
    a = ap.parse_args()
    exe = chromium()
    if not exe:
        print("SKIP: no chromium (apt-get install chromium)")
        return SKIP
    tmp = tempfile.mkdtemp(prefix="ibdem_browser_")
    failures = []
    try:
        run_dir = os.path.join(tmp, "run")
        if a.run:
            shutil.copytree(a.run, run_dir, ignore=shutil.ignore_patterns("checkpoints", "dump"))
            frames = reader.Run(run_dir).particle_frames()
            data_frames = report.view_data(reader.Run(run_dir))["frames"]
            want = {"0": len(data_frames[0]["x"]) // 3, "last": len(data_frames[-1]["x"]) // 3}
            del frames
        else:
            fixture.make_run(run_dir)
            want = {"0": 3, "last": 6}
        page = report.build(run_dir, progress=False)
        url = "file://" + page
        shots = {}
        for frame, n in want.items():
            dom, console, rc = browse(exe, f"{url}#frame={frame}", tmp, "--dump-dom")
            body = re.search(r"<body[^>]*>", dom)
            body = body.group(0) if body else ""
            attrs = dict(re.findall(r'data-(\w+)="([^"]*)"', body))
            ok = (rc == 0 and attrs.get("status") == "ok" and attrs.get("errors") == "0"
                  and attrs.get("grains") == str(n) and not console)
            print(f"frame {frame}: rc {rc}, body {attrs}, console {console or 'none'}, "
                  f"want {n} grains: {'ok' if ok else 'FAIL'}")
            if not ok:
                failures.append(f"frame {frame}")
            png = os.path.join(tmp, f"shot_{frame}.png")
            browse(exe, f"{url}#frame={frame}", tmp, "--window-size=1320,700", f"--screenshot={png}")
            shots[frame] = open(png, "rb").read() if os.path.exists(png) else b""
        differ = shots["0"] and shots["last"] and shots["0"] != shots["last"]
        print(f"screenshots of frame 0 and the last frame: {len(shots['0'])} and "
              f"{len(shots['last'])} bytes, {'differ: ok' if differ else 'SAME or missing: FAIL'}")
        if not differ:
            failures.append("screenshots")
        if a.keep_screenshot and shots["last"]:
            with open(a.keep_screenshot, "wb") as f:
                f.write(shots["last"])
            print(f"kept {a.keep_screenshot}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("FAIL: " + ", ".join(failures) if failures else "report in the browser: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
