/* The neighbour loop of forces_pass.inc for one fluid particle a, eight
 * neighbours at a time in AVX2 single precision. It computes exactly the
 * terms of the scalar loop (see there for the equations) and leaves the same
 * accumulators. A neighbour's packed row (SPH_PK floats) is read with two
 * 128-bit loads and eight rows are transposed into one vector per field, so a
 * neighbour costs two loads instead of a gather per field; its list entry is
 * the row's offset (sph_lists_get_avx2 in forces.c). The last partial
 * block is padded with a itself (the list buffer has 8 spare entries), whose
 * terms all vanish (r = 0, u_ab = 0) except the neighbour count, which is
 * corrected at the end. Lanes are summed in a fixed order at the end, so the
 * result depends on the list alone. */
{
    const __m256 vxa = _mm256_set1_ps(xa), vza = _mm256_set1_ps(za);
    const __m256 vua = _mm256_set1_ps(ua), vwa = _mm256_set1_ps(wa);
    const __m256 vra = _mm256_set1_ps(ra), vpa = _mm256_set1_ps(pa);
    const __m256 vinvh = _mm256_set1_ps(inv_h), vh = _mm256_set1_ps(h);
    const __m256 veta2 = _mm256_set1_ps(eta2), vfk = _mm256_set1_ps(fk);
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
    const __m256 vtiny = _mm256_set1_ps(1e-30f), three_half = _mm256_set1_ps(1.5f);
    const __m256 vtwo = _mm256_set1_ps(2.0f);
    const __m256 half = _mm256_set1_ps(0.5f), absmask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
    __m256 sax = zero, saz = zero, sdrho = zero, svs = zero;
    unsigned snt = 0; /* neighbours within 2h, counted on the integer side */
    const __m256 vvisc = _mm256_set1_ps(visc);
#if PASS_SPS
    const __m256 vsxa = _mm256_set1_ps(sxa), vsxza = _mm256_set1_ps(sxza), vsza = _mm256_set1_ps(sza);
    __m256 sgxx = zero, sgxz = zero, sgzx = zero, sgzz = zero;
#endif
#if PASS_XSPH
    const __m256 vwk = _mm256_set1_ps(wk);
    __m256 scx = zero, scz = zero;
#endif
#if PASS_DDT
    const __m256 vddth = _mm256_set1_ps(ddt_hyd);
    __m256 sdiff = zero;
#endif
    size_t k0;
    for (k0 = 0; k0 < 8; ++k0)
        nbr[cnt + k0] = (int32_t)(SPH_PK * a); /* the buffer has room for this padding */
    for (k0 = 0; k0 < cnt; k0 += 8) {
        const int32_t *idx = nbr + k0;
        __m256 X, Z, U, W, R, M, P, V;
        (void)V;
        {
            /* rows j and j + 4 share a register: [lo(j) | lo(j+4)], then a
             * 4x4 transpose in each 128-bit lane */
            __m256 r0, r1, r2, r3, t0, t1, t2, t3;
#define SPH_ROW2(j, off)                                                              \
    _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(pk + (uint32_t)idx[j] + off)), \
                         _mm_loadu_ps(pk + (uint32_t)idx[j + 4] + off), 1)
#define SPH_T4(o0, o1, o2, o3)                     \
    t0 = _mm256_unpacklo_ps(r0, r1);               \
    t1 = _mm256_unpackhi_ps(r0, r1);               \
    t2 = _mm256_unpacklo_ps(r2, r3);               \
    t3 = _mm256_unpackhi_ps(r2, r3);               \
    o0 = _mm256_shuffle_ps(t0, t2, 0x44);          \
    o1 = _mm256_shuffle_ps(t0, t2, 0xEE);          \
    o2 = _mm256_shuffle_ps(t1, t3, 0x44);          \
    o3 = _mm256_shuffle_ps(t1, t3, 0xEE)
            r0 = SPH_ROW2(0, 0); r1 = SPH_ROW2(1, 0); r2 = SPH_ROW2(2, 0); r3 = SPH_ROW2(3, 0);
            SPH_T4(X, Z, U, W);
            r0 = SPH_ROW2(0, 4); r1 = SPH_ROW2(1, 4); r2 = SPH_ROW2(2, 4); r3 = SPH_ROW2(3, 4);
            SPH_T4(R, M, P, V);
            {
                const __m256 dx = _mm256_sub_ps(vxa, X), dz = _mm256_sub_ps(vza, Z);
                const __m256 r2s = _mm256_fmadd_ps(dx, dx, _mm256_mul_ps(dz, dz));
                /* q = r2 rsqrt(r2) / h with one Newton step (within 2 ulp of
                 * the exact root; vsqrtps held up the whole loop); the floor
                 * keeps a padded lane (r2 = 0) finite */
                const __m256 r2c = _mm256_max_ps(r2s, vtiny);
                const __m256 y0 = _mm256_rsqrt_ps(r2c);
                const __m256 ry = _mm256_mul_ps(r2c, y0);
                const __m256 q = _mm256_mul_ps(_mm256_mul_ps(ry, vinvh),
                                               _mm256_fnmadd_ps(half, _mm256_mul_ps(ry, y0), three_half));
#if PASS_CUBIC
                const __m256 two = _mm256_set1_ps(2.0f);
                const __m256 t2k = _mm256_max_ps(_mm256_sub_ps(two, q), zero);
                const __m256 fin = _mm256_mul_ps(vfk, _mm256_fmadd_ps(_mm256_set1_ps(2.25f), q, _mm256_set1_ps(-3.0f)));
                const __m256 fout = _mm256_div_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(-0.75f), vfk), _mm256_mul_ps(t2k, t2k)), q);
                const __m256 f = _mm256_blendv_ps(fout, fin, _mm256_cmp_ps(q, one, _CMP_LT_OQ));
                const __m256 on = _mm256_cmp_ps(q, two, _CMP_LT_OQ);
