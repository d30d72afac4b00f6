//! Aerodynamic models from user data, so that measured derivatives or coefficient tables run
//! through the same pipeline (average-condition recipe, outer iteration, sweeps) as the
//! vortex-lattice model.
//!
//! * [`PolynomialAero`] (from a [`DerivativeTable`]): the paper's Eqs. 2–3 per coefficient, with
//!   every derivative a piecewise-linear function of α (below);
//! * [`GriddedAero`] (from a [`CoefficientGrid`]): coefficients tabulated on a full
//!   $(\alpha, \beta, \bar p)$ grid, trilinear interpolation, an optional yaw-rate term linear
//!   in $\bar r$, and optional lateral mirror symmetry.
//!
//! The polynomial model is
//!
//! $$C_l = C_{l_0} + C_{l_\beta}\beta + (C_{l_{p0}} + C_{l_{p\beta}}|\beta| + C_{l_{pp}}|\bar p|)\bar p
//!   + C_{l_r}\bar r,$$
//!
//! the same for $C_n$, and $C_Y = C_{Y_0} + C_{Y_\beta}\beta + C_{Y_p}\bar p + C_{Y_r}\bar r$. The
//! damping derivatives are **secant** slopes (docs/theory.md §1.1), so the recipe of
//! [`crate::average_conditions`] in its R3 reading returns them unchanged.
//!
//! Neither extrapolates: a state outside the tables is an [`ModelError::OutOfTableRange`].
//! Angles in **radians** (convert at the input edge), body axes, $\bar p = pb/2V$,
//! $\bar r = rb/2V$, per radian. A table with a single α row is valid at that α only (within
//! [`SINGLE_POINT_TOLERANCE`]): data measured at one angle of attack say nothing about others.

use crate::error::ModelError;
use crate::oracle::{AeroState, AerodynamicModel, Coefficients};
use serde::{Deserialize, Serialize};

/// How far (rad) from the single row of a one-point α table a query may be: rounding of a
/// degree-to-radian conversion (≈ 1e-16 rad), with a wide margin, and far below any
/// meaningful change of α (1e-9 rad = 6e-8 deg).
pub const SINGLE_POINT_TOLERANCE: f64 = 1e-9;

/// The Eq. 2–3 derivatives as columns against a common α grid (piecewise-linear in α).
///
/// Every column is optional and missing ones are zero, because measured data seldom give all
/// of them; a given column must have one value per α. Longitudinal columns (`lift`, `drag`,
/// `pitching_moment`) only feed [`Coefficients`] and are zero if absent.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DerivativeTable {
    /// Angles of attack, rad, strictly increasing (one or more).
    pub alpha: Vec<f64>,
    /// $C_{l_0}$.
    pub cl0: Option<Vec<f64>>,
    /// $C_{l_\beta}$, per rad.
    pub cl_beta: Option<Vec<f64>>,
    /// $C_{l_{p0}}$, per unit $\bar p$.
    pub cl_p0: Option<Vec<f64>>,
    /// $C_{l_{p\beta}} = \partial C_{l_{pt}}/\partial|\beta|$, per rad.
    pub cl_pbeta: Option<Vec<f64>>,
    /// $C_{l_{pp}} = \partial C_{l_{pt}}/\partial|\bar p|$.
    pub cl_pp: Option<Vec<f64>>,
    /// $C_{l_r}$, per unit $\bar r$.
    pub cl_r: Option<Vec<f64>>,
    /// $C_{n_0}$.
    pub cn0: Option<Vec<f64>>,
    /// $C_{n_\beta}$, per rad.
    pub cn_beta: Option<Vec<f64>>,
    /// $C_{n_{p0}}$.
    pub cn_p0: Option<Vec<f64>>,
    /// $C_{n_{p\beta}}$, per rad.
    pub cn_pbeta: Option<Vec<f64>>,
    /// $C_{n_{pp}}$.
    pub cn_pp: Option<Vec<f64>>,
    /// $C_{n_r}$.
    pub cn_r: Option<Vec<f64>>,
    /// $C_{Y_0}$.
    pub cy0: Option<Vec<f64>>,
    /// $C_{Y_\beta}$, per rad.
    pub cy_beta: Option<Vec<f64>>,
    /// $C_{Y_p}$.
    pub cy_p: Option<Vec<f64>>,
    /// $C_{Y_r}$.
    pub cy_r: Option<Vec<f64>>,
    /// $C_L$.
    pub lift: Option<Vec<f64>>,
    /// $C_D$.
    pub drag: Option<Vec<f64>>,
    /// $C_m$.
    pub pitching_moment: Option<Vec<f64>>,
}

