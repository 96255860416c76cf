//! The per-step pass over the modal states of the moving-load loop of [`super::interaction`]
//! (docs/model.md §6): the first-order-hold update of every state, its predictor, the mode
//! shapes at the wheels' new contact points and the sums the contact solve needs.
//!
//! **Layout** (choice): the states in blocks of [`LANES`], every per-state array of a block
//! side by side (array of structures of arrays), and every operation written on a whole block.
//! The plain structure of arrays with one fused loop per state, which this replaces, compiled
//! to scalar instructions (a profile showed `vmulsd`/`vaddsd` only: the compiler did not
//! vectorise its body of some forty streams); block operations vectorise by construction, and
//! a step reads five streams (coefficients, state, and the shapes at the two nodes of each
//! wheel's element). Measured (benches/interaction.rs, freight pass, same machine and load):
//! 2.9× faster undamped, 3.6× with the lumped absorber, 6× two-frequency. The sums are
//! accumulated block by block in state order and each lane's operations are those of the
//! plain loop in its order, so the results are the same bits (the reference digests of
//! `tests/physics/interaction.rs`).

use num_complex::Complex64 as c64;

/// States per block: one AVX-512 register, two AVX2 registers of doubles.
pub const LANES: usize = 8;

/// One value per state of a block.
pub type Lane = [f64; LANES];

/// Number of blocks holding `states` states (the last one padded with zero states, which add
/// nothing: their coefficients and shapes are zero).
pub fn blocks(states: usize) -> usize {
    states.div_ceil(LANES)
}

/// The mode shapes of one block of states at one rail node: index 0 the displacement w (m per
/// unit modal amplitude), index 1 the rotation θ; real and imaginary parts.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShapeBlock {
    /// Real parts, [w, θ].
    pub re: [Lane; 2],
    /// Imaginary parts, [w, θ].
    pub im: [Lane; 2],
}

/// The per-state coefficients of one block over a step h.
#[derive(Clone, Copy, Debug, Default)]
struct CoeffBlock {
    /// e^{λh}.
    e_re: Lane,
    e_im: Lane,
    /// γ₀ (s).
    g0_re: Lane,
    g0_im: Lane,
    /// γ₁ s_j: the end-of-step input coefficient times the input scale.
    g1_re: Lane,
    g1_im: Lane,
    /// w_j γ₁ s_j: the same times the pair weight, for the coupling G.
    cp_re: Lane,
    cp_im: Lane,
    /// Input scale s_j.
    sc_re: Lane,
    sc_im: Lane,
    /// Pair weight w_j (2 for a conjugate pair carried once, 1 for a real root).
    wt: Lane,
}

/// The coefficients of every state for one step length.
#[derive(Clone, Debug)]
pub struct Coeffs {
    blocks: Vec<CoeffBlock>,
    states: usize,
}

impl Coeffs {
    /// From each state's eigenvalue λ_j (rad/s), input scale s_j and pair weight w_j, and
    /// `foh(λ_j)` = (e^{λh}, γ₀, γ₁) of the step.
    pub fn new(
        lambda: &[c64],
        scale: &[c64],
        weight: &[f64],
        foh: impl Fn(c64) -> (c64, c64, c64),
    ) -> Self {
        let states = lambda.len();
        let mut blocks = vec![CoeffBlock::default(); blocks(states)];
        for j in 0..states {
            let (e, g0, g1) = foh(lambda[j]);
            let g1s = g1 * scale[j];
            let cp = g1 * scale[j] * weight[j];
            let (b, l) = (&mut blocks[j / LANES], j % LANES);
            b.e_re[l] = e.re;
            b.e_im[l] = e.im;
            b.g0_re[l] = g0.re;
            b.g0_im[l] = g0.im;
            b.g1_re[l] = g1s.re;
            b.g1_im[l] = g1s.im;
            b.cp_re[l] = cp.re;
            b.cp_im[l] = cp.im;
            b.sc_re[l] = scale[j].re;
            b.sc_im[l] = scale[j].im;
            b.wt[l] = weight[j];
        }
        Self { blocks, states }
    }
}

