#!/usr/bin/python3
"""Prints the wave-speed table of dem_run summaries (JSON written by --summary); stdlib only.

usage: speeds_table.py SUMMARY.json [...]
Each summary is one run or a sweep (with "runs"); one line per run and estimator.
"""
import json
import sys


def rows(path):
    with open(path) as f:
        d = json.load(f)
    runs = d.get("runs", [d])
    for r in runs:
        label = r.get("scene", "?")
        if "sweep_value" in r:
            label += " [%s=%s]" % (d.get("sweep_key", "?"), r["sweep_value"])
        speeds = r.get("wave_speeds", [])
        if not speeds:
            yield label, "-", "-", "no wave speed (no probes)", r
        for w in speeds:
            if "error" in w:
                yield label, w["signal"], w["method"], "failed: " + w["error"][:60], r
            elif not w.get("arrival", True):
                yield label, w["signal"], w["method"], "no arrival: " + w["reason"], r
            elif w.get("kind") == "precursor":
                yield label, w["signal"], w["method"], "precursor, not a speed: " + w["reason"], r
            else:
                yield label, w["signal"], w["method"], "%8.2f +- %5.2f m/s  (dz = %.4f m)" % (
                    w["speed"], w["speed_uncertainty"], abs(w["position1"] - w["position0"])), r


def linearity(r):
    """Contacts at the Coulomb limit / opened, as counts and as a fraction of the contacts, and the
    energy the sliding took as a fraction of the energy put in (the summary's energy_balance)."""
    sl, op = r.get("contacts_max_sliding", 0), r.get("contacts_opened", 0)
    n = r.get("n_contacts", 0) + r.get("n_wall_contacts", 0)
    text = "%d/%d" % (sl, op)
    if n and (sl or op):
        text += " of %d (%.1e/%.1e)" % (n, sl / n, op / n)
    bal = r.get("energy_balance")
    if bal and bal.get("input", 0) > 0 and bal.get("dissipated_sliding", 0) > 0:
        text += ", sliding work %.1e of the input" % (bal["dissipated_sliding"] / bal["input"])
    return text


def main(paths):
    print("%-40s %-34s %-18s %-36s %s" % ("scene", "signal", "method", "speed", "sliding/opened"))
    for p in paths:
        for label, signal, method, text, r in rows(p):
            print("%-40s %-34s %-18s %-36s %s" % (label, signal, method, text, linearity(r)))


if __name__ == "__main__":
    main(sys.argv[1:])
