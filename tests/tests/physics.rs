//! The test FMU's dynamics through the C ABI, against the closed-form solution of
//! dx/dt = −k x + u: this proves that parameters of every type reach the model.

use schuler_tests::{Instance, decay, vr};

const K: f64 = 0.7;
const X0: f64 = 2.0;
const U: f64 = 0.5;
const H: f64 = 0.01;
const N: u32 = 500; // to t = 5

/// x(t) = u/k + (x0 − u/k) e^{−kt}.
fn exact(t: f64) -> f64 {
    U / K + (X0 - U / K) * (-K * t).exp()
}

/// Instantiates, sets k, x0, u and the method, initializes; x after every step to t = 5.
fn run(prefix: &str, method: &str, substeps: i32) -> Vec<f64> {
    let inst = Instance::new(&decay(), prefix);
    inst.set_real_ok(vr::K, K);
    inst.set_real_ok(vr::X0, X0);
    inst.set_real_ok(vr::U, U);
    inst.set_string_ok(vr::METHOD, method);
    inst.set_integer_ok(vr::SUBSTEPS, substeps);
    inst.init();
    assert_eq!(inst.real(vr::X), X0);
    let mut xs = Vec::new();
    for i in 0..N {
        inst.step(f64::from(i) * H, H);
        let r = inst.get_real(&[vr::X, vr::DER_X]).unwrap();
        // der_x is the right-hand side at the new point.
        assert_eq!(
            r[1].to_bits(),
            (-K * r[0] + U).to_bits(),
            "der_x at step {i}"
        );
        xs.push(r[0]);
    }
    assert_eq!(inst.integer(vr::STEPS), N as i32);
    xs
}

#[test]
fn the_exact_method_follows_the_closed_form_solution() {
    let xs = run("physics-exact", "exact", 1);
    for (i, &x) in xs.iter().enumerate() {
        let t = (i as f64 + 1.0) * H;
        let want = exact(t);
        // 500 steps of x∞ + (x − x∞)·e^{−kh} accumulate a few hundred ulps at most.
        assert!(
            ((x - want) / want).abs() <= 1e-9,
            "t = {t}: x = {x:e}, exact {want:e}, relative error {:e}",
            (x - want) / want
        );
    }
}

#[test]
fn euler_with_10_substeps_differs_from_exact_by_the_euler_error() {
    let substeps = 10;
    let xs = run("physics-euler", "euler", substeps);
    let dt = H / f64::from(substeps);
    let x_inf = U / K;
    let mut worst: f64 = 0.0;
    for (i, &x) in xs.iter().enumerate() {
        let n = i as i32 + 1;
        let t = f64::from(n) * H;
        // Explicit Euler on a linear ODE has its own closed form: the deviation from x∞ is
        // multiplied by (1 − k dt) per sub-step. Matching it to rounding shows that the
        // Integer "substeps" reached the model (1 sub-step would give (1 − k h)^n instead).
        let euler = x_inf + (X0 - x_inf) * (1.0 - K * dt).powi(n * substeps);
        assert!(
            ((x - euler) / euler).abs() <= 1e-9,
            "t = {t}: x = {x:e}, Euler closed form {euler:e}"
        );
        worst = worst.max(((x - exact(t)) / exact(t)).abs());
    }
    // The Euler global error: (1 − k dt)^m / e^{−k m dt} = exp(−k² dt t / 2 + O(dt²)), so the
    // relative error of (x − x∞) is about k² dt t / 2, 1.2e-3 at t = 5 for dt = 1e-3; weighted
    // by (x − x∞)/x it peaks near t = 1/k at 1.5e-4 relative in x. The band [1e-6, 1e-2] is a
    // factor ≥ 15 away from that on either side, and excludes both an exact step taken instead
    // (rounding, ~1e-15) and gross mistakes (O(1)). It cannot tell 1 sub-step (1.5e-3) from 10:
    // the closed-form check above does that.
    assert!(
        (1e-6..=1e-2).contains(&worst),
        "worst relative deviation of Euler from exact: {worst:e}"
    );
}

#[test]
fn frozen_set_after_initialization_holds_x() {
    let inst = Instance::new(&decay(), "physics-frozen");
    inst.set_real_ok(vr::K, K);
    inst.set_real_ok(vr::X0, X0);
    inst.set_real_ok(vr::U, U);
    inst.init();
    let mut t = 0.0;
    let mut step = |inst: &Instance| {
        inst.step(t, H);
        t += H;
    };
    for _ in 0..10 {
        step(&inst);
    }
    inst.set_boolean_ok(vr::FROZEN, true);
    let held = inst.real(vr::X);
    for i in 0..50 {
        step(&inst);
        assert_eq!(
            inst.real(vr::X).to_bits(),
            held.to_bits(),
            "x moved at frozen step {i}"
        );
    }
    assert_eq!(inst.integer(vr::STEPS), 60, "frozen steps still count");
    inst.set_boolean_ok(vr::FROZEN, false);
    step(&inst);
    let x = inst.real(vr::X);
    let want = U / K + (held - U / K) * (-K * H).exp();
    assert!(
        x != held && ((x - want) / want).abs() <= 1e-12,
        "x = {x}, want {want}"
    );
}

/// Continuity at k → 0: for k h ≪ 1 the step must tend to x + u h (the k = 0 branch).
/// `u/k + (x − u/k)·e^{−kh}` cancels two numbers of size u/k instead: already at k = 1e-6
/// (h = 0.01) x(h) is off by 6e-9 relative, and at k = 1e-20 it is 0 instead of h.
#[test]
fn a_tiny_k_loses_no_precision() {
    for k in [1e-6, 1e-10, 1e-20] {
        let inst = Instance::new(&decay(), "physics-tiny-k");
        inst.set_real_ok(vr::K, k);
        inst.set_real_ok(vr::X0, 0.0);
        inst.set_real_ok(vr::U, 1.0);
        inst.init();
        inst.step(0.0, H);
        // x(h) = u (1 − e^{−kh}) / k = −u·expm1(−kh)/k, computed without cancellation.
        let want = -(-k * H).exp_m1() / k;
        let x = inst.real(vr::X);
        assert!(
            ((x - want) / want).abs() <= 1e-12,
            "k = {k:e}: x(h) = {x:e}, want {want:e} (relative error {:e})",
            (x - want) / want
        );
    }
}