/// The running state of one block between steps.
#[derive(Clone, Copy, Debug, Default)]
struct StateBlock {
    /// The predictor e^{λh}ζ + γ₀g of the current step.
    pred_re: Lane,
    pred_im: Lane,
    /// Mode shapes at each wheel's contact, current step.
    phi_re: [Lane; 2],
    phi_im: [Lane; 2],
}

/// Reusable state of the loop (no allocation inside it).
#[derive(Clone, Debug)]
pub struct States {
    blocks: Vec<StateBlock>,
    /// ζ and the modal input g = s_j ψᵀF at step 0 (the later steps carry them implicitly as
    /// the predictor + γ₁s·u of the previous step), by state.
    zeta: Vec<c64>,
    g: Vec<c64>,
}

impl States {
    /// Zero states for `states` states.
    pub fn new(states: usize) -> Self {
        let n = blocks(states);
        Self {
            blocks: vec![StateBlock::default(); n],
            zeta: vec![c64::new(0.0, 0.0); n * LANES],
            g: vec![c64::new(0.0, 0.0); n * LANES],
        }
    }

    /// Sets state `j`'s ζ and modal input g at step 0.
    pub fn set_initial(&mut self, j: usize, zeta: c64, g: c64) {
        self.zeta[j] = zeta;
        self.g[j] = g;
    }
}

/// Where the wheels are in one step: the first rail node of each wheel's element, the four
/// shape-function weights (w and θ at that node, then at the next), and the contact forces of
/// the previous step (N).
#[derive(Clone, Copy, Debug)]
pub struct StepInput {
    /// First node of each wheel's element.
    pub nodes: [usize; 2],
    /// Shape-function weights of each wheel.
    pub n: [[f64; 4]; 2],
    /// Contact forces of the previous step, N.
    pub f: [f64; 2],
}

/// What the contact solve reads from a step: Σ w φ_a·pred for wheels a = 0, 1 (m) and the
/// coupling G_ab = Σ w φ_a γ₁ s φ_b (m/N; G_10 left for the caller, = G_01).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepSums {
    /// Predicted modal rail displacement under each wheel, m.
    pub wpred: [f64; 2],
    /// Modal coupling of the end-of-step forces, m/N.
    pub g: [[f64; 2]; 2],
}

/// The mode shape of state `j` at a wheel whose element starts at `node` with weights `n`:
/// φ = N₀ w_e + N₁ θ_e + N₂ w_{e+1} + N₃ θ_{e+1} (the operations of the loop, in its order).
pub fn shape_at(shapes: &[ShapeBlock], nb: usize, node: usize, n: &[f64; 4], j: usize) -> c64 {
    let (b, l) = (j / LANES, j % LANES);
    let (s0, s1) = (&shapes[node * nb + b], &shapes[(node + 1) * nb + b]);
    c64::new(
        s0.re[0][l] * n[0] + s0.re[1][l] * n[1] + s1.re[0][l] * n[2] + s1.re[1][l] * n[3],
        s0.im[0][l] * n[0] + s0.im[1][l] * n[1] + s1.im[0][l] * n[2] + s1.im[1][l] * n[3],
    )
}

#[inline(always)]
fn mul(a: Lane, b: Lane) -> Lane {
    std::array::from_fn(|l| a[l] * b[l])
}

#[inline(always)]
fn add(a: Lane, b: Lane) -> Lane {
    std::array::from_fn(|l| a[l] + b[l])
}

#[inline(always)]
fn sub(a: Lane, b: Lane) -> Lane {
    std::array::from_fn(|l| a[l] - b[l])
}

#[inline(always)]
fn times(a: Lane, s: f64) -> Lane {
    std::array::from_fn(|l| a[l] * s)
}

