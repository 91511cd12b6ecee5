#!/usr/bin/python3
"""Draws wave_report's figures and index.html from report.json.

Every number comes from report.json, which wave_report (C++) computed; this script only draws and
formats. Usage:
    wave_report_plot.py report DIR     figures + DIR/index.html from DIR/report.json
    wave_report_plot.py gallery DIR    DIR/index.html linking every DIR/*/index.html
Needs Debian's python3-matplotlib (run with /usr/bin/python3). The pages use no network resources.
"""
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

STYLE = {"DEM": "-", "continuum": "--"}
CSS = ("body{font-family:sans-serif;max-width:70em;margin:1em auto;padding:0 1em}"
       "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 8px;"
       "text-align:right}th{background:#eee}td.l{text-align:left}img{max-width:100%}")


def esc(text):
    return html.escape(str(text))


def fmt(value, digits=5):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "&ndash;"
    return f"{value:.{digits}g}"


def finish(fig, ax, path, title):
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def time_axes(ax, section):
    for s in section["series"]:
        ax.plot([t * 1e6 for t in s["time"]], s["values"], STYLE.get(s.get("model", "DEM"), "-"),
                label=s["label"], lw=1.2)
    ax.set_xlabel("time t [µs]")
    ax.set_ylabel(section["ylabel"])


def time_figure(section, path, title):
    fig, ax = plt.subplots(figsize=(8, 4.2))
    time_axes(ax, section)
    finish(fig, ax, path, title)


def scaling_axes(ax, curves, key, ylabel):
    # Estimators of one wave often agree to a fraction of a percent: distinct open markers of decreasing
    # size keep each one visible on top of the others.
    markers = "osD^v<>"
    for n, c in enumerate(curves):
        x, y = c["x"], c["y"]
        err = [e if e is not None else 0.0 for e in c["error"]]
        err_txt = f" ± {c['exponent_error']:.1e}" if c.get("exponent_error") is not None else ""
        line = ax.errorbar(x, y, yerr=err, fmt=markers[n % len(markers)], ms=9 - 1.5 * (n % 4), mfc="none",
                           capsize=2, label=f"{c['label']}: exponent {c['exponent']:.4f}{err_txt}")
        lo, hi = min(x), max(x)
        xs = [lo * (hi / lo) ** (k / 40) for k in range(41)]
        ax.plot(xs, [c["prefactor"] * v ** c["exponent"] for v in xs], "-", lw=0.8, color=line[0].get_color())
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(key)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)


def scaling_figure(section, path, title):
    panels = [("speeds", "wave speed [m/s]")] + ([("moduli", "modulus rho v^2 [Pa]")] if section["moduli"] else [])
    fig, axes = plt.subplots(1, len(panels), figsize=(6.5 * len(panels), 4.6), squeeze=False)
    for ax, (name, ylabel) in zip(axes[0], panels):
        scaling_axes(ax, section[name], section["key"], ylabel)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def scaling_caption(section):
    return (f"Speeds and moduli against {section['key']} (log-log), with the fitted power-law exponents "
            "(least squares of the logarithms; Hertzian contacts give 1/6 for speeds and 1/3 for moduli)")


def scaling_table(section):
    out = ["<table><tr><th>quantity</th><th>curve</th><th>exponent</th><th>&plusmn;</th>"
           "<th>rms log residual</th></tr>"]
    for name in ("speeds", "moduli"):
        for c in section[name]:
            out.append(f"<tr><td class=\"l\">{esc(c['quantity'])}</td><td class=\"l\">{esc(c['label'])}</td>"
                       f"<td>{fmt(c['exponent'], 5)}</td><td>{fmt(c.get('exponent_error'), 2)}</td>"
                       f"<td>{fmt(c.get('rms_log_residual'), 2)}</td></tr>")
    out.append("</table>")
    return "\n".join(out)


