/* Solids that the fluid may not enter, fixed or moving with a body (solids.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

static void bounding_box(sph_solid *sol)
{
    size_t k;
    sol->xlo = sol->xhi = sol->x[0];
    sol->zlo = sol->zhi = sol->z[0];
    for (k = 1; k < sol->n; ++k) {
        sol->xlo = fmin(sol->xlo, sol->x[k]);
        sol->xhi = fmax(sol->xhi, sol->x[k]);
        sol->zlo = fmin(sol->zlo, sol->z[k]);
        sol->zhi = fmax(sol->zhi, sol->z[k]);
    }
}

static int inside(const sph_solid *sol, double px, double pz);

/* An edge is buried when the water side of it, half a spacing out, lies
 * inside fixed solids all along it (sampled every half spacing): a paddle's
 * lower edge on the bed, a dike's base, a face against the tank's end wall.
 * A particle is never put back through one: found inside a paddle that had
 * overrun it on the bed, the nearest edge was the paddle's lower one, and
 * through it the particle went into the bed and came out behind the paddle. */
static void mark_buried(const sph_sim *s, sph_solid *sol)
{
    const double layer = 0.5 * s->cfg.dx;
    size_t k, m, b;
    for (k = 0; k < sol->n; ++k) {
        const size_t j = (k + 1) % sol->n;
        const double qx = sol->x[j] - sol->x[k], qz = sol->z[j] - sol->z[k];
        const double len = sqrt(qx * qx + qz * qz);
        const double nx = sol->orient * qz / len, nz = -sol->orient * qx / len;
        const size_t ns = (size_t)ceil(len / layer) + 1;
        int covered = len > 0.0;
        for (m = 0; m < ns && covered; ++m) {
            const double f = (m + 0.5) / ns;
            const double px = sol->x[k] + f * qx + layer * nx;
            const double pz = sol->z[k] + f * qz + layer * nz;
            covered = 0;
            for (b = 0; b < s->nsolids && !covered; ++b)
                covered = &s->solids[b] != sol && s->solids[b].body < 0 &&
                          inside(&s->solids[b], px, pz);
        }
        sol->buried[k] = (unsigned char)covered;
    }
}

static double edge_distance2(const sph_solid *sol, size_t k, double px, double pz)
{
    const size_t j = (k + 1) % sol->n;
    const double qx = sol->x[j] - sol->x[k], qz = sol->z[j] - sol->z[k];
    const double q2 = qx * qx + qz * qz;
    double f = q2 > 0.0 ? ((px - sol->x[k]) * qx + (pz - sol->z[k]) * qz) / q2 : 0.0;
    double ex, ez;
    f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
    ex = sol->x[k] + f * qx - px;
    ez = sol->z[k] + f * qz - pz;
    return ex * ex + ez * ez;
}

/* Marks the cells a point inside the fixed solid may lie in: those whose
 * centre is inside or within half a diagonal of an edge (a cell that no edge
 * enters is wholly inside or wholly outside). Cells are a spacing wide, wider
 * where cells times vertices would pass 5e7 (the cost of this pass). Without
 * memory for it, the solid keeps the bounding box alone. */
static void build_mask(sph_solid *sol, double dx)
{
    const double wx = sol->xhi - sol->xlo, wz = sol->zhi - sol->zlo;
    double cell = fmax(dx, sqrt(wx * wz * (double)sol->n / 5e7)), reach2;
    long ix, iz;
    size_t k;
    sol->mnx = (long)ceil(wx / cell) + 1;
    sol->mnz = (long)ceil(wz / cell) + 1;
    sol->inv_cell = 1.0 / cell;
    sol->mask = sph_alloc((size_t)sol->mnx * (size_t)sol->mnz, 1);
    if (!sol->mask)
        return;
    /* half a diagonal, with room for rounding */
    reach2 = 0.5 * cell * cell * (1.0 + 1e-6);
    for (iz = 0; iz < sol->mnz; ++iz)
        for (ix = 0; ix < sol->mnx; ++ix) {
            const double px = sol->xlo + (ix + 0.5) * cell, pz = sol->zlo + (iz + 0.5) * cell;
            unsigned char m = (unsigned char)inside(sol, px, pz);
            for (k = 0; k < sol->n && !m; ++k)
                m = edge_distance2(sol, k, px, pz) <= reach2;
            sol->mask[iz * sol->mnx + ix] = m;
        }
}

