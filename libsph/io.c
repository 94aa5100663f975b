/* HDF5 snapshots and checkpoints. Layout:
 *   /                 attributes: format, version, time, step, every
 *                     sph_config field (same names), run counters
 *   /meta             caller text (char dataset)
 *   /particles/NAME   x z u w rho p mass (double), kind body id (int32)
 *   /state/NAME       checkpoints: xref zref [txx txz tzz] [du dw drho: Verlet's
 *                     last changes]
 *   /bodies           checkpoints: nbodies x 16 doubles (see body_row)
 *   /damping          checkpoints: nzones x 4 doubles
 * Written to "<path>.tmp", then renamed. */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "internal.h"

#define FORMAT_SNAPSHOT "sphtank-snapshot"
#define FORMAT_CHECKPOINT "sphtank-checkpoint"
#define BODY_COLS 16
#define ZONE_COLS 4

typedef struct field {
    const char *name;
    size_t offset;
    int is_int;
} field;

#define D(f) {#f, offsetof(sph_config, f), 0}
#define I(f) {#f, offsetof(sph_config, f), 1}
static const field config_fields[] = {
    D(dx), D(coefh), I(kernel), D(rho0), D(g), D(depth), D(coefsound), I(viscosity),
    D(alpha), D(nu), I(sps), D(cs), D(ci), I(xsph), D(xsph_eps), D(delta), I(filter),
    I(filter_period), I(integrator), I(dt_mode), D(dt), D(cfl), D(cfl_max), D(xmin),
    D(xmax), D(zmin), D(zmax), D(skin), I(boundary), I(boundary_rho_floor),
};
#undef D
#undef I
#define N_FIELDS (sizeof config_fields / sizeof config_fields[0])

/* HDF5 prints its error stack by default; a library must not. */
typedef struct quiet {
    H5E_auto2_t func;
    void *data;
} quiet;

