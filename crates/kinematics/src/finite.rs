//! The one rule every module applies to its output: no NaN, no infinity in an `Ok`.
//!
//! Finite inputs can still give a result that `f64` cannot represent: a sum of two link
//! vectors near `f64::MAX` (a pivot `B_0 − W − Z`, a triad joint `A_0 + Z_1 + Z_2`, a ground
//! link `W + Z − U`) overflows to infinity. Every public module passes its result through
//! [`representable`] before returning it, so such a result becomes
//! `Err(ModuleError::InvalidInput(..))` ("input magnitudes too large") instead of an `Ok`
//! holding infinities.

use crate::complex::{Complex, is_finite};
use crate::error::{ModuleError, Outcome, RejectedRoot};

/// A result whose numbers can all be checked for finiteness.
pub(crate) trait AllFinite {
    /// `true` when every number held is finite.
    fn all_finite(&self) -> bool;
}

impl AllFinite for f64 {
    fn all_finite(&self) -> bool {
        self.is_finite()
    }
}

impl AllFinite for Complex {
    fn all_finite(&self) -> bool {
        is_finite(*self)
    }
}

impl<T: AllFinite> AllFinite for [T] {
    fn all_finite(&self) -> bool {
        self.iter().all(AllFinite::all_finite)
    }
}

impl<T: AllFinite, const N: usize> AllFinite for [T; N] {
    fn all_finite(&self) -> bool {
        self[..].all_finite()
    }
}

impl<T: AllFinite> AllFinite for Vec<T> {
    fn all_finite(&self) -> bool {
        self[..].all_finite()
    }
}

impl AllFinite for RejectedRoot {
    fn all_finite(&self) -> bool {
        self.rotations.all_finite()
    }
}

impl<T: AllFinite> AllFinite for Outcome<T> {
    fn all_finite(&self) -> bool {
        self.solutions.all_finite() && self.rejected.all_finite()
    }
}

/// The error for a result that overflows `f64` although every input is finite.
pub(crate) fn not_representable() -> ModuleError {
    ModuleError::InvalidInput(
        "input magnitudes too large: the result is not representable in f64 (overflow)".into(),
    )
}

/// `Ok(value)` when every number in it is finite, else [`not_representable`].
pub(crate) fn representable<T: AllFinite>(value: T) -> Result<T, ModuleError> {
    if value.all_finite() {
        Ok(value)
    } else {
        Err(not_representable())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overflowing_results_are_rejected() {
        // Guards the shared output rule: any non-finite number makes the whole result an
        // `InvalidInput` error, a finite one passes unchanged.
        let ok = [Complex::new(1.0, 0.0), Complex::new(-1.0, 1.0)];
        assert_eq!(representable(ok), Ok(ok));
        let bad = [Complex::new(1.0, 0.0), Complex::new(f64::INFINITY, 0.0)];
        assert!(matches!(
            representable(bad),
            Err(ModuleError::InvalidInput(_))
        ));
        let out = Outcome::<Complex> {
            solutions: vec![],
            rejected: vec![RejectedRoot {
                rotations: vec![f64::NAN],
                reason: crate::error::Rejection::Trivial,
            }],
        };
        assert!(representable(out).is_err());
    }
}
