//! SVG plots (plotters, SVG backend only: no system fonts, the viewer draws the text).
//!
//! One small chart function, [`chart`], draws titled axes with units, solid and dashed curves
//! and markers, and a legend; the sweep command builds the paper's pictures from it: A(α) and
//! P(α) with measured points (Figs. 1–2), the C_l–φ loops (Figs. 3–4), the time history, the
//! phase portrait with the average ellipse of Eq. 23, and the C_l derivatives against α.
//! Non-finite samples are dropped, never drawn.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// Filled markers, e.g. for measured points.
    Filled,
}

/// One curve: a label, its points (x, y) and how to draw it. `None` in `points` breaks the line.
#[derive(Debug, Clone)]
pub struct Curve {
    /// Legend text (empty: no legend entry).
    pub label: String,
    /// The samples; `None` ends a segment.
    pub points: Vec<Option<(f64, f64)>>,
    /// Line style.
    pub stroke: Stroke,
    /// Index into the palette.
    pub color: usize,
}

impl Curve {
    /// A curve from finite points (non-finite ones become gaps).
    pub fn new(
        label: impl Into<String>,
        points: impl IntoIterator<Item = (f64, f64)>,
        stroke: Stroke,
        color: usize,
    ) -> Self {
        Self {
            label: label.into(),
            points: points
                .into_iter()
                .map(|(x, y)| (x.is_finite() && y.is_finite()).then_some((x, y)))
                .collect(),
            stroke,
            color,
        }
    }
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
    RGBColor(127, 127, 127),
];

/// A palette colour (cycled).
fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// The data range of the curves, padded by 5 % (a degenerate range gets ±1 or ±10 %).
fn range(curves: &[Curve], axis: fn(&(f64, f64)) -> f64, include_zero: bool) -> (f64, f64) {
    let (mut lo, mut hi) = curves
        .iter()
        .flat_map(|c| c.points.iter().flatten())
        .map(axis)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    if include_zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    if hi - lo <= 1e-12 * (hi.abs() + lo.abs()).max(1e-300) {
        let pad = if hi.abs() > 0.0 { 0.1 * hi.abs() } else { 1.0 };
        return (lo - pad, hi + pad);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// Options of a chart.
#[derive(Debug, Clone)]
pub struct Chart<'a> {
    /// Title (top).
    pub title: &'a str,
    /// x-axis label with units.
    pub x_label: &'a str,
    /// y-axis label with units.
    pub y_label: &'a str,
    /// Extend the y range to include 0.
    pub y_zero: bool,
    /// Extend the x range to include 0.
    pub x_zero: bool,
    /// Second title line (e.g. the case name), smaller.
    pub subtitle: &'a str,
    /// Room above the data for the legend, as a fraction of the y range.
    pub headroom: f64,
    /// Drawn across the plot area when no line (solid or dashed curve) has a point: why the
    /// frame is empty. Empty: none.
    pub empty_note: &'a str,
}

/// Draw `curves` into an SVG document.
pub fn chart(c: &Chart<'_>, curves: &[Curve]) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        draw(&root, c, curves).map_err(|e| format!("plot \"{}\": {e}", c.title))?;
        root.present().map_err(|e| format!("plot \"{}\": {e}", c.title))?;
    }
    Ok(svg)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn draw(root: &Area<'_>, c: &Chart<'_>, curves: &[Curve]) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(62);
    top.draw(&Text::new(
        c.title.to_string(),
        (450, 10),
        ("sans-serif", 20)
            .into_font()
            .into_text_style(&top)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    top.draw(&Text::new(
        c.subtitle.to_string(),
        (450, 38),
        ("sans-serif", 14)
            .into_font()
            .into_text_style(&top)
            .pos(Pos::new(HPos::Center, VPos::Top))
            .color(&RGBColor(90, 90, 90)),
    ))?;
    let (x0, x1) = range(curves, |p| p.0, c.x_zero);
    let (y0, mut y1) = range(curves, |p| p.1, c.y_zero);
    y1 += c.headroom * (y1 - y0);
    let mut chart = ChartBuilder::on(&body)
        .margin(18)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(c.x_label)
        .y_desc(c.y_label)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    // markers are measurements: the note is about the lines (the computed curves)
    let no_data = curves
        .iter()
        .filter(|c| c.stroke != Stroke::Filled)
        .all(|c| c.points.iter().flatten().next().is_none());
    if no_data && !c.empty_note.is_empty() {
        let (xm, ym) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        chart.draw_series(std::iter::once(Text::new(
            c.empty_note.to_string(),
            (xm, ym),
            ("sans-serif", 18)
                .into_font()
                .into_text_style(&body)
                .pos(Pos::new(HPos::Center, VPos::Center))
                .color(&RGBColor(90, 90, 90)),
        )))?;
    }
    let mut any_label = false;
    for curve in curves {
        let col = color(curve.color);
        let segments = curve.points.split(Option::is_none).filter(|s| !s.is_empty());
        let mut labelled = curve.label.is_empty();
        for seg in segments {
            let pts: Vec<(f64, f64)> = seg.iter().flatten().copied().collect();
            // A line through one point draws nothing: a lone point (a one-point branch) is a
            // marker, so that it is seen.
            let lone = pts.len() == 1;
            let anno = match curve.stroke {
                Stroke::Solid | Stroke::Dashed if lone => {
                    chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, col.filled())))?
                }
                Stroke::Solid => chart.draw_series(LineSeries::new(pts, col.stroke_width(2)))?,
                Stroke::Dashed => chart.draw_series(DashedLineSeries::new(pts, 8, 5, col.stroke_width(2)))?,
                Stroke::Filled => chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 5, col.filled())))?,
            };
            if !labelled {
                labelled = true;
                any_label = true;
                let anno = anno.label(curve.label.clone());
                match curve.stroke {
                    Stroke::Filled => {
                        anno.legend(move |(x, y)| Circle::new((x + 11, y), 4, col.filled()));
                    }
                    Stroke::Solid => {
                        anno.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], col.stroke_width(2)));
                    }
                    // the legend sample repeats the curve's dash (8 on, 5 off)
                    Stroke::Dashed => {
                        anno.legend(move |(x, y)| {
                            EmptyElement::at((x, y))
                                + PathElement::new(vec![(0, 0), (8, 0)], col.stroke_width(2))
                                + PathElement::new(vec![(13, 0), (21, 0)], col.stroke_width(2))
                        });
                    }
                }
            }
        }
    }
    if any_label {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(("sans-serif", 15))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    Ok(())
}
