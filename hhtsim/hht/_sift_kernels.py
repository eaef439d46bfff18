"""Compiled (numba) kernels of one MEMD sifting iteration.

One iteration on the current mode ``m`` (T, C) with K directions:

1. ``project``: all projections ``P = m @ V.T`` (T, K), summed in a fixed channel order so that
   equal rows of ``m`` give exactly equal projections (plateaus stay plateaus);
2. ``extrema``: maxima, minima and zero-crossing counts of every projection (plateaus collapse
   to their middle sample, as in Rilling's ``extr.m``);
3. ``knots``: Rilling's ``boundary_conditions`` (NBSYM mirrored extrema at each end), giving for
   every direction the knot times (integer samples, mirrored ones outside [0, T-1]) and the
   sample each knot's value is taken from;
4. ``solve_slopes``: the not-a-knot cubic spline through the *multivariate* values at the knots,
   as first derivatives at the knots (a tridiagonal solve with all C channels as right-hand
   sides, the same system scipy's ``CubicSpline`` solves);
5. ``accumulate``: evaluates both envelopes of every direction on all samples (cubic Hermite form)
   and accumulates the mean envelope ``sum_k (e_max + e_min) / 2`` and the amplitude
   ``sum_k ||e_max - e_min|| / 2``. Parallel over blocks of time, with directions summed in a
   fixed order, so the result does not depend on the number of threads.

Cost per iteration O(K T C) in time; memory O(T C + K T) plus the spline slopes of one batch
of directions (bounded by the caller).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from . import _threads  # noqa: F401  (chooses the threading layer before any kernel runs)

__all__ = ["project", "count_extrema", "extrema", "knots", "solve_batch", "accumulate",
           "boundary_knots", "NBSYM"]

NBSYM = 2
_FM = {"contract"}  # allow FMA; no reassociation except where noted


@njit(parallel=True, cache=True, fastmath=_FM)
def project(m, Vt):
    """PT[k, t] = sum_c m[t, c] * Vt[c, k], summed over c in order 0..C-1.  (K, T)

    Computed in tiles of 64 samples (vectorised over directions) and stored direction-major,
    so that each direction's projection is contiguous for the extrema search.
    """
    T, C = m.shape
    K = Vt.shape[1]
    PT = np.empty((K, T))
    tile = 64
    nt = (T + tile - 1) // tile
    for b in prange(nt):
        t0 = b * tile
        t1 = min(T, t0 + tile)
        buf = np.zeros((t1 - t0, K))
        for i in range(t1 - t0):
            for c in range(C):
                a = m[t0 + i, c]
                for k in range(K):
                    buf[i, k] += a * Vt[c, k]
        for k in range(K):
            for i in range(t1 - t0):
                PT[k, t0 + i] = buf[i, k]
    return PT


@njit(cache=True)
def _extrema_one(y, imax, imin):
    T = y.shape[0]
    nmax = 0
    nmin = 0
    prev = 0
    a = 0
    for i in range(T - 1):
        d = y[i + 1] - y[i]
        if d == 0.0:
            continue
        s = 1 if d > 0.0 else -1
        if prev == 1 and s == -1:
            imax[nmax] = (a + i + 1) // 2
            nmax += 1
        elif prev == -1 and s == 1:
            imin[nmin] = (a + i + 1) // 2
            nmin += 1
        prev = s
        a = i + 1
    # zero crossings: strict sign changes plus runs of exact zeros (each run counts once)
    nz = 0
    inzero = False
    for i in range(T):
        v = y[i]
        if v == 0.0:
            if not inzero:
                nz += 1
                inzero = True
        else:
            inzero = False
            if i + 1 < T:
                w = y[i + 1]
                if (v > 0.0 and w < 0.0) or (v < 0.0 and w > 0.0):
                    nz += 1
    return nmax, nmin, nz


@njit(parallel=True, cache=True)
def count_extrema(PT):
    """Extrema counts (n_max + n_min) of every projection PT (K, T) -> (K,)."""
    K, T = PT.shape
    L = T // 2 + 1
    out = np.zeros(K, dtype=np.int64)
    for k in prange(K):
        ia = np.empty(L, dtype=np.int64)
        ib = np.empty(L, dtype=np.int64)
        a, b, z = _extrema_one(PT[k], ia, ib)
        out[k] = a + b
    return out


@njit(cache=True)
def extrema(PT):
    """Extrema of every row of PT (K, T) (test helper; serial).

    Returns n_max, n_min, n_zero (K,) and i_max, i_min (K, T // 2 + 1) (the first n_max[k] /
    n_min[k] entries of row k are the indices).
    """
    K, T = PT.shape
    L = T // 2 + 1
    nmax = np.zeros(K, dtype=np.int64)
    nmin = np.zeros(K, dtype=np.int64)
    nz = np.zeros(K, dtype=np.int64)
    imax = np.zeros((K, L), dtype=np.int64)
    imin = np.zeros((K, L), dtype=np.int64)
    for k in range(K):
        nmax[k], nmin[k], nz[k] = _extrema_one(PT[k], imax[k], imin[k])
    return nmax, nmin, nz, imax, imin


@njit(cache=True)
def _rev(src, lo, hi, out, n):
    """Append src[hi-1], ..., src[lo] to out[n:], return the new length."""
    for i in range(hi - 1, lo - 1, -1):
        out[n] = src[i]
        n += 1
    return n


@njit(cache=True)
def _boundary(imax, nmax, imin, nmin, y, nbsym, tmax, smax, tmin, smin):
    """Rilling's boundary_conditions; writes knot times and source samples, returns counts."""
    T = y.shape[0]
    lx = T - 1
    lmax = np.empty(nbsym + 1, dtype=np.int64)
    lmin = np.empty(nbsym + 1, dtype=np.int64)
    rmax = np.empty(nbsym + 1, dtype=np.int64)
    rmin = np.empty(nbsym + 1, dtype=np.int64)
    # ---- left end
    if imax[0] < imin[0]:
        if y[0] > y[imin[0]]:
            nlx = _rev(imax, 1, min(nmax, nbsym + 1), lmax, 0)
            nln = _rev(imin, 0, min(nmin, nbsym), lmin, 0)
            lsym = imax[0]
        else:
            nlx = _rev(imax, 0, min(nmax, nbsym), lmax, 0)
            nln = _rev(imin, 0, min(nmin, nbsym - 1), lmin, 0)
            lmin[nln] = 0
            nln += 1
            lsym = 0
    else:
        if y[0] < y[imax[0]]:
            nlx = _rev(imax, 0, min(nmax, nbsym), lmax, 0)
            nln = _rev(imin, 1, min(nmin, nbsym + 1), lmin, 0)
            lsym = imin[0]
        else:
            nlx = _rev(imax, 0, min(nmax, nbsym - 1), lmax, 0)
            lmax[nlx] = 0
            nlx += 1
            nln = _rev(imin, 0, min(nmin, nbsym), lmin, 0)
            lsym = 0
    # ---- right end
    if imax[nmax - 1] < imin[nmin - 1]:
        if y[lx] < y[imax[nmax - 1]]:
            nrx = _rev(imax, max(nmax - nbsym, 0), nmax, rmax, 0)
            nrn = _rev(imin, max(nmin - nbsym - 1, 0), nmin - 1, rmin, 0)
            rsym = imin[nmin - 1]
        else:
            rmax[0] = lx
            nrx = _rev(imax, max(nmax - nbsym + 1, 0), nmax, rmax, 1)
            nrn = _rev(imin, max(nmin - nbsym, 0), nmin, rmin, 0)
            rsym = lx
    else:
        if y[lx] > y[imin[nmin - 1]]:
            nrx = _rev(imax, max(nmax - nbsym - 1, 0), nmax - 1, rmax, 0)
            nrn = _rev(imin, max(nmin - nbsym, 0), nmin, rmin, 0)
            rsym = imax[nmax - 1]
        else:
            nrx = _rev(imax, max(nmax - nbsym, 0), nmax, rmax, 0)
            rmin[0] = lx
            nrn = _rev(imin, max(nmin - nbsym + 1, 0), nmin, rmin, 1)
            rsym = lx
    # ---- mirrored parts that do not reach beyond the ends: mirror about the end sample
    if (nln > 0 and 2 * lsym - lmin[0] > 0) or (nlx > 0 and 2 * lsym - lmax[0] > 0):
        if lsym == imax[0]:
            nlx = _rev(imax, 0, min(nmax, nbsym), lmax, 0)
        else:
            nln = _rev(imin, 0, min(nmin, nbsym), lmin, 0)
        lsym = 0
    if (nrn > 0 and 2 * rsym - rmin[nrn - 1] < lx) or (nrx > 0 and 2 * rsym - rmax[nrx - 1] < lx):
        if rsym == imax[nmax - 1]:
            nrx = _rev(imax, max(nmax - nbsym, 0), nmax, rmax, 0)
        else:
            nrn = _rev(imin, max(nmin - nbsym, 0), nmin, rmin, 0)
        rsym = lx
    # ---- assemble
    nkx = _assemble(lmax, nlx, imax, nmax, rmax, nrx, lsym, rsym, tmax, smax)
    nkn = _assemble(lmin, nln, imin, nmin, rmin, nrn, lsym, rsym, tmin, smin)
    return nkx, nkn


