/* HDF5 snapshots and bit-for-bit restart from checkpoints. */
#include <criterion/criterion.h>
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <unistd.h>

#include "helpers.h"

/* A tank with a piston paddle on the left, a damping zone and the full
 * paper physics, so that the checkpoint must carry every piece of state. */
static sph_sim *paddle_tank(int integrator)
{
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim = NULL;
    sph_motion m = {SPH_MOTION_PISTON, 0.02, 5.2, 0.0, 0.4};
    sph_damping_zone zn = {0.6, 0.9, 2.0, 0.05};
    const double dx = 0.02, depth = 0.2;
    int32_t body;
    cfg.dx = dx;
    cfg.depth = depth;
    cfg.dt_mode = SPH_DT_CFL;
    cfg.filter_period = 7;
    cfg.integrator = integrator;
    cfg.xmin = -0.2;
    cfg.xmax = 1.0;
    cfg.zmin = -0.1;
    cfg.zmax = 0.5;
    const int nl = sph_config_wall_layers(&cfg);
    buf_wall(&b, -0.15, 0.0, 0.9 + dx, 0.0, 0.0, 1.0, dx, nl, SPH_BOUNDARY, -1);
    buf_wall(&b, 0.9, dx, 0.9, 0.35, -1.0, 0.0, dx, nl, SPH_BOUNDARY, -1);
    buf_wall(&b, 0.0, dx, 0.0, 0.35, 1.0, 0.0, dx, nl, SPH_MOVING, 0);
    buf_fluid(&b, 0.0, 0.0, 0.9, depth, dx);
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_body(sim, 0.0, 0.0, &body) == SPH_OK && body == 0, "body");
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, NULL, NULL, b.kind,
                                    b.body) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_set_hydrostatic(sim, depth, 1) == SPH_OK, "hydrostatic");
    cr_assert(sph_sim_set_body_motion(sim, 0, &m) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_damping_add(sim, &zn) == SPH_OK, "%s", sph_last_error());
    buf_free(&b);
    return sim;
}

static void assert_same(sph_sim *a, sph_sim *b)
{
    sph_particles va, vb;
    sph_body_state sa, sb;
    sph_stats ta, tb;
    sph_sim_particles(a, &va);
    sph_sim_particles(b, &vb);
    cr_assert(va.n == vb.n && va.n_active == vb.n_active, "sizes");
    cr_assert(memcmp(va.x, vb.x, va.n * sizeof(double)) == 0, "x bits");
    cr_assert(memcmp(va.z, vb.z, va.n * sizeof(double)) == 0, "z bits");
    cr_assert(memcmp(va.u, vb.u, va.n * sizeof(double)) == 0, "u bits");
    cr_assert(memcmp(va.w, vb.w, va.n * sizeof(double)) == 0, "w bits");
    cr_assert(memcmp(va.rho, vb.rho, va.n * sizeof(double)) == 0, "rho bits");
    cr_assert(memcmp(va.id, vb.id, va.n * sizeof(int32_t)) == 0, "order");
    cr_assert(sph_sim_time(a) == sph_sim_time(b), "time %.17g vs %.17g", sph_sim_time(a),
              sph_sim_time(b));
    cr_assert(sph_sim_body_state(a, 0, &sa) == SPH_OK && sph_sim_body_state(b, 0, &sb) ==
              SPH_OK && sa.dx == sb.dx && sa.vx == sb.vx, "paddle");
    sph_sim_stats(a, &ta);
    sph_sim_stats(b, &tb);
    cr_assert(ta.max_mach == tb.max_mach && ta.max_mach_t == tb.max_mach_t &&
              ta.max_mach_x == tb.max_mach_x && ta.max_density_error_z ==
              tb.max_density_error_z, "peaks and their places: Mach %g at %g s, %g at %g s",
              ta.max_mach, ta.max_mach_t, tb.max_mach, tb.max_mach_t);
}

/* 45 steps, a checkpoint, 52 more (across two filter steps, period 7):
 * the resumed run must end with the same bits */
static void restart_is_bit_for_bit(int integrator)
{
    char path[] = "/tmp/sph_test_ckpt_XXXXXX";
    char file[64];
    sph_sim *run = paddle_tank(integrator), *resumed = NULL;
    char *meta = NULL;
    int fd = mkstemp(path);
    cr_assert(fd >= 0, "temp file");
    close(fd);
    remove(path);
    sprintf(file, "%s.h5", path);
    cr_assert(sph_sim_run(run, 1e9, 45, NULL) == SPH_OK, "%s", sph_sim_last_error(run));
    cr_assert(sph_io_write_checkpoint(run, file, "{\"case\": \"test\"}") == SPH_OK, "%s",
              sph_last_error());
    cr_assert(sph_sim_run(run, 1e9, 52, NULL) == SPH_OK, "%s", sph_sim_last_error(run));
    cr_assert(sph_io_read_checkpoint(&resumed, file, &meta) == SPH_OK, "%s",
              sph_last_error());
    cr_assert(strcmp(meta, "{\"case\": \"test\"}") == 0, "meta round trip: %s", meta);
    sph_io_free(meta);
    cr_assert(sph_sim_step_count(resumed) == 45, "resumed at step 45");
    cr_assert(sph_damping_count(resumed) == 1, "zone restored");
    cr_assert(sph_sim_run(resumed, 1e9, 52, NULL) == SPH_OK, "%s",
              sph_sim_last_error(resumed));
    assert_same(run, resumed);
    remove(file);
    sph_sim_free(run);
    sph_sim_free(resumed);
}

