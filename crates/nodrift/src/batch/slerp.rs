//! Slerp without trigonometry, eight pairs at a time: the kernel behind
//! [`super::slerp_quats`], [`super::slerp_quats_each`] and, one pair at a time,
//! [`crate::interp::slerp`].
//!
//! For `t` in `[0, 1]` the slerp weights `sin((1 - t) θ) / sin θ` and `sin(t θ) / sin θ` are
//! polynomials in `cos θ - 1` (Eberly, "A Fast and Accurate Algorithm for Computing SLERP",
//! 2011), accurate over the whole half-sphere after the shorter-arc sign flip. Eberly writes
//! them in nested form, `1 + c0 y (1 + c1 y (1 + ...))`, 16 dependent multiply-adds; here
//! they are expanded (`sum p_k y^k`, `p_k = c0 c1 ... c(k-1)`, every term of one sign, so
//! nothing cancels) and evaluated by Estrin's scheme, 5 levels deep instead of 16. The
//! kernel runs two groups of four pairs side by side (eight pairs in flight), in
//! structure-of-arrays form, so the processor overlaps them. Pairs this path cannot take (zero, tiny, huge or
//! non-finite inputs, `t` outside `[0, 1]`) go to [`interp::slerp_exact`], in order, which
//! also reports their error.

use glam::Quat;

use super::lanes::{self, F32x4, Mask};
use super::soa::Quat4;
use crate::{Error, Result, interp};

/// Terms of Eberly's series: 16 in f32 keep its truncation error at 3e-8 for all `cos θ` in
/// `[0, 1]` and `s` in `[0, 1]` (8 terms, as in the paper's listing, leave 2e-5).
const TERMS: usize = 16;
/// The last term is scaled by `1 + mu` to stand in for the tail; this `1 + mu` minimizes the
/// maximum error for 16 terms (found numerically).
const ONE_PLUS_MU: f32 = 1.916_672_1;

/// `[u, v]` with `u[i] = 1 / (k (2k + 1))` and `v[i] = k / (2k + 1)` for `k = i + 1`, the last
/// pair times `1 + mu`.
const UV: [[f32; TERMS]; 2] = {
    let mut c = [[0.0; TERMS]; 2];
    let mut i = 0;
    while i < TERMS {
        let k = (i + 1) as f32;
        let scale = if i + 1 == TERMS { ONE_PLUS_MU } else { 1.0 };
        c[0][i] = scale / (k * (2.0 * k + 1.0));
        c[1][i] = scale * k / (2.0 * k + 1.0);
        i += 1;
    }
    c
};

/// The polynomial coefficients for four parameters `t`: `p_k = c0 c1 ... c(k-1)` with
/// `c_i = u_i s² - v_i`, for `s = 1 - t` (`pd`, the weight of `a`) and `s = t` (`pt`, the
/// weight of `b`).
#[derive(Clone, Copy)]
struct Weights {
    pd: [F32x4; TERMS + 1],
    pt: [F32x4; TERMS + 1],
    d: F32x4,
    t: F32x4,
    /// Lanes whose `t` is in `[0, 1]`, where the series holds.
    ok: Mask,
}

impl Weights {
    #[inline(always)]
    fn new(t: F32x4) -> Self {
        let (zero, one) = (F32x4::splat(0.0), F32x4::splat(1.0));
        let d = one - t;
        let (t2, d2) = (t * t, d * d);
        let p = |s2: F32x4| {
            let mut p = [one; TERMS + 1];
            for i in 0..TERMS {
                p[i + 1] = p[i] * (F32x4::splat(UV[0][i]) * s2 - F32x4::splat(UV[1][i]));
            }
            p
        };
        Self {
            pd: p(d2),
            pt: p(t2),
            d,
            t,
            ok: zero.le(t).and(t.le(one)),
        }
    }
}

/// Four pairs ready for the series: the inputs as given, the factors that make them unit
/// (and put `b` in `a`'s hemisphere), `cos θ - 1`, and the lanes this path can take.
struct Prepared {
    a: Quat4,
    b: Quat4,
    ia: F32x4,
    ib: F32x4,
    xm1: F32x4,
    ok: Mask,
}

