//! Plots of a bench (plotters): box plots of the time per run for one scene across methods
//! (the paper's Fig. 6), and the time against the number of obstacles. Each is written as SVG
//! and PNG.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;

use super::runs::RunRecord;
use super::summary::median;

/// Where a TrueType font for the plots' text is looked for, after `$SUBGOAL_FONT`.
pub const FONT_PATHS: [&str; 5] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/System/Library/Fonts/Supplemental/Arial.ttf",
    "C:\\Windows\\Fonts\\arial.ttf",
];

/// Registers a system font as "sans-serif" once. Plots need one to lay out their text.
fn font() -> Result<(), String> {
    static FONT: OnceLock<Result<(), String>> = OnceLock::new();
    FONT.get_or_init(|| {
        let candidates = std::env::var_os("SUBGOAL_FONT")
            .map(PathBuf::from)
            .into_iter()
            .chain(FONT_PATHS.iter().map(PathBuf::from));
        for p in candidates {
            if let Ok(bytes) = std::fs::read(&p) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                    return Ok(());
                }
            }
        }
        Err(format!(
            "no TrueType font found for the plots (set SUBGOAL_FONT, or install DejaVu Sans: \
             looked in {})",
            FONT_PATHS.join(", ")
        ))
    })
    .clone()
}

pub(super) type DrawResult<DB> =
    Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

const SIZE: (u32, u32) = (900, 560);

/// Draws a chart's legend (its series' labels, on a light box) and presents the drawing.
pub(super) fn legend_and_present<'a, DB: DrawingBackend, CT: CoordTranslate>(
    mut chart: ChartContext<'a, DB, CT>,
    root: &'a DrawingArea<DB, Shift>,
) -> DrawResult<DB> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()
}

/// Writes `stem.svg` and `stem.png` with the same drawing.
pub(super) fn both(
    stem: &Path,
    draw_svg: impl Fn(DrawingArea<SVGBackend, Shift>) -> DrawResult<SVGBackend>,
    draw_png: impl Fn(DrawingArea<BitMapBackend, Shift>) -> DrawResult<BitMapBackend>,
) -> Result<Vec<PathBuf>, String> {
    font()?;
    let svg = stem.with_extension("svg");
    let png = stem.with_extension("png");
    let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
    draw_svg(root).map_err(|e| format!("{}: {e}", svg.display()))?;
    let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
    draw_png(root).map_err(|e| format!("{}: {e}", png.display()))?;
    Ok(vec![svg, png])
}

/// Solved times per method, in the given method order, with the run count.
fn times_by_method(
    records: &[RunRecord],
    scene: &str,
    methods: &[String],
) -> Vec<(String, Vec<f64>, usize)> {
    methods
        .iter()
        .map(|m| {
            let rs: Vec<&RunRecord> = records
                .iter()
                .filter(|r| r.scene == scene && &r.method == m)
                .collect();
            let t = rs.iter().filter(|r| r.solved).map(|r| r.time).collect();
            (m.clone(), t, rs.len())
        })
        .filter(|(_, _, n)| *n > 0)
        .collect()
}

fn log_range(values: impl Iterator<Item = f64>) -> (f32, f32) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        return (1e-3, 1.0);
    }
    ((lo.max(1e-5) / 2.0) as f32, (hi.max(1e-4) * 2.0) as f32)
}

/// Tukey's box of a sample: quartiles, and whiskers at the most extreme values within 1.5
/// interquartile ranges of the box.
fn tukey(v: &[f64]) -> [f64; 5] {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let q = |p: f64| {
        let x = p * (s.len() - 1) as f64;
        let (i, f) = (x.floor() as usize, x.fract());
        s[i] + f * (s[(i + 1).min(s.len() - 1)] - s[i])
    };
    let (q1, q2, q3) = (q(0.25), q(0.5), q(0.75));
    let iqr = q3 - q1;
    let lo = s
        .iter()
        .copied()
        .find(|&x| x >= q1 - 1.5 * iqr)
        .unwrap_or(q1);
    let hi = s
        .iter()
        .rev()
        .copied()
        .find(|&x| x <= q3 + 1.5 * iqr)
        .unwrap_or(q3);
    [lo, q1, q2, q3, hi]
}

