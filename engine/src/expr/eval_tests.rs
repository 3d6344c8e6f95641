//! Values (against formulas written directly in `f64`) and AD derivatives (against central
//! finite differences).

use crate::expr::Expression;
use num_dual::Dual64;

fn eval(text: &str, args: &[&[f64]]) -> Vec<f64> {
    let e = Expression::parse(text).unwrap();
    let lens: Vec<usize> = args.iter().map(|a| a.len()).collect();
    let mut out = vec![0.0; e.result_len(&lens).unwrap()];
    e.evaluate(args, &mut out);
    out
}

fn scalar(text: &str, args: &[&[f64]]) -> f64 {
    let out = eval(text, args);
    assert_eq!(out.len(), 1, "`{text}` is not scalar");
    out[0]
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!(
        (got - want).abs() <= 1e-12 * (1.0 + want.abs()),
        "{what}: got {got}, want {want}"
    );
}

#[test]
fn sellar() {
    let (x, z, y1, y2) = (1.0f64, [5.0f64, 2.0], 25.58830237f64, 12.05848815f64);
    let obj = scalar(
        "obj = x**2 + z[1] + y1 + exp(-y2)",
        &[&[x], &z, &[y1], &[y2]],
    );
    assert_close(obj, x * x + z[1] + y1 + (-y2).exp(), "obj");
    let d1 = scalar("y1 = z[0]**2 + z[1] + x - 0.2*y2", &[&z, &[x], &[y2]]);
    assert_close(d1, z[0] * z[0] + z[1] + x - 0.2 * y2, "y1");
    let d2 = scalar("y2 = sqrt(y1) + z[0] + z[1]", &[&[y1], &z]);
    assert_close(d2, y1.sqrt() + z[0] + z[1], "y2");
    assert_close(scalar("c1 = 3.16 - y1", &[&[y1]]), 3.16 - y1, "c1");
}

#[test]
fn precedence_and_associativity() {
    let cases = [
        ("y = -2^2", -4.0),
        ("y = -2**2", -4.0),
        ("y = 2^3^2", 512.0),
        ("y = 1-2-3", -4.0),
        ("y = 8/4/2", 1.0),
        ("y = 2^-1", 0.5),
        ("y = 2**-2**2", 1.0 / 16.0),
        ("y = 2*3+4*5", 26.0),
        ("y = (1+2)*3", 9.0),
        ("y = +-+2", -2.0),
        ("y = 2.5E+4 * 1e-3", 25.0),
        ("y = -(2)^2", -4.0),
        ("y = (-2)^2", 4.0),
    ];
    for (text, want) in cases {
        assert_eq!(scalar(text, &[]), want, "{text}");
    }
    // The same shapes with inputs, so the run-time instructions are exercised too.
    assert_eq!(scalar("y = -a^b", &[&[2.0], &[2.0]]), -4.0);
    assert_eq!(scalar("y = a^b^c", &[&[2.0], &[3.0], &[2.0]]), 512.0);
    assert_eq!(scalar("y = a-b-c", &[&[1.0], &[2.0], &[3.0]]), -4.0);
    assert_eq!(scalar("y = a/b/c", &[&[8.0], &[4.0], &[2.0]]), 1.0);
    assert_eq!(scalar("y = -x^2", &[&[3.0]]), -9.0);
    assert_eq!(scalar("y = a^-b", &[&[2.0], &[1.0]]), 0.5);
    assert_eq!(scalar("y = a^n", &[&[-2.0], &[3.0]]), -8.0);
}

