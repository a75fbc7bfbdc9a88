"""Breaking up the settled lattice in the elbow by raising the water velocity (the paper's
Fig. 14 and §4: Case II (U = 0.06 m/s, Gamma = 50 /s) for 10 s, then U raised by 0.01 m/s every
second to 0.16 m/s; "an increase of roughly 30% in the liquid velocity is capable of entraining
gradually grains from the settled structure, an increase of 70% keeps that structure slipping
over the wall, and an increase of 170% destroys the structure").

    scripts/analysis/mitigation.py RUN_DIR [--out DIR] [--t-ref 10] [--drop 0.10]
                                   [--v-slip 0.01] [--remain 0.20] [--hold 0]
                                   [--v-settle 0.005] [--t-settle 0.5] [--margin M]

RUN_DIR is the run of cases/paper/mitigation.toml (or any run; a constant inlet velocity is
a schedule with one value). Inputs: case.toml (inlet.schedule, [[t, U], ...], or
inlet.velocity), series.csv (grains, contacts_grain_grain, contacts_grain_wall) and the particle
frames (every output.every).

Definitions, per particle output time t:
  U(t)          the inlet velocity: inlet.schedule interpolated linearly (constant outside its
                times, as the solver does), or inlet.velocity; U0 = U(0) (0.06 m/s);
  elbow, settled  settled.py's criterion (settled.settled_elbow_flags): elbow = grains whose
                nearest centreline point lies on the first bend or within --margin (default 0.5 D)
                of arc length of it; settled = |v| < --v-settle (0.005 m/s) in every frame of the
                last --t-settle (0.5 s);
  settled_elbow the number of settled grains in the elbow;
  mean_speed_elbow  mean |v| of all grains in the elbow;
  S_ref         the grains settled in the elbow at the reference time t_ref (--t-ref, default
                10 s: the end of the Case II part; the frame nearest t_ref);
  ref_in_pipe, ref_in_elbow, ref_settled  how many grains of S_ref are still in the pipe, in
                the elbow region, settled (anywhere);
  ref_remaining grains of S_ref still in the pipe and (in the elbow region or settled);
  ref_speed_elbow  mean |v| of the grains of S_ref now in the elbow region (the lattice), and
                ref_speed_pipe the same over those anywhere in the pipe;
  ref_contacts  grain-grain contacts between two grains of S_ref (vtk/contacts_*.vtp of the
                same step; -1 without contact files).
Events, each the first output time t > t_ref at which (with --hold H > 0: from which, in every
frame of [t, t + H] or to the end of the run; default H = 0) the condition holds:
  (a) leave     settled_elbow(t) < (1 - --drop) settled_elbow(t_ref), default drop 0.10: grains
                start to leave the settled lattice (paper: +30 %, U = 0.08 m/s);
  (b) slip      ref_speed_elbow(t) > --v-slip (default 0.01 m/s, twice the settling speed,
                about 1/6 of U0): the lattice as a whole moves over the wall (paper: +70 %,
                "from U = 0.10 m/s all grains on the bottom of the elbow are moving
                continuously");
  (c) break     ref_remaining(t) < --remain (default 0.20) |S_ref|: the lattice has broken up
                and left the elbow (paper: +170 %, U = 0.16 m/s).
The same three on the elbow bed as it is, settled or not (for a bed that creeps, where S_ref
is empty); reference: the means over the second before t_ref (t_ref - 1 s, t_ref]; each the
first t > t_ref from which the condition holds in every frame of [t, t + 0.5 s]:
  (a') bed_leave  grains_elbow < (1 - --drop) x its reference mean: the bed loses grains;
  (b') bed_slip   elbow_speed_p10, the 10th percentile of |v| over the elbow's grains, > --v-slip:
                  nearly all of them move ("all grains on the bottom of the elbow are moving
                  continuously");
  (c') bed_break  elbow_contacts, grain-grain contacts with both grains in the elbow, < --remain
                  x its reference mean ("more spaced, with a consequent decrease in the number of
                  contacts").
  A condition that already held in most of the reference second is flagged in the status.
Each is reported as t, U(t) and the rise 100 (U(t) / U0 - 1) %; "not reached" (with why: the
run ended before t_ref, no settled grain at t_ref, or the condition never met before the end)
otherwise. The resolution is the output interval (0.05 s) and, with the paper's 1-s steps, the
step of U: an event at t has U(t) = the velocity of the step it falls in.

Outputs (in DIR, default RUN_DIR/analysis): mitigation.csv (time, U, grains, contacts_grain_grain,
contacts_grain_wall, contacts, grains_elbow, settled_elbow, mean_speed_elbow, elbow_speed_p10,
elbow_contacts, ref_in_pipe,
ref_in_elbow, ref_settled, ref_remaining, ref_speed_elbow, ref_speed_pipe, ref_contacts; the ref_
columns are nan before t_ref), mitigation_events.csv (event, description, threshold, t, U,
rise_percent, paper_U, paper_rise_percent, status), mitigation_summary.csv, mitigation.png
(contacts against time with U(t) on a twin axis and the event lines; settled grains; speeds).
"""
import os
import sys

