"""Particle placement: the fluid lattice, boundary layers behind segments,
polygon tests. All positions are numpy arrays of shape (n, 2)."""
import numpy as np


def lattice(x0, z0, x1, z1, dx, origin):
    """Centres origin + ((i + 1/2) dx, (j + 1/2) dx) of the lattice cells that
    lie inside [x0, x1] x [z0, z1], so that the particles' volumes fill the
    region exactly when its edges are on lattice lines."""
    ox, oz = origin
    eps = 1e-9
    i0 = int(np.ceil((x0 - ox) / dx - eps))
    i1 = int(np.floor((x1 - ox) / dx - 1.0 + eps))
    j0 = int(np.ceil((z0 - oz) / dx - eps))
    j1 = int(np.floor((z1 - oz) / dx - 1.0 + eps))
    if i1 < i0 or j1 < j0:
        return np.zeros((0, 2))
    xs = ox + (np.arange(i0, i1 + 1) + 0.5) * dx
    zs = oz + (np.arange(j0, j1 + 1) + 0.5) * dx
    gx, gz = np.meshgrid(xs, zs)
    return np.column_stack([gx.ravel(), gz.ravel()])


def layers(p0, p1, normal, dx, n_layers=2):
    """Boundary particles behind the segment p0 -> p1 (normal points into the
    fluid): layer m at (m + 1/2) dx behind the surface, odd layers shifted by
    half a spacing along it. For an axis-aligned segment whose ends lie on
    lattice lines this continues the fluid lattice, which keeps still water
    still (two layers dx/2 apart push the fluid; see docs/numerics.md)."""
    p0 = np.asarray(p0, dtype=float)
    p1 = np.asarray(p1, dtype=float)
    n = np.asarray(normal, dtype=float)
    length = float(np.hypot(*(p1 - p0)))
    if length == 0.0:
        return np.zeros((0, 2))
    t = (p1 - p0) / length
    m = max(1, int(round(length / dx)))
    ds = length / m
    out = []
    for layer in range(n_layers):
        if layer % 2 == 0:
            s = (np.arange(m) + 0.5) * ds
        else:
            s = np.arange(m + 1) * ds
        off = (layer + 0.5) * dx
        out.append(p0 + s[:, None] * t - off * n)
    return np.vstack(out)


def dedup(points, tol, return_index=False):
    """Drops points closer than about tol to an earlier one (first kept);
    with return_index, also the indices of the points kept."""
    if len(points) == 0:
        return (points, np.zeros(0, dtype=np.int64)) if return_index else points
    keys = np.floor(points / tol + 0.5).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    keep = np.sort(first)
    return (points[keep], keep) if return_index else points[keep]


def signed_area(poly):
    x, z = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.sum(x * np.roll(z, -1) - np.roll(x, -1) * z))


def inside_polygon(points, poly):
    """Even-odd ray test, vectorised over points."""
    x, z = points[:, 0], points[:, 1]
    inside = np.zeros(len(points), dtype=bool)
    for (xa, za), (xb, zb) in zip(poly, np.roll(poly, -1, axis=0)):
        if za == zb:
            continue
        cross = (za > z) != (zb > z)
        xi = xa + (z - za) * (xb - xa) / (zb - za)
        inside ^= cross & (x < xi)
    return inside


def distance_to_polygon(points, poly):
    """Distance from each point to the polygon's outline."""
    best = np.full(len(points), np.inf)
    for a, b in zip(poly, np.roll(poly, -1, axis=0)):
        ab = b - a
        l2 = float(ab @ ab)
        if l2 == 0.0:
            continue
        s = np.clip(((points - a) @ ab) / l2, 0.0, 1.0)
        d = np.hypot(*(points - (a + s[:, None] * ab)).T)
        best = np.minimum(best, d)
    return best


def reflex_vertices(poly):
    """Indices of the vertices where the polygon turns back on itself (its
    inside angle above 180 degrees): where the water meets two of its faces
    in a corner narrower than a straight line."""
    sign = 1.0 if signed_area(poly) > 0.0 else -1.0
    d_in = poly - np.roll(poly, 1, axis=0)
    d_out = np.roll(poly, -1, axis=0) - poly
    cross = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
    return np.nonzero(sign * cross < -1e-12)[0]


def outward_normals(poly):
    """Unit outward normal of each edge i -> i+1 of a polygon of either
    orientation."""
    ccw = signed_area(poly) > 0.0
    out = []
    for a, b in zip(poly, np.roll(poly, -1, axis=0)):
        tx, tz = (b - a) / max(float(np.hypot(*(b - a))), 1e-300)
        out.append((tz, -tx) if ccw else (-tz, tx))
    return np.array(out)
