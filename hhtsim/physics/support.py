"""Can the floor supply the wrench a motion needs? Contact forces at the soles, per frame.

:func:`hhtsim.physics.dynamics.root_wrench` gives the external wrench the floor would have to
supply at the root. Checking only its force against one friction cone misses half the question
(where the force acts: a body whose weight lies beyond its feet needs a moment the floor cannot
give) and charges the floor for frames whose contact *label* is off while a sole touches it.
Here the floor may push at K candidate points per frame (e.g. the sole points of the foot
spheres), each force inside a linearised friction cone, and the residual is the part of the
6-D wrench that no admissible set of such forces supplies::

    minimise  |F - sum_k f_k|^2 + |tau - sum_k (p_k - r) x f_k|^2 / L^2
    over      f_k = sum_e lambda_ke d_e,  lambda_ke >= 0,  lambda_k = 0 where the mask is False

with d_e = (mu cos theta_e, mu sin theta_e, 1) the E edges of the pyramid inscribed in the cone
(theta_e = 2 pi e / E from world X) and L a characteristic length. This is a non-negative least
squares problem per frame (``scipy.optimize.nnls``, 6 rows, K' x E columns for the K' admissible
points; measured 50-75 us per frame on real clips with E = 4, 80-125 us with E = 8, mostly
Python and scipy call overhead around a ~15 us solve).

Choice of L: with L = the body height and the residuals reported as force / body weight and
torque / (body weight x height), the cost is exactly the sum of the squared reported residuals,
so neither is favoured by units. A large L (against the feet's extent) also makes the solver
supply the force first: a required centre of pressure (CoP) outside the support polygon then
shows as torque residual (weight x distance outside), not as a push the floor invents.

Everything is metres, newtons, seconds, world frame, Z up, floor at z = ``floor_z_m``.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = [
    "GRAVITY",
    "candidate_contacts",
    "contact_wrench_residual",
    "pyramid_edges",
    "root_torque_world",
    "shift_torque",
    "sole_points",
    "support_from_replay",
    "support_summary",
]

GRAVITY = 9.81


def pyramid_edges(mu: float, n_edges: int = 4) -> np.ndarray:
    """Edge vectors of the friction pyramid inscribed in the cone of coefficient ``mu``.

    Parameters
    ----------
    mu : float
        Friction coefficient (> 0); the cone is ``|f_xy| <= mu f_z``.
    n_edges : int
        Number of edges (>= 3; 4 or 8 usual). Edge e points at azimuth 2 pi e / n_edges from
        world X, so with 4 edges a force along X or Y is bounded by exactly mu f_z and one at
        45 degrees by mu f_z cos(45 deg) (the inscribed pyramid is conservative).

    Returns
    -------
    np.ndarray [shape=(n_edges, 3)]
        d_e = (mu cos theta_e, mu sin theta_e, 1): a coefficient on d_e is that edge's vertical
        force in newtons.
    """
    if not (np.isfinite(mu) and mu > 0):
        raise ParameterError(f"mu must be a finite friction coefficient > 0, got {mu!r}")
    if int(n_edges) != n_edges or n_edges < 3:
        raise ParameterError(f"n_edges must be an integer >= 3 (4 or 8 usual), got {n_edges!r}")
    th = 2.0 * np.pi * np.arange(int(n_edges)) / int(n_edges)
    return np.stack([mu * np.cos(th), mu * np.sin(th), np.ones_like(th)], axis=1)


def root_torque_world(torque_nm: np.ndarray, root_xmat: np.ndarray) -> np.ndarray:
    """The root torque of :class:`~hhtsim.physics.dynamics.RootWrench` in the world frame.

    ``mj_inverse`` returns a free joint's rotational generalised force in the body's own frame
    (its angular velocity is local), about the body's origin (the free joint's anchor).

    Parameters
    ----------
    torque_nm : np.ndarray [shape=(T, 3)]
        ``RootWrench.torque_nm`` (root frame, N m).
    root_xmat : np.ndarray [shape=(T, 3, 3)]
        The root body's orientation per frame (``Replay.body_xmat[:, root_body_id]``), columns
        = body axes in world coordinates.

    Returns
    -------
    np.ndarray [shape=(T, 3)]
        World-frame torque about the root body's origin (``Replay.body_xpos[:, root_body_id]``).
    """
    torque_nm = np.asarray(torque_nm, dtype=float)
    root_xmat = np.asarray(root_xmat, dtype=float)
    if torque_nm.ndim != 2 or torque_nm.shape[1] != 3 or root_xmat.shape != (len(torque_nm), 3, 3):
        raise ParameterError(f"torque_nm must be (T, 3) and root_xmat (T, 3, 3), got "
                             f"{torque_nm.shape} and {root_xmat.shape}")
    return np.einsum("tij,tj->ti", root_xmat, torque_nm)


def shift_torque(torque_nm: np.ndarray, force_n: np.ndarray, from_point_m: np.ndarray,
                 to_point_m: np.ndarray) -> np.ndarray:
    """(T, 3) torque of the same wrench about another point: tau_to = tau_from + (from - to) x F.

    All (T, 3) (points broadcastable), world frame, N m / N / m.
    """
    d = np.asarray(from_point_m, dtype=float) - np.asarray(to_point_m, dtype=float)
    return np.asarray(torque_nm, dtype=float) + np.cross(d, np.asarray(force_n, dtype=float))


def sole_points(feet: dict, *, half_width_m: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The sole point of every foot sphere: its centre minus its radius in z.

    Parameters
    ----------
    feet : dict side -> FootSpheres
        From :func:`hhtsim.physics.contacts.foot_spheres` (sides in sorted order in the output).
    half_width_m : float
        0 (default): one point per sphere, the body as modelled (a capsule foot touches along a
        line, so one foot's support polygon is a segment). > 0: each sole point is replaced by
        two, ``half_width_m`` either side of it across the foot (horizontal, perpendicular to
        the geom's axis), for an assumed sole width; a force at the centre is half at each, so
        the centre point is not needed.

    Returns
    -------
    points_m : np.ndarray [shape=(T, K, 3)]
        World positions, metres (K = spheres of all feet, x 2 with a width).
    heights_m : np.ndarray [shape=(T, K)]
        Their heights (z), metres.
    side : np.ndarray [shape=(K,), dtype=object]
        Which foot each point belongs to.
    """
    sides = sorted(feet)
    if not sides:
        raise ParameterError("feet is empty: the humanoid has no foot geoms to stand on")
    if not (np.isfinite(half_width_m) and half_width_m >= 0):
        raise ParameterError(f"half_width_m must be finite and >= 0 (metres), got {half_width_m!r}")
    pts, names = [], []
    for s in sides:
        p = np.array(feet[s].centres, dtype=float)
        p[..., 2] -= np.asarray(feet[s].radii, dtype=float)
        if half_width_m > 0:
            rot = np.asarray(feet[s].rotations, dtype=float)
            across = np.cross([0.0, 0.0, 1.0], rot[..., :, 2])  # horizontal, across the geom axis
            n = np.linalg.norm(across, axis=-1, keepdims=True)
            # a vertical geom axis has no "across": use the geom's own x axis, flattened
            alt = rot[..., :, 0] * [1.0, 1.0, 0.0]
            across = np.where(n > 1e-6, across / np.maximum(n, 1e-12),
                              alt / np.maximum(np.linalg.norm(alt, axis=-1, keepdims=True), 1e-12))
            off = half_width_m * across
            p = np.stack([p - off, p + off], axis=2).reshape(p.shape[0], -1, 3)
        pts.append(p)
        names += [s] * p.shape[1]
    points = np.concatenate(pts, axis=1)
    return points, points[..., 2].copy(), np.array(names, dtype=object)


