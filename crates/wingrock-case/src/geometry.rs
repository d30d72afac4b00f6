//! `[geometry]` and `[lattice]`: a planform, its reference values and the vortex lattice
//! (docs/aero-model.md). Shared by every view that builds a lattice. Degrees come in; the
//! library gets radians.

use crate::error::CaseError;
use crate::schema::{GeometryTable, LatticeTable};
use crate::values::{angle_deg, need};
use std::cell::RefCell;
use std::rc::Rc;
use wingrock_aero::{
    Fin, Geometry, LatticeSpec, MomentReference, ReferenceOverrides, Spacing, Wake, Wing,
    geometry::le_sweep_from_quarter_chord,
};

/// The lattice of a `[geometry]` case without `[lattice]` (the steady vortex lattice of
/// `sweep`, `derivatives` and `aero`): 40 × 24 per semispan, uniform spanwise and cosine
/// chordwise (the fixtures' lattice; docs/validation.md shows its convergence).
pub fn default_lattice() -> LatticeSpec {
    LatticeSpec::new(40, 24, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine)
}

pub(crate) fn count(field: &str, v: Option<i64>) -> Result<Option<usize>, CaseError> {
    match v {
        None => Ok(None),
        Some(n) if n >= 1 => usize::try_from(n)
            .map(Some)
            .map_err(|_| CaseError::invalid(field, n, "a whole number >= 1 that fits in memory")),
        Some(n) => Err(CaseError::invalid(field, n, "a whole number >= 1")),
    }
}

fn spacing(field: &str, v: Option<&str>) -> Result<Option<Spacing>, CaseError> {
    v.map(|s| {
        crate::values::choice(
            field,
            Some(s),
            &[("uniform", Spacing::Uniform), ("cosine", Spacing::Cosine)],
        )
    })
    .transpose()
}

