//! The registry: every claim, in the order of the paper. Adding a claim is
//! adding it to its section's `claims()`.

use super::Claim;

/// Every registered claim.
pub fn all() -> Vec<Box<dyn Claim>> {
    let mut v = super::model::claims();
    v.extend(super::low_a::claims());
    v.extend(super::high_a::claims());
    v.extend(super::small_psi::claims());
    v.extend(super::so3::claims());
    v.extend(super::numerics::claims());
    v.extend(super::equilibria::claims());
    v
}

/// The claim with this id.
pub fn find(id: &str) -> Option<Box<dyn Claim>> {
    all().into_iter().find(|c| c.info().id == id)
}

#[cfg(test)]
mod tests {
    #[test]
    fn ids_are_unique() {
        let all = super::all();
        let mut ids: Vec<&str> = all.iter().map(|c| c.info().id).collect();
        ids.sort_unstable();
        let n = ids.len();
        ids.dedup();
        assert_eq!(ids.len(), n);
    }
}