def candidate_contacts(sole_heights_m: np.ndarray, labelled: np.ndarray, contact_height_m: float,
                       *, floor_z_m: float = 0.0) -> np.ndarray:
    """Which sole points may push on the floor: labelled in contact, or within reach of it.

    The residual should measure what *no* admissible contact could supply, not a labelling
    artefact (on clean salsa nearly all of today's residual comes from frames labelled "no
    contact" while a sole is within 25 mm of the floor, e.g. a slow-speed condition failing).

    Parameters
    ----------
    sole_heights_m : np.ndarray [shape=(T, K)]
        Height of each candidate point, metres (negative = below the floor).
    labelled : np.ndarray [shape broadcastable to (T, K), dtype=bool]
        Contact labels (e.g. per foot, (T, 1) per point column or already per point).
    contact_height_m : float
        A point at or below ``floor_z_m + contact_height_m`` is a candidate (>= 0).

    Returns
    -------
    np.ndarray [shape=(T, K), dtype=bool]
        ``labelled | (height <= floor + contact_height_m)``.
    """
    h = np.asarray(sole_heights_m, dtype=float)
    if h.ndim != 2:
        raise ParameterError(f"sole_heights_m must be (T, K), got shape {h.shape}")
    if not (np.isfinite(contact_height_m) and contact_height_m >= 0):
        raise ParameterError(f"contact_height_m must be finite and >= 0 (metres), got {contact_height_m!r}")
    try:
        lab = np.broadcast_to(np.asarray(labelled, dtype=bool), h.shape)
    except ValueError:
        raise ParameterError(f"labelled must broadcast to sole_heights_m's shape {h.shape}, "
                             f"got {np.shape(labelled)}") from None
    return lab | (h <= floor_z_m + contact_height_m)


