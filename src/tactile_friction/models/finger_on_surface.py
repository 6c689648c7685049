r"""Fingerpad on a measured or generated rough surface: a population of summits (Ch 3 extended).

The regular-texture chain (``models.finger_on_texture``, Thesis Ch 3, Paper C Sec 3) takes N
identical asperities of one height. A real finish (a laser-textured metal, a moulded polymer,
sandpaper: Ch 4.3) has summits of many heights and radii. The chain here keeps the macro and
meso levels and replaces the micro level by a summit population (Greenwood and Williamson
(1966)), level by level:

1. macro: apparent contact area :math:`A_0 = \pi K_0^2 F^{2/(3+\alpha)}` (Eq 3.2-3.3, with
   Eq 2.7 on a compliant countersurface), ``Fingerpad.apparent_contact_area``;
2. meso: the fingerprint ridges touch over :math:`A_1 = 2 a_1 \eta A_0` (Eq 3.5);
3. the scan is a representative, statistically homogeneous patch of the ridge contact: the
   ridge area holds :math:`A_1/A_{scan}` copies of it, each carrying the load
   :math:`F_{scan} = F A_{scan}/A_1`;
4. micro: the summits of the scan (``surface.summits``: heights z_k above the mean plane,
   radii R_k at the scale of the contact) touch the ridge, a plane at separation d, where
   :math:`\delta_k = z_k - d \ge 0`; each is a JKR contact (Eq 2.23-2.27, Paper C Eq 9-13) with
   the stratum-corneum modulus :math:`E^*(a) = C_i a^\gamma` (Paper C Eq 17; in series with a
   countersurface, Eq 2.7), and d follows from the load balance
   :math:`\sum_k F_k(\delta_k) = F_{scan}` (``contact.population``);
5. friction summed over the population (Eq 2.2-2.4, 3.9):
   :math:`F_\mu = \tau A_{real} + \tfrac{3}{16}\beta \sum_k (a_k/R_k) F_k` with
   :math:`A_{real} = (A_1/A_{scan}) \sum_k \pi a_k^2`; tensile summits (F_k < 0, held by
   adhesion) add area but no deformation friction. The relative indentation reported is the
   load-weighted :math:`\sum_k (a_k/R_k) F_k^+ / F_{scan}`, so that
   :math:`F_{def} = \tfrac{3}{16}\beta (a/R) F` as in Eq 3.9.

The curvature at the scale of each contact: the summit radii depend on the length scale they
are measured at. For each load the chain starts at the pixel scale (summits = maxima of their
8 neighbours, radii from the 1-pixel stencil), solves, and moves up the ladder
:math:`s_j = 2^j \Delta x` to the rung nearest below half the mean contact radius
:math:`\sqrt{A_{real}/(\pi N)}` (summits redefined as maxima within s_j, radii at s_j), until
the rung no longer rises (half: a spherical tip's secant radius at s errs by s^2/(4R^2), at
most 1% for a/R = 0.4). It is an assumption of this package (the thesis has no random
surface model; it names one as the next step, Ch 5), documented in docs/real-surfaces.md.

Special case: a regular texture sampled as a topography (spheres of radius R at spacing
lambda, all of one height) gives N = A1/lambda^2 summits each carrying F/N, the result of
``finger_on_texture`` (a test checks it within 5%, the difference being the sampled curvature).

Hydration and countersurfaces act as in the regular chain (docs/hydration.md): a Corneometer
reading scales C_i, a countersurface modulus enters Eq 2.7, and a shear-strength law is by
default evaluated on the calibrated contact (dry stratum corneum, rigid surface).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..bodies.finger import Fingerpad
from ..bodies.finger_file import resolve_finger
from ..contact.population import population_contact
from ..friction import ShearLaw
from ..results import ResultMixin, quantity_field
from ..skin.hydration import HYDRATION_DATA_RANGE, micro_modulus_factor
from ..surface.summits import SummitPopulation, find_summits, summit_scale_ladder
from ..units import InputError
from ..validity import ChainInputs, evaluate_limits
from .finger_on_texture import (
    DEFAULT_LOSS_FRACTION,
    DEFAULT_WORK_OF_ADHESION,
    check_input,
    fingerpad_inputs,
)

__all__ = ["REPRESENTATIVE_PATCH", "FingerSurfaceResult", "SummitLadder", "finger_on_surface",
           "solve_summit_contact"]

#: The scan stands for the ridge contact: the statement every result carries.
REPRESENTATIVE_PATCH = ("the scan is taken as a representative, statistically homogeneous "
                        "patch of the ridge contact A1 and scaled to it (A1 / scan area copies)")
#: The summit scale is the ladder rung nearest below this fraction of the mean contact radius:
#: half of it, so that a spherical tip's secant radius errs by at most (a/R)^2/16 (1% at
#: a/R = 0.4) while the summits are still resolved at the scale of their contacts.
_SCALE_PER_RADIUS = 0.5
#: At most this many passes up the summit-scale ladder.
_MAX_PASSES = 12


class SummitLadder:
    """The summits of one scan at each rung of the scale ladder, found once each and kept.

    Parameters
    ----------
    patch : SurfacePatch
        The scan (``surface.topography``).
    """

    def __init__(self, patch):
        self.patch = patch
        dx, dy = patch.pixel_size
        self.pixel_size = max(dx, dy)
        self.scales = summit_scale_ladder(self.pixel_size, patch.heights.shape)
        self._rungs: dict[int, SummitPopulation] = {}

    def rung(self, j: int) -> SummitPopulation:
        """Summits detected at scale s_j, the maxima within s_j (Greenwood and Williamson (1966)
        summits, ``surface.summits.find_summits``).

        Parameters
        ----------
        j : int
            Rung index, 0 (one pixel) to ``len(scales) - 1``.
        """
        if j not in self._rungs:
            self._rungs[j] = find_summits(self.patch, scale=float(self.scales[j]))
        return self._rungs[j]

    def rung_for(self, contact_radius) -> np.ndarray:
        """Rung index nearest below each contact radius (0 for NaN or sub-pixel radii), per
        the summit curvature at the scale of the contact (Greenwood and Williamson (1966)).

        Parameters
        ----------
        contact_radius : array_like
            Mean contact radius [m].
        """
        a = np.asarray(contact_radius, dtype=float)
        j = np.searchsorted(self.scales, np.where(np.isfinite(a), a, 0.0) * (1 + 1e-12),
                            side="right") - 1
        return np.clip(j, 0, self.scales.size - 1)


@dataclass(frozen=True)
class FingerSurfaceResult(ResultMixin):
    """Result of :func:`finger_on_surface`; every field an array over the broadcast inputs.

    Field units are in ``FingerSurfaceResult.units()``; the names are those of
    ``FingerTextureResult`` where the quantity is the same (the JSON keys of ``tactile
    predict``), without the texture's ``tip_radius`` and ``spacing``.
    """

    friction_coefficient: np.ndarray = quantity_field("1", "mu = F_mu / F (Eq 2.1, 3.9)")
    adhesion_friction_coefficient: np.ndarray = quantity_field("1", "tau A_real / F")
    deformation_friction_coefficient: np.ndarray = quantity_field(
        "1", "3/16 beta sum (a_k/R_k) F_k / F")
    friction_force: np.ndarray = quantity_field("N", "F_mu, Eq 3.9 over the population")
    apparent_contact_area: np.ndarray = quantity_field("m^2", "A0, Eq 3.2")
    ridge_contact_area: np.ndarray = quantity_field("m^2", "A1, Eq 3.5")
    real_contact_area: np.ndarray = quantity_field("m^2", "(A1/A_scan) sum pi a_k^2")
    contact_ratio: np.ndarray = quantity_field("1", "A_real / A0, Eq 3.7")
    relative_indentation: np.ndarray = quantity_field(
        "1", "load-weighted sum (a_k/R_k) F_k+ / F_scan (Eq 3.8 over the population)")
    mean_contact_radius: np.ndarray = quantity_field("m", "sqrt(A_real / (pi N))")
    summits_in_contact: np.ndarray = quantity_field(
        "1", "summits in contact under the fingerpad, (A1/A_scan) x those of the scan")
    summits_in_contact_scan: np.ndarray = quantity_field("1", "summits of the scan in contact")
    summit_density: np.ndarray = quantity_field("1/m^2", "summits per area at summit_scale")
    summit_scale: np.ndarray = quantity_field(
        "m", "scale of the summits and their curvature (the ladder rung below the mean a)")
    separation: np.ndarray = quantity_field("m", "ridge plane above the scan's mean plane")
    adhesion_force: np.ndarray = quantity_field("N", "sum 3/2 pi R_k W12 over contacts")
    apparent_load: np.ndarray = quantity_field("N", "sum 4 E* a_k^3 / (3 R_k) (Eq 2.25)")
    shear_strength: np.ndarray = quantity_field("Pa", "tau used in the adhesion term")
    validity_flags: np.ndarray = quantity_field("1", "bit mask of validity.LIMITS")
    inputs: dict = None  # type: ignore[assignment]


def solve_summit_contact(ladder: SummitLadder, pressure, w, c, gamma, e_cs):
    """Population contact of a scan per load with the summit scale chosen per load: the
    micro level of the chain (Greenwood and Williamson (1966) summits in JKR contact, Paper C
    Eq 9-13; ``contact.population``), with the ladder rule of the module docstring.

    The scan carries ``pressure`` times the area its summits stand for at each rung
    (``SummitPopulation.scan_area``: the whole scan if periodic, else the interior where a
    summit can be found), and the totals are returned per unit of that area, so that the
    chain scales them to the ridge contact whatever the rung.

    Parameters
    ----------
    ladder : SummitLadder
        The scan's summits.
    pressure : numpy.ndarray
        Nominal pressure on the ridge contact, F / A1, shape (m,) [Pa]; NaN elements are not
        solved (NaN results).
    w : numpy.ndarray
        Work of adhesion per load, shape (m,) [N/m].
    c : numpy.ndarray
        Stratum-corneum coefficient C_i per load, shape (m,) [Pa m^-gamma].
    gamma : float
        Exponent of E = C a^gamma [-] (0: a constant modulus C).
    e_cs : numpy.ndarray
        Countersurface reduced modulus per load, shape (m,) [Pa] (inf: rigid).

    Returns
    -------
    (dict, numpy.ndarray)
        Per-load arrays (shape (m,)): per unit area [1/m^2 x the unit] the PopulationContact
        totals ``real_contact_area``, ``total_apparent_load``, ``total_adhesion_force``,
        ``deformation_moment`` and ``apparent_deformation_moment``; and the
        ``summits_in_contact`` of the scan, ``max_relative_indentation``, ``separation``, the
        summit ``density`` and the ``scan_area`` used; and the rung index (-1 where not
        solved).
    """
    per_area = ("real_contact_area", "total_apparent_load", "total_adhesion_force",
                "deformation_moment", "apparent_deformation_moment")
    keys = per_area + ("summits_in_contact", "max_relative_indentation", "separation")
    m = pressure.size
    ok = np.isfinite(pressure) & np.isfinite(w) & np.isfinite(c) & ~np.isnan(e_cs)
    rung = np.zeros(m, dtype=int)
    out = {key: np.full(m, np.nan) for key in keys + ("density", "scan_area")}
    todo = ok.copy()
    for _ in range(_MAX_PASSES):
        if not todo.any():
            break
        for j in np.unique(rung[todo]):
            sel = todo & (rung == j)
            summits = ladder.rung(int(j))
            if summits.count == 0:
                raise InputError(f"the scan {ladder.patch.name!r} has no summits at the scale "
                                 f"{ladder.scales[j]:g} m: is it flat?")
            area = summits.scan_area
            res = population_contact(summits.heights, summits.radii[j], pressure[sel] * area,
                                     work_of_adhesion=w[sel], micro_coefficient=c[sel],
                                     micro_exponent=gamma, countersurface_modulus=e_cs[sel],
                                     keep_per_summit=False)
            for key in keys:
                v = np.asarray(getattr(res, key), dtype=float)
                out[key][sel] = v / area if key in per_area else v
            out["density"][sel] = summits.density
            out["scan_area"][sel] = area
        with np.errstate(invalid="ignore", divide="ignore"):
            a_mean = np.sqrt(out["real_contact_area"] * out["scan_area"]
                             / (np.pi * out["summits_in_contact"]))
        new = np.where(ok, np.maximum(rung, ladder.rung_for(_SCALE_PER_RADIUS * a_mean)), rung)
        todo = new != rung
        rung = new
    if todo.any():        # cannot happen: the ladder has fewer rungs than passes
        raise RuntimeError("the summit-scale ladder did not settle")
    return out, np.where(ok, rung, -1)


def finger_on_surface(surface, normal_load, *, work_of_adhesion=DEFAULT_WORK_OF_ADHESION,
                      shear_strength=None, shear_law: ShearLaw | None = None,
                      loss_fraction=DEFAULT_LOSS_FRACTION,
                      finger: Fingerpad | str = "thesis-index",
                      deformation_load: str = "applied", hydration=None,
                      countersurface_modulus=None, shear_strength_at: str = "reference",
                      return_contacts: bool = False):
    r"""Coefficient of friction of a fingerpad on a rough surface given as a topography
    (Thesis Eq 3.2-3.9 and Paper C Eq 9-25 with a Greenwood and Williamson (1966) summit
    population; see the module docstring).

    Inputs but ``surface`` broadcast together. A NaN or infinite element gives NaN results in
    that element only, flagged invalid with the parameter's name.

    Parameters
    ----------
    surface : SurfacePatch or SummitLadder
        The scan (``surface.topography.read_topography``, ``random_topography``,
        ``surface.sandpaper.sandpaper_topography``), or its ladder of summits (reused across
        calls).
    normal_load : array_like
        Applied normal load F [N], > 0.
    work_of_adhesion : array_like, optional
        W12 [N/m], >= 0; 20 mN/m (Paper C Table 3, normal skin).
    shear_strength : array_like, optional
        Constant interfacial shear strength tau [Pa]; mutually exclusive with ``shear_law``.
    shear_law : ShearLaw, optional
        A shear-strength law (``tactile_friction.friction``). One of the two is required.
    loss_fraction : array_like, optional
        Viscoelastic loss fraction beta [-]; 0.55 (Thesis Ch 4.2).
    finger : Fingerpad or str, optional
        The fingerpad or a preset name; ``thesis-index`` by default.
    deformation_load : {"applied", "apparent"}
        Summit load in the deformation term: F_k as in Eq 3.9 (default; tensile summits add
        none) or the Hertz-equivalent apparent load of Eq 2.25.
    hydration : array_like, optional
        Corneometer reading [AU], >= 0: scales C_i (``skin.hydration.micro_modulus_factor``);
        readings outside 34-116 AU are flagged. Normal skin when omitted.
    countersurface_modulus : array_like, optional
        Reduced modulus of the countersurface [Pa], > 0, in series with the skin (Eq 2.7);
        rigid when omitted (``inf`` marks a rigid element).
    shear_strength_at : {"reference", "contact"}
        Where a shear-strength law is evaluated when hydration or a countersurface is given:
        on the calibrated contact (finger's own stratum corneum, rigid; default) or on the
        contact itself (see ``finger_on_texture``).
    return_contacts : bool
        Also return the contact spots of the scan (one load only): a dict of the summits in
        contact with ``x``, ``y``, ``height``, ``radius``, ``contact_radius`` and
        ``summit_load`` arrays [SI] and ``normal_load``, for pictures.

    Returns
    -------
    FingerSurfaceResult, or (FingerSurfaceResult, dict) with ``return_contacts``
    """
    ladder = surface if isinstance(surface, SummitLadder) else SummitLadder(surface)
    patch = ladder.patch
    fp = resolve_finger(finger)
    checked = ChainInputs()
    f = check_input(checked, normal_load, "normal_load")
    w, beta, tau_in, h, e_cs = fingerpad_inputs(
        checked, work_of_adhesion, loss_fraction, shear_strength, shear_law, hydration,
        countersurface_modulus, shear_strength_at, deformation_load)

    parts = [f, w, beta] + [x for x in (tau_in, h, e_cs) if x is not None]
    shape = np.broadcast_shapes(*(np.shape(x) for x in parts))

    def flat(x):
        return np.broadcast_to(x, shape).ravel()

    f1, w1 = flat(f), flat(w)
    c_ref = np.full(f1.shape, fp.micro_coefficient)
    c1 = c_ref if h is None else c_ref * micro_modulus_factor(flat(h), fp.micro_exponent)
    e1 = np.full(f1.shape, np.inf) if e_cs is None else flat(e_cs)

    a0 = fp.apparent_contact_area(f1, None if e_cs is None else e1)       # Eq 3.2-3.3
    a1 = fp.ridge_contact_area(f1, None if e_cs is None else e1)          # Eq 3.5
    pressure = f1 / a1                       # the ridge contact carries F over A1 ...
    gamma = fp.micro_exponent
    tot, rung = solve_summit_contact(ladder, pressure, w1, c1, gamma, e1)
    ok = rung >= 0
    copies = a1 / tot["scan_area"]           # ... and holds A1 / A_scan copies of the scan

    real_area = a1 * tot["real_contact_area"]
    f_app = a1 * tot["total_apparent_load"]
    law = shear_law
    if law is None:
        tau = flat(tau_in)
    elif shear_strength_at == "contact" or (h is None and e_cs is None):
        tau = law.evaluate(real_area, f1, adhesive_load=f_app)
    else:                               # the calibrated contact: own stratum corneum, rigid
        ref, _ = solve_summit_contact(ladder, pressure, w1, c_ref, gamma,
                                      np.full(f1.shape, np.inf))
        tau = law.evaluate(a1 * ref["real_contact_area"], f1,
                           adhesive_load=a1 * ref["total_apparent_load"])
    f_adh_fr = tau * real_area                                           # Eq 2.3
    moment = tot["deformation_moment"] if deformation_load == "applied" else \
        tot["apparent_deformation_moment"]
    rel = tot["deformation_moment"] / pressure                           # load-weighted a/R
    f_def = 3.0 / 16.0 * flat(beta) * a1 * moment                        # Eq 2.4 summed
    f_mu = f_adh_fr + f_def
    n_scan = tot["summits_in_contact"]
    with np.errstate(invalid="ignore", divide="ignore"):
        a_mean = np.sqrt(tot["real_contact_area"] * tot["scan_area"] / (np.pi * n_scan))

    state = {} if h is None else {"hydration": flat(h), "hydration_range": HYDRATION_DATA_RANGE}
    flags = evaluate_limits(
        inputs={k: flat(v) for k, v in checked.items()},      # each input as checked once
        contact_ratio=real_area / a0, relative_indentation=rel,
        indentation_over_radius=rel**2, summits_in_scan=n_scan,
        separation=tot["separation"], scan_over_ridge_area=patch.area / a1,
        fingerpad_load=f1, **state)
    flags = np.broadcast_to(flags, f1.shape)

    inputs = {"normal_load": normal_load, "work_of_adhesion": work_of_adhesion,
              "loss_fraction": loss_fraction, "finger": fp.name,
              "deformation_load": deformation_load, "shear_strength_at": shear_strength_at,
              "shear_law": "constant" if law is None else law.name,
              "surface": patch.name, "surface_source": patch.source,
              "scan_area": float(patch.area), "scan_grid_points": list(patch.heights.shape),
              "scan_representation": REPRESENTATIVE_PATCH}
    if hydration is not None:
        inputs["hydration"] = hydration
    if countersurface_modulus is not None:
        inputs["countersurface_modulus"] = countersurface_modulus
    if law is None:
        inputs["shear_strength"] = shear_strength
    else:
        inputs.update(law.parameters())

    def out(x):
        return np.asarray(x, dtype=float).reshape(shape)

    result = FingerSurfaceResult(
        friction_coefficient=out(f_mu / f1),
        adhesion_friction_coefficient=out(f_adh_fr / f1),
        deformation_friction_coefficient=out(f_def / f1),
        friction_force=out(f_mu),
        apparent_contact_area=out(a0),
        ridge_contact_area=out(a1),
        real_contact_area=out(real_area),
        contact_ratio=out(real_area / a0),
        relative_indentation=out(rel),
        mean_contact_radius=out(a_mean),
        summits_in_contact=out(copies * n_scan),
        summits_in_contact_scan=out(n_scan),
        summit_density=out(tot["density"]),
        summit_scale=out(np.where(ok, ladder.scales[np.maximum(rung, 0)], np.nan)),
        separation=out(tot["separation"]),
        adhesion_force=out(a1 * tot["total_adhesion_force"]),
        apparent_load=out(f_app),
        shear_strength=out(np.broadcast_to(tau, f1.shape)),
        validity_flags=np.asarray(flags).reshape(shape),
        inputs=inputs,
    )
    if not return_contacts:
        return result
    if f1.size != 1:
        raise InputError(f"return_contacts needs one load: got {f1.size} (normal_load and the "
                         "other inputs broadcast to that many)")
    if not ok[0]:
        return result, {"x": np.empty(0), "y": np.empty(0), "height": np.empty(0),
                        "radius": np.empty(0), "contact_radius": np.empty(0),
                        "summit_load": np.empty(0), "normal_load": float("nan")}
    j = int(rung[0])
    summits = ladder.rung(j)
    pc = population_contact(summits.heights, summits.radii[j], pressure * summits.scan_area,
                            work_of_adhesion=w1,
                            micro_coefficient=c1, micro_exponent=gamma,
                            countersurface_modulus=e1, keep_per_summit=True)
    touch = np.asarray(pc.in_contact)[0]
    return result, {"x": summits.x[touch], "y": summits.y[touch],
                    "height": summits.heights[touch], "radius": summits.radii[j][touch],
                    "contact_radius": np.asarray(pc.contact_radius)[0][touch],
                    "summit_load": np.asarray(pc.summit_load)[0][touch],
                    "normal_load": float(f1[0]), "summit_scale": float(ladder.scales[j])}