def energy_figure(section, path, title):
    # The balance is a residual a few orders below the dissipation: on its own axes, or it would sit on zero.
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(12, 4.2))
    balance = [s for s in section["series"] if s["label"].startswith("balance")]
    time_axes(a0, {**section, "series": [s for s in section["series"] if s not in balance]})
    a0.set_title("dissipation measured in the force pass", fontsize=10)
    a0.grid(alpha=0.3)
    a0.legend(fontsize=8)
    time_axes(a1, {**section, "series": balance})
    a1.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    finish(fig, a1, path, title)


def layers_figure(section, path, title):
    # Sender and receiver on their own axes: the receiver's pulse is a fraction of the sender's.
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.6))
    # The time both models recorded (a DEM record for the dispersion fit can be four times the continuum's).
    shared = min(max(s["time"]) for key in ("timed", "stress") for s in section[key]["series"] if s["time"])
    for row, key, what in ((0, "timed", "the signal the speeds are timed on"), (1, "stress", "the layer stress")):
        for col, probe in enumerate(("sender", "receiver")):
            ax = axes[row][col]
            part = {**section[key], "series": [s for s in section[key]["series"] if s.get("probe", probe) == probe]}
            time_axes(ax, part)
            ax.set_xlim(0, shared * 1e6)
            if row == 0 and col == 1:
                continue
            ax.set_title(f"{what}: {probe}", fontsize=10)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    finish(fig, axes[0][1], path, title + ": receiver")


def band_caption(section):
    """The layer figure's caption: the band both models were low-passed to, when they were."""
    text = "Layer signals at the sender z0 and receiver z1"
    band = section.get("band")
    if band:
        text += (f", DEM and continuum both low-passed (zero phase, raised cosine from {band['f_pass'] * 1e-3:.4g} "
                 f"to {band['f_stop'] * 1e-3:.4g} kHz) to the band the continuum's mesh resolves: {band['basis']}")
    return text


def spectra_figure(spectra, path, title):
    fig, a0 = plt.subplots(figsize=(8, 4.2))
    f_max = spectra[0]["frequency"][-1]  # the DEM's band (the first model): beyond it the lattice passes nothing
    for s in spectra:
        keep = [i for i, f in enumerate(s["frequency"]) if f <= f_max]
        s = {key: ([s[key][i] for i in keep] if isinstance(s[key], list) else s[key]) for key in s}
        f_khz = [f * 1e-3 for f in s["frequency"]]
        ls = STYLE.get(s["model"], "-")
        a0.semilogy(f_khz, s["sender_amplitude"], ls, label=f"{s['model']} first probe")
        a0.semilogy(f_khz, s["receiver_amplitude"], ls, label=f"{s['model']} second probe")
    a0.set_xlabel("frequency f [kHz]")
    a0.set_ylabel(f"amplitude spectrum [signal unit] ({spectra[0]['signal']})")
    a0.set_title("spectra of the direct arrival at the two probes", fontsize=10)
    a0.grid(alpha=0.3)
    finish(fig, a0, path, title)


