//! The drift view's plot: each strategy's relative scale (or orthogonality) error against the
//! frame, log-log, with the seed's table as points.

use egui_plot::{Corner, Legend, Line, LineStyle, MarkerShape, Plot, PlotPoints, Points};
use nodrift::drift::{SEED_TABLE, Simulator, Strategy};

use super::{strategy_color, strategy_title};
use crate::views::ViewContext;

/// log10 of the plot's floor: errors of exactly 0 are drawn here, labelled "0".
const FLOOR: f64 = -10.0;

/// How a strategy's curve is drawn: width and dashes, so that curves lying on each other stay
/// visible (the wider under the narrower, solid under dashed). The exact strategies all lie on
/// the 0 line; naive and Gram-Schmidt coincide when exaggerated.
fn stroke(s: Strategy) -> (f32, LineStyle) {
    match s {
        Strategy::Trs => (7.0, LineStyle::Solid),
        Strategy::GramSchmidt => (5.0, LineStyle::Solid),
        Strategy::RotationAndScale => (3.0, LineStyle::dashed_loose()),
        Strategy::Naive => (2.0, LineStyle::Solid),
        Strategy::QuantizedScale => (2.0, LineStyle::dotted_dense()),
    }
}

/// The order the curves are drawn in: widest first (underneath).
const DRAW_ORDER: [Strategy; 5] = [
    Strategy::Trs,
    Strategy::GramSchmidt,
    Strategy::RotationAndScale,
    Strategy::Naive,
    Strategy::QuantizedScale,
];

/// The names of the strategies whose curves are the same points as an earlier one's, as
/// "a = b = c" groups (for the note under the plot).
fn coinciding(curves: &[(Strategy, Vec<[f64; 2]>)]) -> Vec<String> {
    let mut groups: Vec<Vec<Strategy>> = Vec::new();
    for (s, pts) in curves {
        let same = groups.iter_mut().find(|g| {
            curves
                .iter()
                .find(|(t, _)| *t == g[0])
                .is_some_and(|(_, other)| other == pts)
        });
        match same {
            Some(g) => g.push(*s),
            None => groups.push(vec![*s]),
        }
    }
    groups
        .into_iter()
        .filter(|g| g.len() > 1)
        .map(|g| {
            g.into_iter()
                .map(strategy_title)
                .collect::<Vec<_>>()
                .join(" = ")
        })
        .collect()
}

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
        ui.checkbox(show_orthogonality, "plot orthogonality error instead")
            .on_hover_text("How far the 3x3 part is from a rotation times a scale: the largest |cos| between two of its axes. Gram-Schmidt keeps it at 0 by construction.");
    });
    let plot_h = (ui.available_height() * 0.55).clamp(180.0, 320.0);
    let show_ortho = *show_orthogonality;
    let curves: Vec<(Strategy, Vec<[f64; 2]>)> = DRAW_ORDER
        .iter()
        .map(|s| {
            let pts = sim
                .result(*s)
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
            (*s, pts)
        })
        .collect();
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
            for (s, pts) in &curves {
                let (width, style) = stroke(*s);
                plot.line(
                    Line::new(strategy_title(*s), PlotPoints::from(pts.clone()))
                        .color(strategy_color(*s))
                        .width(width)
                        .style(style),
                );
            }
            if !show_ortho {
                let seed: PlotPoints<'_> = SEED_TABLE
                    .iter()
                    .map(|row| [(row.frame as f64).log10(), row.rate.log10()])
                    .collect();
                plot.points(
                    Points::new("the note's table", seed)
                        .shape(MarkerShape::Diamond)
                        .radius(5.0)
                        .filled(true)
                        .color(egui::Color32::WHITE),
                );
            }
        });
    cx.widgets.mark("drift:plot", response.response.rect);
    let same = coinciding(&curves);
    if !same.is_empty() {
        ui.label(
            egui::RichText::new(format!(
                "On top of each other here (wide solid under narrow dashed): {}.",
                same.join("; ")
            ))
            .small()
            .weak(),
        );
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coinciding_curves_are_named_in_groups() {
        let a = vec![[0.0, -10.0], [1.0, -10.0]];
        let b = vec![[0.0, -10.0], [1.0, -5.0]];
        let curves = vec![
            (Strategy::Trs, a.clone()),
            (Strategy::GramSchmidt, b.clone()),
            (Strategy::RotationAndScale, a.clone()),
            (Strategy::Naive, b),
            (Strategy::QuantizedScale, a),
        ];
        assert_eq!(
            coinciding(&curves),
            [
                "Trs (T, R, S apart) = set_rotation_and_scale = quantized scale",
                "Gram-Schmidt = naive set_rotation"
            ]
        );
        assert!(coinciding(&curves[..2]).is_empty());
        // Every strategy has a place in the drawing order, the widest first.
        for s in Strategy::ALL {
            assert!(DRAW_ORDER.contains(&s), "{s:?}");
        }
        let widths: Vec<f32> = DRAW_ORDER.iter().map(|s| stroke(*s).0).collect();
        assert!(widths.windows(2).all(|w| w[0] >= w[1]), "{widths:?}");
    }
}