#else
                const __m256 t0k = _mm256_fnmadd_ps(half, q, one);
                const __m256 t = _mm256_max_ps(t0k, zero);
                const __m256 f = _mm256_mul_ps(vfk, _mm256_mul_ps(_mm256_mul_ps(t, t), t));
                const __m256 on = _mm256_cmp_ps(t0k, zero, _CMP_GT_OQ);
#endif
                const __m256 fx = _mm256_mul_ps(f, dx), fz = _mm256_mul_ps(f, dz);
                const __m256 dux = _mm256_sub_ps(vua, U), duz = _mm256_sub_ps(vwa, W);
                const __m256 udr = _mm256_fmadd_ps(dux, dx, _mm256_mul_ps(duz, dz));
                const __m256 rs = _mm256_add_ps(vra, R);
                const __m256 den = _mm256_mul_ps(rs, _mm256_add_ps(r2s, veta2));
                const __m256 x0 = _mm256_rcp_ps(den); /* and one Newton step, as for q */
                const __m256 inv = _mm256_mul_ps(x0, _mm256_fnmadd_ps(den, x0, vtwo));
                const __m256 pt = _mm256_mul_ps(M, _mm256_add_ps(vpa, P));
                const __m256 mu = _mm256_mul_ps(_mm256_mul_ps(vh, udr), _mm256_mul_ps(rs, inv));
                const __m256 amu = _mm256_and_ps(_mm256_and_ps(mu, absmask), on);
                sax = _mm256_fnmadd_ps(pt, fx, sax);
                saz = _mm256_fnmadd_ps(pt, fz, saz);
                sdrho = _mm256_fmadd_ps(M, _mm256_fmadd_ps(dux, fx, _mm256_mul_ps(duz, fz)), sdrho);
#if PASS_LAMINAR
                {
                    const __m256 lam = _mm256_mul_ps(_mm256_mul_ps(vvisc, M), _mm256_mul_ps(_mm256_mul_ps(f, r2s), inv));
                    sax = _mm256_fmadd_ps(lam, dux, sax);
                    saz = _mm256_fmadd_ps(lam, duz, saz);
                }
#else
                {
                    const __m256 piv = _mm256_and_ps(_mm256_cmp_ps(udr, zero, _CMP_LT_OQ),
                                                     _mm256_mul_ps(_mm256_mul_ps(vvisc, udr), inv));
                    /* pi = -visc udr inv, so -m pi F = m (visc udr inv) F */
                    const __m256 mp = _mm256_mul_ps(M, piv);
                    sax = _mm256_fmadd_ps(mp, fx, sax);
                    saz = _mm256_fmadd_ps(mp, fz, saz);
                }
#endif
                svs = _mm256_max_ps(svs, amu);
                snt += (unsigned)__builtin_popcount((unsigned)_mm256_movemask_ps(on));