def attenuation_figure(att, path, title):
    fig, (a0, a1, a2) = plt.subplots(1, 3, figsize=(15, 4.4))
    for m in att["models"]:
        f_khz = [f * 1e-3 for f in m["frequency"]]
        ls = STYLE.get(m["model"], "-")
        a0.semilogy(f_khz, m["sender_amplitude"], ls, label=f"{m['model']}")
        a1.plot(f_khz, m["alpha"], ls, marker=".", ms=3,
                label=f"{m['model']}: {m['receivers']} receivers over {m['distance']:.4g} m")
        vp = [(f, v) for f, v in zip(f_khz, m["phase_velocity"]) if v is not None]
        vg = [(f, v) for f, v in zip(f_khz, m["group_velocity"]) if v is not None]
        a2.plot([f for f, _ in vp], [v for _, v in vp], ls, marker=".", ms=3, label=f"{m['model']} phase v_p")
        a2.plot([f for f, _ in vg], [v for _, v in vg], ls, marker="x", ms=3, alpha=0.6, label=f"{m['model']} group v_g")
    for k, r in enumerate(att["references"]):
        f_khz = [f * 1e-3 for f in r["frequency"]]
        col = ["k", "tab:red", "tab:green"][k % 3]
        a1.plot(f_khz, r["alpha"], "-", color=col, lw=1, alpha=0.8, label=r["label"])
        a2.plot(f_khz, r["phase_velocity"], "-", color=col, lw=1, alpha=0.8, label=r["label"] + " v_p")
    a0.set_xlabel("frequency f [kHz]")
    a0.set_ylabel("first receiver's amplitude spectrum")
    a0.set_title("the band shown (>= 3 % of the peak)", fontsize=10)
    a0.grid(alpha=0.3)
    a0.legend(fontsize=8)
    a1.set_xlabel("frequency f [kHz]")
    a1.set_ylabel("attenuation alpha(f) = -ln|H| / d [Np/m]")
    a1.grid(alpha=0.3)
    a1.legend(fontsize=7)
    a2.set_xlabel("frequency f [kHz]")
    a2.set_ylabel("velocity [m/s]")
    a2.legend(fontsize=7)
    finish(fig, a2, path, title)


def attenuation_caption(att):
    parts = []
    for m in att["models"]:
        parts.append(f"{m['model']}: {m['receivers']} receivers downstream of the {m['source']}, "
                     f"{m['distance']:.4g} m apart, windows of {m['window_seconds'] * 1e6:.4g} us from the first "
                     f"possible arrival (at {m['reference_speed']:.4g} m/s) to before the first unwanted one")
    text = "Attenuation and velocities of the direct wave: " + "; ".join(parts)
    if att.get("notes"):
        text += ". " + "; ".join(att["notes"])
    return text


def front_lines(st, t_max):
    """Each front as (label, z list, t list in us) with None where the line wraps or reflects."""
    lines = []
    if "source" not in st:
        return lines
    z0 = st["source"]
    for fr in st["fronts"]:
        v = fr["speed"]
        ts = [t_max * i / 400 for i in range(401)]
        label = f"{fr['model']} front, {fr['method']} speed {v:.4g} m/s"
        if st.get("periodic"):
            lo, period = st["z_lo"], st["period"]
            for sign in (1, -1):
                zs, tt, last = [], [], None
                for t in ts:
                    z = lo + (z0 - lo + sign * v * t) % period
                    if last is not None and abs(z - last) > 0.5 * period:
                        zs.append(None), tt.append(None)
                    zs.append(z), tt.append(t * 1e6)
                    last = z
                lines.append((label if sign > 0 else None, zs, tt))
        elif "far_wall" in st:
            zf = st["far_wall"]
            length = abs(zf - z0)
            sense = 1 if zf > z0 else -1
            zs, tt = [], []
            for t in ts:
                d = (v * t) % (2 * length)
                zs.append(z0 + sense * (d if d <= length else 2 * length - d))
                tt.append(t * 1e6)
            lines.append((label, zs, tt))
    return lines


def space_time_figure(st, path, title):
    maps = st["maps"]
    fig, axes = plt.subplots(1, len(maps), figsize=(6.5 * len(maps), 5.2), squeeze=False)
    styles = {"DEM": "k-", "continuum": "m--"}
    shared = min(max(m["time"]) for m in maps)  # the time every model recorded (the DEM's may be longer)
    for ax, m in zip(axes[0], maps):
        flat = sorted(abs(x) for row in m["values"] for x in row)
        scale = flat[int(0.995 * (len(flat) - 1))] or 1.0  # robust colour range: the 99.5th percentile
        t_us = [t * 1e6 for t in m["time"]]
        grid = [[m["values"][iz][it] for iz in range(len(m["z"]))] for it in range(len(m["time"]))]
        mesh = ax.pcolormesh([z * 1e3 for z in m["z"]], t_us, grid, shading="nearest", cmap="RdBu_r",
                             vmin=-scale, vmax=scale)
        fig.colorbar(mesh, ax=ax, label=f"{st['field']} (less its rest value)")
        for label, zs, tt in front_lines(st, shared):
            model = label.split(" ")[0] if label else None
            ax.plot([z * 1e3 if z is not None else None for z in zs], tt,
                    styles.get(model, "g:") if model else "k-", lw=0.9, alpha=0.8, label=label)
        ax.set_xlim(min(m["z"]) * 1e3, max(m["z"]) * 1e3)
        ax.set_ylim(0, shared * 1e6)
        ax.set_xlabel("z [mm]")
        ax.set_ylabel("time t [us]")
        ax.set_title(m["model"], fontsize=10)
        if any(label for label, _, _ in front_lines(st, shared)):
            ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def space_time_caption(st):
    fr = "; ".join(f"{f['model']} {f['method']} {f['speed']:.4g} m/s" for f in st["fronts"])
    return (f"Space-time picture of {st['field']} per layer (colour: signed, clipped at the 99.5th percentile of |value|), "
            f"fronts drawn from the source at the measured speeds ({fr or 'none measured'})")


