//! The stability notes of `LimitCycle::stability_note`, in a leaf module: the methods write
//! them and `outcome` reads them back (a sweep shard, docs/cluster.md), so they belong to
//! neither.

/// Why the stability label of a paper cycle is what it is.
pub const PAPER_STABILITY_NOTE: &str = "paper 3-DOF, frozen G and Omega: F'(A) = -P_0/2 (stable iff P_0 > 0)";

/// The stability note of an HB1 cycle at a fold (singular amplitude-equation Jacobian).
pub const HB1_FOLD_NOTE: &str = "HB1: amplitude-equation Jacobian singular (fold of cycles): stability undetermined (growth rate NaN), labelled unstable";

/// Why the HB1 stability label is what it is.
pub const HB1_STABILITY_NOTE: &str =
    "HB1 amplitude equation: F'(A) = A dsigma/dA of the equivalent-linear eigenvalue (stable iff < 0)";

/// The 1-DOF closed form's note.
pub(crate) const CLOSED_FORM_NOTE: &str = "1-DOF Eq. 9: F'(A) = -L_p0/2 (stable iff < 0)";
/// The 1-DOF averaging's note.
pub(crate) const AVERAGING_NOTE: &str = "1-DOF first-order averaging: sign of F'(A) (stable iff < 0)";

/// Every note a method writes.
pub(crate) const ALL: [&str; 5] = [
    PAPER_STABILITY_NOTE,
    HB1_STABILITY_NOTE,
    HB1_FOLD_NOTE,
    CLOSED_FORM_NOTE,
    AVERAGING_NOTE,
];
