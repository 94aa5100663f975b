/* An absorbing wave flume in C alone: the paper's flume (depth 0.45 m,
 * H = 0.067 m, T = 1.2 s) with a piston driven by the feedback of Eq. 26,
 * u = u_target + (omega / C0) (eta_target + D X - eta_measured), a damping
 * zone over the last 30% and a wall at the end. It shows the building blocks
 * a C program needs (linear wave theory, one call per step that moves the
 * paddle and reads the elevation at its face) and times the steps:
 *
 *   absorbing_flume [particles [steps [threads]]]   (defaults 20000 200 1)
 *
 * Prints the cost per particle-step; exits 1 if the run fails or the
 * elevation at the paddle is not finite. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sph/sph.h>

#define DEPTH 0.45
#define LENGTH 10.0
#define HEIGHT 0.067
#define PERIOD 1.2
#define TOP 0.8

typedef struct buffer {
    double *x, *z;
    int32_t *kind, *body;
    size_t n, cap;
} buffer;

static int push(buffer *b, double x, double z, int32_t kind, int32_t body)
{
    if (b->n == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 1024;
        double *nx = realloc(b->x, cap * sizeof *nx);
        double *nz = nx ? realloc(b->z, cap * sizeof *nz) : NULL;
        int32_t *nk = nz ? realloc(b->kind, cap * sizeof *nk) : NULL;
        int32_t *nb = nk ? realloc(b->body, cap * sizeof *nb) : NULL;
        if (nx)
            b->x = nx;
        if (nz)
            b->z = nz;
        if (nk)
            b->kind = nk;
        if (!nb)
            return 0;
        b->body = nb;
        b->cap = cap;
    }
    b->x[b->n] = x;
    b->z[b->n] = z;
    b->kind[b->n] = kind;
    b->body[b->n] = body;
    b->n++;
    return 1;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int fail(sph_sim *sim, buffer *b)
{
    fprintf(stderr, "absorbing_flume: %s\n", sph_last_error());
    sph_sim_free(sim);
    free(b->x);
    free(b->z);
    free(b->kind);
    free(b->body);
    return 1;
}

int main(int argc, char **argv)
{
    const long particles = argc > 1 ? atol(argv[1]) : 20000;
    const long steps = argc > 2 ? atol(argv[2]) : 200;
    const int threads = argc > 3 ? atoi(argv[3]) : 1;
    const char *scheme = argc > 4 ? argv[4] : "pc";
    const double omega = 2.0 * 3.14159265358979323846 / PERIOD, g = 9.81;
    sph_config cfg = sph_config_default();
    sph_damping_zone zone = {0.7 * LENGTH, LENGTH, 2.0, 0.2};
    buffer b = {0};
    sph_sim *sim = NULL;
    double k, c0, d, stroke, dx, x_probe, disp = 0.0, z = DEPTH, dt = 0.0, t0, t1;
    int32_t paddle = 0;
    long i, j, nx, nz, step;
    int m, layers;
    if (particles < 100 || steps < 1 || threads < 1 ||
        (strcmp(scheme, "pc") != 0 && strcmp(scheme, "verlet") != 0)) {
        fprintf(stderr, "usage: absorbing_flume [particles >= 100 [steps >= 1 [threads >= 1 "
                        "[pc | verlet]]]]\n");
        return 2;
    }
    cfg.integrator = strcmp(scheme, "verlet") == 0 ? SPH_INTEGRATOR_VERLET : SPH_INTEGRATOR_PC;
    sph_set_num_threads(threads);
    dx = sqrt(DEPTH * LENGTH / (double)particles);
    cfg.dx = dx;
    cfg.depth = DEPTH;
    cfg.dt_mode = SPH_DT_CFL;
    /* linear theory of the piston: stroke, gain omega / C0 and D (Eq. 21-26) */
    if (sph_wave_number(omega, DEPTH, g, &k) || sph_wave_piston_transfer(k * DEPTH, &c0) ||
        sph_wave_evanescent_sum(omega, DEPTH, g, &d))
        return fail(sim, &b);
    stroke = 0.5 * HEIGHT / c0;
    layers = sph_config_wall_layers(&cfg);
    cfg.xmin = -4.0 * stroke - (layers + 2) * dx;
    cfg.xmax = LENGTH + (layers + 2) * dx;
    cfg.zmin = -(layers + 2) * dx;
    cfg.zmax = TOP + 2.0 * dx;
    if (sph_sim_create(&sim, &cfg) || sph_sim_add_body(sim, -0.5 * dx, 0.5 * TOP, &paddle))
        return fail(sim, &b);
    nx = (long)floor(LENGTH / dx);
    nz = (long)floor(DEPTH / dx);
    for (m = 0; m < layers; ++m) {
        const double off = (m + 0.5) * dx;
        for (i = 0; cfg.xmin + (i + 0.5) * dx < LENGTH + layers * dx; ++i) /* bed */
            if (!push(&b, cfg.xmin + dx + (i + 0.5) * dx, -off, SPH_BOUNDARY, -1))
                return fail(sim, &b);
        for (j = 0; (j + 0.5) * dx < TOP; ++j) {
            if (!push(&b, LENGTH + off, (j + 0.5) * dx, SPH_BOUNDARY, -1) || /* end wall */
                !push(&b, -off, (j + 0.5) * dx, SPH_MOVING, paddle))        /* piston */
                return fail(sim, &b);
        }
    }
    for (i = 0; i < nx; ++i)
        for (j = 0; j < nz; ++j)
            if (!push(&b, (i + 0.5) * dx, (j + 0.5) * dx, SPH_FLUID, -1))
                return fail(sim, &b);
    if (sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, NULL, NULL, b.kind, b.body) ||
        sph_sim_set_hydrostatic(sim, nz * dx, 1) || sph_damping_add(sim, &zone))
        return fail(sim, &b);
    x_probe = 2.0 * sph_config_h(&cfg); /* 2h in front of the face, as sphtank does */
    t0 = t1 = 0.0;
    for (step = 0; step < steps + 5; ++step) {
        const double t = sph_sim_time(sim), ramp_t = 2.0 * PERIOD;
        const double r = t < ramp_t ? 0.5 * (1.0 - cos(3.14159265358979323846 * t / ramp_t)) : 1.0;
        const double dr = t < ramp_t ? 0.5 * 3.14159265358979323846 / ramp_t *
                                           sin(3.14159265358979323846 * t / ramp_t)
                                     : 0.0;
        const double eta_t = r * stroke * c0 * cos(omega * t);
        const double u_t = dr * stroke * sin(omega * t) + r * stroke * omega * cos(omega * t);
        const double eta = isnan(z) ? 0.0 : z - nz * dx;
        const double u = u_t + omega / c0 * (eta_t + d * disp - eta); /* Eq. 26 */
        if (step == 5) /* after the first sort and list builds */
            t0 = now();
        if (sph_sim_step_paddles(sim, 1, &paddle, &u, &x_probe, 0.5, &disp, &z, &dt))
            return fail(sim, &b);
    }
    t1 = now();
    printf("absorbing_flume: %zu particles, %ld steps (%s) on %d thread(s), t = %.4f s: "
           "%.0f ns per particle-step, %.1f wall s per simulated s; paddle at %.5f m, "
           "surface at the paddle %.5f m\n",
           b.n, steps, scheme, threads, sph_sim_time(sim),
           1e9 * (t1 - t0) / ((double)steps * b.n), (t1 - t0) / (steps * dt), disp, z);
    {
        sph_stats st;
        double all;
        sph_sim_stats(sim, &st);
        all = st.t_neighbors + st.t_forces + st.t_integrate + st.t_filter + st.t_damping;
        printf("  of the library's time: neighbours %.0f%%, forces %.0f%%, integration "
               "%.0f%%, filter %.0f%%, damping %.0f%%\n", 100.0 * st.t_neighbors / all,
               100.0 * st.t_forces / all, 100.0 * st.t_integrate / all,
               100.0 * st.t_filter / all, 100.0 * st.t_damping / all);
    }
    sph_sim_free(sim);
    free(b.x);
    free(b.z);
    free(b.kind);
    free(b.body);
    return isfinite(z) ? 0 : 1;
}