static sph_status add_solid(sph_sim *s, int32_t body, size_t n, const double *x,
                            const double *z, int32_t *handle)
{
    sph_solid *grown, *sol;
    double area = 0.0;
    size_t k;
    if (n < 3)
        return sph_fail(s, SPH_EINVAL, "a solid needs at least 3 vertices, got %zu", n);
    for (k = 0; k < n; ++k)
        if (!(isfinite(x[k]) && isfinite(z[k])))
            return sph_fail(s, SPH_EINVAL, "solid vertex %zu (%g, %g) is not finite", k,
                            x[k], z[k]);
    for (k = 0; k < n; ++k) {
        const size_t j = (k + 1) % n;
        area += x[k] * z[j] - x[j] * z[k];
    }
    if (!(fabs(area) > 1e-12))
        return sph_fail(s, SPH_EINVAL, "solid outline of %zu vertices has zero area", n);
    grown = realloc(s->solids, (s->nsolids + 1) * sizeof *grown);
    if (!grown)
        return sph_fail(s, SPH_ENOMEM, "out of memory for a solid");
    s->solids = grown;
    sol = &s->solids[s->nsolids];
    memset(sol, 0, sizeof *sol);
    /* a body's solid keeps its outline at zero displacement behind the moved one */
    sol->x = sph_alloc((body >= 0 ? 4 : 2) * n, sizeof *sol->x);
    if (!sol->x)
        return sph_fail(s, SPH_ENOMEM, "out of memory for a solid of %zu vertices", n);
    sol->z = sol->x + n;
    memcpy(sol->x, x, n * sizeof *x);
    memcpy(sol->z, z, n * sizeof *z);
    sol->n = n;
    sol->orient = area > 0.0 ? 1.0 : -1.0;
    sol->body = body;
    if (body >= 0) {
        sol->xr = sol->x + 2 * n;
        sol->zr = sol->x + 3 * n;
        memcpy(sol->xr, x, n * sizeof *x);
        memcpy(sol->zr, z, n * sizeof *z);
    }
    sol->buried = calloc(n, 1);
    if (!sol->buried) {
        free(sol->x);
        return sph_fail(s, SPH_ENOMEM, "out of memory for a solid of %zu vertices", n);
    }
    bounding_box(sol);
    if (body < 0)
        build_mask(sol, s->cfg.dx);
    if (handle)
        *handle = (int32_t)s->nsolids;
    s->nsolids++;
    /* a fixed solid may bury edges of every solid */
    for (k = 0; k < s->nsolids; ++k)
        if (s->solids[k].body < 0)
            mark_buried(s, &s->solids[k]);
    sph_solids_follow(s, s->t);
    return SPH_OK;
}

sph_status sph_sim_add_solid(sph_sim *s, size_t n, const double *x, const double *z,
                             int32_t *handle)
{
    if (!s || !x || !z)
        return sph_fail(s, SPH_EINVAL, "sph_sim_add_solid: sim, x, z must not be NULL");
    sph_clear_error(s);
    return add_solid(s, -1, n, x, z, handle);
}

sph_status sph_sim_add_body_solid(sph_sim *s, int32_t body, size_t n, const double *x,
                                  const double *z, int32_t *handle)
{
    if (!s || !x || !z)
        return sph_fail(s, SPH_EINVAL, "sph_sim_add_body_solid: sim, x, z must not be NULL");
    sph_clear_error(s);
    if (body < 0 || (size_t)body >= s->nbodies)
        return sph_fail(s, SPH_EINVAL, "solid's body %d does not exist (%zu bodies)",
                        (int)body, s->nbodies);
    return add_solid(s, body, n, x, z, handle);
}

void sph_solids_follow(sph_sim *s, double t)
{
    size_t k, v;
    for (k = 0; k < s->nsolids; ++k) {
        sph_solid *sol = &s->solids[k];
        const sph_body *b;
        double dx, dz, ang, cs, sn;
        if (sol->body < 0)
            continue;
        b = &s->bodies[sol->body];
        sph_body_at(b, s->t, t, &dx, &dz, &ang, &sol->vx, &sol->vz, &sol->omega);
        cs = cos(ang);
        sn = sin(ang);
        sol->cx = b->xc0 + dx;
        sol->cz = b->zc0 + dz;
        for (v = 0; v < sol->n; ++v) {
            const double rx = sol->xr[v] - b->xc0, rz = sol->zr[v] - b->zc0;
            sol->x[v] = sol->cx + cs * rx - sn * rz;
            sol->z[v] = sol->cz + sn * rx + cs * rz;
        }
        bounding_box(sol);
        mark_buried(s, sol);
    }
}

size_t sph_sim_solid_count(const sph_sim *s) { return s ? s->nsolids : 0; }

void sph_solids_free(sph_sim *s)
{
    while (s->nsolids) {
        --s->nsolids;
        free(s->solids[s->nsolids].x);
        free(s->solids[s->nsolids].mask);
        free(s->solids[s->nsolids].buried);
    }
    free(s->solids);
    s->solids = NULL;
}

/* Even-odd rule; points on an edge may go either way. */
static int inside(const sph_solid *sol, double px, double pz)
{
    size_t k, j;
    int in = 0;
    if (px < sol->xlo || px > sol->xhi || pz < sol->zlo || pz > sol->zhi)
        return 0;
    for (k = 0, j = sol->n - 1; k < sol->n; j = k++) {
        const double xk = sol->x[k], zk = sol->z[k], xj = sol->x[j], zj = sol->z[j];
        if ((zk > pz) != (zj > pz) && px < xj + (pz - zj) * (xk - xj) / (zk - zj))
            in = !in;
    }
    return in;
}

