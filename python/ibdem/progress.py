"""Progress of long post-processing on stderr: "label: k/n (p %), elapsed, ETA".

Nothing is printed for a task that ends within `quiet_s` (2 s); after that, on a terminal the
line is redrawn in place, otherwise a line is printed at most every 10 % (and at the end), so
logs stay short. Off with enabled=False or IBDEM_PROGRESS=0 in the environment.
"""
import os
import sys
import time


class Progress:
    def __init__(self, label, total, enabled=True, stream=None, quiet_s=2.0):
        self.label, self.total, self.k = label, int(total), 0
        self.stream = stream or sys.stderr
        self.enabled = enabled and os.environ.get("IBDEM_PROGRESS", "1") != "0" and total > 1
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.t0 = time.time()
        self.last_decile = -1
        self.quiet_s = quiet_s
        self.printed = False

    def step(self, n=1):
        self.k += n
        if not self.enabled or time.time() - self.t0 < self.quiet_s:
            return
        frac = self.k / self.total if self.total else 1.0
        decile = int(10 * frac)
        if self.tty or decile > self.last_decile:
            self.last_decile = decile
            self.printed = True
            self._print(frac, end="\r" if self.tty else "\n")

    def _print(self, frac, end):
        el = time.time() - self.t0
        eta = el / frac - el if frac > 0 else float("nan")
        self.stream.write(f"{self.label}: {self.k}/{self.total} ({100 * frac:.0f} %), "
                          f"{el:.1f} s, ETA {eta:.0f} s{end}")
        self.stream.flush()

    def done(self):
        if self.enabled and self.tty and self.printed:
            self.stream.write("\n")
            self.stream.flush()