def _as(name: str, a, shape: tuple) -> np.ndarray:
    out = np.asarray(a, dtype=float)
    if out.shape != shape:
        raise ParameterError(f"{name} must have shape {shape}, got {out.shape}")
    if not np.isfinite(out).all():
        raise ParameterError(f"{name} has NaN or infinite entries; interpolate or drop those frames")
    return out


#: Tikhonov weight on the edge coefficients (columns are O(1)): picks the least-norm forces
#: among equally good ones (no equal-and-opposite squeeze between two feet, an even split
#: between coincident points) and biases the residual by ~1e-8 of the wrench.
_RIDGE = 1e-4


def _nnls(A: np.ndarray, b: np.ndarray, buffers: dict) -> np.ndarray:
    """NNLS of the 6-row system ``A`` (6, n) with the ridge rows below it (buffers reused per
    n: stacking and ``np.eye`` per frame cost more than the solve)."""
    from scipy.optimize import nnls

    n = A.shape[1]
    buf = buffers.get(n)
    if buf is None:
        buf = buffers[n] = (np.vstack([np.zeros((6, n)), _RIDGE * np.eye(n)]), np.zeros(6 + n))
    M, rhs = buf
    M[:6] = A
    rhs[:6] = b
    try:
        return nnls(M, rhs, maxiter=50 * n)[0]
    except RuntimeError:  # iteration limit on a degenerate frame: the projected-gradient answer
        return _pgd(M, rhs)


def _pgd(A: np.ndarray, b: np.ndarray, iters: int = 5000) -> np.ndarray:
    Q, c = A.T @ A, A.T @ b
    step = 1.0 / max(np.linalg.eigvalsh(Q)[-1], 1e-12)
    x = np.zeros(A.shape[1])
    for _ in range(iters):
        x = np.maximum(x - step * (Q @ x - c), 0.0)
    return x