/* The edge the path (ax, az) -> (bx, bz) first crosses, or the one nearest
 * to its end when the path starts inside too; buried edges count only when
 * every edge is buried. */
static size_t crossed_edge(const sph_solid *sol, double ax, double az, double bx, double bz)
{
    const double rx = bx - ax, rz = bz - az;
    int any_face = 0;
    size_t k, e = SIZE_MAX, near = 0;
    double best_t = HUGE_VAL, best_d = HUGE_VAL;
    for (k = 0; k < sol->n && !any_face; ++k)
        any_face = !sol->buried[k];
    for (k = 0; k < sol->n; ++k) {
        const size_t j = (k + 1) % sol->n;
        const double qx = sol->x[j] - sol->x[k], qz = sol->z[j] - sol->z[k];
        const double wx = sol->x[k] - ax, wz = sol->z[k] - az;
        const double den = rx * qz - rz * qx;
        double d;
        if (any_face && sol->buried[k])
            continue;
        if (den != 0.0) {
            const double t = (wx * qz - wz * qx) / den, u = (wx * rz - wz * rx) / den;
            if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0 && t < best_t) {
                best_t = t;
                e = k;
            }
        }
        /* distance from the end of the path to this edge */
        d = edge_distance2(sol, k, bx, bz);
        if (d < best_d) {
            best_d = d;
            near = k;
        }
    }
    return e != SIZE_MAX ? e : near;
}

/* A particle that ended inside sol more than `layer` (half a spacing: the
 * line of the first wall particles) behind the edge its path crossed has got
 * past the wall's pressure. It is put back in front of the surface, as far
 * out as it went past that line (at most a layer), where fluid particles
 * stand, and loses its velocity into the wall. Mirrored across the layer's
 * line instead, returned particles settled on top of the first wall
 * particles, over-dense, and a long breaking run lost its mean level there
 * (docs/numerics.md section 13). Returns 1 if it was moved. Shallower
 * particles are the wall's pressure's to push back, as without an outline. */
static int put_back(const sph_solid *sol, double layer, double ax, double az, double *x,
                    double *z, double *u, double *w)
{
    const size_t k = crossed_edge(sol, ax, az, *x, *z), j = (k + 1) % sol->n;
    const double qx = sol->x[j] - sol->x[k], qz = sol->z[j] - sol->z[k];
    const double len = sqrt(qx * qx + qz * qz);
    /* outward normal of a counter-clockwise outline is the edge turned clockwise */
    const double nx = sol->orient * qz / len, nz = -sol->orient * qx / len;
    /* where along the edge the particle lies: off its ends, its depth is the
     * distance to the end, not to the edge's line (a particle inside a crest
     * just behind the line of its short landward face sank through the dike
     * never more than half a spacing from that line) */
    const double f = ((*x - sol->x[k]) * qx + (*z - sol->z[k]) * qz) / (len * len);
    double past, out, vn;
    if (f > 0.0 && f < 1.0) {
        past = (sol->x[k] - *x) * nx + (sol->z[k] - *z) * nz - layer;
        if (!(past > 0.0))
            return 0;
        out = past + layer + fmin(past, layer);
        *x += out * nx;
        *z += out * nz;
    } else {
        const double ex = f <= 0.0 ? sol->x[k] : sol->x[j];
        const double ez = f <= 0.0 ? sol->z[k] : sol->z[j];
        past = hypot(*x - ex, *z - ez) - layer;
        if (!(past > 0.0))
            return 0;
        /* in front of that end, as far out as it went past the line */
        *x = ex + fmin(past, layer) * nx;
        *z = ez + fmin(past, layer) * nz;
    }
    /* the velocity into the wall relative to the wall's own (a body's
     * rigid motion at the particle; zero for a fixed solid) */
    vn = (*u - (sol->vx - sol->omega * (*z - sol->cz))) * nx +
         (*w - (sol->vz + sol->omega * (*x - sol->cx))) * nz;
    if (vn < 0.0) {
        *u -= vn * nx;
        *w -= vn * nz;
    }
    return 1;
}

int sph_solids_put_back(const sph_sim *s, double x0, double z0, double *x, double *z,
                        double *u, double *w)
{
    const double layer = 0.5 * s->cfg.dx;
    int pass, hit = 1, returned = 0;
    /* a particle put back into a neighbouring solid (a corner) is put back
     * again; a few passes settle every corner of an outline */
    for (pass = 0; pass < 4 && hit; ++pass) {
        size_t k;
        hit = 0;
        for (k = 0; k < s->nsolids; ++k)
            if (inside(&s->solids[k], *x, *z) &&
                put_back(&s->solids[k], layer, x0, z0, x, z, u, w))
                hit = returned = 1;
    }
    return returned;
}