#if PASS_SPS || PASS_DDT
                {
                    __m256 TXX, TXZ, TZZ, FL;
#define SPH_QROW(j) \
    _mm_loadu_ps((const float *)(const void *)((const char *)pq + 2 * (size_t)(uint32_t)idx[j]))
                    r0 = _mm256_insertf128_ps(_mm256_castps128_ps256(SPH_QROW(0)), SPH_QROW(4), 1);
                    r1 = _mm256_insertf128_ps(_mm256_castps128_ps256(SPH_QROW(1)), SPH_QROW(5), 1);
                    r2 = _mm256_insertf128_ps(_mm256_castps128_ps256(SPH_QROW(2)), SPH_QROW(6), 1);
                    r3 = _mm256_insertf128_ps(_mm256_castps128_ps256(SPH_QROW(3)), SPH_QROW(7), 1);
#undef SPH_QROW
                    SPH_T4(TXX, TXZ, TZZ, FL);
                    (void)TXX; (void)TXZ; (void)TZZ; (void)FL;
#if PASS_DDT
                    {
                        const __m256 psi = _mm256_fmadd_ps(vddth, dz, _mm256_sub_ps(vra, R));
                        const __m256 dterm = _mm256_mul_ps(_mm256_mul_ps(FL, V), _mm256_mul_ps(psi, f));
                        sdiff = _mm256_fmadd_ps(dterm, _mm256_mul_ps(_mm256_mul_ps(r2s, rs), inv), sdiff);
                    }
#endif
#if PASS_SPS
                    {
                        const __m256 sx = _mm256_add_ps(vsxa, TXX), sxz = _mm256_add_ps(vsxza, TXZ);
                        const __m256 sz = _mm256_add_ps(vsza, TZZ);
                        sax = _mm256_fmadd_ps(M, _mm256_fmadd_ps(sx, fx, _mm256_mul_ps(sxz, fz)), sax);
                        saz = _mm256_fmadd_ps(M, _mm256_fmadd_ps(sxz, fx, _mm256_mul_ps(sz, fz)), saz);
                        sgxx = _mm256_fnmadd_ps(_mm256_mul_ps(V, dux), fx, sgxx);
                        sgxz = _mm256_fnmadd_ps(_mm256_mul_ps(V, dux), fz, sgxz);
                        sgzx = _mm256_fnmadd_ps(_mm256_mul_ps(V, duz), fx, sgzx);
                        sgzz = _mm256_fnmadd_ps(_mm256_mul_ps(V, duz), fz, sgzz);
                    }
#endif
                }
#endif
#if PASS_XSPH
                {
#if PASS_CUBIC
                    const __m256 q2 = _mm256_mul_ps(q, q);
                    const __m256 win = _mm256_mul_ps(vwk, _mm256_fmadd_ps(_mm256_set1_ps(0.75f), _mm256_mul_ps(q2, q),
                                                                          _mm256_fnmadd_ps(_mm256_set1_ps(1.5f), q2, one)));
                    const __m256 wout = _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(0.25f), vwk),
                                                      _mm256_mul_ps(_mm256_mul_ps(t2k, t2k), t2k));
                    const __m256 wab = _mm256_blendv_ps(wout, win, _mm256_cmp_ps(q, one, _CMP_LT_OQ));
#else
                    const __m256 t2w = _mm256_mul_ps(t, t);
                    const __m256 wab = _mm256_mul_ps(_mm256_mul_ps(vwk, _mm256_mul_ps(t2w, t2w)),
                                                     _mm256_fmadd_ps(_mm256_set1_ps(2.0f), q, one));
#endif
                    const __m256 c = _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(2.0f), M),
                                                   _mm256_mul_ps(wab, _mm256_mul_ps(_mm256_add_ps(r2s, veta2), inv)));
                    scx = _mm256_fnmadd_ps(c, dux, scx);
                    scz = _mm256_fnmadd_ps(c, duz, scz);
                }
#endif
            }
#undef SPH_ROW2
#undef SPH_T4
        }
    }
    ax = sph_hsum8(sax);
    az = sph_hsum8(saz);
    drho = sph_hsum8(sdrho);
    /* the padded lanes (r = 0) were counted */
    nt = (float)(snt - (unsigned)((8 - cnt % 8) % 8));
    vs = sph_hmax8(svs);
#if PASS_SPS
    gxx = sph_hsum8(sgxx);
    gxz = sph_hsum8(sgxz);
    gzx = sph_hsum8(sgzx);
    gzz = sph_hsum8(sgzz);
#endif
#if PASS_XSPH
    cx = sph_hsum8(scx);
    cz = sph_hsum8(scz);
#endif
#if PASS_DDT
    diff = sph_hsum8(sdiff);
#endif
}