impl DerivativeTable {
    /// A column's value at `alpha` (rad): linear between the tabulated angles, exactly as
    /// [`PolynomialAero`] reads it (the same cell search and the same arithmetic); an α outside
    /// the table is [`ModelError::OutOfTableRange`]. `column` holds one value per
    /// [`DerivativeTable::alpha`].
    pub fn value_at(&self, column: &[f64], alpha: f64) -> Result<f64, ModelError> {
        let (i, t) = locate("alpha", &self.alpha, alpha)?;
        Ok(lerp(column, i, t))
    }
}

/// Column indices of [`PolynomialAero`]'s internal table.
#[derive(Debug, Clone, Copy)]
enum Col {
    Cl0,
    ClBeta,
    ClP0,
    ClPbeta,
    ClPp,
    ClR,
    Cn0,
    CnBeta,
    CnP0,
    CnPbeta,
    CnPp,
    CnR,
    Cy0,
    CyBeta,
    CyP,
    CyR,
    Lift,
    Drag,
    Pitch,
}

const N_COLS: usize = 19;

/// The Eq. 2–3 model with α-dependent derivatives; build with [`PolynomialAero::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialAero {
    alpha: Vec<f64>,
    /// `columns[c][i]`: column `c` (order of [`Col`]) at `alpha[i]`.
    columns: Vec<Vec<f64>>,
    span: f64,
    area: f64,
}

impl PolynomialAero {
    /// Validate `table` (α finite and strictly increasing; each column one finite value per α)
    /// and the reference span b and area S (finite, > 0).
    pub fn new(table: &DerivativeTable, reference_span: f64, reference_area: f64) -> Result<Self, ModelError> {
        positive("reference_span", reference_span)?;
        positive("reference_area", reference_area)?;
        axis("derivatives.alpha", &table.alpha, 1)?;
        let n = table.alpha.len();
        let given: [(&'static str, &Option<Vec<f64>>); N_COLS] = [
            ("derivatives.cl0", &table.cl0),
            ("derivatives.cl_beta", &table.cl_beta),
            ("derivatives.cl_p0", &table.cl_p0),
            ("derivatives.cl_pbeta", &table.cl_pbeta),
            ("derivatives.cl_pp", &table.cl_pp),
            ("derivatives.cl_r", &table.cl_r),
            ("derivatives.cn0", &table.cn0),
            ("derivatives.cn_beta", &table.cn_beta),
            ("derivatives.cn_p0", &table.cn_p0),
            ("derivatives.cn_pbeta", &table.cn_pbeta),
            ("derivatives.cn_pp", &table.cn_pp),
            ("derivatives.cn_r", &table.cn_r),
            ("derivatives.cy0", &table.cy0),
            ("derivatives.cy_beta", &table.cy_beta),
            ("derivatives.cy_p", &table.cy_p),
            ("derivatives.cy_r", &table.cy_r),
            ("derivatives.lift", &table.lift),
            ("derivatives.drag", &table.drag),
            ("derivatives.pitching_moment", &table.pitching_moment),
        ];
        let mut columns = Vec::with_capacity(N_COLS);
        for (name, col) in given {
            match col {
                Some(v) => {
                    values(name, v, n, "alpha")?;
                    columns.push(v.clone());
                }
                None => columns.push(vec![0.0; n]),
            }
        }
        Ok(Self {
            alpha: table.alpha.clone(),
            columns,
            span: reference_span,
            area: reference_area,
        })
    }

    /// The tabulated α range, rad.
    pub fn alpha_range(&self) -> (f64, f64) {
        (self.alpha[0], self.alpha[self.alpha.len() - 1])
    }
}

impl AerodynamicModel for PolynomialAero {
    /// Eqs. 2–3 with the derivatives interpolated linearly in α; an α outside the table is
    /// [`ModelError::OutOfTableRange`].
    fn coefficients(&self, s: &AeroState) -> Result<Coefficients, ModelError> {
        state_finite(s)?;
        let (i, t) = locate("alpha", &self.alpha, s.alpha)?;
        let at = |c: Col| lerp(&self.columns[c as usize], i, t);
        let (b, p, r) = (s.beta, s.pbar, s.rbar);
        let damping = |p0: Col, pb: Col, pp: Col| at(p0) + at(pb) * b.abs() + at(pp) * p.abs();
        Ok(Coefficients {
            lift: at(Col::Lift),
            drag: at(Col::Drag),
            side_force: at(Col::Cy0) + at(Col::CyBeta) * b + at(Col::CyP) * p + at(Col::CyR) * r,
            rolling_moment: at(Col::Cl0)
                + at(Col::ClBeta) * b
                + damping(Col::ClP0, Col::ClPbeta, Col::ClPp) * p
                + at(Col::ClR) * r,
            pitching_moment: at(Col::Pitch),
            yawing_moment: at(Col::Cn0)
                + at(Col::CnBeta) * b
                + damping(Col::CnP0, Col::CnPbeta, Col::CnPp) * p
                + at(Col::CnR) * r,
        })
    }

