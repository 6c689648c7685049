"""A simulated measurement campaign under known factor effects (for tests, benchmarks and
demonstrations of ``tactile campaign``).

Each recording's mean mu is built on the log scale, as the sources of variation of Paper E
Sec 3 act on it:

.. math::

    \\ln \\mu_r = \\ln \\mu_0 + s_{subject} + d_{digit} + b (H_r - 42\\,\\mathrm{AU})
                  + \\ln\\left(1 + a\\, e^{-(k_r - 1)/k_0}\\right) + \\epsilon_r

with subject effects drawn with SD ``subject_sd``, fixed digit effects ``digit_effects``, a
hydration slope ``hydration_slope`` per AU (readings drawn around ``hydration_mean``), a
repeat trend of relative amplitude ``repeat_amplitude`` decaying over ``repeat_decay`` repeats
(Paper E Fig 10) and between-recording noise of SD ``recording_sd``; the strokes of a recording
spread around its mean by ``stroke_spread`` (relative), as
:func:`tactile_friction.measurement.simulate_recording` draws them.
"""

from __future__ import annotations

import csv
import itertools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..units import InputError

__all__ = ["SimulatedCampaign", "simulate_campaign"]


@dataclass(frozen=True)
class SimulatedCampaign:
    """The files written and the truth behind them."""

    files: tuple[str, ...]
    metadata: str                  # the sidecar conditions table
    truth: list[dict]              # per recording: file, conditions, log_mu, mu
    subject_effects: dict          # subject -> s (log mu)


def simulate_campaign(directory, *, subjects=("S1",), digits=("index",), samples=("R5-L50",),
                      skins=("normal",), repeats: int = 3, base_mu: float = 0.4,
                      digit_effects: dict | None = None, subject_sd: float = 0.0,
                      recording_sd: float = 0.05, stroke_spread: float = 0.04,
                      hydration_slope: float = 0.0, hydration_mean: float = 42.0,
                      hydration_sd: float = 4.0, repeat_amplitude: float = 0.0,
                      repeat_decay: float = 6.0, strokes: int = 6, duration: float | None = None,
                      sample_rate: float = 100.0, normal_load: float = 1.0,
                      velocity: float = 0.010, day: str = "2026-03-14",
                      seed: int = 0) -> SimulatedCampaign:
    """Write one recording per combination of subject, digit, sample, skin and repeat into
    ``directory``, with a ``conditions.csv`` sidecar for ``tactile campaign add --metadata``.

    Parameters
    ----------
    directory : str or os.PathLike
        An existing folder for the files.
    subjects, digits, samples, skins : sequence of str
        The levels of each factor (every combination is recorded).
    repeats : int
        Repeats per combination (1, 2, ...).
    base_mu : float
        mu_0, the mean mu of the reference condition [-].
    digit_effects : dict, optional
        Digit -> effect on ln mu (0 for digits not named).
    subject_sd : float
        SD of the subject effects on ln mu.
    recording_sd : float
        SD of the between-recording noise on ln mu.
    stroke_spread : float
        Relative SD of the strokes of a recording around its mean.
    hydration_slope : float
        b, change of ln mu per AU of the Corneometer reading.
    hydration_mean, hydration_sd : float
        Readings drawn per recording [AU].
    repeat_amplitude, repeat_decay : float
        a and k_0 of the repeat trend (Paper E Fig 10).
    strokes : int
        Strokes per recording (ignored when ``duration`` is given).
    duration : float, optional
        Length of each recording [s] (strokes repeat to fill it).
    sample_rate : float
        Sampling rate [Hz] (100 Hz in the thesis).
    normal_load : float
        Mean normal load [N].
    velocity : float
        Sliding speed [m/s].
    day : str
        The day recorded for every file.
    seed : int
        Seed of the random draws.
    """
    from ..measurement import simulate_recording

    directory = Path(directory)
    if not directory.is_dir():
        raise InputError(f"simulate_campaign: folder {str(directory)!r} does not exist")
    if repeats < 1:
        raise InputError(f"repeats = {repeats} must be a positive integer")
    rng = np.random.default_rng(seed)
    s_eff = {s: float(rng.normal(0.0, subject_sd)) if subject_sd > 0 else 0.0 for s in subjects}
    d_eff = dict(digit_effects or {})
    files, truth = [], []
    combos = list(itertools.product(subjects, digits, samples, skins, range(1, repeats + 1)))
    hydration = rng.normal(hydration_mean, hydration_sd, len(combos))
    noise = rng.normal(0.0, recording_sd, len(combos)) if recording_sd > 0 else \
        np.zeros(len(combos))
    for i, (subject, digit, sample, skin, k) in enumerate(combos):
        log_mu = (np.log(base_mu) + s_eff[subject] + d_eff.get(digit, 0.0)
                  + hydration_slope * (hydration[i] - 42.0)
                  + np.log1p(repeat_amplitude * np.exp(-(k - 1) / repeat_decay)) + noise[i])
        mu = float(np.exp(log_mu))
        sim = simulate_recording(strokes=None if duration else strokes, duration=duration,
                                 friction_coefficient=mu, stroke_spread=stroke_spread,
                                 normal_load=normal_load, velocity=velocity,
                                 sample_rate=sample_rate, seed=int(rng.integers(2**31)))
        name = directory / f"rec_{i + 1:05d}.csv"
        sim.write_csv(name, with_position=True)
        files.append(str(name))
        truth.append({"file": name.name, "subject": subject, "digit": digit, "sample": sample,
                      "skin": skin, "repeat": k, "hydration": float(hydration[i]),
                      "log_mu": float(log_mu), "mu": mu})
    meta = directory / "conditions.csv"
    with open(meta, "w", encoding="utf-8", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["file", "subject", "digit", "sample", "skin", "hydration [AU]", "load [N]",
                    "repeat", "day"])
        for t in truth:
            w.writerow([t["file"], t["subject"], t["digit"], t["sample"], t["skin"],
                        f"{t['hydration']:.2f}", f"{normal_load:g}", t["repeat"], day])
    return SimulatedCampaign(tuple(files), str(meta), truth, s_eff)
