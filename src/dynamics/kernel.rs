//! The production integration kernel: the (y1, y2, q) subsystem of the six-DOF model, written
//! once over a number type so that one case ([`f64`]) and a batch of cases side by side in SIMD
//! lanes ([`Lanes`]) run exactly the same floating-point operations (paper eqs. (17)–(20)
//! corrected, docs/model.md §4.4–§4.7).
//!
//! Why a subsystem: in the production coordinates (x1, x2, y1, y2, q, p) of docs/model.md §4.5
//! the mesh force F_m = K_T δ + C_T δ̇ with δ = q − y1 + y2 involves y1, y2, q only, and so do
//! ÿ1, ÿ2 and q̈ (paper eqs. (17)–(20): the friction forces and moments enter them through the
//! excitation and F_m alone). The coordinates x1, x2 (paper eqs. (15)–(16)) and p are driven by
//! the excitation and F_m but feed nothing back. The recorded outputs (y1 and F_m) are therefore
//! the same numbers, bit for bit, whether x1, x2, p are integrated alongside or not; the tests
//! compare this kernel with the full twelve-state right-hand side [`super::model::Lumped::rhs`].

use super::model::{Excitation, Lumped};
use super::rk4::{Real, integrate};
use std::ops::{Add, Mul, Sub};

/// Number of states of the (y1, y2, q) subsystem: (y1, y2, q, ẏ1, ẏ2, q̇).
pub(crate) const REDUCED: usize = 6;
const Y1: usize = 0;
const Y2: usize = 1;
const Q: usize = 2;
const VY1: usize = 3;
const VY2: usize = 4;
const VQ: usize = 5;

/// `L` independent numbers operated on lane by lane (each lane sees the scalar operation, so a
/// lane's result is bit-identical to the scalar computation); laid out so that the compiler
/// maps the lane loops onto SIMD registers.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub(crate) struct Lanes<const L: usize>(pub [f64; L]);

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        #[allow(clippy::assign_op_pattern)]
        impl<const L: usize> $tr for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                let mut out = self.0;
                for (a, b) in out.iter_mut().zip(o.0) {
                    *a = *a $op b;
                }
                Lanes(out)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);

impl<const L: usize> Real for Lanes<L> {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Lanes([v; L])
    }
}

impl<const L: usize> Lanes<L> {
    /// Lane `l` of each item, gathered into lanes.
    pub fn gather<T>(items: &[T; L], f: impl Fn(&T) -> f64) -> Self {
        Lanes(std::array::from_fn(|l| f(&items[l])))
    }
}

/// The coefficients of the subsystem's right-hand side (derived from [`Lumped`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Coeffs<T> {
    /// −K_B.
    neg_kb: T,
    cb: T,
    ct: T,
    inv_m1: T,
    inv_m2: T,
    /// R_b1²/I1 + R_b2²/I2.
    cq: T,
    t1: T,
    t2: T,
    rb1_i1: T,
    rb2_i2: T,
}

impl Coeffs<f64> {
    pub fn of(m: &Lumped) -> Self {
        Self {
            neg_kb: -m.kb,
            cb: m.cb,
            ct: m.ct,
            inv_m1: m.inv_m1,
            inv_m2: m.inv_m2,
            cq: m.cq,
            t1: m.t1,
            t2: m.t2,
            rb1_i1: m.rb1_i1,
            rb2_i2: m.rb2_i2,
        }
    }
}

impl<T: Copy> Coeffs<T> {
    /// Every coefficient through `f`.
    #[inline(always)]
    fn map<U>(&self, f: impl Fn(T) -> U) -> Coeffs<U> {
        Coeffs {
            neg_kb: f(self.neg_kb),
            cb: f(self.cb),
            ct: f(self.ct),
            inv_m1: f(self.inv_m1),
            inv_m2: f(self.inv_m2),
            cq: f(self.cq),
            t1: f(self.t1),
            t2: f(self.t2),
            rb1_i1: f(self.rb1_i1),
            rb2_i2: f(self.rb2_i2),
        }
    }
}