    fn reference_span(&self) -> f64 {
        self.span
    }

    fn reference_area(&self) -> f64 {
        self.area
    }
}

/// Yaw-rate derivatives against the α grid of a [`CoefficientGrid`] (the grid has no $\bar r$
/// axis; Eq. 2 is linear in $\bar r$).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct YawRateColumns {
    /// $C_{l_r}$ at each grid α.
    pub cl_r: Vec<f64>,
    /// $C_{n_r}$ at each grid α.
    pub cn_r: Vec<f64>,
    /// $C_{Y_r}$ at each grid α.
    pub cy_r: Vec<f64>,
}

/// Coefficients tabulated on a full $(\alpha, \beta, \bar p)$ grid, indexed `[i_α][i_β][i_p]`.
///
/// `rolling_moment` is required; the other coefficients are optional and zero if absent.
/// Without `yaw_rate`, only $\bar r = 0$ may be asked for.
///
/// With `mirror_symmetric` the model is taken as laterally symmetric (a symmetric aircraft):
/// a state with β < 0 is answered from its mirror image $(-\beta, -\bar p, -\bar r)$ with
/// $C_Y$, $C_l$, $C_n$ negated, so the β axis must start at 0.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoefficientGrid {
    /// Angles of attack, rad, strictly increasing (one or more).
    pub alpha: Vec<f64>,
    /// Sideslip angles, rad, strictly increasing (two or more).
    pub beta: Vec<f64>,
    /// Roll rates $\bar p$, strictly increasing (two or more).
    pub pbar: Vec<f64>,
    /// $C_l$ on the grid.
    pub rolling_moment: Vec<Vec<Vec<f64>>>,
    /// $C_n$ on the grid.
    pub yawing_moment: Option<Vec<Vec<Vec<f64>>>>,
    /// $C_Y$ on the grid.
    pub side_force: Option<Vec<Vec<Vec<f64>>>>,
    /// $C_L$ on the grid.
    pub lift: Option<Vec<Vec<Vec<f64>>>>,
    /// $C_D$ on the grid.
    pub drag: Option<Vec<Vec<Vec<f64>>>>,
    /// $C_m$ on the grid.
    pub pitching_moment: Option<Vec<Vec<Vec<f64>>>>,
    /// Linear yaw-rate derivatives against `alpha`.
    pub yaw_rate: Option<YawRateColumns>,
    /// Answer β < 0 from the mirror image (see the type docs).
    #[serde(default)]
    pub mirror_symmetric: bool,
}

/// Which coefficient of a [`GriddedAero`].
#[derive(Debug, Clone, Copy)]
enum GridCol {
    Roll,
    Yaw,
    Side,
    Lift,
    Drag,
    Pitch,
}

/// A [`CoefficientGrid`] validated for trilinear interpolation; build with [`GriddedAero::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct GriddedAero {
    alpha: Vec<f64>,
    beta: Vec<f64>,
    pbar: Vec<f64>,
    /// Flattened grids in the order of [`GridCol`]; `None` = zero.
    data: Vec<Option<Vec<f64>>>,
    yaw_rate: Option<YawRateColumns>,
    mirror_symmetric: bool,
    span: f64,
    area: f64,
}