#[test]
fn constants_and_functions() {
    let (x, w) = (0.37f64, -1.2f64);
    let (xs, ws) = ([x], [w]);
    let cases: [(&str, f64); 18] = [
        ("y = exp(x)", x.exp()),
        ("y = log(x)", x.ln()),
        ("y = log10(x)", x.log10()),
        ("y = sqrt(x)", x.sqrt()),
        ("y = sin(x)", x.sin()),
        ("y = cos(x)", x.cos()),
        ("y = tan(x)", x.tan()),
        ("y = asin(x)", x.asin()),
        ("y = acos(x)", x.acos()),
        ("y = atan(x)", x.atan()),
        ("y = atan2(x, w)", x.atan2(w)),
        ("y = sinh(x)", x.sinh()),
        ("y = cosh(x)", x.cosh()),
        ("y = tanh(x)", x.tanh()),
        ("y = abs(w) + 0*x", w.abs()),
        ("y = pi*x", std::f64::consts::PI * x),
        ("y = e^x", std::f64::consts::E.powf(x)),
        ("y = x^1.5 + x^3", x.powf(1.5) + x.powi(3)),
    ];
    for (text, want) in cases {
        let e = Expression::parse(text).unwrap();
        let args: Vec<&[f64]> = (e.inputs().iter())
            .map(|n| if n == "x" { &xs[..] } else { &ws[..] })
            .collect();
        let mut out = [0.0];
        e.evaluate(&args, &mut out);
        assert_close(out[0], want, text);
    }
}

#[test]
fn broadcasting_scalars_over_vectors() {
    let v = [1.0, 2.0, 3.0];
    assert_eq!(eval("y = a*v + 1", &[&[2.0], &v]), [3.0, 5.0, 7.0]);
    assert_eq!(eval("y = v - w", &[&v, &[0.5, 1.0, 4.0]]), [0.5, 1.0, -1.0]);
    assert_eq!(eval("y = 2^v", &[&v]), [2.0, 4.0, 8.0]);
    assert_eq!(eval("y = 10", &[]), [10.0]);
}

#[test]
fn indexing_is_zero_based() {
    let z = [1.0, 2.0, 3.0];
    assert_eq!(eval("y = z[0] - z[2]*v", &[&z, &[1.0, 2.0]]), [-2.0, -5.0]);
    assert_eq!(scalar("y = z[1]", &[&z]), 2.0);
}

#[test]
fn sum_reduces_a_vector() {
    let v = [1.0, 2.0, 3.0];
    assert_eq!(scalar("y = sum(v^2)", &[&v]), 14.0);
    assert_eq!(
        eval("y = v / sum(v)", &[&v]),
        [1.0 / 6.0, 2.0 / 6.0, 3.0 / 6.0]
    );
    assert_eq!(scalar("y = sum(v * w) + s", &[&v, &[1.0], &[0.5]]), 6.5);
    assert_eq!(scalar("y = sum(v * sum(w))", &[&v, &[1.0, 2.0]]), 18.0);
}

#[test]
fn min_and_max_of_three() {
    let args: [&[f64]; 3] = [&[3.0], &[-1.0], &[2.0]];
    assert_eq!(scalar("y = min(a, b, c)", &args), -1.0);
    assert_eq!(scalar("y = max(a, b, c)", &args), 3.0);
    let got = eval("y = min(v, 2, w)", &[&[1.0, 5.0, 3.0], &[4.0, 4.0, 0.0]]);
    assert_eq!(got, [1.0, 2.0, 0.0]);
}

#[test]
fn bad_values_do_not_panic() {
    let text = "y = 1/x + log(x) + sqrt(x - 1) + x^-1 + 0^x + asin(2 + x) + a^b + log(a)";
    let e = Expression::parse(text).unwrap();
    for (x, a, b) in [
        (0.0, -2.0, 0.5),
        (-1.0, 0.0, -1.0),
        (f64::NAN, f64::INFINITY, 0.0),
    ] {
        let mut out = [0.0];
        e.evaluate(&[&[x], &[a], &[b]], &mut out);
        assert!(!out[0].is_finite());
        let mut dual = [Dual64::from_re(0.0)];
        let d = |v: f64| [Dual64::new(v, 1.0)];
        e.evaluate(&[&d(x), &d(a), &d(b)], &mut dual);
        assert!(!dual[0].re.is_finite());
    }
}