/// φ = N₀ w_e + N₁ θ_e + N₂ w_{e+1} + N₃ θ_{e+1} of one block, real and imaginary parts.
#[inline(always)]
fn shape(s0: &ShapeBlock, s1: &ShapeBlock, n: &[f64; 4]) -> (Lane, Lane) {
    let part = |p0: &[Lane; 2], p1: &[Lane; 2]| {
        add(
            add(
                add(times(p0[0], n[0]), times(p0[1], n[1])),
                times(p1[0], n[2]),
            ),
            times(p1[1], n[3]),
        )
    };
    (part(&s0.re, &s1.re), part(&s0.im, &s1.im))
}

/// One pass over the states: the update of the previous step (when `UPD`; else ζ and g are
/// read from the initial values of [`States`]), the predictor, the mode shapes at the new
/// contacts and the sums. `shapes` holds `nb` blocks per rail node. Every operation is a whole
/// block's (what lets it vectorise), each lane's in the order of the complex arithmetic of
/// num_complex, so the results are the bits of the plain loop over states.
#[inline(always)]
fn advance_body<const TWO: bool, const UPD: bool>(
    shapes: &[ShapeBlock],
    c: &Coeffs,
    s: &mut States,
    inp: &StepInput,
) -> StepSums {
    let nb = c.blocks.len();
    let [f0, f1] = inp.f;
    let [node_a, node_b] = inp.nodes;
    let (sa0, sa1) = (
        &shapes[node_a * nb..][..nb],
        &shapes[(node_a + 1) * nb..][..nb],
    );
    let (sb0, sb1) = (
        &shapes[node_b * nb..][..nb],
        &shapes[(node_b + 1) * nb..][..nb],
    );
    let (zeta, g_init) = (&s.zeta[..nb * LANES], &s.g[..nb * LANES]);
    let mut out = StepSums::default();
    for (b, (cb, st)) in c.blocks.iter().zip(s.blocks.iter_mut()).enumerate() {
        // ζ and g: u = φ_0 F_0 + φ_1 F_1, ζ = pred + γ₁s u, g = u s.
        let (zr, zi, gr, gi) = if UPD {
            let (mut ur, mut ui) = (times(st.phi_re[0], f0), times(st.phi_im[0], f0));
            if TWO {
                ur = add(ur, times(st.phi_re[1], f1));
                ui = add(ui, times(st.phi_im[1], f1));
            }
            (
                add(st.pred_re, sub(mul(cb.g1_re, ur), mul(cb.g1_im, ui))),
                add(st.pred_im, add(mul(cb.g1_re, ui), mul(cb.g1_im, ur))),
                sub(mul(ur, cb.sc_re), mul(ui, cb.sc_im)),
                add(mul(ur, cb.sc_im), mul(ui, cb.sc_re)),
            )
        } else {
            let at = |l: usize| b * LANES + l;
            (
                std::array::from_fn(|l| zeta[at(l)].re),
                std::array::from_fn(|l| zeta[at(l)].im),
                std::array::from_fn(|l| g_init[at(l)].re),
                std::array::from_fn(|l| g_init[at(l)].im),
            )
        };
        // Predictor e ζ + γ₀ g.
        let qr = add(
            sub(mul(cb.e_re, zr), mul(cb.e_im, zi)),
            sub(mul(cb.g0_re, gr), mul(cb.g0_im, gi)),
        );
        let qi = add(
            add(mul(cb.e_re, zi), mul(cb.e_im, zr)),
            add(mul(cb.g0_re, gi), mul(cb.g0_im, gr)),
        );
        st.pred_re = qr;
        st.pred_im = qi;
        // Mode shape at wheel 0 and its terms.
        let (ar, ai) = shape(&sa0[b], &sa1[b], &inp.n[0]);
        st.phi_re[0] = ar;
        st.phi_im[0] = ai;
        let t0 = mul(cb.wt, sub(mul(ar, qr), mul(ai, qi)));
        let car = sub(mul(cb.cp_re, ar), mul(cb.cp_im, ai));
        let cai = add(mul(cb.cp_re, ai), mul(cb.cp_im, ar));
        let t1 = sub(mul(car, ar), mul(cai, ai));
        // The sums in state order (the padded states of the last block are left out).
        let live = LANES.min(c.states - b * LANES);
        if TWO {
            let (br, bi) = shape(&sb0[b], &sb1[b], &inp.n[1]);
            st.phi_re[1] = br;
            st.phi_im[1] = bi;
            let t2 = mul(cb.wt, sub(mul(br, qr), mul(bi, qi)));
            let t3 = sub(mul(car, br), mul(cai, bi));
            let cbr = sub(mul(cb.cp_re, br), mul(cb.cp_im, bi));
            let cbi = add(mul(cb.cp_re, bi), mul(cb.cp_im, br));
            let t4 = sub(mul(cbr, br), mul(cbi, bi));
            for l in 0..live {
                out.wpred[0] += t0[l];
                out.g[0][0] += t1[l];
                out.wpred[1] += t2[l];
                out.g[0][1] += t3[l];
                out.g[1][1] += t4[l];
            }
        } else {
            for l in 0..live {
                out.wpred[0] += t0[l];
                out.g[0][0] += t1[l];
            }
        }
    }
    out
}