impl GriddedAero {
    /// Validate the grid: axes finite and strictly increasing (α one or more points, β and
    /// $\bar p$ two or more), every array of the right shape and finite, β starting at 0 when
    /// mirrored; reference span b and area S finite and > 0.
    pub fn new(grid: &CoefficientGrid, reference_span: f64, reference_area: f64) -> Result<Self, ModelError> {
        positive("reference_span", reference_span)?;
        positive("reference_area", reference_area)?;
        axis("grid.alpha", &grid.alpha, 1)?;
        axis("grid.beta", &grid.beta, 2)?;
        axis("grid.pbar", &grid.pbar, 2)?;
        if grid.mirror_symmetric && grid.beta[0] != 0.0 {
            return Err(ModelError::MalformedTable {
                table: "grid.beta",
                detail: format!(
                    "mirror_symmetric needs the beta axis to start at 0 (it starts at {})",
                    grid.beta[0]
                ),
            });
        }
        let shape = (grid.alpha.len(), grid.beta.len(), grid.pbar.len());
        let given: [(&'static str, Option<&Vec<Vec<Vec<f64>>>>); 6] = [
            ("grid.rolling_moment", Some(&grid.rolling_moment)),
            ("grid.yawing_moment", grid.yawing_moment.as_ref()),
            ("grid.side_force", grid.side_force.as_ref()),
            ("grid.lift", grid.lift.as_ref()),
            ("grid.drag", grid.drag.as_ref()),
            ("grid.pitching_moment", grid.pitching_moment.as_ref()),
        ];
        let mut data = Vec::with_capacity(given.len());
        for (name, g) in given {
            data.push(g.map(|g| flatten(name, g, shape)).transpose()?);
        }
        if let Some(y) = &grid.yaw_rate {
            values("grid.yaw_rate.cl_r", &y.cl_r, shape.0, "alpha")?;
            values("grid.yaw_rate.cn_r", &y.cn_r, shape.0, "alpha")?;
            values("grid.yaw_rate.cy_r", &y.cy_r, shape.0, "alpha")?;
        }
        Ok(Self {
            alpha: grid.alpha.clone(),
            beta: grid.beta.clone(),
            pbar: grid.pbar.clone(),
            data,
            yaw_rate: grid.yaw_rate.clone(),
            mirror_symmetric: grid.mirror_symmetric,
            span: reference_span,
            area: reference_area,
        })
    }

    fn trilinear(&self, col: GridCol, a: (usize, f64), b: (usize, f64), p: (usize, f64)) -> f64 {
        let Some(v) = &self.data[col as usize] else {
            return 0.0;
        };
        let (nb, np) = (self.beta.len(), self.pbar.len());
        let mut sum = 0.0;
        for (ia, wa) in corners(a) {
            for (ib, wb) in corners(b) {
                for (ip, wp) in corners(p) {
                    let w = wa * wb * wp;
                    if w != 0.0 {
                        sum += w * v[(ia * nb + ib) * np + ip];
                    }
                }
            }
        }
        sum
    }
}

impl AerodynamicModel for GriddedAero {
    /// Trilinear interpolation in $(\alpha, \beta, \bar p)$ plus the linear yaw-rate term; a
    /// state outside the grid (after mirroring, if enabled) is [`ModelError::OutOfTableRange`].
    fn coefficients(&self, s: &AeroState) -> Result<Coefficients, ModelError> {
        state_finite(s)?;
        let mirror = self.mirror_symmetric && s.beta < 0.0;
        let sign = if mirror { -1.0 } else { 1.0 };
        let (beta, pbar, rbar) = (sign * s.beta, sign * s.pbar, sign * s.rbar);
        let a = locate("alpha", &self.alpha, s.alpha)?;
        let b = locate("beta", &self.beta, beta)?;
        let p = locate("pbar", &self.pbar, pbar)?;
        let (mut cl, mut cn, mut cy) = (
            self.trilinear(GridCol::Roll, a, b, p),
            self.trilinear(GridCol::Yaw, a, b, p),
            self.trilinear(GridCol::Side, a, b, p),
        );
        match &self.yaw_rate {
            Some(y) => {
                cl += lerp(&y.cl_r, a.0, a.1) * rbar;
                cn += lerp(&y.cn_r, a.0, a.1) * rbar;
                cy += lerp(&y.cy_r, a.0, a.1) * rbar;
            }
            None if rbar != 0.0 => {
                return Err(ModelError::OutOfTableRange {
                    field: "rbar",
                    value: s.rbar,
                    min: 0.0,
                    max: 0.0,
                });
            }
            None => {}
        }
        Ok(Coefficients {
            lift: self.trilinear(GridCol::Lift, a, b, p),
            drag: self.trilinear(GridCol::Drag, a, b, p),
            side_force: sign * cy,
            rolling_moment: sign * cl,
            pitching_moment: self.trilinear(GridCol::Pitch, a, b, p),
            yawing_moment: sign * cn,
        })
    }