import numpy as np

from ibdem import reader as ir
from ibdem.analyses.settled import settled_elbow_flags

NAME = "mitigation"
# The paper (Schnorr Filho, Lima & Franklin, Powder Technol. 395 (2022) 811-821, §4 and
# Conclusions): event -> (U in m/s as stated in the text, rise over 0.06 m/s in % as stated).
PAPER_EVENTS = {"leave": (0.08, 30.0), "slip": (0.10, 70.0), "break": (0.16, 170.0)}
BED_HOLD = 0.5  # s: how long a bed event's condition must hold (outputs every 0.05 s: 11 frames)


def inlet_velocity_fn(case):
    """U(t) of the case's inlet: the schedule interpolated linearly, constant outside."""
    inlet = case.get("inlet", {})
    sched = inlet.get("schedule")
    if sched:
        ts = np.array([float(p[0]) for p in sched])
        us = np.array([float(p[1]) for p in sched])
        return lambda t: np.interp(t, ts, us)
    u = float(inlet.get("velocity", 0.06))
    return lambda t: np.full(np.shape(t), u) if np.ndim(t) else u


def analyse(run, t_ref=10.0, drop=0.10, v_slip=0.01, remain=0.20, v_settle=0.005,
            t_settle=0.5, margin=None, hold=0.0):
    frames = run.particle_frames()
    flags, s_range = settled_elbow_flags(run, frames, v_settle, t_settle, margin)
    ufn = inlet_velocity_fn(run.case)
    u0 = float(ufn(0.0))
    s = run.series()
    st = s["time"]
    step = run.fluid_step
    srow = {round(x / step): i for i, x in enumerate(st)}
    cmap = {c.step: c for c in run.contact_frames()}
    times = np.array([fr.time for fr in frames])
    t_end = float(times[-1]) if len(times) else float("nan")
    # the reference frame: nearest t_ref, only if the run got there
    k_ref = None
    if len(times) and t_end >= t_ref - 0.5 * (times[1] - times[0] if len(times) > 1 else 0):
        k_ref = int(np.argmin(np.abs(times - t_ref)))
    ref_ids = set()
    if k_ref is not None:
        st_, el_ = flags[k_ref]
        ref_ids = set(frames[k_ref].id[st_ & el_].tolist())
    rows = []
    for k, (fr, (settled, elbow)) in enumerate(zip(frames, flags)):
        i = srow.get(round(fr.time / step))
        gg = s["contacts_grain_grain"][i] if i is not None else np.nan
        gw = s["contacts_grain_wall"][i] if i is not None else np.nan
        grains = s["grains"][i] if i is not None else fr.n
        spd = fr.speed()
        cf = cmap.get(fr.step)
        e_c = np.nan  # grain-grain contacts with both grains in the elbow
        if cf is not None:
            ia, ib = ir.contact_indices(fr, cf)
            gg_m = (cf.wall == 0) & (ia >= 0) & (ib >= 0)
            e_c = int((elbow[ia[gg_m]] & elbow[ib[gg_m]]).sum())
        row = [fr.time, float(ufn(fr.time)), grains, gg, gw, gg + gw, int(elbow.sum()),
               int((settled & elbow).sum()),
               float(spd[elbow].mean()) if elbow.any() else np.nan,
               float(np.percentile(spd[elbow], 10)) if elbow.any() else np.nan, e_c]
        if k_ref is not None and k >= k_ref:
            inref = np.array([g in ref_ids for g in fr.id.tolist()], bool)
            rem = inref & (elbow | settled)
            ref_c = -1
            if cf is not None and len(ref_ids):
                ref_c = int((inref[ia[gg_m]] & inref[ib[gg_m]]).sum())
            elif cf is not None:
                ref_c = 0
            row += [int(inref.sum()), int((inref & elbow).sum()), int((inref & settled).sum()),
                    int(rem.sum()),
                    float(spd[inref & elbow].mean()) if (inref & elbow).any() else np.nan,
                    float(spd[inref].mean()) if inref.any() else np.nan, ref_c]
        else:
            row += [np.nan] * 7
        rows.append(row)
    a = np.array(rows, float).reshape(-1, len(COLUMNS))
    col = {c: a[:, j] for j, c in enumerate(COLUMNS)}

    n_ref = len(ref_ids)
    settled_ref = float(col["settled_elbow"][k_ref]) if k_ref is not None else np.nan
    conds = {
        "leave": (f"settled_elbow < (1 - {drop:g}) x settled_elbow(t_ref)",
                  f"{(1 - drop) * settled_ref:.6g} grains" if k_ref is not None else "",
                  lambda c: c["settled_elbow"] < (1 - drop) * settled_ref),
        "slip": (f"mean |v| of the t_ref-settled grains in the elbow > {v_slip:g} m/s",
                 f"{v_slip:g} m/s", lambda c: c["ref_speed_elbow"] > v_slip),
        "break": (f"t_ref-settled grains in the pipe and (in the elbow or settled) < {remain:g}"
                  " x their number at t_ref",
                  f"{remain * n_ref:.6g} grains" if k_ref is not None else "",
                  lambda c: c["ref_remaining"] < remain * n_ref),
    }
    events = []
    for name, (desc, thr, cond) in conds.items():
        pu, pr = PAPER_EVENTS[name]
        t_ev = u_ev = rise = np.nan
        if k_ref is None:
            status = (f"not reached: the run ended at t = {t_end:.6g} s, before t_ref = "
                      f"{t_ref:g} s")
        elif name != "leave" and n_ref == 0:
            status = f"not reached: no settled grain in the elbow at t_ref = {t_ref:g} s"
        elif name == "leave" and not settled_ref > 0:
            status = f"not reached: no settled grain in the elbow at t_ref = {t_ref:g} s"
        else:
            with np.errstate(invalid="ignore"):
                ok = cond(col) & (col["time"] > times[k_ref] + 1e-9)
            hit = [j for j in np.flatnonzero(ok)
                   if ok[(col["time"] >= col["time"][j] - 1e-9)
                         & (col["time"] <= col["time"][j] + hold + 1e-9)].all()]
            if len(hit):
                j = hit[0]
                t_ev, u_ev = float(col["time"][j]), float(col["U"][j])
                rise = 100.0 * (u_ev / u0 - 1.0)
                status = "reached"
            else:
                status = f"not reached by the end of the run (t = {t_end:.6g} s)"
        events.append((name, desc, thr, t_ev, u_ev, rise, pu, pr, status))
    events += bed_events(col, times[k_ref] if k_ref is not None else np.nan, u0, drop, v_slip,
                         remain, t_end)
    info = dict(u0=u0, t_ref=float(times[k_ref]) if k_ref is not None else np.nan,
                n_ref=n_ref, settled_ref=settled_ref, t_end=t_end, s_range=s_range)
    return a, events, info


