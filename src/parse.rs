//! Parsing of the numbers and matrices given on the command line, in the
//! library so that it is fuzzed and property-tested (`fuzz/`,
//! `tests/hostile_input.rs`). Every function returns a typed error, never
//! panics.

use crate::dynamics::{Params, quat_to_rotation};
use crate::error::ParamError;
use crate::linalg::Mat3;
use crate::real::Real;

/// A bad command-line value.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ParseError {
    /// Not a finite decimal number.
    #[error("{what} {text:?} is not a finite number")]
    Number {
        /// Which argument.
        what: String,
        /// As given.
        text: String,
    },
    /// A number outside its range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// A rotation that is not one.
    #[error("{0}")]
    Rotation(String),
}

/// A finite decimal at `bits`.
pub fn number<R: Real>(what: &str, text: &str, bits: u32) -> Result<R, ParseError> {
    if text.len() > 4096 {
        return Err(ParseError::Number { what: what.into(), text: format!("{}…", &text[..text.char_indices().nth(40).map_or(text.len(), |c| c.0)]) });
    }
    R::parse_decimal(text, bits).ok_or_else(|| ParseError::Number { what: what.into(), text: text.into() })
}

/// (a, ψ) from decimals at `bits`, validated.
pub fn params<R: Real>(a: &str, psi: &str, bits: u32) -> Result<Params<R>, ParseError> {
    let pa = number::<R>("--a", a, bits)?;
    let pp = number::<R>("--psi", psi, bits)?;
    Ok(Params::new(pa, pp)?)
}

/// An initial rotation: 4 numbers (a quaternion q₁, q₂, q₃, q₄ with q₄ the
/// scalar part; normalised) or 9 (a rotation matrix, row-major; must be
/// orthogonal with determinant 1 to 10⁻⁶), separated by commas or spaces.
pub fn rotation<R: Real>(text: &str, bits: u32) -> Result<Mat3<R>, ParseError> {
    let vals: Vec<R> = text
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .take(10)
        .map(|s| number::<R>("--q0", s, bits))
        .collect::<Result<_, _>>()?;
    match vals.len() {
        4 => {
            let scale = vals.iter().fold(R::from_f64(0.0, bits), |m, x| m.max_of(x.abs()));
            if !(scale > R::from_f64(0.0, bits)) {
                return Err(ParseError::Rotation("--q0: the quaternion is zero".into()));
            }
            let q: Vec<R> = vals.iter().map(|x| x.clone() / &scale).collect();
            Ok(quat_to_rotation(&q))
        }
        9 => {
            let m = Mat3([
                [vals[0].clone(), vals[1].clone(), vals[2].clone()],
                [vals[3].clone(), vals[4].clone(), vals[5].clone()],
                [vals[6].clone(), vals[7].clone(), vals[8].clone()],
            ]);
            let defect = m.orthogonality_defect().to_f64();
            let det = m.det().to_f64();
            if !(defect < 1e-6 && (det - 1.0).abs() < 1e-6) {
                return Err(ParseError::Rotation(format!("--q0 is not a rotation (‖QᵀQ − I‖ = {defect:.1e}, det = {det:.6})")));
            }
            Ok(m)
        }
        n => Err(ParseError::Rotation(format!("--q0 needs 4 (a quaternion) or 9 (a rotation, row-major) numbers, got {n}"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_and_numbers() {
        assert!(rotation::<f64>("0,0,0,1", 53).unwrap().sub(&Mat3::identity(53)).max_abs() < 1e-15);
        assert!(rotation::<f64>("1e-300,0,0,0", 53).is_ok());
        assert!(rotation::<f64>("0,0,0,0", 53).is_err());
        assert!(rotation::<f64>("1 0 0 0 1 0 0 0 1", 53).is_ok());
        assert!(rotation::<f64>("2 0 0 0 1 0 0 0 1", 53).is_err());
        assert!(rotation::<f64>("1,2,3", 53).is_err());
        assert!(number::<f64>("--a", "1e400", 53).is_err());
        assert!(params::<f64>("0.1", "3.5", 53).is_err());
    }
}