@njit(cache=True, inline="always")
def _assemble(left, nl, mid, nm, right, nr, lsym, rsym, tk, src):
    """Knot times ``tk`` and source samples ``src`` of one envelope: the left mirrored
    extrema (reflected about ``lsym``), the extrema themselves, the right mirrored ones."""
    n = 0
    for i in range(nl):
        tk[n] = 2 * lsym - left[i]
        src[n] = left[i]
        n += 1
    for i in range(nm):
        tk[n] = mid[i]
        src[n] = mid[i]
        n += 1
    for i in range(nr):
        tk[n] = 2 * rsym - right[i]
        src[n] = right[i]
        n += 1
    return n


@njit(cache=True)
def boundary_knots(imax, imin, y, nbsym):
    """Knots of both envelopes of one projection y (T,) (test helper around ``_boundary``).

    Returns t_max, src_max, t_min, src_min (int64 arrays): knot times in samples and the sample
    whose value each knot carries.
    """
    nmax = imax.shape[0]
    nmin = imin.shape[0]
    tmax = np.empty(nmax + 2 * nbsym + 2, dtype=np.int64)
    smax = np.empty_like(tmax)
    tmin = np.empty(nmin + 2 * nbsym + 2, dtype=np.int64)
    smin = np.empty_like(tmin)
    a, b = _boundary(imax, nmax, imin, nmin, y, nbsym, tmax, smax, tmin, smin)
    return tmax[:a].copy(), smax[:a].copy(), tmin[:b].copy(), smin[:b].copy()