def bed_events(col, t_ref, u0, drop, v_slip, remain, t_end, hold=BED_HOLD):
    """The three events on the elbow bed as it is, settled or not (see the module's doc):
    reference = the means over (t_ref - 1 s, t_ref]; each event the first t > t_ref from which
    its condition holds in every frame of [t, t + hold]. Rows as analyse()'s events."""
    out = []
    t = col["time"]
    ref = (t > t_ref - 1.0 - 1e-9) & (t <= t_ref + 1e-9) if np.isfinite(t_ref) else t < -1
    with np.errstate(invalid="ignore"):
        n0 = float(np.nanmean(col["grains_elbow"][ref])) if ref.any() else np.nan
        c0 = float(np.nanmean(col["elbow_contacts"][ref])) if ref.any() else np.nan
    conds = {
        "bed_leave": (f"grains in the elbow < (1 - {drop:g}) x their mean over the second "
                      "before t_ref", f"{(1 - drop) * n0:.6g} grains",
                      lambda c: c["grains_elbow"] < (1 - drop) * n0, "leave"),
        "bed_slip": (f"10th percentile of |v| of the elbow's grains > {v_slip:g} m/s (nearly "
                     "all of them moving)", f"{v_slip:g} m/s",
                     lambda c: c["elbow_speed_p10"] > v_slip, "slip"),
        "bed_break": (f"grain-grain contacts within the elbow < {remain:g} x their mean over "
                      "the second before t_ref", f"{remain * c0:.6g} contacts",
                      lambda c: c["elbow_contacts"] < remain * c0, "break"),
    }
    for name, (desc, thr, cond, paper) in conds.items():
        pu, pr = PAPER_EVENTS[paper]
        t_ev = u_ev = rise = np.nan
        if not ref.any():
            status = f"not reached: the run ended at t = {t_end:.6g} s, before t_ref"
        else:
            with np.errstate(invalid="ignore"):
                ok = cond(col)
            before = float(ok[ref].mean())
            after = ok & (t > t_ref + 1e-9)
            hit = [j for j in np.flatnonzero(after)
                   if ok[(t >= t[j] - 1e-9) & (t <= t[j] + hold + 1e-9)].all()
                   and t[j] + hold <= t_end + 1e-9]
            if hit:
                j = hit[0]
                t_ev, u_ev = float(t[j]), float(col["U"][j])
                rise = 100.0 * (u_ev / u0 - 1.0)
                status = "reached"
            else:
                status = f"not reached by the end of the run (t = {t_end:.6g} s)"
            if before > 0.5:
                status += (f"; the condition already held in {100 * before:.0f} % of the "
                           "reference second (before any rise)")
        out.append((name, desc, thr, t_ev, u_ev, rise, pu, pr, status))
    return out