fn draw_box<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    data: &[(String, Vec<f64>, usize)],
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (lo, hi) = log_range(data.iter().flat_map(|d| d.1.iter().copied()));
    let n = data.len();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 24))
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), (lo as f64..hi as f64).log_scale())?;
    let labels: Vec<String> = data
        .iter()
        .map(|(m, t, runs)| format!("{m} ({}/{runs})", t.len()))
        .collect();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_desc("method (solved / runs)")
        .y_desc("time per run, s (log)")
        .x_labels(n.max(1))
        .x_label_formatter(&|v| {
            let i = v.round();
            if (v - i).abs() < 1e-6 && i >= 0.0 {
                labels.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .y_labels(12)
        .y_label_formatter(&|v| format!("{v}"))
        .label_style(("sans-serif", 14))
        .draw()?;
    for (i, (_, t, _)) in data.iter().enumerate() {
        if t.is_empty() {
            continue;
        }
        let x = i as f64;
        let color = Palette99::pick(i).to_rgba();
        let [w0, q1, q2, q3, w1] = tukey(t);
        let line = color.stroke_width(2);
        chart.draw_series([
            Rectangle::new([(x - 0.2, q1), (x + 0.2, q3)], line),
            Rectangle::new([(x - 0.2, q2), (x + 0.2, q2)], color.stroke_width(3)),
        ])?;
        chart.draw_series([
            PathElement::new(vec![(x, q3), (x, w1)], line),
            PathElement::new(vec![(x, q1), (x, w0)], line),
            PathElement::new(vec![(x - 0.1, w1), (x + 0.1, w1)], line),
            PathElement::new(vec![(x - 0.1, w0), (x + 0.1, w0)], line),
        ])?;
        chart.draw_series(
            t.iter()
                .map(|&v| Circle::new((x, v), 3, color.mix(0.6).filled())),
        )?;
    }
    root.present()
}

/// Box plots of the solved runs' times of `scene` per method (`stem`.svg and `stem`.png).
pub fn box_plot(
    records: &[RunRecord],
    scene: &str,
    title: &str,
    methods: &[String],
    stem: &Path,
) -> Result<Vec<PathBuf>, String> {
    let data = times_by_method(records, scene, methods);
    if data.is_empty() {
        return Ok(Vec::new());
    }
    both(
        stem,
        |r| draw_box(r, title, &data),
        |r| draw_box(r, title, &data),
    )
}

/// Per method: (obstacles, time) of every solved run, and (obstacles, median) per count.
type Scaling = Vec<(String, Vec<(f64, f64)>, Vec<(f64, f64)>)>;

fn scaling_data(records: &[RunRecord], methods: &[String]) -> Scaling {
    methods
        .iter()
        .enumerate()
        .map(|(k, m)| {
            // Methods side by side around each count, so that their points do not overlap.
            let shift = (k as f64 - (methods.len() as f64 - 1.0) / 2.0) * 0.08;
            let mut by: BTreeMap<usize, Vec<f64>> = BTreeMap::new();
            for r in records.iter().filter(|r| &r.method == m && r.solved) {
                by.entry(r.obstacles).or_default().push(r.time);
            }
            let points = by
                .iter()
                .flat_map(|(&n, ts)| ts.iter().map(move |&t| (n as f64 + shift, t)))
                .collect();
            let medians = by
                .iter()
                .filter_map(|(&n, ts)| median(ts).map(|md| (n as f64 + shift, md)))
                .collect();
            (m.clone(), points, medians)
        })
        .collect()
}

fn draw_scaling<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    data: &Scaling,
    max_obstacles: usize,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (lo, hi) = log_range(data.iter().flat_map(|d| d.1.iter().map(|p| p.1)));
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Time against the number of movable obstacles",
            ("sans-serif", 24),
        )
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(
            0.5..(max_obstacles as f64 + 0.5),
            (lo as f64..hi as f64).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("movable obstacles besides the goal object")
        .y_desc("time of solved runs, s (log)")
        .y_labels(12)
        .y_label_formatter(&|v| format!("{v}"))
        .x_labels(max_obstacles)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .label_style(("sans-serif", 14))
        .draw()?;
    for (i, (m, points, medians)) in data.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart.draw_series(
            points
                .iter()
                .map(|&(x, y)| Circle::new((x, y), 3, color.mix(0.45).filled())),
        )?;
        chart
            .draw_series(LineSeries::new(
                medians.iter().copied(),
                color.stroke_width(3),
            ))?
            .label(format!("{m} (median)"))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
            });
    }
    legend_and_present(chart, &root)
}

/// The time of solved runs against the number of obstacles, per method (`stem`.svg, .png).
pub fn scaling_plot(
    records: &[RunRecord],
    methods: &[String],
    stem: &Path,
) -> Result<Vec<PathBuf>, String> {
    let max = records
        .iter()
        .map(|r| r.obstacles)
        .max()
        .unwrap_or(1)
        .max(1);
    let data = scaling_data(records, methods);
    both(
        stem,
        |r| draw_scaling(r, &data, max),
        |r| draw_scaling(r, &data, max),
    )
}
