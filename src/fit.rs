//! Least-squares fits: the log–log power law of a convergence study, a
//! straight line with the standard error of its slope, and a circle.

/// y ≈ intercept + slope·x by least squares, with the standard error of the
/// slope and the root-mean-square residual.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct LineFit {
    /// Slope.
    pub slope: f64,
    /// Intercept.
    pub intercept: f64,
    /// Standard error of the slope (0 with two points).
    pub slope_stderr: f64,
    /// RMS residual.
    pub residual: f64,
}

/// Fits a line through (xᵢ, yᵢ); `None` with fewer than two distinct x.
pub fn line(x: &[f64], y: &[f64]) -> Option<LineFit> {
    let n = x.len().min(y.len());
    if n < 2 {
        return None;
    }
    let nf = n as f64;
    let mx = x[..n].iter().sum::<f64>() / nf;
    let my = y[..n].iter().sum::<f64>() / nf;
    let sxx: f64 = x[..n].iter().map(|v| (v - mx).powi(2)).sum();
    if !(sxx > 0.0) {
        return None;
    }
    let sxy: f64 = x[..n].iter().zip(&y[..n]).map(|(a, b)| (a - mx) * (b - my)).sum();
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let ss: f64 = x[..n].iter().zip(&y[..n]).map(|(a, b)| (b - intercept - slope * a).powi(2)).sum();
    let residual = (ss / nf).sqrt();
    let slope_stderr = if n > 2 { (ss / (nf - 2.0) / sxx).sqrt() } else { 0.0 };
    Some(LineFit { slope, intercept, slope_stderr, residual })
}

/// error ≈ C·paramᵖ: the fitted order p, constant C and the fit's quality
/// (residual in natural-log units).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PowerFit {
    /// Fitted order p.
    pub order: f64,
    /// Constant C.
    pub constant: f64,
    /// Standard error of p.
    pub order_stderr: f64,
    /// RMS residual of ln(error).
    pub residual: f64,
}

/// Fits error ≈ C·paramᵖ on the points with positive, finite values.
pub fn power_law(param: &[f64], error: &[f64]) -> Option<PowerFit> {
    let (x, y): (Vec<f64>, Vec<f64>) = param
        .iter()
        .zip(error)
        .filter(|(p, e)| **p > 0.0 && **e > 0.0 && p.is_finite() && e.is_finite())
        .map(|(p, e)| (p.ln(), e.ln()))
        .unzip();
    let f = line(&x, &y)?;
    Some(PowerFit { order: f.slope, constant: f.intercept.exp(), order_stderr: f.slope_stderr, residual: f.residual })
}

/// A circle in the plane.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CircleFit {
    /// Centre x.
    pub cx: f64,
    /// Centre y.
    pub cy: f64,
    /// Radius.
    pub r: f64,
    /// RMS of |pᵢ − c| − r.
    pub residual: f64,
}

/// Kåsa's algebraic circle fit: minimises Σ(xᵢ² + yᵢ² + D xᵢ + E yᵢ + F)²,
/// a linear least-squares problem (solved with nalgebra's SVD), exact for
/// points on a circle; the reported residual is the geometric one.
pub fn circle(x: &[f64], y: &[f64]) -> Option<CircleFit> {
    let n = x.len().min(y.len());
    if n < 3 {
        return None;
    }
    // centre the data for conditioning
    let mx = x[..n].iter().sum::<f64>() / n as f64;
    let my = y[..n].iter().sum::<f64>() / n as f64;
    let a = nalgebra::DMatrix::from_fn(n, 3, |i, j| match j {
        0 => x[i] - mx,
        1 => y[i] - my,
        _ => 1.0,
    });
    let b = nalgebra::DVector::from_fn(n, |i, _| -((x[i] - mx).powi(2) + (y[i] - my).powi(2)));
    let sol = a.svd(true, true).solve(&b, 1e-14).ok()?;
    let (d, e, f) = (sol[0], sol[1], sol[2]);
    let cx = -d / 2.0;
    let cy = -e / 2.0;
    let r2 = cx * cx + cy * cy - f;
    if !(r2 > 0.0) {
        return None;
    }
    let r = r2.sqrt();
    let res = (x[..n]
        .iter()
        .zip(&y[..n])
        .map(|(xi, yi)| (((xi - mx) - cx).hypot((yi - my) - cy) - r).powi(2))
        .sum::<f64>()
        / n as f64)
        .sqrt();
    Some(CircleFit { cx: cx + mx, cy: cy + my, r, residual: res })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_law_recovers_order_and_constant() {
        let p: Vec<f64> = (0..6).map(|k| 0.1 / 2f64.powi(k)).collect();
        let e: Vec<f64> = p.iter().map(|x| 3.0 * x * x).collect();
        let f = power_law(&p, &e).unwrap();
        assert!((f.order - 2.0).abs() < 1e-12);
        assert!((f.constant - 3.0).abs() < 1e-10);
        assert!(f.residual < 1e-12);
    }

    #[test]
    fn circle_fit_is_exact_on_a_circle() {
        let (x, y): (Vec<f64>, Vec<f64>) =
            (0..20).map(|k| f64::from(k) * 0.3).map(|t| (1e-3 + 2e-4 * t.cos(), -5e-4 + 2e-4 * t.sin())).unzip();
        let c = circle(&x, &y).unwrap();
        assert!((c.cx - 1e-3).abs() < 1e-15 && (c.cy + 5e-4).abs() < 1e-15, "{c:?}");
        assert!((c.r - 2e-4).abs() < 1e-15);
        assert!(c.residual < 1e-15);
    }
}
