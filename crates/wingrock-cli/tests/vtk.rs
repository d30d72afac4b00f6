//! `--vtk DIR` (docs/paraview.md): the files are read back with vtkio, the crate that wrote
//! them, and their counts and values checked against the lattice computed here.

use crate::support::{fixture, run, temp_case};
use std::path::{Path, PathBuf};
use vtkio::model::{Attribute, DataSet, Piece, VertexNumbers, Vtk};
use wingrock_aero::{AeroModel, AvlFile, FlightState, SolverOptions};

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wingrock-cli-vtk-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Points, polygon connectivity and offsets, and the named cell arrays of a `.vtp`.
struct Read {
    points: Vec<f64>,
    connectivity: Vec<u64>,
    offsets: Vec<u64>,
    cells: Vec<(String, Vec<f64>)>,
}

fn read(p: &Path) -> Read {
    let vtk = Vtk::import(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let DataSet::PolyData { pieces, .. } = vtk.data else {
        panic!("not PolyData")
    };
    let Piece::Inline(piece) = pieces.into_iter().next().unwrap() else {
        panic!("not inline")
    };
    let Some(VertexNumbers::XML { connectivity, offsets }) = piece.polys.clone() else {
        panic!("no XML polygons")
    };
    let cells = piece
        .data
        .cell
        .iter()
        .map(|a| match a {
            Attribute::DataArray(d) => (d.name.clone(), d.data.clone().cast_into::<f64>().unwrap()),
            other => panic!("unexpected attribute {other:?}"),
        })
        .collect();
    Read {
        points: piece.points.cast_into::<f64>().unwrap(),
        connectivity,
        offsets,
        cells,
    }
}

fn cell<'a>(r: &'a Read, name: &str) -> &'a [f64] {
    &r.cells
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no array {name}"))
        .1
}

#[test]
fn derivatives_vtk_reads_back_with_the_lattice_circulation() {
    let avl = fixture("avl/delta_fin.avl");
    let dir = tmp("derivatives");
    let o = run(&[
        "derivatives",
        "--avl",
        avl.to_str().unwrap(),
        "--alpha-deg",
        "4",
        "--alpha-deg",
        "12",
        "--potential",
        "--json",
        "--vtk",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // the same lattice and circulations computed here
    let m = AvlFile::parse(&std::fs::read_to_string(&avl).unwrap())
        .unwrap()
        .to_geometry()
        .unwrap();
    let model = AeroModel::new(m.geometry, &m.spec, &SolverOptions::default()).unwrap();
    let lat = model.lattice();
    let n = lat.len();
    assert_eq!(n, 2 * 10 * 8 + 4 * 8);
    for (k, alpha) in [4.0f64, 12.0].into_iter().enumerate() {
        let r = read(&dir.join(format!("lattice_{k}.vtp")));
        assert_eq!(r.offsets.len(), n, "one quadrilateral per vortex");
        assert_eq!(r.points.len(), 3 * 4 * n);
        assert_eq!(r.offsets.last().copied(), Some(4 * n as u64));
        assert!(r.connectivity.iter().all(|&c| (c as usize) < 4 * n));
        let gamma = model
            .unit_solutions()
            .circulation(&FlightState::steady(alpha.to_radians(), 0.0).unwrap());
        // f64 arrays are written in full (binary, base64): read back exactly
        assert_eq!(cell(&r, "gamma"), gamma.as_slice());
        // every panel's bound leg lies inside its quadrilateral: the bound-leg midpoint's
        // spanwise (vertical on the fin) station between the panel's corners
        for (i, (a, b)) in lat.bound_a().iter().zip(lat.bound_b()).enumerate() {
            let q = &r.points[12 * i..12 * i + 12];
            let (lo, hi) = (0..3).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
                let xs = [q[c], q[3 + c], q[6 + c], q[9 + c]];
                let mid = 0.5 * (a[c] + b[c]);
                let inside = xs.iter().cloned().fold(f64::INFINITY, f64::min) - 1e-12 <= mid
                    && mid <= xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max) + 1e-12;
                assert!(inside, "panel {i}, axis {c}: {mid} outside {xs:?}");
                (lo.min(mid), hi.max(mid))
            });
            let _ = (lo, hi);
        }
        // the panel areas of the wing halves sum to the planform area, S = 0.5 here (the
        // quadrilaterals tile the outline: exact up to round-off)
        let area: f64 = (0..n)
            .filter(|&i| cell(&r, "surface")[i] < 2.0)
            .map(|i| {
                let q = &r.points[12 * i..12 * i + 12];
                let (d1, d2) = ([q[6] - q[0], q[7] - q[1]], [q[9] - q[3], q[10] - q[4]]);
                0.5 * (d1[0] * d2[1] - d1[1] * d2[0]).abs()
            })
            .sum();
        assert!((area - 0.5).abs() < 1e-12, "{area}");
    }
    let pvd = std::fs::read_to_string(dir.join("lattice.pvd")).unwrap();
    assert!(pvd.contains("file=\"lattice_0.vtp\"") && pvd.contains("file=\"lattice_1.vtp\""));
}