/// [`advance_body`] compiled for AVX2 (4 doubles a vector instead of SSE2's 2; no FMA, so the
/// same bits).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn advance_avx2<const TWO: bool, const UPD: bool>(
    shapes: &[ShapeBlock],
    c: &Coeffs,
    s: &mut States,
    inp: &StepInput,
) -> StepSums {
    advance_body::<TWO, UPD>(shapes, c, s, inp)
}

/// [`advance_body`] compiled for AVX-512 (a block a register; no FMA: the same bits).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn advance_avx512<const TWO: bool, const UPD: bool>(
    shapes: &[ShapeBlock],
    c: &Coeffs,
    s: &mut States,
    inp: &StepInput,
) -> StepSums {
    advance_body::<TWO, UPD>(shapes, c, s, inp)
}

/// The vector width this CPU runs [`advance`] with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Simd {
    /// The target's baseline (SSE2 on x86-64).
    Baseline,
    /// AVX2.
    Avx2,
    /// AVX-512F.
    Avx512,
}

impl Simd {
    /// The widest this CPU has.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                return Simd::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return Simd::Avx2;
            }
        }
        Simd::Baseline
    }
}

fn advance_as<const TWO: bool, const UPD: bool>(
    shapes: &[ShapeBlock],
    c: &Coeffs,
    s: &mut States,
    inp: &StepInput,
    simd: Simd,
) -> StepSums {
    #[cfg(target_arch = "x86_64")]
    match simd {
        // SAFETY: `simd` comes from `Simd::detect`, which found the feature on this CPU.
        Simd::Avx512 => return unsafe { advance_avx512::<TWO, UPD>(shapes, c, s, inp) },
        // SAFETY: as above.
        Simd::Avx2 => return unsafe { advance_avx2::<TWO, UPD>(shapes, c, s, inp) },
        Simd::Baseline => {}
    }
    let _ = simd;
    advance_body::<TWO, UPD>(shapes, c, s, inp)
}

/// One step's pass over the states (see [`advance_body`]): `two` wheels or one, `update` the
/// states by the previous step's forces (every step after the first).
pub fn advance(
    shapes: &[ShapeBlock],
    c: &Coeffs,
    s: &mut States,
    inp: &StepInput,
    two: bool,
    update: bool,
    simd: Simd,
) -> StepSums {
    match (two, update) {
        (true, true) => advance_as::<true, true>(shapes, c, s, inp, simd),
        (true, false) => advance_as::<true, false>(shapes, c, s, inp, simd),
        (false, true) => advance_as::<false, true>(shapes, c, s, inp, simd),
        (false, false) => advance_as::<false, false>(shapes, c, s, inp, simd),
    }
}