/// Build the wing from the planform keys, rejecting keys the planform does not use.
fn wing(g: &GeometryTable) -> Result<Wing, CaseError> {
    const PLANFORMS: &str =
        "\"delta\", \"cropped_delta\", \"arrow\", \"diamond\", \"double_delta\", \"trapezoid\" or \"polygon\"";
    let planform = g
        .planform
        .as_deref()
        .ok_or_else(|| CaseError::missing("geometry.planform", PLANFORMS))?;
    let given: [(&str, bool); 12] = [
        ("root_chord", g.root_chord.is_some()),
        ("sweep_deg", g.sweep_deg.is_some()),
        ("span", g.span.is_some()),
        ("aspect_ratio", g.aspect_ratio.is_some()),
        ("taper", g.taper.is_some()),
        ("te_sweep_deg", g.te_sweep_deg.is_some()),
        ("quarter_chord_sweep_deg", g.quarter_chord_sweep_deg.is_some()),
        ("inner_sweep_deg", g.inner_sweep_deg.is_some()),
        ("outer_sweep_deg", g.outer_sweep_deg.is_some()),
        ("break_span", g.break_span.is_some()),
        ("leading_edge", g.leading_edge.is_some()),
        ("trailing_edge", g.trailing_edge.is_some()),
    ];
    let used: &[&str] = match planform {
        "delta" => &["root_chord", "sweep_deg", "span", "aspect_ratio"],
        "cropped_delta" => &["root_chord", "sweep_deg", "taper"],
        "arrow" | "diamond" => &["root_chord", "sweep_deg", "te_sweep_deg"],
        "double_delta" => &["root_chord", "inner_sweep_deg", "outer_sweep_deg", "break_span"],
        "trapezoid" => &[
            "root_chord",
            "taper",
            "span",
            "aspect_ratio",
            "sweep_deg",
            "quarter_chord_sweep_deg",
        ],
        "polygon" => &["leading_edge", "trailing_edge"],
        other => {
            return Err(CaseError::invalid(
                "geometry.planform",
                format!("\"{other}\""),
                PLANFORMS,
            ));
        }
    };
    if let Some((key, _)) = given.iter().find(|(k, present)| *present && !used.contains(k)) {
        return Err(CaseError::not_used(
            format!("geometry.{key}"),
            format!("by planform = \"{planform}\""),
            format!("only {}", used.join(", ")),
        ));
    }
    let exactly_one = |keys: &[(&str, Option<f64>)]| -> Result<(usize, f64), CaseError> {
        let present: Vec<(usize, f64)> = keys
            .iter()
            .enumerate()
            .filter_map(|(i, (_, v))| v.map(|x| (i, x)))
            .collect();
        let names: Vec<String> = keys.iter().map(|(k, _)| format!("geometry.{k}")).collect();
        match present.as_slice() {
            [one] => Ok(*one),
            [] => Err(CaseError::missing(
                format!("one of {}", names.join(", ")),
                format!("a size for planform \"{planform}\""),
            )),
            _ => Err(CaseError::conflict(
                format!("more than one of {}", names.join(", ")),
                format!("only one for planform \"{planform}\""),
            )),
        }
    };
    let rad = |field: &str, v: Option<f64>| -> Result<f64, CaseError> {
        Ok(angle_deg(field, need(field, v, "an angle in deg")?)?.to_radians())
    };
    let chord = || need("geometry.root_chord", g.root_chord, "a length > 0");
    let e = CaseError::Geometry;
    let w = match planform {
        "delta" => {
            let c = chord()?;
            match exactly_one(&[
                ("sweep_deg", g.sweep_deg),
                ("span", g.span),
                ("aspect_ratio", g.aspect_ratio),
            ])? {
                (0, s) => Wing::delta(angle_deg("geometry.sweep_deg", s)?.to_radians(), c),
                (1, b) => Wing::delta_from_span(b, c),
                (_, a) => Wing::delta_from_aspect_ratio(a, c),
            }
            .map_err(e)?
        }
        "cropped_delta" => Wing::cropped_delta(
            rad("geometry.sweep_deg", g.sweep_deg)?,
            chord()?,
            need("geometry.taper", g.taper, "a taper ratio in [0, 1)")?,
        )
        .map_err(e)?,
        "arrow" => Wing::arrow(
            rad("geometry.sweep_deg", g.sweep_deg)?,
            rad("geometry.te_sweep_deg", g.te_sweep_deg)?,
            chord()?,
        )
        .map_err(e)?,
        "diamond" => Wing::diamond(
            rad("geometry.sweep_deg", g.sweep_deg)?,
            rad("geometry.te_sweep_deg", g.te_sweep_deg)?,
            chord()?,
        )
        .map_err(e)?,
        "double_delta" => Wing::double_delta(
            rad("geometry.inner_sweep_deg", g.inner_sweep_deg)?,
            rad("geometry.outer_sweep_deg", g.outer_sweep_deg)?,
            chord()?,
            need("geometry.break_span", g.break_span, "a length > 0")?,
        )
        .map_err(e)?,
        "trapezoid" => {
            let c = chord()?;
            let taper = need("geometry.taper", g.taper, "a taper ratio >= 0")?;
            let (which, size) = exactly_one(&[("span", g.span), ("aspect_ratio", g.aspect_ratio)])?;
            let span = if which == 0 {
                size
            } else {
                0.5 * size * c * (1.0 + taper)
            };
            let ar = span * span / (0.5 * span * c * (1.0 + taper));
            let le = match exactly_one(&[
                ("sweep_deg", g.sweep_deg),
                ("quarter_chord_sweep_deg", g.quarter_chord_sweep_deg),
            ])? {
                (0, s) => angle_deg("geometry.sweep_deg", s)?.to_radians(),
                (_, s) => le_sweep_from_quarter_chord(
                    angle_deg("geometry.quarter_chord_sweep_deg", s)?.to_radians(),
                    ar,
                    taper,
                )
                .map_err(e)?,
            };
            Wing::trapezoid(span, c, taper, le).map_err(e)?
        }
        _ => {
            let le = g.leading_edge.as_deref().ok_or_else(|| {
                CaseError::missing("geometry.leading_edge", "a list of [x, y] points from root to tip")
            })?;
            let te = g.trailing_edge.as_deref().ok_or_else(|| {
                CaseError::missing("geometry.trailing_edge", "a list of [x, y] points from root to tip")
            })?;
            let (le, te) = (
                xy_points("geometry.leading_edge", le)?,
                xy_points("geometry.trailing_edge", te)?,
            );
            Wing::polygon(le, te).map_err(e)?
        }
    };
    match g.incidence_deg {
        None => Ok(w),
        Some(i) => w
            .with_incidence(angle_deg("geometry.incidence_deg", i)?.to_radians())
            .map_err(e),
    }
}

