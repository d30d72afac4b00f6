//! AVL geometry files in the CLI (docs/avl.md): `[geometry] avl = "wing.avl"` in a case file,
//! `wingrock derivatives --avl FILE`, and the stability derivatives in AVL's `ST` layout
//! (`--format avl-st`). The parsing and the mapping onto the lattice are
//! `wingrock_aero::avl`; this module reads the file and formats.

//!
//! The case crate resolves `geometry.avl` through the loader that `case::with_case_dir`
//! installs, which calls [`case_geometry`].

use std::path::Path;
use wingrock_aero::{AvlFile, AvlModel, Geometry, LatticeSpec, StabilityDerivatives, Wake};

/// Read, parse and map an AVL file; errors name the file and the line.
pub fn load(path: &Path) -> Result<(AvlFile, AvlModel), String> {
    // the case-file reader's size cap and UTF-8 check apply to AVL files too
    let text = crate::text_file::read_case_text(path).map_err(|e| {
        e.to_string()
            .replace("case file", "AVL file")
            .replace("a TOML case", "an AVL")
    })?;
    AvlFile::parse(&text)
        .and_then(|f| f.to_geometry().map(|m| (f, m)))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// The geometry and lattice of `[geometry] avl = "…"`, the file relative to `base` (the case
/// file's directory); the case crate checks that no other geometry key is given.
pub fn case_geometry(base: &Path, file: &str) -> Result<(Geometry, LatticeSpec, Wake), String> {
    let (_, m) = load(&base.join(file))?;
    if m.mach != 0.0 {
        return Err(format!(
            "geometry.avl = \"{file}\": the file's Mach = {} is not used by a case file: expected Mach 0 in the file and flight.mach in the case",
            m.mach
        ));
    }
    Ok((m.geometry, m.spec, Wake::BodyX))
}

/// `{:10.6}`, with an exact negative zero printed as positive.
fn f6(v: f64) -> String {
    format!("{:10.6}", v + 0.0)
}

/// One run case in the layout of AVL's `ST` command (stability axes, then the same block in
/// body axes as AVL's `SB` names them), so that the two programs' outputs can be diffed
/// line by line. Derivatives this lattice does not compute print as `n/a`.
pub fn avl_st(
    name: &str,
    geometry: &Geometry,
    mach: f64,
    d: &StabilityDerivatives,
    n_vortices: usize,
    n_strips: usize,
) -> String {
    let r = geometry.reference();
    let m = geometry.moment_reference();
    let na = "       n/a".to_string();
    let mut o = String::new();
    o.push_str(" ---------------------------------------------------------------\n");
    o.push_str(" Vortex Lattice Output -- Total Forces\n\n");
    o.push_str(&format!(" Configuration: {name}\n"));
    o.push_str(&format!(
        "     # Strips   = {n_strips:3}\n     # Vortices = {n_vortices:3}\n\n"
    ));
    o.push_str(&format!(
        "  Sref = {:<11.5} Cref = {:<11.5} Bref = {:<11.5}\n",
        r.area, r.chord, r.span
    ));
    o.push_str(&format!(
        "  Xref = {:<11.5} Yref = {:<11.5} Zref = {:<11.5}\n\n",
        m.x, m.y, m.z
    ));
    o.push_str(" Standard axis orientation,  X fwd, Z down\n\n");
    o.push_str(&format!(
        "  Alpha = {:10.5}\n  Beta  = {:10.5}\n  Mach  = {:10.3}\n\n",
        d.alpha.to_degrees() + 0.0,
        d.beta.to_degrees() + 0.0,
        mach
    ));
    o.push_str(&format!("  CLtot = {}\n\n", f6(d.stability.lift)));
    for (title, a, roll, yaw) in [
        (
            "Stability-axis derivatives...",
            &d.stability,
            "x' mom.  Cl'|",
            "z' mom.  Cn'|",
        ),
        ("Body-axis derivatives...", &d.body, "x  mom.  Cl |", "z  mom.  Cn |"),
    ] {
        let rate = if title.starts_with("Stab") { "'" } else { " " };
        o.push_str(" ---------------------------------------------------------------\n\n");
        o.push_str(&format!(" {title}\n\n"));
        o.push_str("                             alpha                beta\n");
        o.push_str("                  ----------------    ----------------\n");
        let row2 = |label: &str, n1: &str, v1: String, n2: &str, v2: String| {
            format!(" {label}    {n1} = {v1}    {n2} = {v2}\n")
        };
        o.push_str(&row2("z' force CL |", "CLa", f6(a.lift_alpha), "CLb", na.clone()));
        o.push_str(&row2("y  force CY |", "CYa", na.clone(), "CYb", f6(a.cy_beta)));
        o.push_str(&row2(roll, "Cla", na.clone(), "Clb", f6(a.cl_beta)));
        o.push_str(&row2("y  mom.  Cm |", "Cma", f6(a.cm_alpha), "Cmb", na.clone()));
        o.push_str(&row2(yaw, "Cna", na.clone(), "Cnb", f6(a.cn_beta)));
        o.push('\n');
        o.push_str(&format!(
            "                     roll rate  p{rate}      pitch rate  q{rate}        yaw rate  r{rate}\n"
        ));
        o.push_str("                  ----------------    ----------------    ----------------\n");
        let row3 = |label: &str, v: [(&str, String); 3]| {
            format!(
                " {label}    {} = {}    {} = {}    {} = {}\n",
                v[0].0, v[0].1, v[1].0, v[1].1, v[2].0, v[2].1
            )
        };
        o.push_str(&row3(
            "z' force CL |",
            [("CLp", na.clone()), ("CLq", na.clone()), ("CLr", na.clone())],
        ));
        o.push_str(&row3(
            "y  force CY |",
            [("CYp", f6(a.cy_p)), ("CYq", na.clone()), ("CYr", f6(a.cy_r))],
        ));
        o.push_str(&row3(
            roll,
            [("Clp", f6(a.cl_p)), ("Clq", na.clone()), ("Clr", f6(a.cl_r))],
        ));
        o.push_str(&row3(
            "y  mom.  Cm |",
            [("Cmp", na.clone()), ("Cmq", f6(a.cm_q)), ("Cmr", na.clone())],
        ));
        o.push_str(&row3(
            yaw,
            [("Cnp", f6(a.cn_p)), ("Cnq", na.clone()), ("Cnr", f6(a.cn_r))],
        ));
        o.push('\n');
    }
    // AVL's neutral point: the x where Cm_alpha vanishes, Xnp = Xref - Cref Cm_alpha / CL_alpha
    let xnp = m.x - r.chord * d.stability.cm_alpha / d.stability.lift_alpha;
    o.push_str(&format!(" Neutral point  Xnp = {}\n\n", f6(xnp)));
    o.push_str(" ---------------------------------------------------------------\n");
    o
}
