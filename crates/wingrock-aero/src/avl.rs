//! AVL geometry files (`.avl`) as a geometry source: a parser from text to a typed file, and
//! its mapping onto [`Geometry`] and [`LatticeSpec`] (docs/avl.md).
//!
//! The format is that of AVL 3.x (Drela & Youngren, the user guide `avl_doc.txt`): a header
//! (title; Mach; `iYsym iZsym Zsym`; `Sref Cref Bref`; `Xref Yref Zref`; optional `CDp`), then
//! keyword blocks. Keywords are matched on their first four characters, case-insensitive, as
//! AVL does; `#` and `!` start comments. The parser reads what AVL reads and rejects, with the
//! keyword and its line, what our flat lattice cannot represent: nothing is dropped silently.
//!
//! Axes are AVL's (and [`crate::geometry`]'s): $x$ aft, $y$ right, $z$ up; lengths in the file's
//! unit; angles in degrees in the file, radians after [`AvlFile::to_geometry`].

use crate::error::AeroError;
use crate::geometry::{Fin, Geometry, MomentReference, ReferenceOverrides, Wing};
use crate::lattice::{LatticeSpec, Spacing};

/// A parsed AVL file.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlFile {
    /// The title (first line).
    pub title: String,
    /// Freestream Mach number.
    pub mach: f64,
    /// `iYsym`, `iZsym`, `Zsym`.
    pub symmetry: (i64, i64, f64),
    /// Line of `iYsym iZsym Zsym` (1-based).
    pub symmetry_line: usize,
    /// `Sref`, `Cref`, `Bref`.
    pub reference: [f64; 3],
    /// `Xref`, `Yref`, `Zref` (moment reference point).
    pub moment_reference: [f64; 3],
    /// The surfaces, in file order.
    pub surfaces: Vec<AvlSurface>,
}

/// One `SURFACE` block.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlSurface {
    /// Its name.
    pub name: String,
    /// Line of the `SURFACE` keyword (1-based).
    pub line: usize,
    /// `Nchord` and `Cspace`.
    pub chord: (usize, f64),
    /// `Nspan` and `Sspace` of the surface line, if given.
    pub span: Option<(usize, f64)>,
    /// `YDUPLICATE` plane $y$, if given.
    pub y_duplicate: Option<f64>,
    /// `SCALE` factors (x, y, z).
    pub scale: [f64; 3],
    /// `TRANSLATE` offsets (x, y, z).
    pub translate: [f64; 3],
    /// `ANGLE`, deg, added to every section's incidence.
    pub angle: f64,
    /// The sections, in file order.
    pub sections: Vec<AvlSection>,
}

/// One `SECTION` line (as given, before `SCALE` and `TRANSLATE`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AvlSection {
    /// Line of the data (1-based).
    pub line: usize,
    /// Leading edge (x, y, z).
    pub leading_edge: [f64; 3],
    /// Chord.
    pub chord: f64,
    /// Incidence `Ainc`, deg.
    pub incidence: f64,
    /// `Nspan` and `Sspace` of the section, if given.
    pub span: Option<(usize, f64)>,
}

/// Geometry and lattice of an AVL file.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlModel {
    /// The geometry (apex moved to the origin, wing plane at $z = 0$).
    pub geometry: Geometry,
    /// The lattice the file defines.
    pub spec: LatticeSpec,
    /// The file's Mach number.
    pub mach: f64,
    /// The translation applied to the file's coordinates (x, z) to put the apex at the origin.
    pub shift: [f64; 2],
}

fn syntax(line: usize, keyword: &str, found: &str, expected: &'static str) -> AeroError {
    AeroError::AvlSyntax {
        line,
        keyword: keyword.to_string(),
        found: found.to_string(),
        expected,
    }
}

fn unsupported(line: usize, keyword: &str, reason: &'static str) -> AeroError {
    AeroError::AvlUnsupported {
        line,
        keyword: keyword.to_string(),
        reason,
    }
}

/// The data lines of a file: (1-based line number, text without comments), blank lines dropped.
fn data_lines(text: &str) -> Vec<(usize, &str)> {
    text.lines()
        .enumerate()
        .filter_map(|(k, l)| {
            let end = l.find(['#', '!']).unwrap_or(l.len());
            let t = l[..end].trim();
            (!t.is_empty()).then_some((k + 1, t))
        })
        .collect()
}