    fn reference_span(&self) -> f64 {
        self.span
    }

    fn reference_area(&self) -> f64 {
        self.area
    }
}

/// The two interpolation corners of a located coordinate (one when the axis has one point).
fn corners((i, t): (usize, f64)) -> [(usize, f64); 2] {
    [(i, 1.0 - t), (i + 1, t)]
}

/// Linear interpolation of `v` in cell `i` at fraction `t`.
fn lerp(v: &[f64], i: usize, t: f64) -> f64 {
    if t == 0.0 {
        v[i]
    } else {
        (1.0 - t) * v[i] + t * v[i + 1]
    }
}

/// The cell `i` (with `axis[i] <= x <= axis[i+1]`) and fraction `t` in [0, 1] of `x`; a
/// one-point axis gives (0, 0) within [`SINGLE_POINT_TOLERANCE`].
fn locate(field: &'static str, axis: &[f64], x: f64) -> Result<(usize, f64), ModelError> {
    let (lo, hi) = (axis[0], axis[axis.len() - 1]);
    let out = || ModelError::OutOfTableRange {
        field,
        value: x,
        min: lo,
        max: hi,
    };
    if axis.len() == 1 {
        return if (x - lo).abs() <= SINGLE_POINT_TOLERANCE {
            Ok((0, 0.0))
        } else {
            Err(out())
        };
    }
    if !(x >= lo && x <= hi) {
        return Err(out());
    }
    // First breakpoint above x, clamped so that x = hi falls in the last cell.
    let j = axis.partition_point(|&a| a <= x).clamp(1, axis.len() - 1);
    let i = j - 1;
    Ok((i, (x - axis[i]) / (axis[j] - axis[i])))
}

fn axis(name: &'static str, v: &[f64], min_len: usize) -> Result<(), ModelError> {
    if v.len() < min_len {
        return Err(ModelError::MalformedTable {
            table: name,
            detail: format!("{} breakpoint(s), expected at least {min_len}", v.len()),
        });
    }
    for (i, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(ModelError::MalformedTable {
                table: name,
                detail: format!("entry {i} is {x}, expected a finite number"),
            });
        }
        if i > 0 && x <= v[i - 1] {
            return Err(ModelError::MalformedTable {
                table: name,
                detail: format!(
                    "entry {i} = {x} is not above entry {} = {}: breakpoints must be strictly increasing",
                    i - 1,
                    v[i - 1]
                ),
            });
        }
    }
    Ok(())
}

fn values(name: &'static str, v: &[f64], n: usize, axis_name: &str) -> Result<(), ModelError> {
    if v.len() != n {
        return Err(ModelError::MalformedTable {
            table: name,
            detail: format!("{} values, expected {n} (one per {axis_name} breakpoint)", v.len()),
        });
    }
    if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(ModelError::MalformedTable {
            table: name,
            detail: format!("entry {i} is {x}, expected a finite number"),
        });
    }
    Ok(())
}

fn flatten(
    name: &'static str,
    g: &[Vec<Vec<f64>>],
    (na, nb, np): (usize, usize, usize),
) -> Result<Vec<f64>, ModelError> {
    let shape_err = |detail: String| ModelError::MalformedTable { table: name, detail };
    if g.len() != na {
        return Err(shape_err(format!("{} alpha slices, expected {na}", g.len())));
    }
    let mut out = Vec::with_capacity(na * nb * np);
    for (ia, slice) in g.iter().enumerate() {
        if slice.len() != nb {
            return Err(shape_err(format!(
                "[{ia}] has {} beta rows, expected {nb}",
                slice.len()
            )));
        }
        for (ib, row) in slice.iter().enumerate() {
            if row.len() != np {
                return Err(shape_err(format!(
                    "[{ia}][{ib}] has {} pbar values, expected {np}",
                    row.len()
                )));
            }
            if let Some((ip, x)) = row.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(shape_err(format!(
                    "[{ia}][{ib}][{ip}] is {x}, expected a finite number"
                )));
            }
            out.extend_from_slice(row);
        }
    }
    Ok(out)
}

