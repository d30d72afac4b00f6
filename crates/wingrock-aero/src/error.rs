//! The crate's one error type.

use thiserror::Error;
use wingrock_model::ModelError;

/// Everything that can go wrong between a planform description and a derivative set.
///
/// Input errors name the field, the offending value and what was expected; numerical errors
/// carry the quantity that failed (pivot size, residual, matrix shape).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum AeroError {
    /// A scalar input is NaN, infinite, or outside its physical domain.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidInput {
        /// Name of the input (as a flight dynamicist would write it, e.g. `root_chord`).
        field: &'static str,
        /// The value received.
        value: f64,
        /// The admissible domain, in words.
        expected: &'static str,
    },

    /// A count (strips, chordwise panels) is zero.
    #[error("invalid {field} = 0: expected at least 1")]
    ZeroCount {
        /// Name of the count.
        field: &'static str,
    },

    /// The lattice would be too large to assemble densely.
    #[error("{field} = {value} is above the limit of {limit} (the dense influence matrix would not fit in memory)")]
    TooManyPanels {
        /// Name of the count.
        field: &'static str,
        /// The value requested.
        value: usize,
        /// The stated limit.
        limit: usize,
    },

    /// Fewer spanwise strips than planform segments between break points.
    #[error(
        "n_span = {n_span} is below the {segments} spanwise segments between planform break points: expected at least one strip per segment"
    )]
    TooFewStrips {
        /// Strips requested per semispan.
        n_span: usize,
        /// Number of segments between break points.
        segments: usize,
    },

    /// An edge polyline is malformed (too few points, not starting on the centreline,
    /// spanwise stations not increasing, leading and trailing edge ending at different tips).
    #[error("invalid {edge} point {index} (x = {x}, y = {y}): {reason}")]
    BadOutline {
        /// `leading_edge` or `trailing_edge`.
        edge: &'static str,
        /// Index of the point in its polyline.
        index: usize,
        /// Chordwise station of the point.
        x: f64,
        /// Spanwise station of the point.
        y: f64,
        /// What is wrong with it.
        reason: &'static str,
    },

    /// The leading and trailing edges cross or touch inboard of the tip: the outline intersects itself.
    #[error(
        "self-intersecting outline on the {side} semispan at y = {y}: leading edge x = {x_le} is not ahead of trailing edge x = {x_te}"
    )]
    SelfIntersectingOutline {
        /// `right`, `left` or `fin`.
        side: &'static str,
        /// Spanwise station of the crossing.
        y: f64,
        /// Leading-edge chordwise station there.
        x_le: f64,
        /// Trailing-edge chordwise station there.
        x_te: f64,
    },

    /// A lattice panel has (numerically) zero area.
    #[error("zero-area panel on the {side} surface, strip {strip}, chordwise panel {chordwise}: area = {area}")]
    ZeroAreaPanel {
        /// `right`, `left` or `fin`.
        side: &'static str,
        /// Spanwise strip index (from the root).
        strip: usize,
        /// Chordwise panel index (from the leading edge).
        chordwise: usize,
        /// The panel area.
        area: f64,
    },

    /// A right-hand side has the wrong number of rows.
    #[error("right-hand side has {got} rows: expected {expected} (one per control point)")]
    RhsShape {
        /// Rows received.
        got: usize,
        /// Rows expected.
        expected: usize,
    },

    /// The influence matrix is singular to working precision (coincident control points,
    /// a lattice folded onto itself).
    #[error("singular influence matrix: pivot {index} is {pivot:e}, relative to the largest pivot {max_pivot:e}")]
    SingularInfluenceMatrix {
        /// Index of the smallest pivot.
        index: usize,
        /// Its magnitude.
        pivot: f64,
        /// The largest pivot magnitude.
        max_pivot: f64,
    },

    /// A solve produced a non-finite circulation.
    #[error("non-finite circulation {value} at vortex {index} for right-hand side {column}")]
    NonFiniteSolution {
        /// Vortex index.
        index: usize,
        /// Right-hand-side column.
        column: usize,
        /// The value.
        value: f64,
    },

    /// A user table is malformed (wrong lengths, unsorted or repeated breakpoints, NaN entries).
    #[error("malformed table {table}: {detail}")]
    MalformedTable {
        /// The table or column, as the user wrote it (e.g. `grid.rolling_moment`).
        table: &'static str,
        /// What is wrong, with the offending index and value.
        detail: String,
    },

    /// An AVL file line does not read as the format says.
    #[error("AVL line {line}: {keyword}: found \"{found}\": expected {expected}")]
    AvlSyntax {
        /// 1-based line number.
        line: usize,
        /// The keyword or header item being read.
        keyword: String,
        /// What was found.
        found: String,
        /// What the format asks for.
        expected: &'static str,
    },

    /// An AVL feature our lattice cannot represent (it is rejected, never dropped).
    #[error("AVL line {line}: {keyword}: {reason}")]
    AvlUnsupported {
        /// 1-based line number.
        line: usize,
        /// The keyword.
        keyword: String,
        /// Why, and what is supported.
        reason: &'static str,
    },

    /// A user table, the average-conditions recipe or a model call through the
    /// [`AerodynamicModel`](wingrock_model::AerodynamicModel) interface failed.
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// A lattice failure seen through the model interface: [`ModelError::Backend`] with this
/// error as its source, unless it already is a [`ModelError`].
impl From<AeroError> for ModelError {
    fn from(e: AeroError) -> Self {
        match e {
            AeroError::Model(m) => m,
            other => ModelError::backend("vortex lattice", other),
        }
    }
}

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, AeroError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(AeroError::InvalidInput {
            field,
            value,
            expected: "a finite number > 0",
        })
    }
}

/// Check that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64, AeroError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AeroError::InvalidInput {
            field,
            value,
            expected: "a finite number",
        })
    }
}

/// Check that `value` is a finite angle strictly inside (−limit, limit) radians.
pub(crate) fn angle_within(
    field: &'static str,
    value: f64,
    limit: f64,
    expected: &'static str,
) -> Result<f64, AeroError> {
    if value.is_finite() && value.abs() < limit {
        Ok(value)
    } else {
        Err(AeroError::InvalidInput { field, value, expected })
    }
}
