"""Figures of the validation report, regenerated from the model with matplotlib."""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np

from ..bodies import PROBE_CASES, skin_condition
from ..data import read_table
from ..models.ball_on_texture import ball_on_texture
from ..models.finger_on_texture import finger_on_texture
from ..models.probe_on_skin import probe_on_forearm
from ..skin import skin_preset
from .checks.probe import PROBE_LOSS_FRACTION, PROBE_SHEAR_STRENGTH
from .checks.registry import held_out_error, run_checks
from .checks.scaling import load_exponent_table
from .checks.texture import DRY_SD, texture_prediction
from .literature import literature_points

__all__ = ["FIGURES", "render_all"]


_STYLE = {"font.size": 10, "axes.grid": True, "grid.alpha": 0.3, "figure.dpi": 110,
          "savefig.bbox": "tight"}


class _Figures:
    """``subplots`` as pyplot has it, on standalone Figures: no backend is chosen and no global
    state of the user's matplotlib is changed."""

    @staticmethod
    def subplots(*args, figsize=None, **kwargs):
        from matplotlib.figure import Figure

        fig = Figure(figsize=figsize)
        return fig, fig.subplots(*args, **kwargs)


def _fig_modulus_vs_length_scale(plt, ctx=None):
    """E*_eff(a) with the Table 2 band and the literature points (Fig 2.3, Paper B Fig 5)."""
    fig, ax = plt.subplots(figsize=(7, 4.8))
    a = np.geomspace(1e-7, 3e-2, 300)
    for name, color in (("forearm-dry", "C0"), ("forearm-wet", "C1")):
        skin = skin_preset(name)
        lo, hi = skin.modulus_band(a)
        ax.fill_between(a * 1e3, lo, hi, color=color, alpha=0.15,
                        label=f"{name}: Paper B Table 2 range")
        ax.loglog(a * 1e3, skin.effective_modulus(a), color=color, lw=2,
                  label=f"{name}: Eq 2.9 (Table 2.1)")
    pts = literature_points()
    for vivo, marker, label in ((True, "o", "in vivo (Paper B text)"),
                                (False, "s", "isolated SC / epidermis (Paper B text)")):
        sel = [p for p in pts if p.in_vivo == vivo]
        ax.loglog([p.length_scale * 1e3 for p in sel], [p.modulus for p in sel], marker,
                  color="k", mfc="none" if vivo else "0.5", ls="none", label=label)
    ax.set_xlabel("contact length scale a [mm]")
    ax.set_ylabel("effective modulus E*_eff [Pa]")
    ax.set_title("Skin effective modulus against length scale")
    ax.legend(fontsize=8, loc="upper right")
    return fig


def _fig_modulus_vs_indentation(plt, ctx=None):
    """E*_eff against indentation for several indenter radii, delta <= 0.25 R (Paper B Fig 6)."""
    fig, ax = plt.subplots(figsize=(7, 4.5))
    skin = skin_preset("forearm-dry")
    for r in (10e-6, 100e-6, 1e-3, 10e-3):
        d = np.geomspace(1e-8, 0.25 * r, 200)
        ax.loglog(d * 1e6, skin.effective_modulus(np.sqrt(d * r)), lw=2,
                  label=f"R = {r * 1e3:g} mm")
    ax.axvline(10, color="0.4", ls=":", lw=1)
    ax.annotate("delta = 10 um (Paper B abstract)", (10, 2e5), fontsize=8, rotation=90,
                va="bottom", ha="right")
    ax.set_xlabel("indentation delta [um]")
    ax.set_ylabel("effective modulus E*_eff [Pa]")
    ax.set_title("E*_eff against indentation, a = sqrt(delta R) (Paper B Eq 8)")
    ax.legend(fontsize=8)
    return fig


