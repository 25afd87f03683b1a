//! The plan-quality plot of a bench: per scene and method, the mean agent path length of the
//! solved runs' plans as the search found them (hollow) and as reported after the plan
//! optimizer (filled), joined by a line. Written as SVG and PNG like the other plots.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::plots::{DrawResult, both, legend_and_present};
use super::runs::RunRecord;
use super::summary::mean_std;

/// Per method: (x, raw mean length, reported mean length) per scene it solved.
type Lengths = Vec<(String, Vec<(f64, f64, f64)>)>;

fn lengths(records: &[RunRecord], scenes: &[String], methods: &[String]) -> Lengths {
    methods
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let shift = (k as f64 - (methods.len() as f64 - 1.0) / 2.0) * 0.12;
            let points = scenes
                .iter()
                .enumerate()
                .filter_map(|(i, s)| {
                    let rs: Vec<&RunRecord> = records
                        .iter()
                        .filter(|r| &r.scene == s && &r.method == m && r.solved)
                        .collect();
                    let raw: Vec<f64> = rs.iter().filter_map(|r| r.length_raw).collect();
                    let done: Vec<f64> = rs.iter().filter_map(|r| r.length).collect();
                    Some((i as f64 + shift, mean_std(&raw)?.0, mean_std(&done)?.0))
                })
                .collect();
            (m.clone(), points)
        })
        .collect()
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    data: &Lengths,
    scenes: &[String],
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let top = data
        .iter()
        .flat_map(|d| d.1.iter().map(|p| p.1.max(p.2)))
        .fold(1.0f64, f64::max)
        * 1.08;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Agent path length per scene: raw plan (hollow) and optimized (filled)",
            ("sans-serif", 22),
        )
        .margin(16)
        .x_label_area_size(90)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..(scenes.len() as f64 - 0.5), 0.0..top)?;
    chart
        .configure_mesh()
        .y_desc("mean path length of solved runs, m")
        .x_labels(scenes.len().max(1))
        .x_label_formatter(&|v| {
            let i = v.round();
            if (v - i).abs() < 1e-6 && i >= 0.0 {
                scenes.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .label_style(("sans-serif", 13))
        .x_label_style(
            ("sans-serif", 12)
                .into_font()
                .transform(FontTransform::Rotate90),
        )
        .draw()?;
    for (i, (m, points)) in data.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        for &(x, raw, done) in points {
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x, raw), (x, done)],
                color.stroke_width(2),
            )))?;
        }
        chart.draw_series(
            points
                .iter()
                .map(|&(x, raw, _)| Circle::new((x, raw), 5, color.stroke_width(2))),
        )?;
        chart
            .draw_series(
                points
                    .iter()
                    .map(|&(x, _, done)| Circle::new((x, done), 5, color.filled())),
            )?
            .label(m.clone())
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, color.filled()));
    }
    legend_and_present(chart, &root)
}

/// The raw and optimized mean path length per scene and method (`stem`.svg, .png).
pub fn quality_plot(
    records: &[RunRecord],
    scenes: &[String],
    methods: &[String],
    stem: &Path,
) -> Result<Vec<PathBuf>, String> {
    let data = lengths(records, scenes, methods);
    both(stem, |r| draw(r, &data, scenes), |r| draw(r, &data, scenes))
}