def contact_wrench_residual(force_n, torque_nm_world, ref_point_m, contact_points_m, contact_mask,
                            mu: float, *, n_edges: int = 4, length_m: float = 1.0,
                            floor_z_m: float = 0.0) -> dict:
    """The part of a required external wrench no friction-limited push at the contacts supplies.

    Parameters
    ----------
    force_n : np.ndarray [shape=(T, 3)]
        Required external force, world frame, newtons (``RootWrench.force_n``).
    torque_nm_world : np.ndarray [shape=(T, 3)]
        Required external torque about ``ref_point_m``, world frame, N m (see
        :func:`root_torque_world`: ``RootWrench.torque_nm`` is in the root's frame).
    ref_point_m : np.ndarray [shape=(T, 3)]
        The point the torque is taken about, metres (e.g. the root body's origin).
    contact_points_m : np.ndarray [shape=(T, K, 3)]
        Candidate contact points, metres (e.g. :func:`sole_points`).
    contact_mask : np.ndarray [shape=(T, K), dtype=bool]
        Only these points may push (e.g. :func:`candidate_contacts`).
    mu : float
        Friction coefficient; each force lies in the inscribed pyramid of :func:`pyramid_edges`.
    n_edges : int
        Pyramid edges (4 or 8 usual).
    length_m : float
        Characteristic length L: torque rows are divided by it (see the module notes; pass the
        body height so the cost is force / W and torque / (W h) squared alike).
    floor_z_m : float
        Floor height, for the required centre of pressure.

    Returns
    -------
    dict
        ``residual_force_n`` (T,) : ``|F - sum f_k|``, newtons.
        ``residual_torque_nm`` (T,) : ``|tau - sum (p_k - r) x f_k|`` about ``ref_point_m``, N m.
        ``residual_wrench`` (T, 6) : the residual force (N) and torque (N m) vectors.
        ``contact_forces_n`` (T, K, 3) : the solved forces (0 at masked points).
        ``cop_m`` (T, 3) : centre of pressure of the solved forces (vertical-force-weighted
        mean of the contact points; NaN where they push with no vertical force).
        ``required_cop_m`` (T, 3) : where on the floor the required wrench has no horizontal
        moment (NaN where the required F_z <= 0): the CoP the motion asks for.
        ``cop_gap_m`` (T,) : horizontal distance between the two (NaN where either is NaN);
        > 0 when the required CoP lies outside the support polygon.
        ``flight`` (T,) bool : no admissible point (residual = the whole wrench).

    Notes
    -----
    One ``scipy.optimize.nnls`` per frame with an admissible point (6 rows, K' x n_edges
    columns, K' = admissible points), in a Python loop: about 50-150 us per frame. The residual
    (not always the individual forces: two points on one spot share the load arbitrarily) is
    unique. With a non-zero force residual the torque residual depends on ``ref_point_m``.
    """
    F = np.asarray(force_n, dtype=float)
    if F.ndim != 2 or F.shape[1] != 3:
        raise ParameterError(f"force_n must be (T, 3), got shape {F.shape}")
    T = len(F)
    F = _as("force_n", F, (T, 3))
    tau = _as("torque_nm_world", torque_nm_world, (T, 3))
    ref = _as("ref_point_m", ref_point_m, (T, 3))
    P = np.asarray(contact_points_m, dtype=float)
    if P.ndim != 3 or P.shape[0] != T or P.shape[2] != 3:
        raise ParameterError(f"contact_points_m must be (T, K, 3) with T = {T}, got shape {P.shape}")
    K = P.shape[1]
    P = _as("contact_points_m", P, (T, K, 3))
    mask = np.asarray(contact_mask)
    if mask.shape != (T, K) or mask.dtype != bool:
        raise ParameterError(f"contact_mask must be a boolean (T, K) = {(T, K)} array, got "
                             f"{mask.dtype} {mask.shape}")
    if not (np.isfinite(length_m) and length_m > 0):
        raise ParameterError(f"length_m must be a finite length > 0 (metres; e.g. the body "
                             f"height), got {length_m!r}")
    D = pyramid_edges(mu, n_edges)
    E = len(D)
    w = 1.0 / length_m

    # every frame's wrench columns at once: (T, K, E, 6), torque rows scaled by 1/L
    arms = P - ref[:, None, :]
    cols = np.empty((T, K, E, 6))
    cols[..., :3] = D
    cols[..., 3:] = np.cross(arms[:, :, None, :], D[None, None]) * w
    b = np.concatenate([F, tau * w], axis=1)

    lam = np.zeros((T, K, E))
    buffers: dict = {}
    for t in np.flatnonzero(mask.any(axis=1)):
        m = mask[t]
        A = cols[t, m].reshape(-1, 6).T
        lam[t, m] = _nnls(A, b[t], buffers).reshape(-1, E)

    forces = lam @ D                                       # (T, K, 3)
    supplied = np.concatenate([forces.sum(axis=1), np.cross(arms, forces).sum(axis=1)], axis=1)
    res = np.concatenate([F, tau], axis=1) - supplied

    fz = forces[..., 2]
    fz_sum = fz.sum(axis=1)
    scale = np.maximum(np.linalg.norm(F, axis=1), 1.0)
    pushes = fz_sum > 1e-9 * scale
    with np.errstate(invalid="ignore", divide="ignore"):
        cop = np.einsum("tk,tkc->tc", fz, P) / fz_sum[:, None]
    cop[~pushes] = np.nan

    # required CoP p on z = floor: horizontal moment about p vanishes,
    # tau_p = tau + (r - p) x F  ->  solve for (r - p)_xy with (r - p)_z = r_z - floor
    dz = ref[:, 2] - floor_z_m
    up = F[:, 2] > 1e-9 * scale
    with np.errstate(invalid="ignore", divide="ignore"):
        dx = (tau[:, 1] + dz * F[:, 0]) / F[:, 2]
        dy = (dz * F[:, 1] - tau[:, 0]) / F[:, 2]
    req = np.stack([ref[:, 0] - dx, ref[:, 1] - dy, np.full(T, float(floor_z_m))], axis=1)
    req[~up] = np.nan
    gap = np.linalg.norm(req[:, :2] - cop[:, :2], axis=1)

    return {
        "residual_force_n": np.linalg.norm(res[:, :3], axis=1),
        "residual_torque_nm": np.linalg.norm(res[:, 3:], axis=1),
        "residual_wrench": res,
        "contact_forces_n": forces,
        "cop_m": cop,
        "required_cop_m": req,
        "cop_gap_m": gap,
        "flight": ~mask.any(axis=1),
    }


