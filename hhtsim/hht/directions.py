"""Direction vectors for multivariate EMD: a Hammersley point set mapped onto the sphere.

Rehman & Mandic (2010) project an n-channel signal on K unit vectors spread evenly over the
(n-1)-sphere. The point set is a Hammersley sequence: for i = 1..K the first coordinate is
``(i - 0.5) / K`` and coordinate d (d = 1..n-1) is the radical inverse of i in the d-th prime
(2, 3, 5, ...). Each point h in [0, 1]^n is mapped to b = 2h - 1 and then to the unit vector
with the hyperspherical angles ``theta_j = atan2(||b_{j+1:}||, b_j)``; that equals
``b / ||b||`` with the last coordinate made non-negative (a hemisphere is enough: the
projection on -v has the same extrema as on v, with maxima and minima swapped).
For n = 3 the references use a two-angle construction instead (z = 2u - 1, phi = 2 pi w).

Differences from the public MATLAB code (``memd.m``), on purpose:

- its first coordinate is ``(i + 0.5) / K`` for i = 1..K, which exceeds 1 for i = K; here it
  is ``(i - 0.5) / K`` (inside (0, 1));
- its prime table repeats 149, so channels 36 and 37 get identical coordinates; here the
  primes are computed.

Arrays only: this module knows nothing of skeletons.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["first_primes", "radical_inverse", "hammersley", "hammersley_directions",
           "default_n_dirs"]


def default_n_dirs(n_channels: int) -> int:
    """Default direction count: ``max(64, 2 * n_channels)`` (1 for a single channel).

    The MATLAB default is 64 and the rule of thumb is at least twice the channel count.
    A one-channel signal has only the directions +1 and -1, which give the same envelopes, so
    one direction is exact there.
    """
    if n_channels <= 1:
        return 1
    return max(64, 2 * int(n_channels))


def first_primes(n: int) -> np.ndarray:
    """The first ``n`` prime numbers, shape (n,), int64."""
    if n <= 0:
        return np.zeros(0, dtype=np.int64)
    limit = 16
    while True:
        sieve = np.ones(limit + 1, dtype=bool)
        sieve[:2] = False
        for p in range(2, int(limit**0.5) + 1):
            if sieve[p]:
                sieve[p * p :: p] = False
        primes = np.flatnonzero(sieve)
        if primes.size >= n:
            return primes[:n].astype(np.int64)
        limit *= 2


def radical_inverse(i: np.ndarray, base: int) -> np.ndarray:
    """Van der Corput radical inverse of the integers ``i`` in ``base`` (digits mirrored about
    the radix point), in [0, 1)."""
    i = np.asarray(i, dtype=np.int64).copy()
    out = np.zeros(i.shape, dtype=np.float64)
    inv = 1.0 / base
    while np.any(i > 0):
        out += (i % base) * inv
        i //= base
        inv /= base
    return out


def hammersley(n_points: int, n_dims: int) -> np.ndarray:
    """Hammersley point set in [0, 1]^n_dims, shape (n_points, n_dims).

    Row i (i = 1..n_points) is ``((i - 0.5)/n_points, phi_2(i), phi_3(i), phi_5(i), ...)``
    with ``phi_p`` the radical inverse in prime base p.
    """
    i = np.arange(1, n_points + 1)
    seq = np.empty((n_points, n_dims))
    seq[:, 0] = (i - 0.5) / n_points
    for d, p in enumerate(first_primes(n_dims - 1), start=1):
        seq[:, d] = radical_inverse(i, int(p))
    return seq


def hammersley_directions(n_dirs: int, n_channels: int) -> np.ndarray:
    """Unit direction vectors on the (n_channels - 1)-sphere, shape (n_dirs, n_channels).

    Parameters
    ----------
    n_dirs : int
        Number of directions K >= 1.
    n_channels : int
        Dimension n >= 1 of the signal.

    Returns
    -------
    np.ndarray [shape=(K, n)]
        Rows of unit norm. For n = 1 every row is [1.0]. For n = 3 the references'
        two-angle construction ``(sqrt(1-z^2) cos phi, sqrt(1-z^2) sin phi, z)`` with
        ``z = 2 h_0 - 1`` and ``phi = 2 pi h_1``; otherwise ``b / ||b||`` with ``b = 2h - 1``
        and the last coordinate made non-negative (identical, to rounding, to the
        hyperspherical-angle construction of ``memd.m``).
    """
    if int(n_dirs) != n_dirs or n_dirs < 1:
        raise ParameterError(f"n_dirs={n_dirs} must be an integer >= 1")
    if int(n_channels) != n_channels or n_channels < 1:
        raise ParameterError(f"n_channels={n_channels} must be an integer >= 1")
    n_dirs, n_channels = int(n_dirs), int(n_channels)
    if n_channels == 1:
        return np.ones((n_dirs, 1))
    seq = hammersley(n_dirs, n_channels)
    if n_channels == 3:
        z = np.clip(2.0 * seq[:, 0] - 1.0, -1.0, 1.0)
        phi = 2.0 * np.pi * seq[:, 1]
        st = np.sqrt(1.0 - z * z)
        return np.stack([st * np.cos(phi), st * np.sin(phi), z], axis=1)
    b = 2.0 * seq - 1.0
    b[:, -1] = np.abs(b[:, -1])
    norm = np.linalg.norm(b, axis=1)
    out = np.zeros_like(b)
    ok = norm > 0
    out[ok] = b[ok] / norm[ok, None]
    # b = 0 (only possible for tiny K): all angles atan2(0, 0) = 0 -> the first axis.
    out[~ok, 0] = 1.0
    return out