@njit(parallel=True, cache=True)
def knots(PT, nbsym):
    """Extrema and envelope knots of every projection PT (K, T), parallel over directions.

    Returns n_ext (K,) extrema counts, n_zero (K,) zero-crossing counts, and for the maxima
    and minima envelopes: knot times (K, W), knot source samples (K, W) and knot counts (K,)
    with W = T // 2 + 2 nbsym + 2. Directions with fewer than 3 extrema get 0 knots.
    """
    K, T = PT.shape
    L = T // 2 + 1
    W = L + 2 * nbsym + 2
    tmax = np.empty((K, W), dtype=np.int64)
    smax = np.empty((K, W), dtype=np.int64)
    tmin = np.empty((K, W), dtype=np.int64)
    smin = np.empty((K, W), dtype=np.int64)
    nkx = np.zeros(K, dtype=np.int64)
    nkn = np.zeros(K, dtype=np.int64)
    next_ = np.zeros(K, dtype=np.int64)
    nzero = np.zeros(K, dtype=np.int64)
    for k in prange(K):
        ia = np.empty(L, dtype=np.int64)
        ib = np.empty(L, dtype=np.int64)
        y = PT[k]
        a, b, z = _extrema_one(y, ia, ib)
        next_[k] = a + b
        nzero[k] = z
        if a + b >= 3:
            p, q = _boundary(ia, a, ib, b, y, nbsym, tmax[k], smax[k], tmin[k], smin[k])
            nkx[k] = p
            nkn[k] = q
    return next_, nzero, tmax, smax, nkx, tmin, smin, nkn


