//! Multi-blade coordinates (MBC) and the blade sets of the two modes (DESIGN.md 3.3).
//!
//! Coordinates of an N-bladed rotor, in this order:
//! `b = [beta0, beta1s, beta1c, beta2s, beta2c, ..., (betad if N even)]`, so that a blade at
//! azimuth psi has `beta(psi) = beta0 + beta1s sin psi + beta1c cos psi + ...`.
//!
//! A mode supplies K blade azimuths and a load scale:
//! - real blades (N_V = 0): K = N, psi_k = psi_r + 2 pi (k-1)/N, scale 1;
//! - virtual blades (N_V >= N): K = N_V, psi_k = 2 pi (k-1)/N_V (fixed), scale N/N_V.
//!
//! Row k of M is m(psi_k) = [1, sin psi_k, cos psi_k, ..., d_k], with d_k = (-1)^(k-1) for real
//! blades and cos(N psi_k / 2) for virtual blades; the differential column has zero azimuth
//! derivatives in both modes.

use nalgebra::DMatrix;
use std::f64::consts::TAU;

/// Which blades the rotor model evaluates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BladeMode {
    /// The N real blades at psi_r(t) + 2 pi (k-1)/N ("base model"; time-periodic).
    Real,
    /// N_V >= N virtual blades at fixed azimuths, loads scaled by N/N_V (time-invariant).
    Virtual(usize),
}

impl BladeMode {
    /// The FMU convention: 0 = real blades, otherwise the number of virtual blades.
    pub fn from_n_v(n_v: usize) -> BladeMode {
        if n_v == 0 {
            BladeMode::Real
        } else {
            BladeMode::Virtual(n_v)
        }
    }

    /// The FMU number: 0 for real blades.
    pub fn n_v(self) -> usize {
        match self {
            BladeMode::Real => 0,
            BladeMode::Virtual(n) => n,
        }
    }
}

/// Largest number of virtual blades (the cost of f grows linearly with it).
pub const MAX_VIRTUAL_BLADES: usize = 360;

/// Error for a blade count that leaves the multi-blade map rank-deficient, or too many
/// virtual blades.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BladeModeError {
    pub blades: usize,
    pub n_v: usize,
}

impl std::fmt::Display for BladeModeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.n_v > MAX_VIRTUAL_BLADES {
            return write!(
                f,
                "N_V = {} is invalid: at most {MAX_VIRTUAL_BLADES} virtual blades",
                self.n_v
            );
        }
        write!(
            f,
            "N_V = {} is invalid for a {}-bladed rotor: use 0 (real blades) or N_V >= {} \
             (fewer virtual blades than real ones cannot represent the {} multi-blade coordinates)",
            self.n_v, self.blades, self.blades, self.blades
        )
    }
}

impl std::error::Error for BladeModeError {}

/// Number of multi-blade columns that carry a harmonic (excluding coning and differential).
fn harmonic_count(n: usize) -> usize {
    (n - 1) / 2
}

/// One row of M and its first and second azimuth derivatives, written into the slices.
/// `differential` is the value of the differential column (only used when N is even).
pub fn mbc_row(
    n: usize,
    psi: f64,
    differential: f64,
    m: &mut [f64],
    dm: &mut [f64],
    ddm: &mut [f64],
) {
    m[0] = 1.0;
    dm[0] = 0.0;
    ddm[0] = 0.0;
    for j in 1..=harmonic_count(n) {
        let jf = j as f64;
        let (s, c) = (jf * psi).sin_cos();
        let is = 2 * j - 1;
        let ic = 2 * j;
        m[is] = s;
        m[ic] = c;
        dm[is] = jf * c;
        dm[ic] = -jf * s;
        ddm[is] = -jf * jf * s;
        ddm[ic] = -jf * jf * c;
    }
    if n.is_multiple_of(2) {
        m[n - 1] = differential;
        dm[n - 1] = 0.0;
        ddm[n - 1] = 0.0;
    }
}