def support_summary(result: dict, mass_kg: float, height_m: float, *,
                    cop_tolerance_m: float = 0.02) -> dict:
    """Clip-level numbers of :func:`contact_wrench_residual`, in body weights.

    Parameters
    ----------
    result : dict
        Output of :func:`contact_wrench_residual`.
    mass_kg, height_m : float
        Body mass and height; W = mass_kg x 9.81 N.
    cop_tolerance_m : float
        A required CoP farther than this from the supplied one counts as outside the support.

    Returns
    -------
    dict
        ``residual_force_bw_p50``, ``_p95``, ``_max`` : residual force / W over all frames.
        ``residual_torque_bw_m_p50``, ``_p95``, ``_max`` : residual torque / (W x height).
        ``residual_force_bw_supported_p95``, ``residual_torque_bw_m_supported_p95`` : the same
        over frames with an admissible contact only (flight frames excluded).
        ``cop_outside_ratio`` : among frames with an admissible contact and an upward required
        force, the fraction whose ``cop_gap_m`` exceeds ``cop_tolerance_m``.
        ``flight_ratio`` : frames with no admissible contact / T.
        Percentiles of an empty clip are NaN, ratios 0.
    """
    if not (mass_kg > 0 and height_m > 0):
        raise ParameterError(f"mass_kg and height_m must be > 0, got {mass_kg!r} and {height_m!r}")
    W = mass_kg * GRAVITY
    f = np.asarray(result["residual_force_n"]) / W
    m = np.asarray(result["residual_torque_nm"]) / (W * height_m)
    flight = np.asarray(result["flight"], dtype=bool)
    gap = np.asarray(result["cop_gap_m"])
    T = len(f)

    def q(x, p):
        return float(np.percentile(x, p)) if len(x) else float("nan")

    out = {}
    for name, x in (("residual_force_bw", f), ("residual_torque_bw_m", m)):
        out[f"{name}_p50"], out[f"{name}_p95"] = q(x, 50), q(x, 95)
        out[f"{name}_max"] = float(x.max()) if T else float("nan")
        out[f"{name}_supported_p95"] = q(x[~flight], 95)
    judged = ~flight & np.isfinite(np.asarray(result["required_cop_m"])[:, 0])
    with np.errstate(invalid="ignore"):
        outside = judged & ~(gap <= cop_tolerance_m)
    out["cop_outside_ratio"] = float(outside.sum() / judged.sum()) if judged.any() else 0.0
    out["flight_ratio"] = float(flight.mean()) if T else 0.0
    return out