Test(io, checkpoint_restart_is_bit_for_bit, .timeout = 60 * TEST_TIMEOUT_SCALE)
{
    restart_is_bit_for_bit(SPH_INTEGRATOR_PC);
}

Test(io, verlet_checkpoint_restart_is_bit_for_bit, .timeout = 60 * TEST_TIMEOUT_SCALE)
{
    restart_is_bit_for_bit(SPH_INTEGRATOR_VERLET);
}

/* A checkpoint written before the integrator was a choice has no such
 * attribute: it resumes with the predictor-corrector it was run with. */
Test(io, checkpoint_without_integrator_resumes_predictor_corrector)
{
    const char *file = "/tmp/sph_test_ckpt_no_integrator.h5";
    sph_sim *sim = paddle_tank(SPH_INTEGRATOR_PC), *resumed = NULL;
    sph_config cfg;
    hid_t f;
    cr_assert(sph_sim_run(sim, 1e9, 3, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    cr_assert(sph_io_write_checkpoint(sim, file, NULL) == SPH_OK, "%s", sph_last_error());
    f = H5Fopen(file, H5F_ACC_RDWR, H5P_DEFAULT);
    cr_assert(f >= 0 && H5Adelete(f, "integrator") >= 0, "attribute removed");
    H5Fclose(f);
    cr_assert(sph_io_read_checkpoint(&resumed, file, NULL) == SPH_OK, "%s", sph_last_error());
    sph_sim_config(resumed, &cfg);
    cr_assert(cfg.integrator == SPH_INTEGRATOR_PC, "integrator %d", cfg.integrator);
    cr_assert(sph_sim_run(resumed, 1e9, 2, NULL) == SPH_OK, "%s", sph_sim_last_error(resumed));
    cr_assert(sph_sim_run(sim, 1e9, 2, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    assert_same(sim, resumed);
    remove(file);
    sph_sim_free(sim);
    sph_sim_free(resumed);
}

Test(io, snapshot_layout_and_attributes)
{
    const char *file = "/tmp/sph_test_snapshot.h5";
    sph_sim *sim = paddle_tank(SPH_INTEGRATOR_PC);
    sph_particles v;
    hid_t f, ds, sp, at;
    double t, dx;
    hssize_t npts;
    cr_assert(sph_sim_run(sim, 1e9, 3, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    cr_assert(sph_io_write_snapshot(sim, file, "scene") == SPH_OK, "%s", sph_last_error());
    cr_assert(access("/tmp/sph_test_snapshot.h5.tmp", F_OK) != 0, "temporary renamed");
    sph_sim_particles(sim, &v);
    f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    cr_assert(f >= 0, "opens");
    ds = H5Dopen2(f, "particles/rho", H5P_DEFAULT);
    sp = H5Dget_space(ds);
    npts = H5Sget_simple_extent_npoints(sp);
    cr_assert(npts == (hssize_t)v.n, "rho has %lld of %zu", (long long)npts, v.n);
    H5Sclose(sp);
    H5Dclose(ds);
    at = H5Aopen(f, "time", H5P_DEFAULT);
    H5Aread(at, H5T_NATIVE_DOUBLE, &t);
    H5Aclose(at);
    cr_assert(t == sph_sim_time(sim), "time attribute");
    at = H5Aopen(f, "dx", H5P_DEFAULT);
    H5Aread(at, H5T_NATIVE_DOUBLE, &dx);
    H5Aclose(at);
    cr_assert(dx == 0.02, "configuration stored as attributes");
    H5Fclose(f);
    {
        sph_sim *bad = NULL;
        cr_assert(sph_io_read_checkpoint(&bad, file, NULL) == SPH_EIO && bad == NULL,
                  "a snapshot is not a checkpoint");
        cr_assert(strstr(sph_last_error(), "not a sphtank checkpoint") != NULL, "%s",
                  sph_last_error());
    }
    remove(file);
    sph_sim_free(sim);
}

Test(io, unwritable_and_missing_files)
{
    sph_sim *sim = paddle_tank(SPH_INTEGRATOR_PC), *bad = NULL;
    cr_assert(sph_io_write_snapshot(sim, "/nonexistent_dir/x.h5", NULL) == SPH_EIO, "no dir");
    cr_assert(strstr(sph_last_error(), "/nonexistent_dir/x.h5.tmp") != NULL, "%s",
              sph_last_error());
    cr_assert(access("/nonexistent_dir/x.h5", F_OK) != 0, "nothing written");
    cr_assert(sph_io_write_checkpoint(sim, "", NULL) == SPH_EINVAL, "empty path");
    cr_assert(sph_io_read_checkpoint(&bad, "/tmp/does_not_exist.h5", NULL) == SPH_EIO,
              "missing file");
    cr_assert(strstr(sph_last_error(), "cannot open") != NULL, "%s", sph_last_error());
    sph_sim_free(sim);
}