static void quiet_on(quiet *q)
{
    H5Eget_auto2(H5E_DEFAULT, &q->func, &q->data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

static void quiet_off(const quiet *q) { H5Eset_auto2(H5E_DEFAULT, q->func, q->data); }

static int attr_write(hid_t loc, const char *name, hid_t type, const void *value)
{
    hid_t sp = H5Screate(H5S_SCALAR), at;
    int ok;
    if (sp < 0)
        return 0;
    at = H5Acreate2(loc, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
    ok = at >= 0 && H5Awrite(at, type, value) >= 0;
    if (at >= 0)
        H5Aclose(at);
    H5Sclose(sp);
    return ok;
}

static int attr_read(hid_t loc, const char *name, hid_t type, void *value)
{
    hid_t at = H5Aopen(loc, name, H5P_DEFAULT);
    int ok = at >= 0 && H5Aread(at, type, value) >= 0;
    if (at >= 0)
        H5Aclose(at);
    return ok;
}

/* Three doubles as NAME_t, NAME_x, NAME_z. */
static int attrs_write(hid_t loc, const char *name, const double v[3])
{
    const char *suffix[3] = {"t", "x", "z"};
    char full[64];
    int k;
    for (k = 0; k < 3; ++k) {
        snprintf(full, sizeof full, "%s_%s", name, suffix[k]);
        if (!attr_write(loc, full, H5T_NATIVE_DOUBLE, &v[k]))
            return 0;
    }
    return 1;
}

/* The three of attrs_write, left as they are where a file has none. */
static int attrs_read(hid_t loc, const char *name, double v[3])
{
    const char *suffix[3] = {"t", "x", "z"};
    char full[64];
    int k;
    for (k = 0; k < 3; ++k) {
        snprintf(full, sizeof full, "%s_%s", name, suffix[k]);
        if (H5Aexists(loc, full) > 0 && !attr_read(loc, full, H5T_NATIVE_DOUBLE, &v[k]))
            return 0;
    }
    return 1;
}

static int attr_string(hid_t loc, const char *name, const char *value)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    int ok = t >= 0 && H5Tset_size(t, strlen(value) + 1) >= 0 &&
             attr_write(loc, name, t, value);
    if (t >= 0)
        H5Tclose(t);
    return ok;
}

static int attr_string_equals(hid_t loc, const char *name, const char *expect)
{
    char buf[64] = {0};
    hid_t t = H5Tcopy(H5T_C_S1);
    int ok = t >= 0 && H5Tset_size(t, sizeof buf) >= 0 && attr_read(loc, name, t, buf);
    if (t >= 0)
        H5Tclose(t);
    return ok && strcmp(buf, expect) == 0;
}

static int dset_write(hid_t loc, const char *name, hid_t type, size_t rows, size_t cols,
                      const void *data)
{
    hsize_t dims[2];
    hid_t sp, ds;
    int ok;
    dims[0] = rows;
    dims[1] = cols;
    hid_t dcpl = H5P_DEFAULT;
    sp = H5Screate_simple(cols > 1 ? 2 : 1, dims, NULL);
    if (sp < 0)
        return 0;
    if (rows * cols > 0) {
        /* a Fletcher-32 checksum per chunk: HDF5 checks it on every read, so
         * a damaged checkpoint fails to load instead of resuming garbage */
        hsize_t chunk[2];
        chunk[0] = rows < 65536 ? rows : 65536;
        chunk[1] = cols;
        dcpl = H5Pcreate(H5P_DATASET_CREATE);
        if (dcpl < 0 || H5Pset_chunk(dcpl, cols > 1 ? 2 : 1, chunk) < 0 ||
            H5Pset_fletcher32(dcpl) < 0) {
            if (dcpl >= 0)
                H5Pclose(dcpl);
            H5Sclose(sp);
            return 0;
        }
    }
    ds = H5Dcreate2(loc, name, type, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    ok = ds >= 0 && (rows * cols == 0 || H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                                 data) >= 0);
    if (ds >= 0)
        H5Dclose(ds);
    if (dcpl != H5P_DEFAULT)
        H5Pclose(dcpl);
    H5Sclose(sp);
    return ok;
}

/* Rows of a dataset (its first dimension); 0 if it does not exist. */
static size_t dset_rows(hid_t loc, const char *name)
{
    hsize_t dims[2] = {0, 0};
    hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
    if (ds >= 0) {
        hid_t sp = H5Dget_space(ds);
        if (sp >= 0) {
            H5Sget_simple_extent_dims(sp, dims, NULL);
            H5Sclose(sp);
        }
        H5Dclose(ds);
    }
    return (size_t)dims[0];
}

/* Reads a dataset of exactly count elements. */
static int dset_read(hid_t loc, const char *name, hid_t type, size_t count, void *data)
{
    hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT), sp;
    hssize_t npts;
    int ok = 0;
    if (ds < 0)
        return 0;
    sp = H5Dget_space(ds);
    npts = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
    if (npts == (hssize_t)count)
        ok = count == 0 || H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
    if (sp >= 0)
        H5Sclose(sp);
    H5Dclose(ds);
    return ok;
}

static int write_config(hid_t f, const sph_config *c)
{
    size_t k;
    for (k = 0; k < N_FIELDS; ++k) {
        const char *base = (const char *)c + config_fields[k].offset;
        if (!attr_write(f, config_fields[k].name,
                        config_fields[k].is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, base))
            return 0;
    }
    return 1;
}

static const char *read_config(hid_t f, sph_config *c)
{
    size_t k;
    *c = sph_config_default();
    for (k = 0; k < N_FIELDS; ++k) {
        char *base = (char *)c + config_fields[k].offset;
        /* files written before there was a choice of integrator: the default */
        if (config_fields[k].offset == offsetof(sph_config, integrator) &&
            H5Aexists(f, "integrator") <= 0)
            continue;
        if (!attr_read(f, config_fields[k].name,
                       config_fields[k].is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, base))
            return config_fields[k].name;
    }
    return NULL;
}

static int write_particles(hid_t f, const sph_sim *s)
{
    const double *d[7];
    const char *dn[7] = {"x", "z", "u", "w", "rho", "p", "mass"};
    const int32_t *iv[3];
    const char *in[3] = {"kind", "body", "id"};
    hid_t g = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int k, ok = g >= 0;
    d[0] = s->x; d[1] = s->z; d[2] = s->u; d[3] = s->w; d[4] = s->rho; d[5] = s->p;
    d[6] = s->mass;
    iv[0] = s->kind; iv[1] = s->body; iv[2] = s->id;
    for (k = 0; ok && k < 7; ++k)
        ok = dset_write(g, dn[k], H5T_NATIVE_DOUBLE, s->n, 1, d[k]);
    for (k = 0; ok && k < 3; ++k)
        ok = dset_write(g, in[k], H5T_NATIVE_INT32, s->n, 1, iv[k]);
    if (g >= 0)
        H5Gclose(g);
    return ok;
}

static void body_row(const sph_body *b, double *r)
{
    r[0] = b->xc0; r[1] = b->zc0; r[2] = b->dx; r[3] = b->dz; r[4] = b->angle;
    r[5] = b->vx; r[6] = b->vz; r[7] = b->omega; r[8] = b->motion.type;
    r[9] = b->motion.amplitude; r[10] = b->motion.omega; r[11] = b->motion.phase;
    r[12] = b->motion.ramp; r[13] = b->ax; r[14] = b->az; r[15] = b->alpha;
}

static void body_from_row(sph_body *b, const double *r)
{
    b->xc0 = r[0]; b->zc0 = r[1]; b->dx = r[2]; b->dz = r[3]; b->angle = r[4];
    b->vx = r[5]; b->vz = r[6]; b->omega = r[7]; b->motion.type = (int)r[8];
    b->motion.amplitude = r[9]; b->motion.omega = r[10]; b->motion.phase = r[11];
    b->motion.ramp = r[12]; b->ax = r[13]; b->az = r[14]; b->alpha = r[15];
}

static int write_run_state(hid_t f, const sph_sim *s)
{
    long n_active = (long)s->n_active, n_fluid0 = (long)s->n_fluid0;
    long exd = (long)s->excluded_domain, exn = (long)s->excluded_nonfinite;
    double *rows = NULL;
    hid_t g;
    size_t k;
    int ok = attr_write(f, "n_active", H5T_NATIVE_LONG, &n_active) &&
             attr_write(f, "n_fluid0", H5T_NATIVE_LONG, &n_fluid0) &&
             attr_write(f, "excluded_domain", H5T_NATIVE_LONG, &exd) &&
             attr_write(f, "excluded_nonfinite", H5T_NATIVE_LONG, &exn) &&
             attr_write(f, "wall_returns", H5T_NATIVE_LONG, &s->wall_returns) &&
             attr_write(f, "rebuilds", H5T_NATIVE_LONG, &s->rebuilds) &&
             attr_write(f, "need_rebuild", H5T_NATIVE_INT, &s->need_rebuild) &&
             attr_write(f, "started", H5T_NATIVE_INT, &s->started) &&
             attr_write(f, "verlet_ready", H5T_NATIVE_INT, &s->verlet_ready) &&
             attr_write(f, "disp_step", H5T_NATIVE_DOUBLE, &s->disp_step) &&
             attr_write(f, "list_skin", H5T_NATIVE_DOUBLE, &s->list_skin) &&
             attr_write(f, "dt_last", H5T_NATIVE_DOUBLE, &s->dt_last) &&
             attr_write(f, "max_mach", H5T_NATIVE_DOUBLE, &s->max_mach) &&
             attr_write(f, "max_drho", H5T_NATIVE_DOUBLE, &s->max_drho) &&
             attrs_write(f, "max_mach_at", s->mach_at) &&
             attrs_write(f, "max_drho_at", s->drho_at) &&
             attr_write(f, "dt_limit", H5T_NATIVE_DOUBLE, &s->dt_limit);
    if (!ok)
        return 0;
    g = H5Gcreate2(f, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ok = g >= 0 && dset_write(g, "xref", H5T_NATIVE_DOUBLE, s->n_active, 1, s->xref) &&
         dset_write(g, "zref", H5T_NATIVE_DOUBLE, s->n_active, 1, s->zref);
    if (ok && s->cfg.integrator == SPH_INTEGRATOR_VERLET)
        ok = dset_write(g, "du", H5T_NATIVE_DOUBLE, s->n, 1, s->u0) &&
             dset_write(g, "dw", H5T_NATIVE_DOUBLE, s->n, 1, s->w0) &&
             dset_write(g, "drho", H5T_NATIVE_DOUBLE, s->n, 1, s->rho0);
    if (ok && s->cfg.sps)
        ok = dset_write(g, "txx", H5T_NATIVE_DOUBLE, s->n, 1, s->txx) &&
             dset_write(g, "txz", H5T_NATIVE_DOUBLE, s->n, 1, s->txz) &&
             dset_write(g, "tzz", H5T_NATIVE_DOUBLE, s->n, 1, s->tzz);
    if (g >= 0)
        H5Gclose(g);
    if (!ok)
        return 0;
    rows = sph_alloc(s->nbodies * BODY_COLS + 1, sizeof *rows);
    if (!rows)
        return 0;
    for (k = 0; k < s->nbodies; ++k)
        body_row(&s->bodies[k], rows + k * BODY_COLS);
    ok = dset_write(f, "bodies", H5T_NATIVE_DOUBLE, s->nbodies, BODY_COLS, rows);
    free(rows);
    if (ok) {
        double zr[SPH_MAX_ZONES * ZONE_COLS];
        for (k = 0; k < s->nzones; ++k) {
            zr[k * ZONE_COLS + 0] = s->zones[k].x_start;
            zr[k * ZONE_COLS + 1] = s->zones[k].x_end;
            zr[k * ZONE_COLS + 2] = s->zones[k].alpha;
            zr[k * ZONE_COLS + 3] = s->zones[k].tau;
        }
        ok = dset_write(f, "damping", H5T_NATIVE_DOUBLE, s->nzones, ZONE_COLS, zr);
    }
    return ok;
}

static sph_status write_file(const sph_sim *s, const char *path, const char *meta,
                             int checkpoint)
{
    char tmp[4096];
    quiet q;
    hid_t f;
    int ok;
    const char *version = sph_version();
    if (!path || !*path)
        return sph_fail(NULL, SPH_EINVAL, "output path is empty");
    if (strlen(path) + 5 > sizeof tmp)
        return sph_fail(NULL, SPH_EINVAL, "output path of %zu characters is too long",
                        strlen(path));
    sprintf(tmp, "%s.tmp", path);
    {
        /* the file is built in memory (HDF5's core driver, no backing store)
         * and written out here: a full disk is then an fwrite error of ours,
         * and HDF5 is never left holding a file it cannot close (it crashed
         * at exit that way) */
        FILE *fh = fopen(tmp, "wb");
        hid_t fapl;
        void *image = NULL;
        ssize_t size = -1;
        if (!fh)
            return sph_fail(NULL, SPH_EIO, "cannot create %s (directory missing or not "
                            "writable)", tmp);
        quiet_on(&q);
        fapl = H5Pcreate(H5P_FILE_ACCESS);
        f = fapl < 0 || H5Pset_fapl_core(fapl, 1 << 20, 0) < 0
                ? -1
                : H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
        if (fapl >= 0)
            H5Pclose(fapl);
        ok = f >= 0;
        ok = ok && attr_string(f, "format", checkpoint ? FORMAT_CHECKPOINT : FORMAT_SNAPSHOT) &&
             attr_string(f, "version", version) &&
             attr_write(f, "time", H5T_NATIVE_DOUBLE, &s->t) &&
             attr_write(f, "step", H5T_NATIVE_LONG, &s->step) && write_config(f, &s->cfg) &&
             dset_write(f, "meta", H5T_NATIVE_CHAR, meta ? strlen(meta) : 0, 1,
                        meta ? meta : "") &&
             write_particles(f, s) && (!checkpoint || write_run_state(f, s));
        if (ok && H5Fflush(f, H5F_SCOPE_LOCAL) >= 0)
            size = H5Fget_file_image(f, NULL, 0);
        if (size > 0 && (image = malloc((size_t)size)) != NULL &&
            H5Fget_file_image(f, image, (size_t)size) != size) {
            free(image);
            image = NULL;
        }
        if (f >= 0 && H5Fclose(f) < 0)
            ok = 0;
        quiet_off(&q);
        if (!ok || !image) {
            free(image);
            fclose(fh);
            remove(tmp);
            return sph_fail(NULL, SPH_EIO, "building %s failed (out of memory?)", tmp);
        }
        ok = fwrite(image, 1, (size_t)size, fh) == (size_t)size;
        free(image);
        ok = (fflush(fh) == 0) && ok;
        ok = (fclose(fh) == 0) && ok;
        if (!ok) {
            remove(tmp);
            return sph_fail(NULL, SPH_EIO, "writing %s failed (disk full?)", tmp);
        }
    }
    if (rename(tmp, path) != 0) {
        remove(tmp);
        return sph_fail(NULL, SPH_EIO, "cannot rename %s to %s", tmp, path);
    }
    return SPH_OK;
}

sph_status sph_io_write_snapshot(const sph_sim *s, const char *path, const char *meta)
{
    if (!s || !path)
        return sph_fail(NULL, SPH_EINVAL, "sph_io_write_snapshot: sim, path must not be NULL");
    return write_file(s, path, meta, 0);
}

sph_status sph_io_write_checkpoint(const sph_sim *s, const char *path, const char *meta)
{
    if (!s || !path)
        return sph_fail(NULL, SPH_EINVAL, "sph_io_write_checkpoint: sim, path must not be NULL");
    return write_file(s, path, meta, 1);
}

/* Rebuilds the neighbour lists exactly as they were when the checkpoint was
 * written: from the reference positions, in the stored order. */
static sph_status restore_lists(sph_sim *s, size_t n_active)
{
    size_t i, n_inside;
    sph_status st;
    for (i = n_active; i < s->n; ++i) {
        s->xref[i] = s->x[i];
        s->zref[i] = s->z[i];
    }
    st = sph_neighbors_sort(s->nb, s->n, s->xref, s->zref, s->kind, s->perm, &n_inside);
    if (st)
        return sph_fail(s, st, "%s", sph_last_error());
    for (i = 0; i < s->n; ++i)
        if (s->perm[i] != (int32_t)i)
            break;
    if (i < s->n || n_inside != n_active)
        return sph_fail(s, SPH_EIO,
                        "checkpoint particle order does not match its cell lists "
                        "(particle %zu)", i);
    s->n_active = n_active;
    return sph_sim_build_lists(s, s->xref, s->zref);
}

static sph_status read_into(sph_sim *s, hid_t f, const char *path, char **meta)
{
    double *d[7];
    const char *dn[7] = {"x", "z", "u", "w", "rho", "p", "mass"};
    int32_t *iv[3];
    const char *in[3] = {"kind", "body", "id"};
    long n_active = 0, n_fluid0 = 0, exd = 0, exn = 0, step = 0;
    size_t n, k, nb, nz;
    double *rows;

    n = dset_rows(f, "particles/x");
    nb = dset_rows(f, "bodies");
    rows = sph_alloc(nb * BODY_COLS + 1, sizeof *rows);
    if (!rows)
        return sph_fail(s, SPH_ENOMEM, "out of memory for %zu bodies", nb);
    if (!dset_read(f, "bodies", H5T_NATIVE_DOUBLE, nb * BODY_COLS, rows)) {
        free(rows);
        return sph_fail(s, SPH_EIO, "%s: no readable /bodies dataset", path);
    }
    for (k = 0; k < nb; ++k) {
        if (sph_sim_add_body(s, 0.0, 0.0, NULL)) {
            free(rows);
            return SPH_ENOMEM;
        }
        body_from_row(&s->bodies[k], rows + k * BODY_COLS);
    }
    free(rows);
    {
        /* placeholder particles to size the arrays, overwritten below */
        double *px = calloc(n + 1, sizeof *px), *pz = calloc(n + 1, sizeof *pz);
        int32_t *kd = calloc(n + 1, sizeof *kd);
        sph_status st = SPH_ENOMEM;
        if (px && pz && kd) {
            for (k = 0; k < n; ++k) {
                px[k] = s->cfg.xmin;
                pz[k] = s->cfg.zmin;
            }
            st = sph_sim_add_particles(s, n, px, pz, NULL, NULL, NULL, NULL, kd, NULL);
        }
        free(px);
        free(pz);
        free(kd);
        if (st)
            return sph_fail(s, st, "%s: cannot allocate %zu particles", path, n);
    }
    d[0] = s->x; d[1] = s->z; d[2] = s->u; d[3] = s->w; d[4] = s->rho; d[5] = s->p;
    d[6] = s->mass;
    iv[0] = s->kind; iv[1] = s->body; iv[2] = s->id;
    for (k = 0; k < 7; ++k) {
        char name[32];
        sprintf(name, "particles/%s", dn[k]);
        if (!dset_read(f, name, H5T_NATIVE_DOUBLE, n, d[k]))
            return sph_fail(s, SPH_EIO, "%s: cannot read /%s", path, name);
    }
    for (k = 0; k < 3; ++k) {
        char name[32];
        sprintf(name, "particles/%s", in[k]);
        if (!dset_read(f, name, H5T_NATIVE_INT32, n, iv[k]))
            return sph_fail(s, SPH_EIO, "%s: cannot read /%s", path, name);
    }
    if (!(attr_read(f, "time", H5T_NATIVE_DOUBLE, &s->t) &&
          attr_read(f, "step", H5T_NATIVE_LONG, &step) &&
          attr_read(f, "n_active", H5T_NATIVE_LONG, &n_active) &&
          attr_read(f, "n_fluid0", H5T_NATIVE_LONG, &n_fluid0) &&
          attr_read(f, "excluded_domain", H5T_NATIVE_LONG, &exd) &&
          attr_read(f, "excluded_nonfinite", H5T_NATIVE_LONG, &exn) &&
          attr_read(f, "rebuilds", H5T_NATIVE_LONG, &s->rebuilds) &&
          attr_read(f, "need_rebuild", H5T_NATIVE_INT, &s->need_rebuild) &&
          attr_read(f, "started", H5T_NATIVE_INT, &s->started) &&
          attr_read(f, "disp_step", H5T_NATIVE_DOUBLE, &s->disp_step) &&
          attr_read(f, "dt_last", H5T_NATIVE_DOUBLE, &s->dt_last) &&
          attr_read(f, "max_mach", H5T_NATIVE_DOUBLE, &s->max_mach) &&
          attr_read(f, "max_drho", H5T_NATIVE_DOUBLE, &s->max_drho) &&
          attr_read(f, "dt_limit", H5T_NATIVE_DOUBLE, &s->dt_limit)))
        return sph_fail(s, SPH_EIO, "%s: missing run-state attributes", path);
    if (n_active < 0 || (size_t)n_active > n)
        return sph_fail(s, SPH_EIO, "%s: n_active %ld out of range", path, n_active);
    /* checkpoints of versions before the peaks' places have none: NaN */
    if (!attrs_read(f, "max_mach_at", s->mach_at) || !attrs_read(f, "max_drho_at", s->drho_at))
        return sph_fail(s, SPH_EIO, "%s: cannot read where the peaks were", path);
    /* checkpoints of versions before solids have no count: 0 */
    if (H5Aexists(f, "wall_returns") > 0 &&
        !attr_read(f, "wall_returns", H5T_NATIVE_LONG, &s->wall_returns))
        return sph_fail(s, SPH_EIO, "%s: cannot read the wall_returns attribute", path);
    s->step = step;
    s->n_fluid0 = (size_t)n_fluid0;
    s->excluded_domain = (size_t)exd;
    s->excluded_nonfinite = (size_t)exn;
    if (!(dset_read(f, "state/xref", H5T_NATIVE_DOUBLE, (size_t)n_active, s->xref) &&
          dset_read(f, "state/zref", H5T_NATIVE_DOUBLE, (size_t)n_active, s->zref)))
        return sph_fail(s, SPH_EIO, "%s: cannot read /state/xref, zref", path);
    if (s->cfg.sps && !(dset_read(f, "state/txx", H5T_NATIVE_DOUBLE, n, s->txx) &&
                        dset_read(f, "state/txz", H5T_NATIVE_DOUBLE, n, s->txz) &&
                        dset_read(f, "state/tzz", H5T_NATIVE_DOUBLE, n, s->tzz)))
        return sph_fail(s, SPH_EIO, "%s: cannot read the SPS stresses", path);
    if (s->cfg.integrator == SPH_INTEGRATOR_VERLET &&
        !(attr_read(f, "verlet_ready", H5T_NATIVE_INT, &s->verlet_ready) &&
          dset_read(f, "state/du", H5T_NATIVE_DOUBLE, n, s->u0) &&
          dset_read(f, "state/dw", H5T_NATIVE_DOUBLE, n, s->w0) &&
          dset_read(f, "state/drho", H5T_NATIVE_DOUBLE, n, s->rho0)))
        return sph_fail(s, SPH_EIO, "%s: cannot read Verlet's last changes /state/du, dw, drho",
                        path);
    nz = dset_rows(f, "damping");
    if (nz > SPH_MAX_ZONES)
        return sph_fail(s, SPH_EIO, "%s: %zu damping zones (at most %d)", path, nz,
                        SPH_MAX_ZONES);
    {
        double zr[SPH_MAX_ZONES * ZONE_COLS];
        if (!dset_read(f, "damping", H5T_NATIVE_DOUBLE, nz * ZONE_COLS, zr))
            return sph_fail(s, SPH_EIO, "%s: cannot read /damping", path);
        for (k = 0; k < nz; ++k) {
            s->zones[k].x_start = zr[k * ZONE_COLS + 0];
            s->zones[k].x_end = zr[k * ZONE_COLS + 1];
            s->zones[k].alpha = zr[k * ZONE_COLS + 2];
            s->zones[k].tau = zr[k * ZONE_COLS + 3];
        }
        s->nzones = nz;
    }
    if (meta) {
        hid_t ds = H5Dopen2(f, "meta", H5P_DEFAULT);
        hssize_t len = -1;
        if (ds >= 0) {
            hid_t sp = H5Dget_space(ds);
            len = H5Sget_simple_extent_npoints(sp);
            H5Sclose(sp);
            H5Dclose(ds);
        }
        if (len < 0)
            return sph_fail(s, SPH_EIO, "%s: no /meta dataset", path);
        *meta = calloc((size_t)len + 1, 1);
        if (!*meta)
            return sph_fail(s, SPH_ENOMEM, "out of memory for %ld bytes of meta", (long)len);
        if (!dset_read(f, "meta", H5T_NATIVE_CHAR, (size_t)len, *meta)) {
            free(*meta);
            *meta = NULL;
            return sph_fail(s, SPH_EIO, "%s: cannot read /meta", path);
        }
    }
    {
        /* checkpoints written before lists had their own skin used cfg.skin */
        double skin = s->cfg.skin;
        if (H5Aexists(f, "list_skin") > 0 &&
            !attr_read(f, "list_skin", H5T_NATIVE_DOUBLE, &skin))
            return sph_fail(s, SPH_EIO, "%s: cannot read the list_skin attribute", path);
        sph_sim_set_list_skin(s, skin);
    }
    if (s->need_rebuild)
        return SPH_OK;
    return restore_lists(s, (size_t)n_active);
}

sph_status sph_io_read_checkpoint(sph_sim **out, const char *path, char **meta)
{
    if (!out || !path)
        return sph_fail(NULL, SPH_EINVAL, "sph_io_read_checkpoint: out, path must not be NULL");
    quiet q;
    hid_t f;
    sph_config cfg;
    const char *missing;
    sph_sim *s = NULL;
    sph_status st;
    if (!out || !path)
        return sph_fail(NULL, SPH_EINVAL, "read_checkpoint: out and path are required");
    *out = NULL;
    if (meta)
        *meta = NULL;
    quiet_on(&q);
    f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) {
        quiet_off(&q);
        return sph_fail(NULL, SPH_EIO, "cannot open %s as HDF5", path);
    }
    if (!attr_string_equals(f, "format", FORMAT_CHECKPOINT)) {
        H5Fclose(f);
        quiet_off(&q);
        return sph_fail(NULL, SPH_EIO, "%s is not a sphtank checkpoint (format attribute)",
                        path);
    }
    missing = read_config(f, &cfg);
    if (missing) {
        H5Fclose(f);
        quiet_off(&q);
        return sph_fail(NULL, SPH_EIO, "%s: configuration attribute '%s' missing", path,
                        missing);
    }
    st = sph_sim_create(&s, &cfg);
    if (st == SPH_OK)
        st = read_into(s, f, path, meta);
    H5Fclose(f);
    quiet_off(&q);
    if (st) {
        if (s)
            sph_fail(NULL, st, "%s", s->err);
        if (meta && *meta) {
            free(*meta);
            *meta = NULL;
        }
        sph_sim_free(s);
        return st;
    }
    *out = s;
    return SPH_OK;
}

void sph_io_free(void *ptr) { free(ptr); }