def support_from_replay(replay, humanoid, wrench, *, mu: float, contact_height_m: float,
                        labelled: dict | None = None, n_edges: int = 4,
                        length_m: float | None = None, half_width_m: float = 0.0) -> dict:
    """:func:`contact_wrench_residual` for a replay (a thin adapter; the work is on arrays).

    Parameters
    ----------
    replay : Replay
        Of the same frames as ``wrench`` (replay the motion given to ``root_wrench``).
    humanoid : Humanoid
    wrench : RootWrench
    mu, n_edges : see :func:`contact_wrench_residual`.
    contact_height_m : float
        Sole points this close to the floor may push (:func:`candidate_contacts`).
    labelled : dict side -> np.ndarray [shape=(T,), dtype=bool], optional
        Contact labels per foot (a report's ``contact_left/right`` series); a labelled foot may also push at its
        lowest sole point (the one its label judged), wherever that is.
    length_m : float, optional
        Torque weight length; default the humanoid's height.
    half_width_m : float
        Assumed half width of the soles (see :func:`sole_points`); 0 = the capsules as built.

    Returns
    -------
    dict
        The keys of :func:`contact_wrench_residual`, plus ``contact_points_m`` (T, K, 3),
        ``contact_mask`` (T, K), ``point_side`` (K,) and ``ref_point_m`` (T, 3) (the floor point
        below the root body's origin, which the torques are about).
    """
    import mujoco

    from .contacts import foot_spheres

    T = replay.n_frames
    if len(wrench.force_n) != T:
        raise ParameterError(f"wrench has {len(wrench.force_n)} frames, replay {T}: replay the "
                             "motion root_wrench was given (after drop_rest_frame)")
    bid = mujoco.mj_name2id(humanoid.model(), mujoco.mjtObj.mjOBJ_BODY, wrench.root)
    if bid < 0:
        raise ParameterError(f"wrench.root {wrench.root!r} is not a body of the humanoid")
    # torques about the floor point below the root: a push at the floor then makes horizontal
    # moment only through its vertical part, so a CoP outside the feet shows as torque residual
    # and friction beyond the cone as force residual (about the root 1 m up, the solver could
    # trade one for the other through the friction forces' lever arm)
    root = replay.body_xpos[:, bid]
    ref = root.copy()
    ref[:, 2] = 0.0
    tau = shift_torque(root_torque_world(wrench.torque_nm, replay.body_xmat[:, bid]),
                       wrench.force_n, root, ref)
    pts, heights, side = sole_points(foot_spheres(humanoid, replay.geom_xpos, replay.geom_xmat),
                                     half_width_m=half_width_m)
    lab = np.zeros(heights.shape, dtype=bool)
    for s, on in (labelled or {}).items():
        cols = np.flatnonzero(side == s)
        if cols.size == 0:
            continue
        on = np.asarray(on, dtype=bool)
        if on.shape != (T,):
            raise ParameterError(f"labelled[{s!r}] must be a (T,) = ({T},) boolean array, got {on.shape}")
        lowest = cols[heights[:, cols].argmin(axis=1)]
        lab[np.arange(T)[on], lowest[on]] = True
    mask = candidate_contacts(heights, lab, contact_height_m)
    out = contact_wrench_residual(wrench.force_n, tau, ref, pts, mask, mu, n_edges=n_edges,
                                  length_m=humanoid.height_m if length_m is None else length_m)
    out.update(contact_points_m=pts, contact_mask=mask, point_side=side, ref_point_m=ref)
    return out