#[test]
fn unsteady_vtk_has_the_bound_rings_and_the_wake() {
    // the small case of tests/unsteady.rs: 2 x 2 panels per semispan, 8 steps of 0.25
    let case = r#"name = "small delta"
[geometry]
planform = "delta"
sweep_deg = 80.0
root_chord = 1.0
moment_ref_x = 0.6
[lattice]
n_span = 2
n_chord = 2
[mass]
Ixx = 2.7e-4
[flight]
speed = 50.0
density = 0.002377
alpha_deg = 20.0
[unsteady]
time_step = 0.25
wake_length = 1.0
duration = 2.0
"#;
    let path = temp_case("vtk_unsteady", case);
    let dir = tmp("unsteady");
    let o = run(&[
        "unsteady",
        path.to_str().unwrap(),
        "--motion",
        "impulsive",
        "--json",
        "--vtk",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // eight steps, fewer than the default 100 snapshots: one snapshot per step, k = 0..7
    let bound = read(&dir.join("bound_7.vtp"));
    // 2 chordwise rows x 4 spanwise columns (both semispans) of rings
    assert_eq!(bound.offsets.len(), 2 * 4);
    assert_eq!(bound.points.len(), 3 * 4 * 8);
    assert!(cell(&bound, "gamma").iter().all(|g| g.is_finite()));
    let wake = read(&dir.join("wake_7.vtp"));
    let g = cell(&wake, "gamma");
    let age = cell(&wake, "row_age");
    assert_eq!(g.len(), wake.offsets.len());
    assert!(!g.is_empty());
    // the wake keeps wake_length / time_step = 4 rows behind each edge of 4 panels
    let rows = age.iter().cloned().fold(0.0, f64::max) as usize + 1;
    assert_eq!(rows, 4);
    let trailing = cell(&wake, "leading_edge").iter().filter(|&&s| s == 0.0).count();
    assert_eq!(trailing, 4 * 4);
    // the first snapshot is the wake after one step: one row
    let first = read(&dir.join("wake_0.vtp"));
    let rows0 = cell(&first, "row_age").iter().cloned().fold(0.0, f64::max) as usize + 1;
    assert_eq!(rows0, 1);
    // eight times, two parts (bound lattice and wake) at each, t = 0.25 ... 2.0
    let pvd = std::fs::read_to_string(dir.join("unsteady.pvd")).unwrap();
    let times: Vec<f64> = pvd
        .lines()
        .filter_map(|l| l.split("timestep=\"").nth(1))
        .map(|r| r.split('"').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), 16, "{pvd}");
    for (k, pair) in times.chunks(2).enumerate() {
        assert_eq!(pair[0], pair[1]);
        assert!((pair[0] - 0.25 * (k + 1) as f64).abs() < 1e-9, "{pvd}");
    }
    assert!(pvd.contains("bound_7.vtp") && pvd.contains("wake_7.vtp"));
    // --vtk-every 4: steps 4 and 8
    let dir4 = tmp("unsteady_every4");
    let o = run(&[
        "unsteady",
        path.to_str().unwrap(),
        "--motion",
        "impulsive",
        "--vtk",
        dir4.to_str().unwrap(),
        "--vtk-every",
        "4",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let pvd = std::fs::read_to_string(dir4.join("unsteady.pvd")).unwrap();
    assert_eq!(pvd.matches("timestep=").count(), 4, "{pvd}");
    assert!(dir4.join("wake_1.vtp").exists() && !dir4.join("wake_2.vtp").exists());
}