@njit(cache=True, fastmath=_FM)
def _slopes(tk, src, n, m, S, off):
    """First derivatives at the knots of the not-a-knot cubic spline through m[src[i]] at
    times tk[i] (i < n), written to S[off:off+n] (n, C). Same tridiagonal system as scipy's
    ``CubicSpline`` (n == 2: straight line; n == 3: the parabola through the three points),
    solved without pivoting (Thomas); the scalar coefficients are shared by all C columns."""
    C = m.shape[1]
    if n == 1:
        for c in range(C):
            S[off, c] = 0.0
        return
    if n == 2:
        h = float(tk[1] - tk[0])
        for c in range(C):
            s = (m[src[1], c] - m[src[0], c]) / h
            S[off, c] = s
            S[off + 1, c] = s
        return
    if n == 3:
        h0 = float(tk[1] - tk[0])
        h1 = float(tk[2] - tk[1])
        for c in range(C):
            s0 = (m[src[1], c] - m[src[0], c]) / h0
            s1 = (m[src[2], c] - m[src[1], c]) / h1
            f = (s1 - s0) / (h0 + h1)
            S[off, c] = s0 - f * h0
            S[off + 1, c] = s0 + f * h0
            S[off + 2, c] = s0 + f * (h0 + 2.0 * h1)
        return
    dx = np.empty(n - 1)
    for i in range(n - 1):
        dx[i] = float(tk[i + 1] - tk[i])
    # row i: S_i = al[i] * (y_b - y_a) + be[i] * (y_c - y_b) - g[i] * S_{i-1}  (forward sweep)
    al = np.empty(n)
    be = np.empty(n)
    g = np.empty(n)
    cp = np.empty(n)
    d0 = dx[0] + dx[1]
    inv = 1.0 / dx[1]                        # diagonal of row 0
    al[0] = (dx[0] + 2.0 * d0) * dx[1] / (dx[0] * d0) * inv
    be[0] = dx[0] * dx[0] / (dx[1] * d0) * inv
    g[0] = 0.0
    cp[0] = d0 * inv
    for i in range(1, n - 1):
        inv = 1.0 / (2.0 * (dx[i - 1] + dx[i]) - dx[i] * cp[i - 1])
        al[i] = 3.0 * dx[i] / dx[i - 1] * inv
        be[i] = 3.0 * dx[i - 1] / dx[i] * inv
        g[i] = dx[i] * inv
        cp[i] = dx[i - 1] * inv
    dn = dx[n - 3] + dx[n - 2]
    inv = 1.0 / (dx[n - 3] - dn * cp[n - 2])
    al[n - 1] = dx[n - 2] * dx[n - 2] / (dx[n - 3] * dn) * inv
    be[n - 1] = (2.0 * dn + dx[n - 2]) * dx[n - 3] / (dx[n - 2] * dn) * inv
    g[n - 1] = dn * inv
    cp[n - 1] = 0.0
    r0 = src[0]
    r1 = src[1]
    r2 = src[2]
    a0 = al[0]
    b0 = be[0]
    for c in range(C):
        y1 = m[r1, c]
        S[off, c] = a0 * (y1 - m[r0, c]) + b0 * (m[r2, c] - y1)
    for i in range(1, n - 1):
        ra = src[i - 1]
        rb = src[i]
        rc = src[i + 1]
        a = al[i]
        b = be[i]
        gi = g[i]
        o = off + i
        for c in range(C):
            yb = m[rb, c]
            S[o, c] = a * (yb - m[ra, c]) + b * (m[rc, c] - yb) - gi * S[o - 1, c]
    ra = src[n - 3]
    rb = src[n - 2]
    rc = src[n - 1]
    a = al[n - 1]
    b = be[n - 1]
    gi = g[n - 1]
    o = off + n - 1
    for c in range(C):
        yb = m[rb, c]
        S[o, c] = a * (yb - m[ra, c]) + b * (m[rc, c] - yb) - gi * S[o - 1, c]
    for i in range(n - 2, -1, -1):
        f = cp[i]
        o = off + i
        for c in range(C):
            S[o, c] -= f * S[o + 1, c]