/// Leading numbers of a line (AVL reads free format; it stops at the first word).
fn numbers(line: usize, keyword: &str, text: &str, min: usize, expected: &'static str) -> Result<Vec<f64>, AeroError> {
    let mut out = Vec::new();
    for tok in text
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
    {
        match tok.parse::<f64>() {
            Ok(v) if v.is_finite() => out.push(v),
            Ok(_) => return Err(syntax(line, keyword, tok, expected)),
            Err(_) if out.len() >= min => break,
            Err(_) => return Err(syntax(line, keyword, tok, expected)),
        }
    }
    if out.len() < min {
        return Err(syntax(line, keyword, text, expected));
    }
    Ok(out)
}

fn count(line: usize, keyword: &str, v: f64, what: &'static str) -> Result<usize, AeroError> {
    if v >= 1.0 && v.fract() == 0.0 && v <= crate::lattice::MAX_PER_DIRECTION as f64 {
        Ok(v as usize)
    } else {
        Err(syntax(line, keyword, &v.to_string(), what))
    }
}

fn spacing(line: usize, keyword: &str, v: f64) -> Result<f64, AeroError> {
    if v.abs() <= 3.0 {
        Ok(v)
    } else {
        Err(syntax(line, keyword, &v.to_string(), "a spacing parameter in [-3, 3]"))
    }
}

/// The keyword of a line, if it starts with one AVL knows (first four letters, any case).
fn keyword(text: &str) -> Option<&'static str> {
    const KEYWORDS: [&str; 20] = [
        "SURFACE",
        "BODY",
        "COMPONENT",
        "INDEX",
        "YDUPLICATE",
        "SCALE",
        "TRANSLATE",
        "ANGLE",
        "NOWAKE",
        "NOALBE",
        "NOLOAD",
        "SECTION",
        "NACA",
        "AIRFOIL",
        "AFILE",
        "BFILE",
        "CLAF",
        "CDCL",
        "CONTROL",
        "DESIGN",
    ];
    let word = text.split_whitespace().next()?;
    if word.len() < 4 || !word.chars().all(|c| c.is_ascii_alphabetic()) {
        return None;
    }
    let head = word[..4].to_ascii_uppercase();
    KEYWORDS.into_iter().find(|k| k[..4] == head)
}

fn in_surface<'a>(
    s: &'a mut Option<AvlSurface>,
    line: usize,
    kw: &str,
    t: &str,
) -> Result<&'a mut AvlSurface, AeroError> {
    s.as_mut()
        .ok_or_else(|| syntax(line, kw, t, "a SURFACE before this keyword"))
}