/// The K blade azimuths with their maps: M (K x N), dM/dpsi, d2M/dpsi2, and M+ (N x K).
#[derive(Debug, Clone)]
pub struct BladeSet {
    /// Blade azimuths psi_k, rad.
    pub azimuths: Vec<f64>,
    pub m: DMatrix<f64>,
    pub dm: DMatrix<f64>,
    pub ddm: DMatrix<f64>,
    /// Pseudo-inverse (M^T M)^-1 M^T.
    pub m_pinv: DMatrix<f64>,
    /// Scale applied to hub loads: 1 for real blades, N/N_V for virtual ones.
    pub load_scale: f64,
}

impl BladeSet {
    /// The fixed blade set of the virtual-blade mode.
    pub fn virtual_blades(n: usize, n_v: usize) -> Result<BladeSet, BladeModeError> {
        if n_v < n || n < 2 || n_v > MAX_VIRTUAL_BLADES {
            return Err(BladeModeError { blades: n, n_v });
        }
        let azimuths: Vec<f64> = (0..n_v).map(|k| TAU * k as f64 / n_v as f64).collect();
        let differential: Vec<f64> = azimuths
            .iter()
            .map(|&p| (0.5 * n as f64 * p).cos())
            .collect();
        let mut set = Self::build(n, &azimuths, &differential, n as f64 / n_v as f64);
        let mtm = set.m.transpose() * &set.m;
        let chol = mtm.cholesky().ok_or(BladeModeError { blades: n, n_v })?;
        set.m_pinv = chol.solve(&set.m.transpose());
        Ok(set)
    }