impl<const L: usize> Coeffs<Lanes<L>> {
    /// Lane `l` holds the coefficients of `c[l]`.
    pub fn lanes(c: &[Coeffs<f64>; L]) -> Self {
        Self {
            neg_kb: Lanes::gather(c, |c| c.neg_kb),
            cb: Lanes::gather(c, |c| c.cb),
            ct: Lanes::gather(c, |c| c.ct),
            inv_m1: Lanes::gather(c, |c| c.inv_m1),
            inv_m2: Lanes::gather(c, |c| c.inv_m2),
            cq: Lanes::gather(c, |c| c.cq),
            t1: Lanes::gather(c, |c| c.t1),
            t2: Lanes::gather(c, |c| c.t2),
            rb1_i1: Lanes::gather(c, |c| c.rb1_i1),
            rb2_i2: Lanes::gather(c, |c| c.rb2_i2),
        }
    }
}

/// What the subsystem needs of the excitation at one instant: K_T and the drive term
/// R_b1/I1 (M1 + T1) − R_b2/I2 (M2 − T2) of q̈, whose friction moments scale with the normal
/// load (docs/model.md §4.3, P2).
pub(crate) trait Forcing<T: Real>: Copy {
    fn kt(&self) -> T;
    /// The drive term of q̈ when the mesh force is `fm`.
    fn drive(&self, c: &Coeffs<T>, fm: T) -> T;
}

/// Static friction load F_N (paper eq. (8)): the drive term does not depend on the state and
/// is tabulated.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub(crate) struct StaticForcing<T> {
    pub kt: T,
    pub drive: T,
}

/// Dynamic friction load F_m (docs/model.md P2): the moments per newton, scaled at every stage.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub(crate) struct DynamicForcing<T> {
    pub kt: T,
    pub m1: T,
    pub m2: T,
}

impl Forcing<f64> for StaticForcing<f64> {
    #[inline(always)]
    fn kt(&self) -> f64 {
        self.kt
    }
    #[inline(always)]
    fn drive(&self, _: &Coeffs<f64>, _: f64) -> f64 {
        self.drive
    }
}

impl Forcing<f64> for DynamicForcing<f64> {
    #[inline(always)]
    fn kt(&self) -> f64 {
        self.kt
    }
    #[inline(always)]
    fn drive(&self, c: &Coeffs<f64>, fm: f64) -> f64 {
        drive(c, self.m1 * fm, self.m2 * fm)
    }
}

/// A lane table entry read straight into the register type `V`.
impl<V: Simd> Forcing<V> for StaticForcing<Lanes<LANES>> {
    #[inline(always)]
    fn kt(&self) -> V {
        V::load(&self.kt)
    }
    #[inline(always)]
    fn drive(&self, _: &Coeffs<V>, _: V) -> V {
        V::load(&self.drive)
    }
}

impl<V: Simd> Forcing<V> for DynamicForcing<Lanes<LANES>> {
    #[inline(always)]
    fn kt(&self) -> V {
        V::load(&self.kt)
    }
    #[inline(always)]
    fn drive(&self, c: &Coeffs<V>, fm: V) -> V {
        drive(c, V::load(&self.m1) * fm, V::load(&self.m2) * fm)
    }
}

/// R_b1/I1 (M1 + T1) − R_b2/I2 (M2 − T2): I1 θ̈1 + R_b1 F_m and I2 θ̈2 − R_b2 F_m of paper
/// eqs. (19)–(20) corrected, combined into q̈ = R_b1 θ̈1 − R_b2 θ̈2 (docs/model.md §4.5).
#[inline(always)]
fn drive<T: Real>(c: &Coeffs<T>, mom1: T, mom2: T) -> T {
    let drive1 = mom1 + c.t1;
    let drive2 = mom2 - c.t2;
    c.rb1_i1 * drive1 - c.rb2_i2 * drive2
}

