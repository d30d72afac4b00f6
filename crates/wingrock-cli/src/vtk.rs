//! ParaView output (`--vtk DIR`, docs/paraview.md): the lattice panels with their circulation
//! and load, and for unsteady runs the bound rings and the shed wake sheets, as VTK XML
//! PolyData (`.vtp`, written by the `vtkio` crate) with a `.pvd` collection naming the time
//! of each file.
//!
//! Axes are the lattice's geometry axes: $x$ aft from the apex, $y$ right, $z$ up (ParaView's
//! view up is then $+z$). Steady lattices are in the case's length unit; unsteady snapshots in
//! root chords, as `wingrock_unsteady` holds them.

use std::path::{Path, PathBuf};
use vtkio::model::{Attribute, Attributes, ByteOrder, DataSet, IOBuffer, PolyDataPiece, Version, VertexNumbers, Vtk};
use wingrock_aero::{Geometry, Lattice, Surface};
use wingrock_unsteady::{SheetKind, WakeSnapshot};

/// Quadrilaterals with per-cell arrays: the corners of each are its own four points (panels
/// of different strips do not share corners where the outline has a kink in chordwise spacing).
#[derive(Debug, Default)]
pub struct QuadMesh {
    /// Corner points.
    pub points: Vec<[f64; 3]>,
    /// Corner indices of each quad, in ring order.
    pub quads: Vec<[usize; 4]>,
    /// Named per-cell arrays, one value per quad.
    pub cell_data: Vec<(&'static str, Vec<f64>)>,
}

impl QuadMesh {
    fn quad(&mut self, corners: [[f64; 3]; 4]) {
        let k = self.points.len();
        self.points.extend(corners);
        self.quads.push([k, k + 1, k + 2, k + 3]);
    }
}

/// The panels of `lattice` with `gamma` (Γ/V per vortex, a length) and the load coefficient
/// $\Delta C_p = 2(\Gamma/V)/\Delta x$ of each panel ($\Delta x$ its chordwise length at mid-strip:
/// the Kutta–Joukowski force $\rho V \Gamma$ per unit span spread over the panel's chord, with the
/// freestream velocity only).
pub fn lattice_mesh(geometry: &Geometry, lattice: &Lattice, gamma: &[f64]) -> QuadMesh {
    let mut m = QuadMesh::default();
    let (mut g, mut dcp, mut surface) = (Vec::new(), Vec::new(), Vec::new());
    let wing = geometry.wing();
    for st in lattice.strips() {
        let stations = lattice.spec().chord_spacing.chord_stations(st.count).edges;
        let (s0, s1) = match st.surface {
            Surface::Fin => (st.z - 0.5 * st.width, st.z + 0.5 * st.width),
            _ => (st.y.abs() - 0.5 * st.width, st.y.abs() + 0.5 * st.width),
        };
        // leading edge and chord at a spanwise (or, on the fin, vertical) station
        let edge = |s: f64| -> (f64, f64) {
            match st.surface {
                Surface::RightWing => (wing.right().x_le(s), wing.right().chord(s)),
                Surface::LeftWing => (wing.left().x_le(s), wing.left().chord(s)),
                Surface::Fin => geometry.fin().map_or((0.0, 0.0), |f| {
                    (
                        f.x_root_le + s * f.le_sweep.tan(),
                        f.root_chord + (f.tip_chord - f.root_chord) * s / f.height,
                    )
                }),
            }
        };
        let place = |x: f64, s: f64| -> [f64; 3] {
            match st.surface {
                Surface::RightWing => [x, s, 0.0],
                Surface::LeftWing => [x, -s, 0.0],
                Surface::Fin => [x, 0.0, s],
            }
        };
        let ((le0, c0), (le1, c1)) = (edge(s0), edge(s1));
        for i in 0..st.count {
            let (fa, fb) = (stations[i], stations[i + 1]);
            m.quad([
                place(le0 + fa * c0, s0),
                place(le1 + fa * c1, s1),
                place(le1 + fb * c1, s1),
                place(le0 + fb * c0, s0),
            ]);
            let k = st.first + i;
            let gk = gamma.get(k).copied().unwrap_or(f64::NAN);
            g.push(gk);
            dcp.push(2.0 * gk / ((fb - fa) * st.chord));
            surface.push(match st.surface {
                Surface::RightWing => 0.0,
                Surface::LeftWing => 1.0,
                Surface::Fin => 2.0,
            });
        }
    }
    m.cell_data = vec![("gamma", g), ("delta_cp", dcp), ("surface", surface)];
    m
}

/// The bound rings of an unsteady snapshot with their Γ/(V c_r).
pub fn bound_mesh(w: &WakeSnapshot) -> QuadMesh {
    let (rows, cols) = w.bound_shape;
    let nn = cols + 1;
    let mut m = QuadMesh::default();
    let mut g = Vec::with_capacity(rows * cols);
    for i in 0..rows {
        for j in 0..cols {
            let n = |r: usize, c: usize| w.bound_nodes.get(r * nn + c).copied().unwrap_or([f64::NAN; 3]);
            m.quad([n(i, j), n(i, j + 1), n(i + 1, j + 1), n(i + 1, j)]);
            g.push(w.bound_gamma.get(i * cols + j).copied().unwrap_or(f64::NAN));
        }
    }
    m.cell_data = vec![("gamma", g)];
    m
}

/// The shed sheets of an unsteady snapshot: ring row $k$ between node row $k-1$ (the edge for
/// $k = 0$) and node row $k$, newest first. Cell arrays: `gamma`, `sheet` (its index),
/// `row_age` ($k$) and `leading_edge` (1 on a leading-edge sheet, 0 on the trailing edge's).
pub fn wake_mesh(w: &WakeSnapshot) -> QuadMesh {
    let mut m = QuadMesh::default();
    let (mut g, mut sheet, mut age, mut le) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (s, sh) in w.sheets.iter().enumerate() {
        let mut prev = &sh.edge;
        for (k, row) in sh.rows.iter().enumerate() {
            for j in 0..prev.len().saturating_sub(1).min(row.len().saturating_sub(1)) {
                m.quad([prev[j], prev[j + 1], row[j + 1], row[j]]);
                g.push(sh.gamma.get(k).and_then(|r| r.get(j)).copied().unwrap_or(f64::NAN));
                sheet.push(s as f64);
                age.push(k as f64);
                le.push(f64::from(u8::from(sh.kind == SheetKind::LeadingEdge)));
            }
            prev = row;
        }
    }
    m.cell_data = vec![("gamma", g), ("sheet", sheet), ("row_age", age), ("leading_edge", le)];
    m
}

/// Write `mesh` as VTK XML PolyData.
pub fn write_vtp(path: &Path, title: &str, mesh: &QuadMesh) -> Result<(), String> {
    let connectivity: Vec<u64> = mesh.quads.iter().flatten().map(|&k| k as u64).collect();
    let offsets: Vec<u64> = (1..=mesh.quads.len() as u64).map(|k| 4 * k).collect();
    let piece = PolyDataPiece {
        points: IOBuffer::F64(mesh.points.iter().flatten().copied().collect()),
        polys: Some(VertexNumbers::XML { connectivity, offsets }),
        data: Attributes {
            point: Vec::new(),
            cell: mesh
                .cell_data
                .iter()
                .map(|(name, v)| Attribute::scalars(*name, 1).with_data(v.clone()))
                .collect(),
        },
        ..Default::default()
    };
    let vtk = Vtk {
        version: Version::new((1, 0)),
        title: title.to_string(),
        byte_order: ByteOrder::LittleEndian,
        data: DataSet::inline(piece),
        file_path: None,
    };
    vtk.export(path)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// A ParaView collection (`.pvd`): `(time, part, file)` per entry, file names relative to the
/// collection. vtkio reads and writes data sets, not collections; the format is a few lines
/// of XML (VTK's `vtkPVDReader`).
pub fn write_pvd(path: &Path, entries: &[(f64, usize, String)]) -> Result<(), String> {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    for (t, part, file) in entries {
        s.push_str(&format!(
            "    <DataSet timestep=\"{t}\" group=\"\" part=\"{part}\" file=\"{}\"/>\n",
            file.replace('&', "&amp;").replace('"', "&quot;").replace('<', "&lt;")
        ));
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn prepare(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create --vtk directory {}: {e}", dir.display()))
}

/// `--vtk DIR` of `aero` and `derivatives`: `lattice_<k>.vtp` per state (time = its index) and
/// `lattice.pvd`.
pub fn write_steady(
    dir: &Path,
    title: &str,
    geometry: &Geometry,
    lattice: &Lattice,
    states: &[(String, Vec<f64>)],
) -> Result<Vec<PathBuf>, String> {
    prepare(dir)?;
    let mut entries = Vec::new();
    let mut files = Vec::new();
    for (k, (label, gamma)) in states.iter().enumerate() {
        let name = format!("lattice_{k}.vtp");
        let p = dir.join(&name);
        write_vtp(
            &p,
            &format!("{title}: {label}"),
            &lattice_mesh(geometry, lattice, gamma),
        )?;
        entries.push((k as f64, 0, name));
        files.push(p);
    }
    let pvd = dir.join("lattice.pvd");
    write_pvd(&pvd, &entries)?;
    files.push(pvd);
    Ok(files)
}

/// `--vtk DIR` of `unsteady`: `bound_<k>.vtp` and `wake_<k>.vtp` per saved snapshot (part 0
/// and 1 at its time, t V/c_r) and `unsteady.pvd`.
pub fn write_unsteady(dir: &Path, title: &str, snapshots: &[(f64, &WakeSnapshot)]) -> Result<Vec<PathBuf>, String> {
    prepare(dir)?;
    let mut entries = Vec::new();
    let mut files = Vec::new();
    for (k, (t, w)) in snapshots.iter().enumerate() {
        for (part, stem, mesh) in [(0, "bound", bound_mesh(w)), (1, "wake", wake_mesh(w))] {
            let name = format!("{stem}_{k}.vtp");
            let p = dir.join(&name);
            write_vtp(&p, &format!("{title}: {stem}, t V/c_r = {t}"), &mesh)?;
            entries.push((*t, part, name));
            files.push(p);
        }
    }
    let pvd = dir.join("unsteady.pvd");
    write_pvd(&pvd, &entries)?;
    files.push(pvd);
    Ok(files)
}