fn positive(field: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::InvalidInput {
            field,
            value,
            expected: "a finite number > 0",
        })
    }
}

fn state_finite(s: &AeroState) -> Result<(), ModelError> {
    for (field, value) in [("alpha", s.alpha), ("beta", s.beta), ("pbar", s.pbar), ("rbar", s.rbar)] {
        if !value.is_finite() {
            return Err(ModelError::InvalidInput {
                field,
                value,
                expected: "a finite number",
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    //! Exactness of the interpolation on data it can represent, the recipe through the tables,
    //! and the errors.
    use super::*;
    use crate::average_conditions::{Reading, RecipeOptions, average_derivatives};

    const DEG: f64 = std::f64::consts::PI / 180.0;

    /// C_lp0(α) = k(α − 20°) on a two-row table, the rest constant.
    fn linear_in_alpha() -> DerivativeTable {
        let alpha = vec![10.0 * DEG, 40.0 * DEG];
        let k = 0.5;
        DerivativeTable {
            cl_p0: Some(alpha.iter().map(|a| k * (a - 20.0 * DEG)).collect()),
            cl_beta: Some(vec![-0.1, -0.1]),
            cl_pbeta: Some(vec![-0.3, -0.3]),
            cl_pp: Some(vec![-1.0, -1.0]),
            cn_beta: Some(vec![0.05, 0.09]),
            alpha,
            ..Default::default()
        }
    }

    #[test]
    fn polynomial_model_interpolates_linearly_and_the_recipe_recovers_it() {
        let m = PolynomialAero::new(&linear_in_alpha(), 0.35, 0.18).unwrap();
        let alpha = 30.0 * DEG;
        let opts = RecipeOptions {
            reading: Reading::Consistent,
            ..Default::default()
        };
        let d = average_derivatives(&m, alpha, 0.17, 0.01, &opts).unwrap();
        // Linear interpolation of a linear function: exact to a few ulp of the inputs. The
        // recipe divides differences of O(0.1) coefficients by h = 1e-4 (≈ 16ε/h, see
        // average_conditions) and then by β_ave or p̄_max.
        let tol = 16.0 * f64::EPSILON / opts.limit_step;
        assert!((d.cl_p0 - 0.5 * 10.0 * DEG).abs() <= tol);
        assert!((d.cl_pbeta + 0.3).abs() <= tol / 0.17);
        assert!((d.cl_pp + 1.0).abs() <= tol / 0.02);
        assert!((d.cn_beta - 0.07666666666666667).abs() <= 1e-15);
        assert!((d.cl_beta + 0.1).abs() <= 1e-15);
    }

    #[test]
    fn polynomial_model_rejects_alpha_outside_and_bad_columns() {
        let m = PolynomialAero::new(&linear_in_alpha(), 0.35, 0.18).unwrap();
        let s = AeroState {
            alpha: 45.0 * DEG,
            ..Default::default()
        };
        assert!(matches!(
            m.coefficients(&s),
            Err(ModelError::OutOfTableRange { field: "alpha", .. })
        ));
        let mut t = linear_in_alpha();
        t.cl_pp = Some(vec![1.0]);
        assert!(matches!(
            PolynomialAero::new(&t, 0.35, 0.18),
            Err(ModelError::MalformedTable {
                table: "derivatives.cl_pp",
                ..
            })
        ));
        let mut t = linear_in_alpha();
        t.alpha = vec![0.5, 0.5];
        assert!(matches!(
            PolynomialAero::new(&t, 0.35, 0.18),
            Err(ModelError::MalformedTable {
                table: "derivatives.alpha",
                ..
            })
        ));
        let mut t = linear_in_alpha();
        t.cl_beta = Some(vec![-0.1, f64::NAN]);
        assert!(PolynomialAero::new(&t, 0.35, 0.18).is_err());
        assert!(PolynomialAero::new(&linear_in_alpha(), 0.0, 0.18).is_err());
    }

    #[test]
    fn single_row_table_is_valid_only_at_its_alpha() {
        let t = DerivativeTable {
            alpha: vec![30.0 * DEG],
            cl_beta: Some(vec![-0.1]),
            ..Default::default()
        };
        let m = PolynomialAero::new(&t, 1.0, 1.0).unwrap();
        let at = |alpha| {
            m.coefficients(&AeroState {
                alpha,
                beta: 0.1,
                ..Default::default()
            })
        };
        assert!((at(30f64.to_radians()).unwrap().rolling_moment + 0.01).abs() < 1e-17);
        assert!(at(31.0 * DEG).is_err());
    }

    /// A grid sampled from a function that is trilinear in (α, β, p̄): interpolation is exact.
    fn trilinear_grid(mirror: bool) -> (CoefficientGrid, impl Fn(f64, f64, f64) -> f64) {
        let f =
            |a: f64, b: f64, p: f64| 0.01 + 0.2 * a - 0.1 * b + 0.05 * p + 0.3 * a * b - 0.7 * b * p + 0.4 * a * b * p;
        let alpha = vec![10.0 * DEG, 20.0 * DEG, 35.0 * DEG];
        let beta = if mirror {
            vec![0.0, 0.1, 0.3]
        } else {
            vec![-0.3, 0.0, 0.1, 0.3]
        };
        let pbar = vec![-0.05, 0.0, 0.02, 0.06];
        let rolling_moment = alpha
            .iter()
            .map(|&a| {
                beta.iter()
                    .map(|&b| pbar.iter().map(|&p| f(a, b, p)).collect())
                    .collect()
            })
            .collect();
        (
            CoefficientGrid {
                alpha,
                beta,
                pbar,
                rolling_moment,
                mirror_symmetric: mirror,
                ..Default::default()
            },
            f,
        )
    }

    #[test]
    fn gridded_model_is_exact_for_trilinear_data() {
        let (g, f) = trilinear_grid(false);
        let m = GriddedAero::new(&g, 1.0, 1.0).unwrap();
        for &(a, b, p) in &[
            (12.0 * DEG, 0.05, 0.01),
            (35.0 * DEG, 0.3, 0.06),
            (10.0 * DEG, -0.3, -0.05),
            (27.0 * DEG, -0.2, 0.04),
        ] {
            let c = m
                .coefficients(&AeroState {
                    alpha: a,
                    beta: b,
                    pbar: p,
                    rbar: 0.0,
                })
                .unwrap();
            // Trilinear interpolation reproduces a trilinear function up to the rounding of a
            // sum of 8 weighted O(0.1) terms.
            assert!((c.rolling_moment - f(a, b, p)).abs() < 1e-15, "{a} {b} {p}");
            assert_eq!(c.lift, 0.0);
        }
    }

    #[test]
    fn gridded_model_mirrors_and_reports_out_of_range() {
        let (g, f) = trilinear_grid(true);
        let m = GriddedAero::new(&g, 1.0, 1.0).unwrap();
        let s = AeroState {
            alpha: 20.0 * DEG,
            beta: -0.1,
            pbar: 0.02,
            rbar: 0.0,
        };
        let c = m.coefficients(&s).unwrap();
        assert!((c.rolling_moment + f(20.0 * DEG, 0.1, -0.02)).abs() < 1e-15);
        let far = AeroState { beta: 0.5, ..s };
        assert!(matches!(
            m.coefficients(&far),
            Err(ModelError::OutOfTableRange { field: "beta", .. })
        ));
        let yawing = AeroState { rbar: 0.01, ..s };
        assert!(matches!(
            m.coefficients(&yawing),
            Err(ModelError::OutOfTableRange { field: "rbar", .. })
        ));
    }

    #[test]
    fn gridded_model_rejects_malformed_grids() {
        let (mut g, _) = trilinear_grid(false);
        g.rolling_moment[1][2].pop();
        match GriddedAero::new(&g, 1.0, 1.0) {
            Err(ModelError::MalformedTable { table, detail }) => {
                assert_eq!(table, "grid.rolling_moment");
                assert!(detail.contains("[1][2]"), "{detail}");
            }
            other => panic!("{other:?}"),
        }
        let (mut g, _) = trilinear_grid(false);
        g.pbar = vec![0.0];
        g.rolling_moment = vec![vec![vec![0.0]; 4]; 3];
        assert!(GriddedAero::new(&g, 1.0, 1.0).is_err());
        let (mut g, _) = trilinear_grid(false);
        g.mirror_symmetric = true;
        assert!(GriddedAero::new(&g, 1.0, 1.0).is_err());
    }
}