#[inline(always)]
fn prepare(a: Quat4, b: Quat4) -> Prepared {
    let (la, lb) = (F32x4::dot4(a, a).sqrt(), F32x4::dot4(b, b).sqrt());
    let (tiny, huge) = (F32x4::splat(1e-18), F32x4::splat(1e18));
    // Written so that NaN fails.
    let ok = tiny
        .lt(la)
        .and(tiny.lt(lb))
        .and(la.lt(huge))
        .and(lb.lt(huge));
    // The hemisphere is the sign of the dot product of the inputs as given, in f64, as
    // `interp::slerp_exact` chooses it, so both go the same way round for rotations 180
    // degrees apart. The f32 dot product has that sign wherever it is not tiny against
    // `|a| |b|` (its error is a few ulp of that); the rare other lanes are redone in f64.
    let d = F32x4::dot4(a, b);
    let lab = la * lb;
    let mut sign = F32x4::select(
        d.lt(F32x4::splat(0.0)),
        F32x4::splat(-1.0),
        F32x4::splat(1.0),
    );
    if d.abs().le(F32x4::splat(1e-5) * lab).any() {
        let (a, b) = (a.map(F32x4::to_array), b.map(F32x4::to_array));
        let s: [f32; 4] = core::array::from_fn(|k| {
            let d: f64 = (0..4)
                .map(|c| f64::from(a[c][k]) * f64::from(b[c][k]))
                .sum();
            if d < 0.0 { -1.0 } else { 1.0 }
        });
        sign = F32x4::load(&s);
    }
    // One division for both factors: 1 / |a| = |b| / (|a| |b|).
    let one = F32x4::splat(1.0);
    let r = one / lab;
    let x = (sign * d * r).max(F32x4::splat(0.0)).min(one);
    Prepared {
        a,
        b,
        ia: lb * r,
        ib: sign * la * r,
        xm1: F32x4::select(ok, x - one, F32x4::splat(0.0)),
        ok,
    }
}

/// The slerps of two groups of four pairs (the weights of each group in `w`), before the
/// final normalization: `wa a + wb b`, and the lanes that are good so far.
#[inline(always)]
fn blend(p: [Prepared; 2], w: [&Weights; 2]) -> [(Quat4, Mask); 2] {
    let [y0, y1] = [p[0].xm1, p[1].xm1].map(Powers::new);
    let (ad0, at0) = (y0.poly(&w[0].pd), y0.poly(&w[0].pt));
    let (ad1, at1) = (y1.poly(&w[1].pd), y1.poly(&w[1].pt));
    let mix = |p: &Prepared, w: &Weights, ad: F32x4, at: F32x4| {
        let (wa, wb) = (ad * w.d * p.ia, at * w.t * p.ib);
        let q: Quat4 = core::array::from_fn(|c| p.a[c] * wa + p.b[c] * wb);
        (q, p.ok.and(w.ok))
    };
    [mix(&p[0], w[0], ad0, at0), mix(&p[1], w[1], ad1, at1)]
}

/// `y, y², y⁴, y⁸, y¹⁶`, for Estrin's scheme.
#[derive(Clone, Copy)]
struct Powers([F32x4; 5]);

impl Powers {
    #[inline(always)]
    fn new(y: F32x4) -> Self {
        let y2 = y * y;
        let y4 = y2 * y2;
        let y8 = y4 * y4;
        Self([y, y2, y4, y8, y8 * y8])
    }

    /// `sum p[k] y^k` for `k = 0..=16`.
    #[inline(always)]
    fn poly(self, p: &[F32x4; TERMS + 1]) -> F32x4 {
        let [y, y2, y4, y8, y16] = self.0;
        let l1: [F32x4; 8] = core::array::from_fn(|j| p[2 * j] + p[2 * j + 1] * y);
        let l2: [F32x4; 4] = core::array::from_fn(|j| l1[2 * j] + l1[2 * j + 1] * y2);
        let l3: [F32x4; 2] = core::array::from_fn(|j| l2[2 * j] + l2[2 * j + 1] * y4);
        (l3[0] + l3[1] * y8) + p[TERMS] * y16
    }
}

/// `q / |q|` for `|q|` near 1, and the lanes where `|q|` is near 1 (as it is for a slerp of
/// unit quaternions; anything else is left to the exact path). One Newton step for
/// `1 / sqrt(n)` at `n = 1`, `(3 - n) / 2`, is exact to `(n - 1)²`: below 4e-9 here.
#[inline(always)]
fn normalize(q: Quat4, ok: Mask) -> (Quat4, Mask) {
    let n2 = F32x4::dot4(q, q);
    let ok = ok.and((n2 - F32x4::splat(1.0)).abs().lt(F32x4::splat(1e-4)));
    let inv = F32x4::splat(1.5) - F32x4::splat(0.5) * n2;
    (q.map(|c| c * inv), ok)
}

/// The parameter of each pair: one for all, or one per pair.
#[derive(Clone, Copy)]
pub(crate) enum Param<'a> {
    All(f32),
    Each(&'a [f32]),
}

/// Slerps of `a[i]` and `b[i]` into `out` (lengths already checked by the caller: `4 n`
/// floats each, and `n` parameters for [`Param::Each`]).
pub(crate) fn run(a: &[f32], b: &[f32], t: Param<'_>, out: &mut [f32]) -> Result<()> {
    match t {
        Param::All(t) => {
            let w = Weights::new(F32x4::splat(t));
            groups(a, b, out, |_, a, b, o, used| {
                eight(a, b, [&w, &w], o, used, &|_| t)
            })
        }
        Param::Each(ts) => groups(a, b, out, |first, a, b, o, used| {
            // Past the end (padding lanes of the tail): t = 0.
            let lane = |i: usize| ts.get(first + i).copied().unwrap_or(0.0);
            let w = [0, 4]
                .map(|g| Weights::new(F32x4::new(lane(g), lane(g + 1), lane(g + 2), lane(g + 3))));
            eight(a, b, [&w[0], &w[1]], o, used, &lane)
        }),
    }
}