/// The geometry of `[geometry]`, with the reference overrides of `[reference]` (either table may
/// give the area and span, not both).
pub(crate) fn build_geometry(
    g: &GeometryTable,
    reference_area: Option<f64>,
    reference_span: Option<f64>,
) -> Result<Geometry, CaseError> {
    if g.avl.is_some() {
        return Err(CaseError::Avl(
            "key geometry.avl is not supported by this command: expected a planform".into(),
        ));
    }
    let w = wing(g)?;
    let fin = match &g.fin {
        None => None,
        Some(f) => Some(
            Fin::new(
                need("geometry.fin.root_chord", f.root_chord, "a length > 0")?,
                need("geometry.fin.tip_chord", f.tip_chord, "a length >= 0")?,
                angle_deg(
                    "geometry.fin.sweep_deg",
                    need("geometry.fin.sweep_deg", f.sweep_deg, "an angle in deg")?,
                )?
                .to_radians(),
                need("geometry.fin.height", f.height, "a length > 0")?,
                need("geometry.fin.x", f.x, "the root leading-edge station from the apex")?,
            )
            .map_err(CaseError::Geometry)?,
        ),
    };
    let moment = MomentReference::new(
        need(
            "geometry.moment_ref_x",
            g.moment_ref_x,
            "the moment reference station from the apex, along the root chord",
        )?,
        0.0,
        match g.moment_ref_z {
            None => 0.0,
            Some(z) => need("geometry.moment_ref_z", Some(z), "a finite number")?,
        },
    )
    .map_err(CaseError::Geometry)?;
    let either = |a: Option<f64>, an: &str, b: Option<f64>, bn: &str| match (a, b) {
        (Some(_), Some(_)) => Err(CaseError::conflict(
            format!("both {an} and {bn}"),
            "one reference value",
        )),
        (x, y) => Ok(x.or(y)),
    };
    let overrides = ReferenceOverrides {
        area: either(g.ref_area, "geometry.ref_area", reference_area, "reference.area")?,
        span: either(g.ref_span, "geometry.ref_span", reference_span, "reference.span")?,
        chord: g.ref_chord,
    };
    Geometry::new(w, fin, moment, overrides).map_err(CaseError::Geometry)
}

impl GeometryTable {
    /// The other keys given beside `avl`.
    pub(crate) fn keys_beside_avl(&self) -> Vec<&'static str> {
        let given = [
            ("planform", self.planform.is_some()),
            ("root_chord", self.root_chord.is_some()),
            ("sweep_deg", self.sweep_deg.is_some()),
            ("span", self.span.is_some()),
            ("aspect_ratio", self.aspect_ratio.is_some()),
            ("taper", self.taper.is_some()),
            ("te_sweep_deg", self.te_sweep_deg.is_some()),
            ("quarter_chord_sweep_deg", self.quarter_chord_sweep_deg.is_some()),
            ("inner_sweep_deg", self.inner_sweep_deg.is_some()),
            ("outer_sweep_deg", self.outer_sweep_deg.is_some()),
            ("break_span", self.break_span.is_some()),
            ("leading_edge", self.leading_edge.is_some()),
            ("trailing_edge", self.trailing_edge.is_some()),
            ("incidence_deg", self.incidence_deg.is_some()),
            ("moment_ref_x", self.moment_ref_x.is_some()),
            ("moment_ref_z", self.moment_ref_z.is_some()),
            ("ref_area", self.ref_area.is_some()),
            ("ref_span", self.ref_span.is_some()),
            ("ref_chord", self.ref_chord.is_some()),
            ("fin", self.fin.is_some()),
        ];
        given.iter().filter(|(_, g)| *g).map(|(k, _)| *k).collect()
    }
}

/// What `geometry.avl = "FILE"` resolves to: the file's geometry, lattice and wake.
pub type AvlGeometry = (Geometry, LatticeSpec, Wake);

/// Reads and maps the AVL file named by `geometry.avl` (the caller's: this crate reads no
/// files). The error is one line naming the file.
pub type AvlLoader = dyn Fn(&str) -> Result<AvlGeometry, String>;

thread_local! {
    // The views take text only; the caller that reads a case file installs the loader (relative
    // to the case file's directory) around the parse instead of threading it through every view.
    static AVL_LOADER: RefCell<Option<Rc<AvlLoader>>> = const { RefCell::new(None) };
}

/// Run `f` (a case parse) with `loader` resolving `geometry.avl`.
pub fn with_avl_loader<T>(loader: Rc<AvlLoader>, f: impl FnOnce() -> T) -> T {
    let old = AVL_LOADER.with(|l| l.replace(Some(loader)));
    let out = f();
    AVL_LOADER.with(|l| *l.borrow_mut() = old);
    out
}

