"""The speed of sound a scene needs. Weak compressibility holds while the
flow's Mach number |u| / c0 stays below 0.1 (density errors ~ Ma^2 below
1%), with c0 = coefsound sqrt(g d). With coefsound="auto" (the default) the
scene estimates the fastest flow it will make and takes the coefsound that
puts that speed at Mach 0.1, never below 10 (still water's hydrostatic
compression 1/coefsound^2 is 1% there):

- a paddle's wave that breaks (steeper than half the Miche limit, or meeting
  a sloping face or a submerged crest): its breaking crest, 1.8 times the
  celerity at the peak period (a plunging jet runs faster than the crest:
  1.65 celerities measured in the overtopping_irregular case); where it
  breaks on a sloping face, also the particles its jet throws off the face
  where it lands, 3.6 celerities (the seawall case at dx 0.008 m: 6.73 m/s,
  3.3 celerities, a particle on the dike's seaward slope; 2.0-2.1 at
  0.05 and 0.025 m, whose coarser jets land less sharply); otherwise
  the orbital speed at the crest of its standing wave against a wall,
  omega H coth(kd);
- a paddle that does not absorb in a tank closed by a wall with no damping
  zone or beach: nothing takes the energy out, the standing wave grows until it
  collapses, and its jets and splashes reach 3 celerities (measured: 2.0 c
  at dx 0.04 m, 2.9 c at 0.025 m in the absorbing_wavemaker case's general
  paddle);
- water above a dry part of the tank that lies lower than the water's top
  (a dam break's column, the lee of a dike): the front of a dam break of
  that height on a dry bed, 2 sqrt(g drop) (Ritter); where that ground lies
  behind a crest that a breaking wave overtops, the jet arrives with its own
  speed, so the two add in energy, sqrt(jet^2 + 4 g drop) (the seawall
  case's fastest particle, 5.2 m/s at dx 0.05 m, ran down the dike's lee
  slope: its jet alone gives 3.65 m/s, the fall alone 3.6, together 5.15);
- twice the largest initial velocity given by initial_velocity().

The height of a wave is its target height; for an irregular sea the highest
wave of about a thousand, 1.86 Hs (Rayleigh); for a paddle record or a
target elevation series, twice the paddle's stroke through the piston's
transfer function at the peak period."""
import math

import numpy as np

from . import waves
from .signals import IrregularWave, SolitaryWave, StokesSecond
from .wavemaker import RegularWave

MACH = 0.1
MIN_COEFSOUND = 10.0
JET = 1.8           # a breaking crest's speed, in celerities
SPLASH = 3.6        # what a jet landing on a slope throws off it, in celerities
STANDING_JET = 3.0  # a collapsing resonant standing wave's splashes, in celerities
HMAX_OVER_HS = 1.86  # the highest of ~1000 Rayleigh-distributed waves
BREAKING_DEPTH = 0.78  # a wave breaks where H exceeds 0.78 of the depth


def _height_and_celerity(paddle, depth, g):
    w = paddle.wave
    if w is None:
        return 0.0, 0.0
    if isinstance(w, SolitaryWave):
        return w.height, math.sqrt(g * (depth + w.height))
    if isinstance(w, (RegularWave, StokesSecond)):
        h = w.height
    elif isinstance(w, IrregularWave):
        h = HMAX_OVER_HS * w.hs
    else:  # a paddle record or a target elevation: from the stroke
        h = 2.0 * paddle.stroke * paddle.c0
    return h, _omega(w) / paddle.k


def _omega(wave):
    return wave.omega if isinstance(wave, RegularWave) else 2.0 * math.pi / wave.peak_period()


def _breaks_on(solids, level, height):
    """(where, slope): a face that crosses the still-water level and is not
    vertical (a slope: the wave breaks and runs up it; slope is its solid's
    name), or a crest submerged by less than height / 0.78 (slope None)."""
    for s in solids:
        poly = s["poly"]
        top = poly[:, 1].max()
        if top < level and height > BREAKING_DEPTH * (level - top):
            return f"breaks over the submerged crest of solid '{s['name']}'", None
        for a, b in zip(poly, np.roll(poly, -1, axis=0)):
            lo, hi = sorted((a[1], b[1]))
            if lo < level < hi and abs(b[0] - a[0]) > 0.05 * (hi - lo):
                return f"breaks on the sloping face of solid '{s['name']}'", s["name"]
    return None, None


def _ground(x, bed, solids):
    """Height of the highest solid surface (or the bed) on the vertical at x."""
    z = bed
    for s in solids:
        poly = s["poly"]
        for a, b in zip(poly, np.roll(poly, -1, axis=0)):
            if min(a[0], b[0]) <= x <= max(a[0], b[0]) and a[0] != b[0]:
                z = max(z, a[1] + (x - a[0]) * (b[1] - a[1]) / (b[0] - a[0]))
    return z


