"""Plain, readable reference of MEMD / NA-MEMD for the tests (and the benchmark's baseline).

A straightforward port of the published algorithm (Rehman & Mandic 2010, Rilling et al. 2003):
one Python loop over directions, one ``scipy.interpolate.CubicSpline`` per envelope, the
MATLAB code's hyperspherical angles for the directions. It follows hhtsim's fixes of the
reference's quirks (relative thresholds, channel means removed first, computed primes,
first Hammersley coordinate inside (0, 1)), so the fast path in ``hhtsim.hht.memd`` must agree
with it to rounding (the tests require 1e-9 of max|x|).

Nothing here is optimised; keep it obvious.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

NBSYM = 2


# ---------------------------------------------------------------------------- directions

def primes(n):
    out = []
    k = 2
    while len(out) < n:
        if all(k % p for p in out if p * p <= k):
            out.append(k)
        k += 1
    return out


def hamm(n, base):
    """memd.m's ``hamm``: radical inverse of 1..n in ``base``; base < 0 means the first
    coordinate, here (i - 0.5)/n (the MATLAB code's (i + 0.5)/n exceeds 1 at i = n)."""
    if base > 1:
        seq = np.zeros(n)
        seed = np.arange(1, n + 1)
        base_inv = 1.0 / base
        while np.any(seed != 0):
            digit = seed % base
            seq = seq + digit * base_inv
            base_inv = base_inv / base
            seed = seed // base
        return seq
    return (np.arange(1, n + 1) - 0.5) / (-base)


def directions(ndir, n_dim):
    """memd.m's direction vectors (hyperspherical angles; n = 3: two-angle construction)."""
    if n_dim == 1:
        return np.ones((ndir, 1))
    bases = [-ndir] + primes(n_dim - 1)
    seq = np.stack([hamm(ndir, b) for b in bases[: (2 if n_dim == 3 else n_dim)]], axis=1)
    out = np.zeros((ndir, n_dim))
    for it in range(ndir):
        if n_dim != 3:
            b = 2 * seq[it] - 1
            tht = np.zeros(n_dim - 1)
            for k in range(n_dim - 1):
                tht[k] = np.arctan2(np.sqrt(np.sum(b[k + 1:] ** 2)), b[k])
            v = np.ones(n_dim)
            for j in range(n_dim):
                for k in range(min(j, n_dim - 1)):
                    v[j] *= np.sin(tht[k])
                if j < n_dim - 1:
                    v[j] *= np.cos(tht[j])
            out[it] = v
        else:
            tt = min(max(2 * seq[it, 0] - 1, -1.0), 1.0)
            phirad = seq[it, 1] * 2 * np.pi
            st = np.sqrt(1.0 - tt * tt)
            out[it] = [st * np.cos(phirad), st * np.sin(phirad), tt]
    return out


# ---------------------------------------------------------------------------- extrema

def local_extrema(x):
    """Rilling's extr.m: (indmin, indmax, n_zero_crossings); plateau extrema at the middle
    sample ``round((start + end)/2)`` (half up); sign tests instead of products."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    d = np.diff(x)
    sd = np.sign(d)
    indmin, indmax = [], []
    for i in range(1, n - 1):
        if sd[i - 1] < 0 and sd[i] > 0:
            indmin.append(i)
        elif sd[i - 1] > 0 and sd[i] < 0:
            indmax.append(i)
    # plateaus: runs of zero differences
    i = 0
    while i < n - 1:
        if d[i] == 0:
            j = i
            while j < n - 1 and d[j] == 0:
                j += 1
            # samples i..j are equal; d[i-1] before, d[j] after
            if i > 0 and j < n - 1:
                mid = (i + j + 1) // 2
                if d[i - 1] > 0 and d[j] < 0:
                    indmax.append(mid)
                elif d[i - 1] < 0 and d[j] > 0:
                    indmin.append(mid)
            i = j
        else:
            i += 1
    # zero crossings: sign changes plus runs of exact zeros
    nz = int(np.sum((x[:-1] > 0) & (x[1:] < 0)) + np.sum((x[:-1] < 0) & (x[1:] > 0)))
    z = np.concatenate([[False], x == 0, [False]]).astype(int)
    nz += int(np.sum(np.diff(z) == 1))
    return np.array(sorted(indmin), dtype=int), np.array(sorted(indmax), dtype=int), nz


def boundary_conditions(indmin, indmax, y, nbsym=NBSYM):
    """Rilling's boundary_conditions (0-based): knot times and source samples."""
    lx = len(y) - 1
    nmin, nmax = len(indmin), len(indmax)
    if indmax[0] < indmin[0]:
        if y[0] > y[indmin[0]]:
            lmax = indmax[1:min(nmax, nbsym + 1)][::-1]
            lmin = indmin[:min(nmin, nbsym)][::-1]
            lsym = indmax[0]
        else:
            lmax = indmax[:min(nmax, nbsym)][::-1]
            lmin = np.r_[indmin[:min(nmin, nbsym - 1)][::-1], 0]
            lsym = 0
    else:
        if y[0] < y[indmax[0]]:
            lmax = indmax[:min(nmax, nbsym)][::-1]
            lmin = indmin[1:min(nmin, nbsym + 1)][::-1]
            lsym = indmin[0]
        else:
            lmax = np.r_[indmax[:min(nmax, nbsym - 1)][::-1], 0]
            lmin = indmin[:min(nmin, nbsym)][::-1]
            lsym = 0
    if indmax[-1] < indmin[-1]:
        if y[-1] < y[indmax[-1]]:
            rmax = indmax[max(nmax - nbsym, 0):][::-1]
            rmin = indmin[max(nmin - nbsym - 1, 0):-1][::-1]
            rsym = indmin[-1]
        else:
            rmax = np.r_[lx, indmax[max(nmax - nbsym + 1, 0):][::-1]]
            rmin = indmin[max(nmin - nbsym, 0):][::-1]
            rsym = lx
    else:
        if y[-1] > y[indmin[-1]]:
            rmax = indmax[max(nmax - nbsym - 1, 0):-1][::-1]
            rmin = indmin[max(nmin - nbsym, 0):][::-1]
            rsym = indmax[-1]
        else:
            rmax = indmax[max(nmax - nbsym, 0):][::-1]
            rmin = np.r_[lx, indmin[max(nmin - nbsym + 1, 0):][::-1]]
            rsym = lx
    tlmin, tlmax = 2 * lsym - lmin, 2 * lsym - lmax
    trmin, trmax = 2 * rsym - rmin, 2 * rsym - rmax
    if (len(tlmin) and tlmin[0] > 0) or (len(tlmax) and tlmax[0] > 0):
        if lsym == indmax[0]:
            lmax = indmax[:min(nmax, nbsym)][::-1]
        else:
            lmin = indmin[:min(nmin, nbsym)][::-1]
        lsym = 0
        tlmin, tlmax = 2 * lsym - lmin, 2 * lsym - lmax
    if (len(trmin) and trmin[-1] < lx) or (len(trmax) and trmax[-1] < lx):
        if rsym == indmax[-1]:
            rmax = indmax[max(nmax - nbsym, 0):][::-1]
        else:
            rmin = indmin[max(nmin - nbsym, 0):][::-1]
        rsym = lx
        trmin, trmax = 2 * rsym - rmin, 2 * rsym - rmax
    tmin = np.r_[tlmin, indmin, trmin].astype(int)
    smin = np.r_[lmin, indmin, rmin].astype(int)
    tmax = np.r_[tlmax, indmax, trmax].astype(int)
    smax = np.r_[lmax, indmax, rmax].astype(int)
    return tmax, smax, tmin, smin


# ---------------------------------------------------------------------------- sifting

def envelope_mean(m, dirs):
    """Mean envelope (T, C), amplitude (T,), n_used, extrema counts (K,), zero counts (K,)."""
    T, C = m.shape
    t = np.arange(T)
    env_mean = np.zeros((T, C))
    amp = np.zeros(T)
    n_used = 0
    nem = np.zeros(len(dirs), dtype=int)
    nzm = np.zeros(len(dirs), dtype=int)
    for k, v in enumerate(dirs):
        y = m @ v
        indmin, indmax, nz = local_extrema(y)
        nem[k] = len(indmin) + len(indmax)
        nzm[k] = nz
        if nem[k] < 3:
            continue
        tmax, smax, tmin, smin = boundary_conditions(indmin, indmax, y)
        env_max = CubicSpline(tmax, m[smax], bc_type="not-a-knot")(t)
        env_min = CubicSpline(tmin, m[smin], bc_type="not-a-knot")(t)
        amp += np.sqrt(np.sum((env_max - env_min) ** 2, axis=1)) / 2
        env_mean += (env_max + env_min) / 2
        n_used += 1
    if n_used:
        env_mean /= n_used
        amp /= n_used
    return env_mean, amp, n_used, nem, nzm


def rilling_stop(env_mean, amp, thresholds):
    t1, t2, alpha = thresholds
    norm = np.sqrt(np.sum(env_mean ** 2, axis=1))
    tiny = 1e-12 * amp.max()
    sigma = np.zeros_like(norm)
    for i in range(len(norm)):
        if amp[i] > tiny:
            sigma[i] = norm[i] / amp[i]
        elif norm[i] > tiny:
            sigma[i] = np.inf
    return np.mean(sigma > t1) <= alpha and np.all(sigma <= t2)


def memd(x, n_dirs=64, stop="rilling", thresholds=(0.075, 0.75, 0.075), n_sifts=None,
         sd_threshold=0.2, max_imfs=None, max_iterations=1000):
    """Reference MEMD: returns imfs (K, T, C), trend (T, C), iterations per IMF."""
    x = np.asarray(x, dtype=float)
    T, C = x.shape
    dirs = directions(1 if C == 1 else n_dirs, C)
    S = n_sifts if n_sifts is not None else (10 if stop == "fixed" else 4)
    mu = x.mean(axis=0)
    r = x - mu
    scale = np.max(np.abs(r))
    imfs, iters = [], []
    while max_imfs is None or len(imfs) < max_imfs:
        if scale == 0 or np.max(np.abs(r)) < 1e-10 * scale:
            break
        ner = [sum(len(a) for a in local_extrema(r @ v)[:2]) for v in dirs]
        if all(n < 3 for n in ner):
            break
        m = r.copy()
        it = 0
        counter = 0
        while True:
            if stop == "fixed" and it == S:
                break
            if it == max_iterations:
                break
            env_mean, amp, n_used, nem, nzm = envelope_mean(m, dirs)
            it += 1
            if n_used == 0:
                break
            if stop == "rilling" and rilling_stop(env_mean, amp, thresholds):
                break
            if stop == "s-number":
                if np.all(np.abs(nzm - nem) > 1):  # memd.m: reset only when all fail
                    counter = 0
                else:
                    counter += 1
                    if counter >= S:
                        break
            if stop == "sd":
                sd = np.sum(env_mean ** 2) / np.sum(m ** 2)
                m = m - env_mean
                if sd < sd_threshold:
                    break
            else:
                m = m - env_mean
        imfs.append(m)
        iters.append(it)
        r = r - m
    out = np.stack(imfs) if imfs else np.zeros((0, T, C))
    return out, r + mu, iters