/// Checks every AD partial of `text` against central differences (h = 1e-6, rel tol 1e-6).
fn check_derivatives(text: &str, args: &[&[f64]]) {
    let e = Expression::parse(text).unwrap();
    let lens: Vec<usize> = args.iter().map(|a| a.len()).collect();
    let n = e.result_len(&lens).unwrap();
    let f = |args: &[Vec<f64>]| {
        let refs: Vec<&[f64]> = args.iter().map(Vec::as_slice).collect();
        let mut out = vec![0.0; n];
        e.evaluate(&refs, &mut out);
        out
    };
    let base: Vec<Vec<f64>> = args.iter().map(|a| a.to_vec()).collect();
    let values = f(&base);
    let h = 1e-6;
    for k in 0..args.len() {
        for j in 0..args[k].len() {
            let seeded: Vec<Vec<Dual64>> = (base.iter().enumerate())
                .map(|(kk, a)| {
                    (a.iter().enumerate())
                        .map(|(jj, &v)| Dual64::new(v, if (kk, jj) == (k, j) { 1.0 } else { 0.0 }))
                        .collect()
                })
                .collect();
            let refs: Vec<&[Dual64]> = seeded.iter().map(Vec::as_slice).collect();
            let mut ad = vec![Dual64::from_re(0.0); n];
            e.evaluate(&refs, &mut ad);
            let (mut plus, mut minus) = (base.clone(), base.clone());
            plus[k][j] += h;
            minus[k][j] -= h;
            let (fp, fm) = (f(&plus), f(&minus));
            for i in 0..n {
                let (re, v) = (ad[i].re, values[i]);
                assert!(
                    (re - v).abs() <= 1e-14 * v.abs(),
                    "`{text}` value {i}: {re} vs {v}"
                );
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                assert!(
                    (ad[i].eps - fd).abs() <= 1e-6 * (1.0 + fd.abs()),
                    "`{text}`: d out[{i}] / d {}[{j}]: AD {} vs FD {fd}",
                    e.inputs()[k],
                    ad[i].eps
                );
            }
        }
    }
}

#[test]
fn derivatives_match_finite_differences() {
    let sellar = "obj = x**2 + z[1] + y1 + exp(-y2)";
    check_derivatives(
        sellar,
        &[&[1.0], &[5.0, 2.0], &[25.58830237], &[12.05848815]],
    );
    check_derivatives("y = x^3 - 2*x^2 + x^-2 + x**2.0", &[&[-1.3]]);
    check_derivatives("y = abs(x) * w + abs(x - w)", &[&[-0.7], &[1.9]]);
    check_derivatives("y = x^2.5 + x^0.5 + 2^x + x^w", &[&[1.7], &[0.3]]);
    check_derivatives(
        "y = exp(-x)*sin(x)/(1 + x^2) + log(x) + log10(x) + sqrt(x) - cos(x)",
        &[&[0.8]],
    );
    check_derivatives(
        "y = tan(x) + asin(x/2) + acos(x/3) + atan(x) + atan2(x, w) + sinh(x) + cosh(x) \
         + tanh(x)",
        &[&[0.6], &[-1.4]],
    );
    check_derivatives(
        "y = max(a, b, 2*c) + min(a, b, c)",
        &[&[0.5], &[1.5], &[0.4]],
    );
    check_derivatives(
        "y = v^2 * s + sum(v*w) + z[1]/v - pi*e",
        &[&[1.0, 2.0, 3.0], &[1.5], &[0.5, -1.0, 2.0], &[4.0, 5.0]],
    );
}

#[test]
fn integer_powers_differentiate_at_zero_and_negative_bases() {
    let e = Expression::parse("y = x^2 + x^3.0 + x**1").unwrap();
    let mut out = [Dual64::from_re(0.0)];
    e.evaluate(&[&[Dual64::new(0.0, 1.0)]], &mut out);
    assert_eq!((out[0].re, out[0].eps), (0.0, 1.0));
    e.evaluate(&[&[Dual64::new(-2.0, 1.0)]], &mut out);
    assert_eq!(
        (out[0].re, out[0].eps),
        (4.0 - 8.0 - 2.0, -4.0 + 12.0 + 1.0)
    );
    // A variable integer-valued exponent on a negative base is still real.
    let e = Expression::parse("y = a^n").unwrap();
    let mut out = [Dual64::from_re(0.0)];
    e.evaluate(
        &[&[Dual64::new(-2.0, 1.0)], &[Dual64::from_re(3.0)]],
        &mut out,
    );
    assert_eq!(out[0].re, -8.0);
    assert!((out[0].eps - 12.0).abs() < 1e-12, "{}", out[0].eps);
}