def _drop(scene, tank, fluid, wave_height):
    """How far the water can fall onto a dry part of the tank: the water's
    top (with the highest wave's crest) above the lowest dry ground, and the
    same for the dry ground behind a crest (higher ground between it and the
    nearest water: a dike's lee, not a beach above the still level).
    Returns (drop, x, lee drop, lee x); 0 and None where there is none."""
    dx = scene.dx
    columns = np.arange(tank["x0"] + 0.5 * dx, tank["x1"], dx)
    xs = np.sort(fluid[:, 0])
    if xs.size == 0 or columns.size == 0:
        return 0.0, None, 0.0, None
    i = np.clip(np.searchsorted(xs, columns), 1, xs.size - 1)
    near = np.minimum(np.abs(xs[i] - columns), np.abs(xs[i - 1] - columns))
    wet = np.flatnonzero(near <= dx)
    dry = np.flatnonzero(near > dx)
    if dry.size == 0:
        return 0.0, None, 0.0, None
    ground = np.array([_ground(x, scene.bed, scene._solids) for x in columns])
    top = max(float(fluid[:, 1].max()) + 0.5 * dx, scene.level + wave_height)
    k = dry[int(np.argmin(ground[dry]))]
    lee = []
    for j in dry:
        m = np.searchsorted(wet, j)
        sides = [wet[m - 1]] if m > 0 else []
        sides += [wet[m]] if m < wet.size else []
        n = min(sides, key=lambda a: abs(a - j))
        crest = ground[min(n, j):max(n, j) + 1].max()
        if crest > ground[j] + dx:
            lee.append(j)
    if not lee:
        return top - ground[k], float(columns[k]), 0.0, None
    kl = lee[int(np.argmin(ground[lee]))]
    return top - ground[k], float(columns[k]), top - ground[kl], float(columns[kl])


def expected_flows(scene, tank, fluid, u, w):
    """The fastest flows the built scene is expected to make, as (speed
    [m/s], what it is), fastest first."""
    g, d = scene.g, scene.depth
    speeds = [(0.0, "still water")]
    jets = []  # breaking crests' speeds
    for p in scene.paddles:
        h, c = _height_and_celerity(p, d, g)
        if h <= 0.0:
            continue
        if isinstance(p.wave, SolitaryWave):
            speeds.append((c, f"a solitary wave of {h:g} m runs at sqrt(g (d + H)) = "
                              f"{c:.3g} m/s"))
            continue
        k = p.k
        steep = h * k / (2.0 * math.pi) > 0.5 * 0.142 * math.tanh(k * d)
        where, slope = _breaks_on(scene._solids, scene.level, h)
        if steep:
            where = "is steeper than half the Miche limit"
        if where:
            jets.append(JET * c)
            speeds.append((JET * c, f"the {h:.3g} m wave {where}: {JET:g} x its celerity "
                                    f"{c:.3g} m/s"))
            if slope:
                speeds.append((SPLASH * c, f"the {h:.3g} m wave's jet lands on the sloping "
                                           f"face of solid '{slope}' and throws particles off "
                                           f"it at {SPLASH:g} x its celerity {c:.3g} m/s"))
        elif not p.absorbing and not scene.zones and tank["right_wall"]:
            speeds.append((STANDING_JET * c, f"the paddle does not absorb and the tank has a "
                                             f"wall and no damping zone: its standing wave "
                                             f"grows until it collapses, {STANDING_JET:g} x "
                                             f"the celerity {c:.3g} m/s"))
        else:
            orbital = _omega(p.wave) * h / math.tanh(k * d)
            speeds.append((orbital, f"the {h:.3g} m wave's orbital speed at a wall, "
                                    f"omega H coth(kd) = {orbital:.3g} m/s"))
    heights = [_height_and_celerity(p, d, g)[0] for p in scene.paddles]
    drop, at, lee, lee_at = _drop(scene, tank, fluid, max(heights, default=0.0))
    if drop > 0.0:
        v = 2.0 * math.sqrt(g * drop)
        speeds.append((v, f"water falls {drop:.3g} m onto dry ground at x = {at:.3g} m: "
                          f"a dam-break front 2 sqrt(g drop) = {v:.3g} m/s"))
    if lee > 0.0 and jets:
        jet = max(jets)
        v = math.hypot(jet, 2.0 * math.sqrt(g * lee))
        speeds.append((v, f"a breaking jet of {jet:.3g} m/s overtops and falls {lee:.3g} m "
                          f"onto dry ground at x = {lee_at:.3g} m: sqrt(jet^2 + 4 g drop) = "
                          f"{v:.3g} m/s"))
    v0 = 2.0 * float(np.max(np.hypot(u, w))) if len(u) else 0.0
    if v0 > 0.0:
        speeds.append((v0, f"twice the largest initial velocity, {v0:.3g} m/s"))
    return sorted(speeds, key=lambda s: -s[0])


def choose(scene, flows):
    """(coefsound, reason) for the scene, from its expected_flows."""
    v, why = flows[0]
    need = v / (MACH * math.sqrt(scene.g * scene.depth))
    coefsound = max(MIN_COEFSOUND, math.ceil(2.0 * need) / 2.0)
    if coefsound == MIN_COEFSOUND:
        return coefsound, (f"{MIN_COEFSOUND:g}, the least that keeps still water's "
                           f"compression at 1% (fastest expected flow: {why})")
    return coefsound, f"Mach {MACH:g} at the fastest expected flow: {why}"