@njit(parallel=True, cache=True)
def solve_batch(m, dirs, tkx, skx, nkx, offx, Sx, tkn, skn, nkn, offn, Sn):
    """Spline slopes of both envelopes for the directions ``dirs`` (parallel over them)."""
    for j in prange(dirs.shape[0]):
        k = dirs[j]
        _slopes(tkx[k], skx[k], nkx[k], m, Sx, offx[j])
        _slopes(tkn[k], skn[k], nkn[k], m, Sn, offn[j])


@njit(cache=True)
def _find(tk, n, t):
    """Index i of the interval [tk[i], tk[i+1]) holding t, clipped to [0, n-2]."""
    lo = 0
    hi = n - 1
    if n < 2:
        return 0
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tk[mid] <= t:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True, inline="always")
def _hermite(tk, src, n, i, t):
    """Cubic Hermite weights (value 0, value 1, slope 0, slope 1) at sample t in knot
    interval i, and the two source rows; a single knot gives a constant."""
    if n < 2:
        return 1.0, 0.0, 0.0, 0.0, src[0], src[0]
    h = float(tk[i + 1] - tk[i])
    u = (t - tk[i]) / h
    u2 = u * u
    u3 = u2 * u
    return (2.0 * u3 - 3.0 * u2 + 1.0, 3.0 * u2 - 2.0 * u3, (u3 - 2.0 * u2 + u) * h,
            (u3 - u2) * h, src[i], src[i + 1])


@njit(parallel=True, cache=True, fastmath={"contract", "reassoc"})
def accumulate(m, dirs, tkx, skx, nkx, offx, Sx, tkn, skn, nkn, offn, Sn, M, A, need_amp,
               block):
    """M[t] += sum_k (e_max + e_min)/2 and A[t] += sum_k ||e_max - e_min||/2 over ``dirs``.

    Parallel over blocks of ``block`` samples; within a sample the directions are added in the
    order of ``dirs``, so the sums do not depend on the thread count.
    """
    T, C = m.shape
    nb = (T + block - 1) // block
    for b in prange(nb):
        t0 = b * block
        t1 = min(T, t0 + block)
        for j in range(dirs.shape[0]):
            k = dirs[j]
            tx = tkx[k]
            sx = skx[k]
            nx = nkx[k]
            tn = tkn[k]
            sn = skn[k]
            nn = nkn[k]
            ox = offx[j]
            on = offn[j]
            ix = _find(tx, nx, t0)
            jn = _find(tn, nn, t0)
            for t in range(t0, t1):
                while ix < nx - 2 and tx[ix + 1] <= t:
                    ix += 1
                while jn < nn - 2 and tn[jn + 1] <= t:
                    jn += 1
                xa0, xa1, xb0, xb1, xr0, xr1 = _hermite(tx, sx, nx, ix, t)
                na0, na1, nb0, nb1, nr0, nr1 = _hermite(tn, sn, nn, jn, t)
                ixs = ox + ix
                jns = on + jn
                ixs1 = ixs + 1 if nx >= 2 else ixs
                jns1 = jns + 1 if nn >= 2 else jns
                ss = 0.0
                for c in range(C):
                    e1 = (xa0 * m[xr0, c] + xa1 * m[xr1, c]
                          + xb0 * Sx[ixs, c] + xb1 * Sx[ixs1, c])
                    e2 = (na0 * m[nr0, c] + na1 * m[nr1, c]
                          + nb0 * Sn[jns, c] + nb1 * Sn[jns1, c])
                    M[t, c] += 0.5 * (e1 + e2)
                    d = e1 - e2
                    ss += d * d
                if need_amp:
                    A[t] += 0.5 * math.sqrt(ss)