/// Groups of eight pairs per block of [`super::touch`]: 256 pairs, 12 KiB.
const BLOCK: usize = 32;

/// Runs `f(first, a, b, out, used)` on the pairs eight at a time, the last one to seven
/// padded with identity pairs (`used` of the eight are real).
#[inline(always)]
fn groups(
    a: &[f32],
    b: &[f32],
    out: &mut [f32],
    mut f: impl FnMut(usize, &[f32; 32], &[f32; 32], &mut [f32; 32], usize) -> Result<()>,
) -> Result<()> {
    let (a8, a1) = a.as_chunks::<32>();
    let (b8, b1) = b.as_chunks::<32>();
    let (o8, o1) = out.as_chunks_mut::<32>();
    // Compute-bound: the whole block is read into cache first (see `super::touch`).
    let blocks = o8
        .chunks_mut(BLOCK)
        .zip(a8.chunks(BLOCK))
        .zip(b8.chunks(BLOCK));
    for (k, ((o, a), b)) in blocks.enumerate() {
        super::touch(&[a.as_flattened(), b.as_flattened(), o.as_flattened()]);
        for (g, ((o, a), b)) in o.iter_mut().zip(a).zip(b).enumerate() {
            f(8 * (BLOCK * k + g), a, b, o, 8)?;
        }
    }
    if !o1.is_empty() {
        let pad: [f32; 32] = core::array::from_fn(|i| super::IDENTITY4[i % 16]);
        let (a, b) = (super::padded(a1, pad), super::padded(b1, pad));
        let mut o = [0.0; 32];
        f(8 * o8.len(), &a, &b, &mut o, o1.len() / 4)?;
        o1.copy_from_slice(&o[..o1.len()]);
    }
    Ok(())
}

/// Eight slerps; the first `used` of them are real pairs (the rest is padding), and those
/// the series cannot take are redone by [`interp::slerp_exact`] with parameter `t(i)`. Out of
/// line: one copy of the SIMD code for every caller (the package's size budget), at a call
/// per eight pairs.
#[inline(never)]
fn eight(
    a: &[f32; 32],
    b: &[f32; 32],
    w: [&Weights; 2],
    out: &mut [f32; 32],
    used: usize,
    t: &dyn Fn(usize) -> f32,
) -> Result<()> {
    let (a4, _) = a.as_chunks::<16>();
    let (b4, _) = b.as_chunks::<16>();
    let p = [0, 1].map(|g| prepare(lanes::load4(&a4[g]), lanes::load4(&b4[g])));
    let [(q0, ok0), (q1, ok1)] = blend(p, w);
    let ((q0, ok0), (q1, ok1)) = (normalize(q0, ok0), normalize(q1, ok1));
    let (o4, _) = out.as_chunks_mut::<16>();
    lanes::store4(q0, &mut o4[0]);
    lanes::store4(q1, &mut o4[1]);
    if ok0.all() && ok1.all() {
        return Ok(());
    }
    let ok = [ok0.to_array(), ok1.to_array()];
    let (a, _) = a.as_chunks::<4>();
    let (b, _) = b.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for i in 0..used {
        if !ok[i / 4][i % 4] {
            let t = t(i);
            if !t.is_finite() {
                return Err(Error::NonFinite { arg: "t" });
            }
            o[i] =
                interp::slerp_exact(Quat::from_array(a[i]), Quat::from_array(b[i]), t)?.to_array();
        }
    }
    Ok(())
}

/// One slerp by the polynomial weights, or `None` when this path cannot take it (`t` outside
/// `[0, 1]`, zero, huge or non-finite inputs): the caller then uses [`interp::slerp_exact`].
#[inline]
pub(crate) fn slerp_one(a: Quat, b: Quat, t: f32) -> Option<Quat> {
    let lane0 = |q: Quat| {
        let [x, y, z, w] = q.to_array();
        [x, y, z, w].map(|c| F32x4::new(c, 0.0, 0.0, 1.0))
    };
    let w = Weights::new(F32x4::splat(t));
    let p = prepare(lane0(a), lane0(b));
    let idle = prepare(lane0(Quat::IDENTITY), lane0(Quat::IDENTITY));
    let [(q, ok), _] = blend([p, idle], [&w, &w]);
    if !ok.to_array()[0] {
        return None;
    }
    // Normalized in f64, not f32 as in the kernels: a single value is held to |q| - 1 within
    // 1e-7 (the value API's promise); f32 normalization leaves up to about 1.2e-7.
    let q = glam::DVec4::from_array(q.map(|c| f64::from(c.to_array()[0])));
    let len = q.length();
    if len.is_finite() && len > 0.5 {
        Some(Quat::from_vec4((q / len).as_vec4()))
    } else {
        None
    }
}