/// The geometry, lattice and wake of `[geometry]` and `[lattice]` (or of `geometry.avl`);
/// `default` is the lattice when `[lattice]` is absent.
pub(crate) fn geometry_and_lattice(
    g: &GeometryTable,
    lattice: Option<&LatticeTable>,
    reference_area: Option<f64>,
    reference_span: Option<f64>,
    default: LatticeSpec,
) -> Result<AvlGeometry, CaseError> {
    if let Some(file) = &g.avl {
        if let Some(k) = g.keys_beside_avl().first() {
            return Err(CaseError::Avl(format!(
                "key geometry.{k} given beside geometry.avl: expected the AVL file alone to define the geometry"
            )));
        }
        if lattice.is_some() {
            return Err(CaseError::Avl(
                "table [lattice] given beside geometry.avl: expected the AVL file to define the lattice (Nchord Cspace Nspan Sspace)"
                    .into(),
            ));
        }
        if reference_area.or(reference_span).is_some() {
            return Err(CaseError::Avl(
                "[reference] area or span given beside geometry.avl: expected the AVL file's Sref, Bref".into(),
            ));
        }
        let loader = AVL_LOADER.with(|l| l.borrow().clone()).ok_or_else(|| {
            CaseError::Avl(format!(
                "geometry.avl = \"{file}\": expected a case read from a file (the AVL file is relative to it)"
            ))
        })?;
        return loader(file).map_err(CaseError::Avl);
    }
    let geometry = build_geometry(g, reference_area, reference_span)?;
    let (spec, wake) = match lattice {
        Some(l) => build_lattice(l)?,
        None => (default, Wake::BodyX),
    };
    Ok((geometry, spec, wake))
}

/// The lattice and wake of `[lattice]`.
pub(crate) fn build_lattice(l: &LatticeTable) -> Result<(LatticeSpec, Wake), CaseError> {
    let both = spacing("lattice.spacing", l.spacing.as_deref())?.unwrap_or(Spacing::Uniform);
    let mut spec = LatticeSpec::new(
        count("lattice.n_span", l.n_span)?
            .ok_or_else(|| CaseError::missing("lattice.n_span", "strips per semispan (>= 1)"))?,
        count("lattice.n_chord", l.n_chord)?
            .ok_or_else(|| CaseError::missing("lattice.n_chord", "chordwise panels (>= 1)"))?,
        both,
    );
    spec.span_spacing = spacing("lattice.span_spacing", l.span_spacing.as_deref())?.unwrap_or(both);
    spec.chord_spacing = spacing("lattice.chord_spacing", l.chord_spacing.as_deref())?.unwrap_or(both);
    for (key, value, name, target) in [
        ("lattice.cspace", l.cspace, "chord_spacing", &mut spec.chord_spacing),
        ("lattice.sspace", l.sspace, "span_spacing", &mut spec.span_spacing),
    ] {
        let Some(p) = value else { continue };
        if l.spacing.is_some()
            || (name == "chord_spacing" && l.chord_spacing.is_some())
            || (name == "span_spacing" && l.span_spacing.is_some())
        {
            return Err(CaseError::conflict(
                format!("{key} and lattice.{name} (or lattice.spacing) both"),
                "one spacing",
            ));
        }
        if !(p.is_finite() && p.abs() <= 3.0) {
            return Err(CaseError::invalid_number(
                key,
                p,
                "an AVL spacing parameter in [-3, 3] (0 equal, 1 cosine, 2 sine, -2 -sine)",
            ));
        }
        *target = Spacing::Avl(p);
    }
    spec.fin_n_span = count("lattice.fin_n_span", l.fin_n_span)?;
    spec.fin_n_chord = count("lattice.fin_n_chord", l.fin_n_chord)?;
    let wake = match l.wake_angle_deg {
        None => Wake::BodyX,
        Some(a) => Wake::Inclined {
            angle: angle_deg("lattice.wake_angle_deg", a)?.to_radians(),
        },
    };

    Ok((spec, wake))
}

/// `[[x, y], ...]` with exactly two numbers per point.
fn xy_points(field: &str, points: &[Vec<f64>]) -> Result<Vec<[f64; 2]>, CaseError> {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| match p.as_slice() {
            &[x, y] => Ok([x, y]),
            other => Err(CaseError::invalid(
                format!("{field}[{i}]"),
                format!("a point of {} element(s)", other.len()),
                "a point [x, y] of exactly two numbers",
            )),
        })
        .collect()
}
