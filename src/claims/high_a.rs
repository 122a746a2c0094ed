//! Claims of this part of the paper (being written).

use super::Claim;

/// All claims of this module.
pub fn claims() -> Vec<Box<dyn Claim>> {
    Vec::new()
}
