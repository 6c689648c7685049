"""Pictures of a scan: its heights, its power spectrum and the contact spots at a load.

Drawn on standalone matplotlib figures and returned as PNG bytes (the package never chooses a
backend or changes the user's matplotlib state).
"""

from __future__ import annotations

import io

import numpy as np

__all__ = ["hurst_exponent_estimate", "plot_surface"]


def hurst_exponent_estimate(wavevector, psd) -> float:
    r"""Hurst exponent H from the slope of the isotropic power spectrum,
    :math:`C(q) \propto q^{-2-2H}` (self-affine surfaces; Persson et al. (2005), Jacobs, Junge
    and Pastewka (2017)), fitted by least squares in log-log over the finite, positive points
    between the 10th and 90th percentile of log q (away from the scan size and the pixel).

    Parameters
    ----------
    wavevector : array_like
        q [1/m].
    psd : array_like
        C(q) [m^4].
    """
    q = np.asarray(wavevector, dtype=float)
    c = np.asarray(psd, dtype=float)
    ok = np.isfinite(q) & np.isfinite(c) & (q > 0) & (c > 0)
    if ok.sum() < 4:
        return float("nan")
    lq, lc = np.log(q[ok]), np.log(c[ok])
    lo, hi = np.percentile(lq, [10, 90])
    mid = (lq >= lo) & (lq <= hi)
    if mid.sum() < 3:
        mid = np.ones_like(lq, bool)
    slope = np.polyfit(lq[mid], lc[mid], 1)[0]
    return float(-(slope + 2.0) / 2.0)


def plot_surface(patch, *, contacts: dict | None = None, spectrum=None,
                 title: str = "") -> bytes:
    """PNG of the height map, the power spectrum and, at a load, the contact spots (the
    summits of Greenwood and Williamson (1966) that touch, ``models.finger_on_surface``).

    Parameters
    ----------
    patch : SurfacePatch
        The scan.
    contacts : dict, optional
        ``x``, ``y`` and ``contact_radius`` [m] of the summits in contact (from
        ``models.finger_on_surface.finger_on_surface(..., return_contacts=True)``), with
        ``normal_load`` [N] for the caption.
    spectrum : tuple, optional
        (wavevector [1/m], psd [m^4]) to draw.
    title : str
        Figure title.
    """
    from matplotlib.collections import EllipseCollection
    from matplotlib.figure import Figure

    panels = 1 + (contacts is not None) + (spectrum is not None)
    fig = Figure(figsize=(5.2 * panels, 4.4))
    axes = fig.subplots(1, panels, squeeze=False)[0]
    sx, sy = (s * 1e6 for s in patch.physical_sizes)
    extent = (0.0, sy, sx, 0.0)
    h = np.asarray(patch.heights) * 1e6
    ax = axes[0]
    im = ax.imshow(h, extent=extent, cmap="cividis", interpolation="nearest")
    fig.colorbar(im, ax=ax, label="height [um]")
    ax.set_xlabel("y [um]")
    ax.set_ylabel("x [um]")
    ax.set_title("heights", fontsize=9)
    k = 1
    if contacts is not None:
        ax = axes[k]
        k += 1
        ax.imshow(h, extent=extent, cmap="Greys", interpolation="nearest", alpha=0.6)
        xs = np.asarray(contacts["x"]) * 1e6
        ys = np.asarray(contacts["y"]) * 1e6
        rs = np.asarray(contacts["contact_radius"]) * 1e6
        d = 2.0 * np.maximum(rs, 0.5 * sx / h.shape[0])     # at least a pixel, to be seen
        ax.add_collection(EllipseCollection(d, d, np.zeros_like(d), units="xy",
                                            offsets=np.column_stack([ys, xs]),
                                            offset_transform=ax.transData,
                                            facecolors="tab:red", alpha=0.8, linewidths=0))
        ax.set_xlim(0, sy)
        ax.set_ylim(sx, 0)
        ax.set_xlabel("y [um]")
        ax.set_title(f"{xs.size} contact spots at {contacts.get('normal_load', float('nan')):g}"
                     " N (radius to scale)", fontsize=9)
    if spectrum is not None:
        ax = axes[k]
        q, c = (np.asarray(v, dtype=float) for v in spectrum)
        ok = (q > 0) & (c > 0)
        ax.loglog(q[ok], c[ok], "-", color="tab:blue")
        hurst = hurst_exponent_estimate(q, c)
        ax.set_xlabel("wavevector q [1/m]")
        ax.set_ylabel("isotropic PSD C(q) [m^4]")
        ax.set_title(f"power spectrum (Hurst estimate {hurst:.2f})", fontsize=9)
    if title:
        fig.suptitle(title, fontsize=10)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight",
                metadata={"Software": "tactile-friction"})
    return buf.getvalue()