impl StaticForcing<f64> {
    /// The excitation `e` (per newton of normal load) under the static load F_N of `m`.
    pub fn new(c: &Coeffs<f64>, m: &Lumped, e: &Excitation) -> Self {
        Self {
            kt: e.kt,
            drive: drive(c, e.m1 * m.f_n, e.m2 * m.f_n),
        }
    }
}

impl DynamicForcing<f64> {
    pub fn new(e: &Excitation) -> Self {
        Self {
            kt: e.kt,
            m1: e.m1,
            m2: e.m2,
        }
    }
}

/// Mesh force F_m = K_T δ + C_T δ̇, δ = q − y1 + y2 (docs/model.md §4.4), subsystem state.
#[inline(always)]
pub(crate) fn mesh_force<T: Real>(c: &Coeffs<T>, z: &[T; REDUCED], kt: T) -> T {
    let delta = z[Q] - z[Y1] + z[Y2];
    let ddelta = z[VQ] - z[VY1] + z[VY2];
    kt * delta + c.ct * ddelta
}

/// Paper eqs. (17)–(18) corrected and q̈ from (19)–(20) (docs/model.md §4.4, §4.5), the same
/// operations as the twelve-state [`Lumped::rhs`].
#[inline(always)]
fn rhs<T: Real, F: Forcing<T>>(c: &Coeffs<T>, z: &[T; REDUCED], e: &F) -> [T; REDUCED] {
    let (y1, y2, vy1, vy2, vq) = (z[Y1], z[Y2], z[VY1], z[VY2], z[VQ]);
    let fm = mesh_force(c, z, e.kt());
    let ay1 = (c.neg_kb * y1 - c.cb * vy1 + fm) * c.inv_m1; // (17)
    let ay2 = (c.neg_kb * y2 - c.cb * vy2 - fm) * c.inv_m2; // (18) corrected
    let aq = e.drive(c, fm) - c.cq * fm;
    [vy1, vy2, vq, ay1, ay2, aq]
}

/// What a run of the kernel records of one case: y1 and F_m at the kept samples, the extremes
/// of F_m in recording order, and whether every y1 is finite.
pub(crate) struct Record<'a> {
    pub y1: &'a mut Vec<f64>,
    pub mesh_force: &'a mut Vec<f64>,
    pub mesh_force_min: f64,
    pub mesh_force_max: f64,
    pub finite: bool,
}

impl<'a> Record<'a> {
    /// Records into `y1` and `mesh_force` (appended).
    pub fn new(y1: &'a mut Vec<f64>, mesh_force: &'a mut Vec<f64>) -> Self {
        Self {
            y1,
            mesh_force,
            mesh_force_min: f64::INFINITY,
            mesh_force_max: f64::NEG_INFINITY,
            finite: true,
        }
    }

    /// Records the next kept sample.
    #[inline(always)]
    fn put(&mut self, y1: f64, fm: f64) {
        self.y1.push(y1);
        self.mesh_force.push(fm);
        self.mesh_force_min = self.mesh_force_min.min(fm);
        self.mesh_force_max = self.mesh_force_max.max(fm);
        self.finite &= y1.is_finite();
    }
}

/// The schedule shared by every lane: sample count, kept samples, step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Schedule {
    pub samples: usize,
    pub first_kept: usize,
    pub h: f64,
}

/// Runs the subsystem for one case: `table` of forcings, initial subsystem state `z0`.
pub(crate) fn run_single<F: Forcing<f64>>(
    c: &Coeffs<f64>,
    table: &[F],
    s: Schedule,
    z0: [f64; REDUCED],
    out: &mut Record<'_>,
) {
    integrate(
        table,
        s.samples,
        s.h,
        z0,
        #[inline(always)]
        |z, e| rhs(c, z, e),
        #[inline(always)]
        |k, z, e| {
            if k >= s.first_kept {
                out.put(z[Y1], mesh_force(c, z, e.kt()));
            }
        },
    );
}