def _fig_probe_areas(plt, ctx=None):
    """A0 and A_real against load for the 7.8 mm glass probe (Ch 2.2)."""
    fig, ax = plt.subplots(figsize=(7, 4.5))
    loads = np.geomspace(0.01, 2.0, 60)
    for skin, ls in (("cleaned", "-"), ("hydrated", "--")):
        res = probe_on_forearm(7.8e-3, loads, shear_strength=PROBE_SHEAR_STRENGTH,
                               work_of_adhesion=skin_condition(skin).work_of_adhesion)
        ax.loglog(loads, res.apparent_contact_area * 1e6, "C0", ls=ls, lw=2,
                  label=f"A0, {skin}")
        ax.loglog(loads, res.real_contact_area * 1e6, "C3", ls=ls, lw=2,
                  label=f"A_real, {skin}")
    m0 = np.polyfit(np.log(loads), np.log(res.apparent_contact_area), 1)[0]
    ax.set_xlabel("normal load F [N]")
    ax.set_ylabel("contact area [mm^2]")
    ax.set_title(f"7.8 mm probe on the forearm (Eq 2.12, 2.21); A0 ~ F^{m0:.2f} at W12 = 0.1 N/m")
    ax.legend(fontsize=8)
    return fig


def _fig_probe_exponents(plt, ctx=None):
    """Exponent n of the nine Table 2.2 cases by skin condition (Fig 2.5)."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    colors = {"cleaned": "C0", "normal": "C2", "hydrated": "C3"}
    for c in PROBE_CASES:
        loads = np.geomspace(c.load_min, c.load_max, 30)
        res = probe_on_forearm(c.probe_radius, loads, shear_strength=PROBE_SHEAR_STRENGTH,
                               loss_fraction=PROBE_LOSS_FRACTION,
                               work_of_adhesion=skin_condition(c.skin).work_of_adhesion)
        ax.bar(c.case, res.exponent_n, color=colors[c.skin])
    for skin, color in colors.items():
        ax.bar(np.nan, np.nan, color=color, label=skin)
    ax.axhspan(0.67, 1.11, color="0.85", zorder=0, label="literature range 0.67-1.11 (Fig 2.1)")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xticks([c.case for c in PROBE_CASES])
    ax.set_xlabel("case of Table 2.2")
    ax.set_ylabel("exponent n of F_mu = k F^n")
    ax.set_ylim(0.5, 1.2)
    ax.set_title(f"Model exponents n (tau = {PROBE_SHEAR_STRENGTH / 1e3:g} kPa, "
                 f"beta = {PROBE_LOSS_FRACTION:g})")
    ax.legend(fontsize=8, loc="lower right")
    return fig


def _fig_contact_vs_texture(plt, ctx=None):
    """Contact ratio and relative indentation against spacing and tip radius at 1 N (Fig 3.3)."""
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.5))
    lam = np.geomspace(10e-6, 300e-6, 100)
    radii = np.array([2e-6, 5e-6, 10e-6, 20e-6])
    rr = np.geomspace(1e-6, 30e-6, 100)
    spacings = np.array([20e-6, 50e-6, 100e-6, 200e-6])
    by_spacing = finger_on_texture(radii[:, None], lam[None, :], 1.0, shear_strength=0.0)
    by_radius = finger_on_texture(rr[None, :], spacings[:, None], 1.0, shear_strength=0.0)
    for col, res, x, labels in ((0, by_spacing, lam, [f"R = {r * 1e6:g} um" for r in radii]),
                                (1, by_radius, rr,
                                 [f"spacing = {s * 1e6:g} um" for s in spacings])):
        ok = np.asarray(res.valid)
        for i, label in enumerate(labels):
            for ax, field in ((axes[0, col], res.contact_ratio),
                              (axes[1, col], res.relative_indentation)):
                ax.loglog(x * 1e6, np.where(ok[i], field[i], np.nan), lw=2, color=f"C{i}",
                          label=label)
                ax.loglog(x * 1e6, np.where(ok[i], np.nan, field[i]), lw=1, ls=":",
                          color=f"C{i}")
    axes[0, 0].set_ylabel("contact ratio A_real/A0 [-]")
    axes[1, 0].set_ylabel("relative indentation a/R [-]")
    axes[1, 0].set_xlabel("spacing [um]")
    axes[1, 1].set_xlabel("tip radius R [um]")
    for ax in axes.ravel():
        ax.legend(fontsize=7)
    fig.suptitle("Fingerpad on textures at 1 N (Eq 3.7-3.8, W12 = 20 mN/m); dotted: invalid")
    return fig


def _bars(plt, skin: str, title: str, how: dict, calibration=None):
    """The Ch 4.2 textures: measured mu against the report's predictions, adhesion /
    deformation split (the same predictions as the ``texture.mu-*`` checks)."""
    rows = [r for r in read_table("measured_friction") if r["skin"] == skin]
    names = [r["texture"] for r in rows]
    measured = np.array([float(r["friction_coefficient"]) for r in rows])
    state = "normal" if skin == "normal" else "damp"
    preds = [texture_prediction(n, state, calibration) for n in names]
    adh = np.array([float(p[0].adhesion_friction_coefficient) for p in preds])
    dfm = np.array([float(p[0].deformation_friction_coefficient) for p in preds])
    held = all(p[2] for p in preds)
    laws = sorted({p[1].shear_law.name for p in preds})
    fig, ax = plt.subplots(figsize=(7, 4.2))
    x = np.arange(len(names))
    ax.bar(x, adh, 0.6, color="C0", label="model: adhesion")
    ax.bar(x, dfm, 0.6, bottom=adh, color="C1", label="model: deformation")
    err = DRY_SD * measured if skin == "normal" else None
    ax.errorbar(x, measured, yerr=err, fmt="kD", capsize=4,
                label="measured (Ch 4.2)" + (", +-20% SD" if err is not None else ""))
    ax.set_xticks(x, names)
    ax.set_ylabel("coefficient of friction [-]")
    ax.set_title(title.format(law="/".join(laws), how=how[held]), fontsize=9)
    ax.legend(fontsize=8)
    return fig


def _fig_dry_textures(plt, ctx=None):
    """Held-out predictions against measured mu for the dry textures (Ch 4.2)."""
    return _bars(plt, "normal", "Dry skin, 1 N: {how} ({law})", {
        True: "default model, each texture left out of its calibration (held out)",
        False: "the given calibration (not held out)"}, _calibration(ctx))


def _fig_damp_textures(plt, ctx=None):
    """Damp skin: measured against the model at 97 AU (Ch 4.2, Fig 4.10; docs/hydration.md)."""
    return _bars(plt, "damp", "Damp skin (97 AU), 1 N: {how} ({law}) with the hydration "
                 "mapping (softer stratum corneum, beta and W12 of the reading)",
                 {True: "dry calibration, held out",
                  False: "the given calibration, not held out"}, _calibration(ctx))


def _fig_prediction_summary(plt, ctx=None):
    """Relative error of every held-out prediction, by check, with the mean |error|."""
    results = [r for r in _results(ctx) if r.section == "prediction" and r.held_out
               and r.relative_error is not None and np.isfinite(r.relative_error)]
    fig, ax = plt.subplots(figsize=(7.5, 1.2 + 0.24 * max(len(results), 4)))
    if not results:
        ax.text(0.5, 0.5, "no held-out prediction checks selected", ha="center",
                transform=ax.transAxes)
        return fig
    groups = list(dict.fromkeys(r.group for r in results))
    y = np.arange(len(results))[::-1]
    err = np.array([100 * r.relative_error for r in results])
    colors = [f"C{groups.index(r.group)}" for r in results]
    ax.barh(y, err, color=colors)
    for g in groups:
        ax.barh(np.nan, np.nan, color=f"C{groups.index(g)}", label=g)
    ax.axvline(0, color="k", lw=0.8)
    ax.set_yticks(y, [r.id for r in results], fontsize=7)
    mean = 100 * held_out_error(results)
    ax.set_xlabel("relative error (predicted - measured) / |measured| [%]")
    ax.set_title(f"Held-out predictions: mean |error| {mean:.1f}% over {len(results)} points",
                 fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    return fig


def _fig_load_exponents(plt, ctx=None):
    """Exponent n of mu ~ F^n on m1-m4 for every law, with Paper D's measured range."""
    table = load_exponent_table()
    fig, ax = plt.subplots(figsize=(7, 4.2))
    textures = table["textures"]
    x = np.arange(len(textures))
    rows = table["laws"]
    width = 0.8 / len(rows)
    for i, row in enumerate(rows):
        ax.bar(x - 0.4 + (i + 0.5) * width, [row["exponents"][t] for t in textures], width,
               color=f"C{i}", edgecolor="k" if row["default"] else "none",
               label=row["law"] + (" (default)" if row["default"] else ""))
    low, high = table["measured"]["metal textures m1-m4"]
    ax.axhspan(low, high, color="0.8", zorder=0, label=f"measured {low:g} to {high:g} (Paper D)")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xticks(x, textures)
    ax.set_ylabel("exponent n of mu ~ F^n (0.5-2 N)")
    ax.set_title("Load exponents on the Paper D metal textures, every law calibrated on the dry "
                 "textures", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    return fig


def _fig_hydration(plt, ctx=None):
    """Damp textures, sandpaper and the TPU ranges: measured against the default law with the
    hydration mapping, on the calibrated contact (default) and on the softened one."""
    from ..api import predict
    from ..calibration import resolve_calibration
    from .checks.hydration import TPU_READINGS, tpu_predictions
    from .checks.sandpaper import sandpaper_measurements

    cal = resolve_calibration(_calibration(ctx))
    damp = [(r["texture"], float(r["friction_coefficient"]))
            for r in read_table("measured_friction") if r["skin"] == "damp"]
    points = [(f"{t} damp", {"texture": t, "skin": "damp"}, mu) for t, mu in damp]
    points += [(f"{g} {s}", {"sandpaper": g, "skin": s}, mu)
               for (g, s), (d, mu) in sandpaper_measurements().items()]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), width_ratios=[2.2, 1])
    x = np.arange(len(points))
    for at, marker, label in (("reference", "o", "model (interface keeps its tau: default)"),
                              ("contact", "x", "model (tau follows the softened contact)")):
        y = [float(predict(**kw, calibration=cal, shear_strength_at=at).friction_coefficient)
             for _, kw, _ in points]
        ax.plot(x, y, marker, color="C0" if at == "reference" else "C3", label=label)
    ax.plot(x, [mu for *_, mu in points], "kD", label="measured (Ch 4.2, Ch 4.3)")
    ax.set_xticks(x, [p[0] for p in points], rotation=35, ha="right", fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("coefficient of friction [-]")
    ax.set_title(f"Damp textures (97 AU) and sandpaper, 1 N, law '{cal.shear_law.name}' "
                 "(dry calibration)", fontsize=9)
    ax.legend(fontsize=7)
    for i, state in enumerate(TPU_READINGS):
        low, high = ((0.6, 1.1), (1.25, 2.3))[i]
        bx.fill_between([i - 0.4, i + 0.4], low, high, color="0.8",
                        label="measured range (Paper D)" if i == 0 else None)
        for j, at in enumerate(("reference", "contact")):
            mu = tpu_predictions(state, cal, at)
            bx.plot([i - 0.15 + 0.3 * j] * 2, [mu.min(), mu.max()], "-",
                    color="C0" if at == "reference" else "C3", lw=4)
    bx.set_xticks([0, 1], [f"{s}\n{r[1]:g} AU" for s, r in TPU_READINGS.items()])
    bx.set_xlim(-0.6, 1.6)
    bx.set_title("TPU1-4, 0.5-2 N (TPU modulus assumed)", fontsize=9)
    bx.legend(fontsize=7)
    return fig


def _fig_sandpaper(plt, ctx=None):
    """Sandpaper P80-P2000: the rough-surface chain on generated grit against the measured
    ends, normal and damp skin, with the adhesion part (Ch 4.3; docs/real-surfaces.md)."""
    from .checks.sandpaper import sandpaper_trend

    trend = sandpaper_trend()
    d = np.array(trend["particle_diameter"]) * 1e6
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    for skin, color in (("normal", "C0"), ("damp", "C3")):
        t = trend["skins"][skin]
        ax.plot(d, t["friction_coefficient"], "o-", color=color, label=f"model, {skin} skin")
        ax.plot(d, t["adhesion_friction_coefficient"], "--", color=color, lw=0.8,
                label=f"  adhesion part, {skin}")
        grades = trend["grades"]
        md = [d[grades.index(g)] for g in t["measured"]]
        ax.plot(md, list(t["measured"].values()), "D", color=color, mec="k", ms=8,
                label=f"measured, {skin} (Ch 4.3)")
    ax.set_xscale("log")
    ax.set_xlabel("particle diameter (FEPA median) [um]")
    ax.set_ylabel("coefficient of friction [-]")
    ax.set_title(f"Sandpaper at 1 N, generated grit, law '{trend['law']}' (dry calibration): "
                 "held out", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    return fig


def _fig_skin_models(plt, ctx=None):
    """E*(a) of Eq 2.9 and of the exact multilayer model, Table 2.1 and fitted, with the in
    vivo literature moduli (docs/skin-elasticity.md)."""
    from dataclasses import replace

    from .skin_models import FITTED_LAYERS, skin_model_comparison

    table = skin_model_comparison()
    base = skin_preset("forearm-dry")
    a = np.geomspace(1e-6, 1e-2, 120)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for method, color in (("thesis", "C0"), ("exact", "C3")):
        ax.loglog(a * 1e3, base.modulus(a, method) / 1e3, "-", color=color,
                  label=f"{method} (Table 2.1)")
        fitted = table["models"][method]["fitted"]["moduli"]
        moduli = list(base.moduli)
        for i, v in zip(FITTED_LAYERS, fitted.values(), strict=True):
            moduli[i] = v
        skin = replace(base, moduli=tuple(moduli))
        ax.loglog(a * 1e3, skin.modulus(a, method) / 1e3, "--", color=color,
                  label=f"{method} (dermis, hypodermis fitted)")
    pts = table["points"]
    ax.loglog([p["length_scale"] * 1e3 for p in pts], [p["measured"] / 1e3 for p in pts], "kD",
              ms=4, label="in vivo literature (Paper B)")
    ax.set_xlabel("contact length scale a [mm]")
    ax.set_ylabel("E*(a) [kPa]")
    ax.set_title("Skin models: Eq 2.9-2.10 against the exact bonded multilayer solution "
                 "(flat-punch modulus)", fontsize=9)
    ax.legend(fontsize=7)
    return fig


def _fig_ball_on_disk(plt, ctx=None):
    """PP ball on textures: contact ratio and relative indentation against lambda/R (Paper C Fig 3)."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    ratio = np.geomspace(2, 100, 100)
    for i, r in enumerate((2e-6, 5e-6, 10e-6, 20e-6)):
        res = ball_on_texture(r, ratio * r)
        axes[0].loglog(ratio, res.contact_ratio, color=f"C{i}", lw=2, label=f"R = {r * 1e6:g} um")
        axes[1].loglog(ratio, res.relative_indentation, color=f"C{i}", lw=2)
    hertz = ball_on_texture(5e-6, ratio * 5e-6, work_of_adhesion=0.0)
    axes[0].loglog(ratio, hertz.contact_ratio, "k:", label="Hertz (W12 = 0)")
    axes[1].loglog(ratio, hertz.relative_indentation, "k:")
    axes[0].set_ylabel("contact ratio A_real/A0 [-]")
    axes[1].set_ylabel("relative indentation a/R [-]")
    for ax in axes:
        ax.set_xlabel("lambda / R [-]")
    axes[0].legend(fontsize=8)
    fig.suptitle("PP ball (3 mm) on textures, 0.1 N, W12 = 60 mN/m (Paper C Eq 15-16)")
    return fig


@dataclass(frozen=True)
class _Context:
    """What the figures that show check results need."""

    results: tuple
    calibration: object = None


def _results(ctx) -> list:
    return list(ctx.results) if ctx is not None else run_checks()


def _calibration(ctx):
    return None if ctx is None else ctx.calibration


#: (name, caption, function, section) of every figure, in report order within each section.
FIGURES = [
    ("prediction-summary", "Relative error of every held-out prediction check (the summary "
     "figure: its mean is the prediction score)", _fig_prediction_summary, "prediction"),
    ("modulus-length-scale", "E*_eff(a) with its range band and the literature points "
     "(Thesis Fig 2.3, Paper B Fig 5)", _fig_modulus_vs_length_scale, "prediction"),
    ("modulus-indentation", "E*_eff against indentation for several radii (Paper B Fig 6)",
     _fig_modulus_vs_indentation, "reproduction"),
    ("probe-areas", "A0 and A_real against load for the forearm probe (Ch 2.2)", _fig_probe_areas,
     "reproduction"),
    ("probe-exponents", "Exponent n of the nine Table 2.2 cases by skin condition, against the "
     "measured range of Fig 2.1 (Fig 2.5)", _fig_probe_exponents, "prediction"),
    ("texture-contact", "Contact ratio and relative indentation against spacing and tip radius "
     "at 1 N (Fig 3.3)", _fig_contact_vs_texture, "reproduction"),
    ("dry-textures", "Held-out predictions against measured coefficient of friction, dry "
     "textures, with the adhesion / deformation split (Ch 4.2)", _fig_dry_textures, "prediction"),
    ("damp-textures", "Damp skin (Ch 4.2, Fig 4.10)", _fig_damp_textures, "prediction"),
    ("load-exponents", "Load exponents n on the Paper D metal textures for every shear-strength "
     "law, against the measured -0.83 to -0.65 (Paper D Sec 3.2)", _fig_load_exponents,
     "prediction"),
    ("hydration", "Damp textures, sandpaper and the TPU textures: measured against the dry "
     "calibration with the hydration mapping, on the calibrated contact (default) and on the "
     "softened one (docs/hydration.md)", _fig_hydration, "prediction"),
    ("sandpaper", "Sandpaper P80-P2000: the rough-surface chain on each grade's generated grit "
     "against the measured ends (Ch 4.3), with the adhesion part; the rise on dry skin is "
     "ploughing, which the model lacks (docs/real-surfaces.md)", _fig_sandpaper, "prediction"),
    ("skin-models", "E*(a) of Eq 2.9-2.10 and of the exact bonded multilayer solution, with "
     "Table 2.1 and with the deep layers fitted, against the in vivo moduli of Paper B",
     _fig_skin_models, "prediction"),
    ("ball-on-disk", "Ball-on-disk contact ratio against lambda/R (Paper C Fig 3)",
     _fig_ball_on_disk, "reproduction"),
]


def render_all(progress=None, results=None, calibration=None) -> list[tuple[str, str, bytes, str]]:
    """Render every figure to PNG bytes: a list of (name, caption, png, section).

    Parameters
    ----------
    progress : callable, optional
        Called with each figure's name after it is rendered.
    results : list of CheckResult, optional
        The evaluated checks the summary figure shows; all checks are run if omitted.
    calibration : ModelCalibration, optional
        The calibration of the prediction figures (``tactile validate --calibration``).
    """
    import matplotlib

    ctx = _Context(tuple(run_checks(calibration=calibration) if results is None else results),
                   calibration)
    out = []
    with matplotlib.rc_context(_STYLE):
        for name, caption, make, section in FIGURES:
            fig = make(_Figures, ctx)
            buf = io.BytesIO()
            fig.savefig(buf, format="png", metadata={"Software": "tactile-friction"})
            out.append((name, caption, buf.getvalue(), section))
            if progress is not None:
                progress(name)
    return out