impl AvlFile {
    /// Parse the text of an AVL file.
    pub fn parse(text: &str) -> Result<Self, AeroError> {
        let lines = data_lines(text);
        let mut it = lines.iter().copied().peekable();
        let mut next = |what: &'static str, last: usize| {
            it.next()
                .ok_or_else(|| syntax(last + 1, what, "end of file", "more lines"))
        };
        let (l0, title) = next("title", 0)?;
        let (l1, t) = next("Mach", l0)?;
        let mach = numbers(l1, "Mach", t, 1, "the Mach number")?[0];
        let (l2, t) = next("iYsym iZsym Zsym", l1)?;
        let s = numbers(l2, "iYsym iZsym Zsym", t, 3, "three numbers iYsym iZsym Zsym")?;
        let (l3, t) = next("Sref Cref Bref", l2)?;
        let r = numbers(l3, "Sref Cref Bref", t, 3, "three numbers Sref Cref Bref")?;
        let (l4, t) = next("Xref Yref Zref", l3)?;
        let m = numbers(l4, "Xref Yref Zref", t, 3, "three numbers Xref Yref Zref")?;
        let mut file = AvlFile {
            title: title.to_string(),
            mach,
            symmetry: (s[0] as i64, s[1] as i64, s[2]),
            symmetry_line: l2,
            reference: [r[0], r[1], r[2]],
            moment_reference: [m[0], m[1], m[2]],
            surfaces: Vec::new(),
        };
        let rest: Vec<(usize, &str)> = it.collect();
        let mut k = 0;
        // optional CDp: a number line before the first keyword
        if let Some(&(line, t)) = rest.first()
            && keyword(t).is_none()
        {
            let cdp = numbers(line, "CDp", t, 1, "the profile drag CDp, or a keyword")?[0];
            if cdp != 0.0 {
                return Err(unsupported(
                    line,
                    "CDp",
                    "profile drag is not modelled (a potential-flow lattice): expected 0",
                ));
            }
            k = 1;
        }
        let mut surface: Option<AvlSurface> = None;
        let take = |k: &mut usize, kw: &str, line: usize| -> Result<(usize, &str), AeroError> {
            *k += 1;
            rest.get(*k)
                .copied()
                .ok_or_else(|| syntax(line + 1, kw, "end of file", "a data line"))
        };
        while k < rest.len() {
            let (line, t) = rest[k];
            let Some(kw) = keyword(t) else {
                return Err(syntax(
                    line,
                    "keyword",
                    t,
                    "an AVL keyword (SURFACE, SECTION, YDUPLICATE, ...)",
                ));
            };
            match kw {
                "SURFACE" => {
                    if let Some(done) = surface.take() {
                        file.surfaces.push(done);
                    }
                    let (_, name) = take(&mut k, kw, line)?;
                    let (ln, d) = take(&mut k, kw, line)?;
                    let v = numbers(ln, "SURFACE", d, 2, "Nchord Cspace [Nspan Sspace]")?;
                    let chord = (
                        count(ln, "Nchord", v[0], "a whole number of chordwise vortices >= 1")?,
                        spacing(ln, "Cspace", v[1])?,
                    );
                    let span = match v.len() {
                        2 => None,
                        3 => return Err(syntax(ln, "SURFACE", d, "Nchord Cspace, or Nchord Cspace Nspan Sspace")),
                        _ => Some((
                            count(ln, "Nspan", v[2], "a whole number of spanwise vortices >= 1")?,
                            spacing(ln, "Sspace", v[3])?,
                        )),
                    };
                    surface = Some(AvlSurface {
                        name: name.to_string(),
                        line,
                        chord,
                        span,
                        y_duplicate: None,
                        scale: [1.0; 3],
                        translate: [0.0; 3],
                        angle: 0.0,
                        sections: Vec::new(),
                    });
                }
                "YDUPLICATE" => {
                    let (ln, d) = take(&mut k, kw, line)?;
                    in_surface(&mut surface, line, kw, t)?.y_duplicate =
                        Some(numbers(ln, kw, d, 1, "the y of the mirror plane")?[0]);
                }
                "SCALE" | "TRANSLATE" => {
                    let (ln, d) = take(&mut k, kw, line)?;
                    let v = numbers(ln, kw, d, 3, "three numbers (x, y, z)")?;
                    let s = in_surface(&mut surface, line, kw, t)?;
                    if kw == "SCALE" {
                        if v[..3].iter().any(|&x| x <= 0.0) {
                            return Err(syntax(ln, kw, d, "three positive scale factors"));
                        }
                        s.scale = [v[0], v[1], v[2]];
                    } else {
                        s.translate = [v[0], v[1], v[2]];
                    }
                }
                "ANGLE" => {
                    let (ln, d) = take(&mut k, kw, line)?;
                    in_surface(&mut surface, line, kw, t)?.angle = numbers(ln, kw, d, 1, "an incidence in deg")?[0];
                }
                "SECTION" => {
                    let (ln, d) = take(&mut k, kw, line)?;
                    let v = numbers(ln, kw, d, 5, "Xle Yle Zle Chord Ainc [Nspan Sspace]")?;
                    let span = match v.len() {
                        5 => None,
                        6 => return Err(syntax(ln, kw, d, "Xle Yle Zle Chord Ainc, or with Nspan Sspace")),
                        _ => Some((
                            count(ln, "Nspan", v[5], "a whole number of spanwise vortices >= 1")?,
                            spacing(ln, "Sspace", v[6])?,
                        )),
                    };
                    if v[3] < 0.0 {
                        return Err(syntax(ln, "Chord", &v[3].to_string(), "a chord >= 0"));
                    }
                    in_surface(&mut surface, line, kw, t)?.sections.push(AvlSection {
                        line: ln,
                        leading_edge: [v[0], v[1], v[2]],
                        chord: v[3],
                        incidence: v[4],
                        span,
                    });
                }
                "NACA" => {
                    // a symmetric NACA section (00xx) has a straight camber line: a flat plate
                    // to a vortex lattice, which ignores thickness
                    let (ln, d) = take(&mut k, kw, line)?;
                    let digits = d.split_whitespace().next().unwrap_or("");
                    in_surface(&mut surface, line, kw, t)?;
                    if !(digits.len() == 4 && digits.starts_with("00") && digits.chars().all(|c| c.is_ascii_digit())) {
                        return Err(unsupported(
                            ln,
                            "NACA",
                            "cambered sections are not supported (our lattice is flat): expected a symmetric 00xx section",
                        ));
                    }
                }
                "CLAF" => {
                    let (ln, d) = take(&mut k, kw, line)?;
                    in_surface(&mut surface, line, kw, t)?;
                    if numbers(ln, kw, d, 1, "the lift-slope factor")?[0] != 1.0 {
                        return Err(unsupported(
                            ln,
                            "CLAF",
                            "a section lift-slope factor other than 1 is not supported",
                        ));
                    }
                }
                "AFILE" | "AIRFOIL" | "BFILE" => {
                    return Err(unsupported(
                        line,
                        kw,
                        "cambered or tabulated sections are not supported (our lattice is flat)",
                    ));
                }
                "BODY" => return Err(unsupported(line, kw, "slender bodies are not modelled")),
                "COMPONENT" | "INDEX" => {
                    return Err(unsupported(
                        line,
                        kw,
                        "component grouping is not supported (one lattice, no surface interaction groups)",
                    ));
                }
                "CONTROL" => return Err(unsupported(line, kw, "control surfaces are not modelled")),
                "DESIGN" => return Err(unsupported(line, kw, "design variables are not modelled")),
                "CDCL" => return Err(unsupported(line, kw, "profile drag polars are not modelled")),
                // NOWAKE, NOALBE, NOLOAD
                _ => {
                    return Err(unsupported(
                        line,
                        kw,
                        "this surface flag changes the lattice's physics and is not modelled",
                    ));
                }
            }
            k += 1;
        }
        if let Some(done) = surface.take() {
            file.surfaces.push(done);
        }
        Ok(file)
    }

    /// The geometry and lattice this file defines.
    ///
    /// Supported: one wing surface with `YDUPLICATE 0` whose sections, after `SCALE` and
    /// `TRANSLATE`, lie in one plane $z$ = const from the centreline $y = 0$ outboard, with one
    /// incidence (`Ainc` + `ANGLE`, the same on every section); optionally one vertical fin
    /// surface (no `YDUPLICATE`, two sections on $y = 0$ rising from the wing plane, `Ainc` 0).
    /// The spanwise spacing must be given on the `SURFACE` line. The apex is moved to the
    /// origin and the wing plane to $z = 0$ (the moment reference moves with them).
    pub fn to_geometry(&self) -> Result<AvlModel, AeroError> {
        let (iy, iz, _) = self.symmetry;
        if iy != 0 || iz != 0 {
            return Err(unsupported(
                self.symmetry_line,
                "iYsym iZsym",
                "symmetry planes are not supported (lateral derivatives need the whole wing): expected 0 0 and YDUPLICATE",
            ));
        }
        let mut wing = None;
        let mut fin = None;
        for s in &self.surfaces {
            if s.sections.len() < 2 {
                return Err(syntax(s.line, "SURFACE", &s.name, "at least two SECTIONs"));
            }
            let pts: Vec<([f64; 3], f64, f64, usize)> = s
                .sections
                .iter()
                .map(|c| {
                    let p = c.leading_edge;
                    (
                        [
                            s.scale[0] * p[0] + s.translate[0],
                            s.scale[1] * p[1] + s.translate[1],
                            s.scale[2] * p[2] + s.translate[2],
                        ],
                        s.scale[0] * c.chord,
                        c.incidence + s.angle,
                        c.line,
                    )
                })
                .collect();
            let vertical = pts.iter().all(|p| p.0[1] == 0.0) && s.y_duplicate.is_none();
            if vertical {
                if fin.is_some() {
                    return Err(unsupported(
                        s.line,
                        "SURFACE",
                        "more than one fin surface is not supported",
                    ));
                }
                fin = Some((s, pts));
            } else {
                if wing.is_some() {
                    return Err(unsupported(
                        s.line,
                        "SURFACE",
                        "more than one wing surface is not supported (one planform per lattice)",
                    ));
                }
                wing = Some((s, pts));
            }
        }
        let Some((ws, wp)) = wing else {
            return Err(syntax(
                self.surfaces.first().map_or(1, |s| s.line),
                "SURFACE",
                "no wing",
                "one wing SURFACE with YDUPLICATE 0",
            ));
        };
        match ws.y_duplicate {
            Some(0.0) => {}
            Some(_) => {
                return Err(unsupported(
                    ws.line,
                    "YDUPLICATE",
                    "a mirror plane off the centreline is not supported: expected YDUPLICATE 0.0",
                ));
            }
            None => {
                return Err(unsupported(
                    ws.line,
                    "SURFACE",
                    "a wing without YDUPLICATE 0.0 (one half only) is not supported",
                ));
            }
        }
        let (z0, x0) = (wp[0].0[2], wp[0].0[0]);
        for p in &wp {
            if p.0[2] != z0 {
                return Err(unsupported(
                    p.3,
                    "SECTION",
                    "a non-planar wing (Zle varying: dihedral) is not supported: our lattice is flat",
                ));
            }
            if p.2 != wp[0].2 {
                return Err(unsupported(
                    p.3,
                    "SECTION",
                    "twist (Ainc + ANGLE varying between sections) is not supported: our lattice has one incidence",
                ));
            }
        }
        if wp[0].0[1] != 0.0 {
            return Err(unsupported(
                wp[0].3,
                "SECTION",
                "the first wing section must lie on the centreline Yle = 0 (after SCALE and TRANSLATE)",
            ));
        }
        let le: Vec<[f64; 2]> = wp.iter().map(|p| [p.0[0] - x0, p.0[1]]).collect();
        let te: Vec<[f64; 2]> = wp.iter().map(|p| [p.0[0] - x0 + p.1, p.0[1]]).collect();
        let mut w = Wing::polygon(le, te)?;
        if wp[0].2 != 0.0 {
            w = w.with_incidence(wp[0].2.to_radians())?;
        }
        let (nc, cspace) = ws.chord;
        let Some((ns, sspace)) = ws.span else {
            let line = ws
                .sections
                .iter()
                .find(|c| c.span.is_some())
                .map_or(ws.line, |c| c.line);
            return Err(unsupported(
                line,
                "SECTION",
                "per-section spanwise spacing is not supported: give Nspan Sspace on the SURFACE line",
            ));
        };
        let mut spec =
            LatticeSpec::new(ns, nc, Spacing::Avl(0.0)).with_spacing(Spacing::Avl(sspace), Spacing::Avl(cspace));
        let fin = match fin {
            None => None,
            Some((fs, fp)) => {
                if fp.len() != 2 {
                    return Err(unsupported(
                        fs.line,
                        "SURFACE",
                        "a fin needs exactly two sections (root and tip)",
                    ));
                }
                let (root, tip) = (&fp[0], &fp[1]);
                if root.0[2] != z0 || tip.0[2] <= z0 {
                    return Err(unsupported(
                        tip.3,
                        "SECTION",
                        "a fin must rise from the wing plane: root Zle on the wing plane, tip above it",
                    ));
                }
                if root.2 != 0.0 || tip.2 != 0.0 {
                    return Err(unsupported(
                        root.3,
                        "SECTION",
                        "fin incidence is not supported: expected Ainc 0",
                    ));
                }
                let Some((fns, fss)) = fs.span else {
                    return Err(unsupported(
                        fs.line,
                        "SURFACE",
                        "per-section spanwise spacing is not supported: give Nspan Sspace on the SURFACE line",
                    ));
                };
                if fss != sspace || fs.chord.1 != cspace {
                    return Err(unsupported(
                        fs.line,
                        "SURFACE",
                        "the fin's Cspace and Sspace must equal the wing's (one spacing per lattice)",
                    ));
                }
                spec.fin_n_span = Some(fns);
                spec.fin_n_chord = Some(fs.chord.0);
                let h = tip.0[2] - z0;
                Some(Fin::new(
                    root.1,
                    tip.1,
                    ((tip.0[0] - root.0[0]) / h).atan(),
                    h,
                    root.0[0] - x0,
                )?)
            }
        };
        let [sref, cref, bref] = self.reference;
        let [xr, yr, zr] = self.moment_reference;
        let geometry = Geometry::new(
            w,
            fin,
            MomentReference::new(xr - x0, yr, zr - z0)?,
            ReferenceOverrides {
                area: Some(sref),
                span: Some(bref),
                chord: Some(cref),
            },
        )?;
        Ok(AvlModel {
            geometry,
            spec,
            mach: self.mach,
            shift: [-x0, -z0],
        })
    }
}