/// Number of cases the lane kernel integrates side by side.
pub(crate) const LANES: usize = 8;

/// A register type holding [`LANES`] numbers.
pub(crate) trait Simd: Real {
    fn load(l: &Lanes<LANES>) -> Self;
    fn store(self) -> [f64; LANES];
}

impl Simd for Lanes<LANES> {
    #[inline(always)]
    fn load(l: &Lanes<LANES>) -> Self {
        *l
    }
    #[inline(always)]
    fn store(self) -> [f64; LANES] {
        self.0
    }
}

/// Runs [`LANES`] cases side by side in the register type `V`: lane l of `table[j]` is case
/// l's forcing at half step j, lane l of `c` and `z0` its coefficients and initial state.
#[inline(always)]
fn run_lanes_in<V: Simd, F: Forcing<V>>(
    c: &Coeffs<Lanes<LANES>>,
    table: &[F],
    s: Schedule,
    z0: &[Lanes<LANES>; REDUCED],
    out: &mut [Record<'_>; LANES],
) {
    let c = c.map(|v| V::load(&v));
    integrate(
        table,
        s.samples,
        s.h,
        z0.map(|v| V::load(&v)),
        #[inline(always)]
        |z, e| rhs(&c, z, e),
        #[inline(always)]
        |k, z, e| {
            if k >= s.first_kept {
                let (y1, fm) = (z[Y1].store(), mesh_force(&c, z, e.kt()).store());
                for (l, o) in out.iter_mut().enumerate() {
                    o.put(y1[l], fm[l]);
                }
            }
        },
    );
}

/// Which code runs the lanes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LanePath {
    /// The widest registers the CPU has.
    Fastest,
    /// Plain arrays without target features (any CPU); the tests compare it with `Fastest`.
    #[cfg_attr(not(test), allow(dead_code))]
    Portable,
}

/// Runs [`LANES`] cases side by side, in 512-bit registers when the CPU has AVX-512F, in
/// pairs of 256-bit registers when it has AVX2, else in plain arrays. Every path performs the
/// same IEEE operations lane by lane (no fused multiply-add), so the numbers do not depend on
/// the path taken.
pub(crate) fn run_lanes<F>(
    c: &Coeffs<Lanes<LANES>>,
    table: &[F],
    s: Schedule,
    z0: &[Lanes<LANES>; REDUCED],
    out: &mut [Record<'_>; LANES],
    path: LanePath,
) where
    F: Forcing<Lanes<LANES>> + SimdForcing,
{
    #[cfg(target_arch = "x86_64")]
    if path == LanePath::Fastest {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU supports AVX-512F (checked just above).
            unsafe { x86::run_avx512(c, table, s, z0, out) };
            return;
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            unsafe { x86::run_avx2(c, table, s, z0, out) };
            return;
        }
    }
    run_lanes_in::<Lanes<LANES>, F>(c, table, s, z0, out)
}

/// The lane forcings the register types can read.
#[cfg(target_arch = "x86_64")]
pub(crate) trait SimdForcing: Forcing<x86::V8> + Forcing<x86::V4x2> {}
#[cfg(target_arch = "x86_64")]
impl<F: Forcing<x86::V8> + Forcing<x86::V4x2>> SimdForcing for F {}
#[cfg(not(target_arch = "x86_64"))]
pub(crate) trait SimdForcing {}
#[cfg(not(target_arch = "x86_64"))]
impl<F> SimdForcing for F {}