COLUMNS = ["time", "U", "grains", "contacts_grain_grain", "contacts_grain_wall", "contacts",
           "grains_elbow", "settled_elbow", "mean_speed_elbow", "elbow_speed_p10",
           "elbow_contacts", "ref_in_pipe", "ref_in_elbow",
           "ref_settled", "ref_remaining", "ref_speed_elbow", "ref_speed_pipe", "ref_contacts"]
EVENT_COLUMNS = ["event", "description", "threshold", "t", "U", "rise_percent", "paper_U",
                 "paper_rise_percent", "status"]


def run(run, out, t_ref=10.0, drop=0.10, v_slip=0.01, remain=0.20, v_settle=0.005,
        t_settle=0.5, margin=None, hold=0.0):
    a, events, info = analyse(run, t_ref, drop, v_slip, remain, v_settle, t_settle, margin,
                              hold)
    int_cols = {"grains", "contacts_grain_grain", "contacts_grain_wall", "contacts",
                "grains_elbow", "settled_elbow", "elbow_contacts", "ref_in_pipe", "ref_in_elbow", "ref_settled",
                "ref_remaining", "ref_contacts"}
    rows = [[int(v) if (c in int_cols and np.isfinite(v)) else v for c, v in zip(COLUMNS, r)]
            for r in a]
    ir.write_csv(os.path.join(out, NAME + ".csv"), COLUMNS, rows)
    ir.write_csv(os.path.join(out, NAME + "_events.csv"), EVENT_COLUMNS, events)
    summary = [
        ("u0", info["u0"], "m/s", "inlet velocity at t = 0 (the reference of the rises)"),
        ("t_ref", info["t_ref"], "s", "time of the reference frame (nearest --t-ref)"),
        ("settled_elbow_ref", info["settled_ref"], "-",
         f"settled grains in the elbow at t_ref (|v| < {v_settle} m/s for {t_settle} s)"),
        ("t_end", info["t_end"], "s", "last particle frame"),
    ]
    for name, _, _, t_ev, u_ev, rise, _, pr, status in events:
        summary += [(f"{name}_t", t_ev, "s", f"event {name}: first time ({status})"),
                    (f"{name}_U", u_ev, "m/s", f"event {name}: U at that time"),
                    (f"{name}_rise", rise, "%", f"event {name}: 100 (U/U0 - 1); paper {pr:g} %")]
    ir.write_summary(os.path.join(out, NAME + "_summary.csv"), summary)
    plot(run, a, events, info, os.path.join(out, NAME + ".png"), v_slip)
    return summary