def dispersion_figure(d, path, title):
    fig, ax = plt.subplots(figsize=(8, 5.5))
    m = d["map"]
    f_khz = [w / (2 * math.pi) * 1e-3 for w in m["omega"]]
    # log10 power as (omega rows, k columns)
    grid = [[m["log10_power"][ik][iw] for ik in range(len(m["k"]))] for iw in range(len(m["omega"]))]
    mesh = ax.pcolormesh(m["k"], f_khz, grid, shading="nearest", cmap="viridis", vmin=-8, vmax=0)
    fig.colorbar(mesh, ax=ax, label=f"log10 power of {d['field']} (relative)")
    if "lattice" in d:
        lat = d["lattice"]
        for b, band in enumerate(lat["bands"]):
            for sign in (1, -1):
                ax.plot([sign * k for k in lat["k"]], [w / (2 * math.pi) * 1e-3 for w in band], "-", color="w",
                        lw=0.8, alpha=0.9, label="lattice bands (6 DOF)" if b == 0 and sign > 0 else None)
    if d.get("continuum_speed"):
        c = d["continuum_speed"]
        ks = [-d["k_zone_edge"], 0, d["k_zone_edge"]]
        ax.plot(ks, [abs(k) * c / (2 * math.pi) * 1e-3 for k in ks], "c--", lw=1,
                label=f"continuum omega = c k, c = {c:.4g} m/s")
    modes = d["modes"]
    ax.plot(modes["k"], [w / (2 * math.pi) * 1e-3 for w in modes["omega"]], "k+", ms=7,
            label="DEM mode fits")
    ax.set_xlim(min(m["k"]), max(m["k"]))
    ax.set_ylim(0, max(f_khz))
    ax.set_xlabel("wave number k [rad/m] (k > 0: travelling towards +axis)")
    ax.set_ylabel("frequency f = omega / 2 pi [kHz]")
    finish(fig, ax, path, title)


def speeds_table(rows):
    out = ["<table><tr><th>source</th><th>method</th><th>wave</th><th>speed [m/s]</th>"
           "<th>&plusmn; [m/s]</th><th>detail</th></tr>"]
    for r in rows:
        out.append(f"<tr><td class=l>{esc(r['source'])}</td><td class=l>{esc(r['method'])}</td>"
                   f"<td class=l>{esc(r['wave'])}</td><td>{fmt(r['speed'], 6)}</td>"
                   f"<td>{fmt(r['uncertainty'], 2)}</td><td class=l>{esc(r['detail'])}</td></tr>")
    out.append("</table>")
    return "\n".join(out)