    /// The blade set of the real blades at rotor azimuth `psi_r` (blade 1 at psi_r).
    pub fn real_blades(n: usize, psi_r: f64) -> BladeSet {
        let azimuths: Vec<f64> = (0..n).map(|k| psi_r + TAU * k as f64 / n as f64).collect();
        let differential: Vec<f64> = (0..n)
            .map(|k| if k % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        let mut set = Self::build(n, &azimuths, &differential, 1.0);
        // Equally spaced real blades: M^-1 = (1/N) diag(1, 2, ..., 2, 1) M^T exactly.
        let mut pinv = set.m.transpose();
        for i in 0..n {
            let weight = if i == 0 || (n.is_multiple_of(2) && i == n - 1) {
                1.0
            } else {
                2.0
            };
            pinv.row_mut(i).scale_mut(weight / n as f64);
        }
        set.m_pinv = pinv;
        set
    }

    fn build(n: usize, azimuths: &[f64], differential: &[f64], load_scale: f64) -> BladeSet {
        let k = azimuths.len();
        let mut m = DMatrix::zeros(k, n);
        let mut dm = DMatrix::zeros(k, n);
        let mut ddm = DMatrix::zeros(k, n);
        let (mut r, mut dr, mut ddr) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for (i, (&psi, &d)) in azimuths.iter().zip(differential).enumerate() {
            mbc_row(n, psi, d, &mut r, &mut dr, &mut ddr);
            for j in 0..n {
                m[(i, j)] = r[j];
                dm[(i, j)] = dr[j];
                ddm[(i, j)] = ddr[j];
            }
        }
        BladeSet {
            azimuths: azimuths.to_vec(),
            m,
            dm,
            ddm,
            m_pinv: DMatrix::zeros(n, k),
            load_scale,
        }
    }
}

/// Names of the multi-blade coordinates, e.g. `["beta0", "beta1s", "beta1c", "betad"]` for N = 4.
pub fn coordinate_names(n: usize) -> Vec<String> {
    let mut names = vec!["beta0".to_string()];
    for j in 1..=harmonic_count(n) {
        names.push(format!("beta{j}s"));
        names.push(format!("beta{j}c"));
    }
    if n.is_multiple_of(2) {
        names.push("betad".to_string());
    }
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn too_many_virtual_blades_is_an_error_not_an_allocation() {
        assert!(BladeSet::virtual_blades(4, MAX_VIRTUAL_BLADES).is_ok());
        let e = BladeSet::virtual_blades(4, usize::MAX).unwrap_err();
        assert!(e.to_string().contains("at most 360 virtual blades"), "{e}");
    }

    fn identity_error(set: &BladeSet) -> f64 {
        let n = set.m.ncols();
        (&set.m_pinv * &set.m - DMatrix::<f64>::identity(n, n))
            .abs()
            .max()
    }

    #[test]
    fn pseudo_inverse_is_left_inverse_for_all_blade_counts() {
        for n in 2..=7 {
            for n_v in [n, n + 1, 2 * n, 3 * n] {
                let set = BladeSet::virtual_blades(n, n_v).unwrap();
                assert_eq!(set.m.shape(), (n_v, n));
                let err = identity_error(&set);
                assert!(err < 1e-12, "N={n} N_V={n_v}: |M+ M - I| = {err}");
            }
            for psi_r in [0.0, 0.3, 2.0] {
                let err = identity_error(&BladeSet::real_blades(n, psi_r));
                assert!(err < 1e-12, "real N={n} psi_r={psi_r}: {err}");
            }
        }
    }

    #[test]
    fn equally_spaced_pseudo_inverse_has_the_paper_form() {
        // (1/N_V) [1, 2 sin, 2 cos, ...]^T for the harmonic rows.
        let (n, n_v) = (5, 10);
        let set = BladeSet::virtual_blades(n, n_v).unwrap();
        for k in 0..n_v {
            let psi = set.azimuths[k];
            assert!((set.m_pinv[(0, k)] - 1.0 / n_v as f64).abs() < 1e-14);
            assert!((set.m_pinv[(1, k)] - 2.0 * psi.sin() / n_v as f64).abs() < 1e-14);
            assert!((set.m_pinv[(4, k)] - 2.0 * (2.0 * psi).cos() / n_v as f64).abs() < 1e-14);
        }
    }

    #[test]
    fn fewer_virtual_than_real_blades_is_rejected() {
        for n in 2..=7 {
            for n_v in 1..n {
                let err = BladeSet::virtual_blades(n, n_v).unwrap_err();
                let text = err.to_string();
                assert!(
                    text.contains(&format!("N_V = {n_v}")) && text.contains(&format!(">= {n}")),
                    "{text}"
                );
            }
        }
    }

    #[test]
    fn equal_count_matches_real_blades_at_zero_azimuth() {
        for n in 2..=7 {
            let v = BladeSet::virtual_blades(n, n).unwrap();
            let r = BladeSet::real_blades(n, 0.0);
            assert!((&v.m - &r.m).abs().max() < 1e-14);
            assert!((&v.m_pinv - &r.m_pinv).abs().max() < 1e-12);
        }
    }

    #[test]
    fn derivative_columns_are_azimuth_derivatives() {
        let n = 7;
        let h = 1e-6;
        let (mut a, mut da, mut dda) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut p, mut q, mut rr) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        mbc_row(n, 0.7 + h, 0.0, &mut p, &mut q, &mut rr);
        let (mut mm, mut mq, mut mr) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        mbc_row(n, 0.7 - h, 0.0, &mut mm, &mut mq, &mut mr);
        mbc_row(n, 0.7, 0.0, &mut a, &mut da, &mut dda);
        for j in 0..n {
            assert!(((p[j] - mm[j]) / (2.0 * h) - da[j]).abs() < 1e-8);
            assert!(((q[j] - mq[j]) / (2.0 * h) - dda[j]).abs() < 1e-8);
        }
    }

    #[test]
    fn names() {
        assert_eq!(coordinate_names(4), ["beta0", "beta1s", "beta1c", "betad"]);
        assert_eq!(
            coordinate_names(5),
            ["beta0", "beta1s", "beta1c", "beta2s", "beta2c"]
        );
        assert_eq!(coordinate_names(2), ["beta0", "betad"]);
    }
}
