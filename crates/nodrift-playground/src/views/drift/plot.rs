//! The drift view's plot: each strategy's relative scale (or orthogonality) error against the
//! frame, log-log, with the seed's table as points.

use egui_plot::{Corner, Legend, Line, MarkerShape, Plot, PlotPoints, Points};
use nodrift::drift::{SEED_TABLE, Simulator};

use super::{strategy_color, strategy_title};
use crate::views::ViewContext;

/// log10 of the plot's floor: errors of exactly 0 are drawn here, labelled "0".
const FLOOR: f64 = -10.0;

/// The plot and its heading; `show_orthogonality` is the heading's switch.
pub(super) fn show(
    ui: &mut egui::Ui,
    cx: &mut ViewContext<'_>,
    sim: &Simulator,
    show_orthogonality: &mut bool,
) {
    ui.add_space(6.0);
    ui.horizontal(|ui| {
        ui.label(egui::RichText::new("Relative scale error vs frame (log-log)").strong());
        ui.checkbox(show_orthogonality, "plot orthogonality error instead");
    });
    let plot_h = (ui.available_height() * 0.55).clamp(180.0, 320.0);
    let show_ortho = *show_orthogonality;
    let response = Plot::new("drift_plot")
        .height(plot_h)
        .legend(Legend::default().position(Corner::LeftTop))
        .x_axis_label("frame")
        .y_axis_label(if show_ortho {
            "orthogonality error"
        } else {
            "relative scale error"
        })
        .x_axis_formatter(|m, _| pow10_label(m.value))
        .y_axis_formatter(|m, _| {
            if (m.value - FLOOR).abs() < 1e-9 {
                "0".to_owned()
            } else {
                pow10_label(m.value)
            }
        })
        .include_y(FLOOR)
        .include_y(-1.0)
        .include_x(0.0)
        .include_x(5.5)
        .allow_scroll(false)
        .show(ui, |plot| {
            for r in sim.strategy_results() {
                let pts: PlotPoints<'_> = r
                    .series
                    .iter()
                    .map(|p| {
                        let e = if show_ortho {
                            p.orthogonality_error
                        } else {
                            p.scale_error
                        };
                        [
                            (p.frame as f64).log10(),
                            if e > 0.0 { e.log10().max(FLOOR) } else { FLOOR },
                        ]
                    })
                    .collect();
                plot.line(
                    Line::new(strategy_title(r.strategy), pts)
                        .color(strategy_color(r.strategy))
                        .width(2.0),
                );
            }
            if !show_ortho {
                let seed: PlotPoints<'_> = SEED_TABLE
                    .iter()
                    .map(|row| [(row.frame as f64).log10(), row.rate.log10()])
                    .collect();
                plot.points(
                    Points::new("seed's table", seed)
                        .shape(MarkerShape::Diamond)
                        .radius(5.0)
                        .filled(true)
                        .color(egui::Color32::WHITE),
                );
            }
        });
    cx.widgets.mark("drift:plot", response.response.rect);
}

/// An axis label at powers of ten ("1", "10", "1e3"), nothing between them.
pub(super) fn pow10_label(v: f64) -> String {
    if (v - v.round()).abs() < 1e-6 {
        let e = v.round() as i32;
        match e {
            0 => "1".to_owned(),
            1 => "10".to_owned(),
            _ => format!("1e{e}"),
        }
    } else {
        String::new()
    }
}