/// x86-64 register types: eight lanes in one AVX-512 register ([`x86::V8`]) or in two AVX
/// registers ([`x86::V4x2`]). Their operations are only reached from the `target_feature`
/// functions below, which [`run_lanes`] calls after checking the CPU.
#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::run_lanes_in;
    use super::{Coeffs, Forcing, LANES, Lanes, REDUCED, Real, Record, Schedule, Simd};
    use std::arch::x86_64::*;
    use std::ops::{Add, Mul, Sub};

    #[derive(Clone, Copy)]
    #[repr(transparent)]
    pub(crate) struct V8(__m512d);

    #[derive(Clone, Copy)]
    pub(crate) struct V4x2(__m256d, __m256d);

    // SAFETY (every `unsafe` block in this module): the intrinsics need AVX-512F (V8) or AVX
    // (V4x2); these operations are inlined into `run_avx512` and `run_avx2` respectively, which
    // `run_lanes` calls only on CPUs with those features. Loads and stores are unaligned, from
    // and to 64-byte `Lanes<8>` / `[f64; 8]`.
    macro_rules! binary {
        ($tr:ident, $f:ident, $i512:ident, $i256:ident) => {
            impl $tr for V8 {
                type Output = Self;
                #[inline(always)]
                fn $f(self, o: Self) -> Self {
                    V8(unsafe { $i512(self.0, o.0) })
                }
            }
            impl $tr for V4x2 {
                type Output = Self;
                #[inline(always)]
                fn $f(self, o: Self) -> Self {
                    unsafe { V4x2($i256(self.0, o.0), $i256(self.1, o.1)) }
                }
            }
        };
    }
    binary!(Add, add, _mm512_add_pd, _mm256_add_pd);
    binary!(Sub, sub, _mm512_sub_pd, _mm256_sub_pd);
    binary!(Mul, mul, _mm512_mul_pd, _mm256_mul_pd);

    impl Real for V8 {
        #[inline(always)]
        fn splat(v: f64) -> Self {
            V8(unsafe { _mm512_set1_pd(v) })
        }
    }
    impl Real for V4x2 {
        #[inline(always)]
        fn splat(v: f64) -> Self {
            unsafe { V4x2(_mm256_set1_pd(v), _mm256_set1_pd(v)) }
        }
    }

    impl Simd for V8 {
        #[inline(always)]
        fn load(l: &Lanes<LANES>) -> Self {
            V8(unsafe { _mm512_loadu_pd(l.0.as_ptr()) })
        }
        #[inline(always)]
        fn store(self) -> [f64; LANES] {
            let mut out = [0.0; LANES];
            unsafe { _mm512_storeu_pd(out.as_mut_ptr(), self.0) };
            out
        }
    }
    impl Simd for V4x2 {
        #[inline(always)]
        fn load(l: &Lanes<LANES>) -> Self {
            let p = l.0.as_ptr();
            unsafe { V4x2(_mm256_loadu_pd(p), _mm256_loadu_pd(p.add(4))) }
        }
        #[inline(always)]
        fn store(self) -> [f64; LANES] {
            let mut out = [0.0; LANES];
            let p = out.as_mut_ptr();
            unsafe {
                _mm256_storeu_pd(p, self.0);
                _mm256_storeu_pd(p.add(4), self.1);
            }
            out
        }
    }

    #[target_feature(enable = "avx512f")]
    pub(super) fn run_avx512<F: Forcing<V8>>(
        c: &Coeffs<Lanes<LANES>>,
        table: &[F],
        s: Schedule,
        z0: &[Lanes<LANES>; REDUCED],
        out: &mut [Record<'_>; LANES],
    ) {
        run_lanes_in::<V8, F>(c, table, s, z0, out)
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn run_avx2<F: Forcing<V4x2>>(
        c: &Coeffs<Lanes<LANES>>,
        table: &[F],
        s: Schedule,
        z0: &[Lanes<LANES>; REDUCED],
        out: &mut [Record<'_>; LANES],
    ) {
        run_lanes_in::<V4x2, F>(c, table, s, z0, out)
    }
}

/// The subsystem state of a twelve-state production state.
pub(crate) fn reduce(z: &super::model::State) -> [f64; REDUCED] {
    [z[2], z[3], z[4], z[8], z[9], z[10]]
}
