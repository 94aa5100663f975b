"""Linear wavemaker theory (paper Eq. 20-26): thin wrappers of libsph's
GSL-based root finders and transfer functions."""
from __future__ import annotations

import math

import numpy as np

from ._lib import check, ffi, lib
from .validate import integer, number

G = 9.81


#: Evanescent modes beyond this many add nothing in double precision.
MAX_MODES = 100_000


def _out(fn, *args):
    out = ffi.new("double *")
    check(fn(*args, out))
    return out[0]


def _wave(omega, depth, g):
    """Type checks; the library checks the ranges and names the bad value."""
    return number("omega", omega), number("depth", depth), number("g", g)


def wave_number(omega: float, depth: float, g: float = G) -> float:
    """The progressive wave number k of omega^2 = g k tanh(k h) (Eq. 23).

    Parameters
    ----------
    omega : float
        Angular frequency [rad/s].
    depth : float
        Water depth [m].
    g : float
        Gravity [m/s2].

    Returns
    -------
    float
        k [1/m].
    """
    return _out(lib.sph_wave_number, *_wave(omega, depth, g))


def evanescent_wave_numbers(omega: float, depth: float, n: int, g: float = G) -> np.ndarray:
    """The evanescent wave numbers k_1 .. k_n of omega^2 = -g k_m tan(k_m h) (Eq. 24).

    Parameters
    ----------
    omega : float
        Angular frequency [rad/s].
    depth : float
        Water depth [m].
    n : int
        Number of modes, 1 to MAX_MODES.
    g : float
        Gravity [m/s2].

    Returns
    -------
    numpy.ndarray
        k_m [1/m].
    """
    args = _wave(omega, depth, g)
    n = integer("n", n, 1, MAX_MODES)
    return np.array([_out(lib.sph_wave_evanescent_number, *args, m) for m in range(1, n + 1)])


def piston_transfer(kh: float) -> float:
    """The piston's Biesel transfer C0 = wave amplitude / stroke amplitude (Eq. 21).

    Parameters
    ----------
    kh : float
        Relative depth k h.

    Returns
    -------
    float
        C0.
    """
    return _out(lib.sph_wave_piston_transfer, number("kh", kh))


def flap_transfer(kh: float) -> float:
    """The transfer of a flap hinged at the bed.

    Parameters
    ----------
    kh : float
        Relative depth k h.

    Returns
    -------
    float
        Wave amplitude / displacement amplitude at the still-water level.
    """
    return _out(lib.sph_wave_flap_transfer, number("kh", kh))


def evanescent_coefficients(omega: float, depth: float, n: int, g: float = G) -> np.ndarray:
    """The coefficients C_1 .. C_n of the piston's evanescent modes (Eq. 22).

    Parameters
    ----------
    omega : float
        Angular frequency [rad/s].
    depth : float
        Water depth [m].
    n : int
        Number of modes, 1 to MAX_MODES.
    g : float
        Gravity [m/s2].

    Returns
    -------
    numpy.ndarray
        C_m.
    """
    args = _wave(omega, depth, g)
    n = integer("n", n, 1, MAX_MODES)
    return np.array([_out(lib.sph_wave_evanescent_mode, *args, m) for m in range(1, n + 1)])


def evanescent_sum(omega: float, depth: float, g: float = G) -> float:
    """The sum D of all the piston's evanescent coefficients C_n (Eq. 26).

    Parameters
    ----------
    omega : float
        Angular frequency [rad/s].
    depth : float
        Water depth [m].
    g : float
        Gravity [m/s2].

    Returns
    -------
    float
        D.
    """
    return _out(lib.sph_wave_evanescent_sum, *_wave(omega, depth, g))


def _period_wave_number(period, depth, g):
    return wave_number(2.0 * math.pi / number("period", period, 0.0, lo_open=True), depth, g)


def wavelength(period: float, depth: float, g: float = G) -> float:
    """The linear wavelength.

    Parameters
    ----------
    period : float
        Wave period [s].
    depth : float
        Water depth [m].
    g : float
        Gravity [m/s2].

    Returns
    -------
    float
        2 pi / k [m].
    """
    return 2.0 * math.pi / _period_wave_number(period, depth, g)


def group_velocity(period: float, depth: float, g: float = G) -> float:
    """The linear group velocity.

    Parameters
    ----------
    period : float
        Wave period [s].
    depth : float
        Water depth [m].
    g : float
        Gravity [m/s2].

    Returns
    -------
    float
        c_g [m/s].
    """
    omega = 2.0 * math.pi / number("period", period, 0.0, lo_open=True)
    k = wave_number(omega, depth, g)
    kh = k * depth
    # deep water: 2kh / sinh(2kh) underflows to 0 (sinh itself would overflow)
    shoal = 2.0 * kh / math.sinh(2.0 * kh) if kh < 300.0 else 0.0
    return 0.5 * omega / k * (1.0 + shoal)


def stokes_second_harmonic(height: float, period: float, depth: float, g: float = G) -> float:
    """The bound second-harmonic amplitude of a Stokes second-order wave.

    eta = (H/2) cos(theta) + a2 cos(2 theta), with
    a2 = (H^2 k / 16) cosh(kh) (2 + cosh 2kh) / sinh^3(kh).

    Parameters
    ----------
    height, period, depth : float
        Wave height [m], period [s] and water depth [m].
    g : float
        Gravity [m/s2].

    Returns
    -------
    float
        a2 [m].
    """
    k = _period_wave_number(period, depth, g)
    kh = k * depth
    return height ** 2 * k / 16.0 * math.cosh(kh) * (2.0 + math.cosh(2.0 * kh)) / \
        math.sinh(kh) ** 3


def madsen_second_harmonic_stroke(height: float, period: float, depth: float,
                                  g: float = G) -> float:
    """The second-harmonic piston motion that makes a Stokes second-order wave.

    Madsen (1971): a piston moving X(t) = (S/2) sin(wt) + X2 sin(2wt) makes
    the bound second harmonic of the Stokes wave without the spurious free
    one, with X2 = (H^2 / (32 h)) (3 cosh(kh) / sinh^3(kh) - 2 / m1), where
    m1 = H / S is the piston's first-order transfer (Eq. 21).

    Parameters
    ----------
    height, period, depth : float
        Wave height [m], period [s] and water depth [m].
    g : float
        Gravity [m/s2].

    Returns
    -------
    float
        X2 [m].
    """
    kh = _period_wave_number(period, depth, g) * depth
    m1 = piston_transfer(kh)
    return height ** 2 / (32.0 * depth) * (3.0 * math.cosh(kh) / math.sinh(kh) ** 3 - 2.0 / m1)