def voigt_table(name, c):
    labels = ["xx", "yy", "zz", "yz", "xz", "xy"]
    out = [f"<table><tr><th>{esc(name)} [MPa]</th>" + "".join(f"<th>{l}</th>" for l in labels) + "</tr>"]
    for i, row in enumerate(c):
        out.append(f"<tr><th>{labels[i]}</th>" + "".join(f"<td>{v * 1e-6:.4f}</td>" for v in row) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def report(folder):
    with open(os.path.join(folder, "report.json")) as f:
        r = json.load(f)
    scene = r.get("scene", "")
    # (section = PNG name, drawer, title, caption); a figure for each section the report has.
    kinds = [
        ("walls", time_figure, lambda d: f"{scene}: wall stresses (seed Fig. 2)",
         lambda d: "Wall stresses at the agitation and receiver walls"),
        ("sweep", time_figure, lambda d: f"{scene}: receiver wall, sweep over {d['key']} (seed Fig. 3)",
         lambda d: f"Receiver wall stress for each {d['key']}"),
        ("scaling", scaling_figure, lambda d: f"{scene}: against {d['key']}", scaling_caption),
        ("layers", layers_figure, lambda d: f"{scene}: layers at z0 and z1 (seed Fig. 4)",
         band_caption),
        ("spectra", spectra_figure, lambda d: f"{scene}: spectra at the two probes",
         lambda d: "Spectra of the direct arrival at the two probes (in a periodic column the first is the "
                   "perturbed layer itself: their ratio is not an attenuation)"),
        ("attenuation", attenuation_figure, lambda d: f"{scene}: attenuation and velocities per frequency",
         attenuation_caption),
        ("space_time", space_time_figure, lambda d: f"{scene}: the wave in space and time", space_time_caption),
        ("energy", energy_figure, lambda d: f"{scene}: energy balance E + D - W - E0",
         lambda d: f"Energy balance: dissipation measured in the force pass; max |E + D - W - E0| = "
                   f"{fmt(d['residual_relative'], 2)} of the energy put in ({fmt(d['input'], 4)} J)"),
        ("dispersion", dispersion_figure, lambda d: f"{scene}: k-omega map ({d['wave']} wave)",
         lambda d: "k-omega map with lattice branches and the continuum line"),
    ]
    figures = []
    for key, draw, title, caption in kinds:
        if r.get(key) and (key != "attenuation" or r[key].get("models")):
            draw(r[key], os.path.join(folder, key + ".png"), title(r[key]))
            figures.append((key + ".png", caption(r[key])))
    body = [f"<h1>{esc(scene)}</h1>", "<p>Inputs: " + ", ".join(
        f"{esc(k)} <code>{esc(v)}</code>" for k, v in r["inputs"].items() if v) + "</p>",
        "<h2>Wave speeds</h2>", speeds_table(r["speeds"])]
    for png, caption in figures:
        body.append(f"<h2>{esc(caption)}</h2><img src=\"{png}\" alt=\"{esc(caption)}\">")
        if png == "scaling.png":
            body.append(scaling_table(r["scaling"]))
    if r.get("stiffness"):
        st = r["stiffness"]
        body.append(f"<h2>Stiffness tensor (Voigt)</h2><p>rho_bulk = {fmt(st['rho_bulk'], 6)} kg/m&sup3;, "
                    f"volume = {fmt(st['volume'], 6)} m&sup3;</p>")
        for name, c in st["voigt"].items():
            body.append(voigt_table(name, c))
    write_page(os.path.join(folder, "index.html"), f"grainwave report: {scene}", body)


def write_page(path, title, body):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{esc(title)}</title>"
                f"<style>{CSS}</style></head><body>\n" + "\n".join(body) + "\n</body></html>\n")
    os.replace(tmp, path)


def gallery(folder):
    body = ["<h1>grainwave reports</h1>"]
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name, "report.json")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            r = json.load(f)
        body.append(f"<h2><a href=\"{esc(name)}/index.html\">{esc(name)}</a> ({esc(r.get('scene', ''))})</h2>")
        body.append(speeds_table(r["speeds"]))
    write_page(os.path.join(folder, "index.html"), "grainwave reports", body)


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("report", "gallery"):
        sys.exit("usage: wave_report_plot.py report|gallery DIR")
    (report if sys.argv[1] == "report" else gallery)(sys.argv[2])
