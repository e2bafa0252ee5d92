//! The drift view's tables: the seed's drift table recomputed live next to the seed's numbers,
//! and each strategy's verdict and maximum errors.

use nodrift::drift::{SEED_TABLE, Simulator, Strategy, human_duration};

use super::{fmt_int, seed_verdict, strategy_color, strategy_help, strategy_title};

/// The source note's experiment in one sentence, where its table is shown.
pub(super) const NOTE_EXPERIMENT: &str = "The note's experiment: set the rotation of a scaled 4x4 matrix every frame in f32 by reading its scale back out of the matrix and rebuilding the 3x3 part (naive set_rotation); \"rate\" is the relative scale error, and the note gives the frame at which it was first reached.";
use crate::views::common::{header_row, sci};

/// The seed's table: at which frame each strategy reached each of the seed's error rates.
/// `exaggerated`: the mantissa bits when "exaggerate" is on (the frames then are not the
/// seed's f32 ones, and the table says so).
pub(super) fn seed_table(ui: &mut egui::Ui, sim: &Simulator, exaggerated: Option<u32>) {
    ui.label(egui::RichText::new("The source note's drift table, computed live").strong());
    ui.label(egui::RichText::new(NOTE_EXPERIMENT).small().weak());
    if let Some(bits) = exaggerated {
        ui.colored_label(
                crate::style::NOTE,
                format!("Exaggerated to {bits} mantissa bits: these frames are not comparable with the note's (f32)."),
            );
    }
    let naive = sim.result(Strategy::Naive).table();
    let gs = sim.result(Strategy::GramSchmidt).table();
    let exact = [
        Strategy::RotationAndScale,
        Strategy::QuantizedScale,
        Strategy::Trs,
    ];
    let exact_tables: Vec<_> = exact.iter().map(|s| sim.result(*s).table()).collect();
    // Wider than a phone: it scrolls sideways rather than squeezing the page.
    egui::ScrollArea::horizontal()
        .id_salt("seed_table_scroll")
        .show(ui, |ui| {
            egui::Grid::new("seed_table")
                .striped(true)
                .spacing([14.0, 3.0])
                .show(ui, |ui| {
                    header_row(
                        ui,
                        &[
                            "rate",
                            "note frame",
                            "note time",
                            "naive frame",
                            "naive at 60 Hz",
                            "Gram-Schmidt frame",
                            "Trs / set_rotation_and_scale / quantized",
                        ],
                    );
                    for (i, seed) in SEED_TABLE.iter().enumerate() {
                        ui.monospace(format!("{:.5}", seed.rate));
                        ui.monospace(seed.frame.to_string());
                        ui.monospace(seed.time);
                        let row = naive[i];
                        ui.monospace(
                            egui::RichText::new(
                                row.frame.map_or("—".to_owned(), |f| f.to_string()),
                            )
                            .color(strategy_color(Strategy::Naive)),
                        );
                        ui.monospace(row.seconds_at_60hz.map_or("—".to_owned(), human_duration));
                        ui.monospace(
                            egui::RichText::new(
                                gs[i].frame.map_or("—".to_owned(), |f| f.to_string()),
                            )
                            .color(strategy_color(Strategy::GramSchmidt)),
                        );
                        let reached: Vec<String> = exact_tables
                            .iter()
                            .filter_map(|t| t[i].frame.map(|f| f.to_string()))
                            .collect();
                        ui.monospace(if reached.is_empty() {
                            "never".to_owned()
                        } else {
                            reached.join(" / ")
                        });
                        ui.end_row();
                    }
                });
        });
    ui.label(
        egui::RichText::new(format!(
            "— = not reached in the {} frames run so far. Fast-forward to fill the table.",
            fmt_int(sim.frames_done())
        ))
        .small()
        .weak(),
    );
}

/// Each strategy: the seed's verdict and its largest scale, column and orthogonality errors.
pub(super) fn summary(ui: &mut egui::Ui, sim: &Simulator) {
    ui.label(egui::RichText::new("Strategies").strong());
    egui::ScrollArea::horizontal()
        .id_salt("drift_summary_scroll")
        .show(ui, |ui| {
            egui::Grid::new("drift_summary")
                .striped(true)
                .spacing([14.0, 3.0])
                .show(ui, |ui| {
                    header_row(
                        ui,
                        &[
                            "strategy",
                            "verdict",
                            "max scale error",
                            "max matrix column error",
                            "max orthogonality error",
                        ],
                    );
                    for r in sim.strategy_results() {
                        ui.colored_label(strategy_color(r.strategy), strategy_title(r.strategy))
                            .on_hover_text(strategy_help(r.strategy));
                        ui.label(egui::RichText::new(seed_verdict(r.strategy)).small());
                        ui.monospace(sci(r.max_scale_error));
                        ui.monospace(sci(r.max_matrix_scale_error));
                        ui.monospace(sci(r.max_orthogonality_error));
                        ui.end_row();
                    }
                });
        });
    ui.label(
            egui::RichText::new(
                "Scale error: the scale each strategy will use next frame, against frame 0. The matrix column error of the drift-free strategies is one rounding of the f32 matrix, not accumulated.",
            )
            .small()
            .weak(),
        );
}