def plot(run, a, events, info, path, v_slip):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c = {n: a[:, j] for j, n in enumerate(COLUMNS)}
    t = c["time"]
    fig, ax = plt.subplots(3, 1, figsize=(7.5, 8.5), sharex=True)
    ax[0].plot(t, c["contacts"], "k-", label="all contacts")
    ax[0].plot(t, c["contacts_grain_grain"], "b-", lw=0.8, label="grain-grain")
    ax[0].plot(t, c["contacts_grain_wall"], "r-", lw=0.8, label="grain-wall")
    ax[0].plot(t, c["elbow_contacts"], "c-", lw=0.8, label="grain-grain within the elbow")
    ax[0].set_ylabel("contacts")
    tw = ax[0].twinx()
    tw.plot(t, c["U"], "g-", lw=1.2, label="U(t)")
    tw.set_ylabel("U (m/s)", color="g")
    ax[1].plot(t, c["grains_elbow"], "0.5", label="grains in the elbow")
    ax[1].plot(t, c["settled_elbow"], "k-", label="settled in the elbow")
    ax[1].plot(t, c["ref_remaining"], "m-", label="of the t_ref-settled: remaining")
    ax[1].plot(t, c["ref_settled"], "c--", label="of the t_ref-settled: still settled")
    ax[1].set_ylabel("grains")
    ax[2].plot(t, c["mean_speed_elbow"], "0.5", label="mean |v|, grains in the elbow")
    ax[2].plot(t, c["elbow_speed_p10"], "k:", lw=0.8, label="10th percentile |v| in the elbow")
    ax[2].plot(t, c["ref_speed_elbow"], "m-", label="mean |v|, t_ref-settled in the elbow")
    ax[2].axhline(v_slip, color="m", ls=":", lw=0.8, label=f"v_slip = {v_slip:g} m/s")
    ax[2].set_ylabel("speed (m/s)")
    ax[2].set_xlabel("t (s)")
    colours = {"leave": "orange", "slip": "red", "break": "purple", "bed_leave": "orange",
               "bed_slip": "red", "bed_break": "purple"}
    for x in ax:
        if np.isfinite(info["t_ref"]):
            x.axvline(info["t_ref"], color="0.3", ls="--", lw=0.8)
        for name, _, _, t_ev, u_ev, rise, _, pr, _ in events:
            if np.isfinite(t_ev):
                x.axvline(t_ev, color=colours[name], lw=1.0,
                          ls=":" if name.startswith("bed_") else "-",
                          label=f"{name}: t = {t_ev:.2f} s, {rise:+.0f} % (paper {pr:+.0f} %)"
                          if x is ax[1] else None)
        x.legend(fontsize=7, loc="upper left")
    tw.legend(fontsize=7, loc="upper right")
    missed = [e[0] for e in events if not np.isfinite(e[3])]
    fig.suptitle(f"{run.case.get('title', '')}\nt_ref = {info['t_ref']:.3g} s, "
                 f"{info['n_ref']} settled grains in the elbow then"
                 + (f"; not reached: {', '.join(missed)}" if missed else ""), fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _args(ap):
    ap.add_argument("--t-ref", type=float, default=10.0,
                    help="reference time: the lattice is the grains settled then (default 10 s)")
    ap.add_argument("--drop", type=float, default=0.10,
                    help="event leave: relative drop of the settled count (default 0.10)")
    ap.add_argument("--v-slip", type=float, default=0.01,
                    help="event slip: mean speed of the lattice grains (default 0.01 m/s)")
    ap.add_argument("--remain", type=float, default=0.20,
                    help="event break: fraction of the lattice grains remaining (default 0.20)")
    ap.add_argument("--hold", type=float, default=0.0,
                    help="an event needs its condition in every frame of [t, t + hold] "
                         "(or to the end of the run; default 0 s: the first frame)")
    ap.add_argument("--v-settle", type=float, default=0.005, help="settled speed (m/s)")
    ap.add_argument("--t-settle", type=float, default=0.5, help="settled duration (s)")
    ap.add_argument("--margin", type=float, default=None,
                    help="elbow region: bend +- this arc length (m, default 0.5 D)")


def main():
    return ir.analysis_main(__doc__, run, _args)


if __name__ == "__main__":
    main()
