//! The drift view's left panel: run, pause and fast-forward, the simulation's parameters,
//! and the "exaggerate" switch. Any parameter change restarts the simulator.

use nodrift::drift::{self, RotationSource, human_duration};
use nodrift::glam::Vec3;

use super::{AXIS, DEG, DriftView, SCALE, Speed, fmt_int};
use crate::input::drag;
// `View` for `frames_simulated`.
use crate::views::{View as _, ViewContext};

impl DriftView {
    /// The whole panel.
    pub(super) fn controls(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        ui.heading("Matrix drift");
        ui.label("Every frame each strategy sets the rotation of its own scaled 4x4 pose. The naive one reads the scale back from the matrix, so f32 rounding feeds on itself.");
        ui.add_space(6.0);
        self.notes.ui(ui);
        let mut changed = self.run_controls(ui, cx);
        changed |= self.parameters(ui, cx);
        changed |= self.exaggerate_controls(ui, cx);
        if changed {
            self.restart();
        }
        ui.separator();
        ui.label(
            egui::RichText::new("keys: space run/pause · F fast-forward 1M · R reset")
                .small()
                .weak(),
        );
    }

    /// Run/pause, reset, speed, fast-forward and its progress, and how far the run is.
    /// Returns whether "Reset" was clicked.
    fn run_controls(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        let mut changed = false;
        ui.horizontal(|ui| {
            let playing = self.speed != Speed::Paused;
            // One width for both labels: "Reset" stays where it is.
            let r = ui
                .add(
                    egui::Button::new(if playing { "Pause" } else { "Run" })
                        .min_size(egui::vec2(56.0, 0.0)),
                )
                .on_hover_text("Run or pause the simulation (key: space).");
            cx.widgets.mark("drift:play", r.rect);
            if r.clicked() {
                self.speed = if playing {
                    Speed::Paused
                } else {
                    Speed::Hundred
                };
            }
            let r = ui
                .button("Reset")
                .on_hover_text("Start again at frame 0 with the same parameters (key: R).");
            cx.widgets.mark("drift:reset", r.rect);
            if r.clicked() {
                changed = true;
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("speed")
                .on_hover_text("Simulated frames per displayed frame: ×1 is real time at 60 Hz.");
            for s in Speed::ALL.into_iter().skip(1) {
                ui.selectable_value(&mut self.speed, s, s.label());
            }
        });
        ui.horizontal(|ui| {
            ui.label("fast-forward").on_hover_text("Simulate that many more frames as fast as the machine can, a chunk per displayed frame (key F: one million).");
            for (label, n, key) in [
                ("+100k", 100_000, "drift:ff100k"),
                ("+1M", 1_000_000, "drift:ff1m"),
                ("+10M", 10_000_000, "drift:ff10m"),
            ] {
                let r = ui.add_enabled(self.fast_forward.is_none(), egui::Button::new(label));
                cx.widgets.mark(key, r.rect);
                if r.clicked() {
                    let now = self.frames_simulated();
                    self.fast_forward = Some((now, now + n));
                }
            }
        });
        // The progress row keeps its place while no fast-forward runs, so nothing under it
        // moves when one starts.
        let (done, total) = self.fast_forward.map_or((0, 1), |(start, target)| {
            (
                self.frames_simulated().saturating_sub(start),
                (target - start).max(1),
            )
        });
        ui.scope(|ui| {
            if self.fast_forward.is_none() {
                ui.set_invisible();
            }
            ui.horizontal(|ui| {
                let r = ui.add(
                    egui::ProgressBar::new(done as f32 / total as f32)
                        .desired_width(200.0)
                        .text(format!("{} / {} frames", fmt_int(done), fmt_int(total))),
                );
                if self.fast_forward.is_some() {
                    cx.widgets.mark("drift:progress", r.rect);
                }
                if ui.button("stop").clicked() {
                    self.fast_forward = None;
                }
            });
        });
        let running = self.speed != Speed::Paused || self.fast_forward.is_some();
        let rate = match (running, self.rate.rate()) {
            (false, _) => "paused".to_owned(),
            (true, None) => "measuring speed".to_owned(),
            (true, Some(r)) => format!("{:.2} M frames/s", r / 1e6),
        };
        ui.label(
            egui::RichText::new(format!(
                "{} frames simulated · {rate}",
                fmt_int(self.frames_simulated()),
            ))
            .monospace()
            .small(),
        )
        .on_hover_text("How fast this machine runs the five strategies, measured over at least 2 ms of stepping (one chunk is shorter than the browser's clock resolution).");
        ui.label(
            egui::RichText::new(format!(
                "= {} at 60 Hz",
                human_duration(self.frames_simulated() as f64 / drift::FRAMES_PER_SECOND)
            ))
            .small()
            .weak(),
        );

        changed
    }

    /// Scale, turn per frame, axis, rotation source, quantization grid. Returns whether one
    /// changed.
    fn parameters(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        let mut changed = false;
        ui.separator();
        ui.label(egui::RichText::new("Parameters").strong());
        egui::Grid::new("drift_params")
            .num_columns(2)
            .spacing([8.0, 6.0])
            .show(ui, |ui| {
                ui.label("scale").on_hover_text("The objects' scale. Drift is relative: its size hardly matters, but a non-uniform scale drifts differently per axis.");
                ui.vertical(|ui| {
                    changed |= ui
                        .checkbox(&mut self.uniform, "uniform")
                        .on_hover_text("One scale for x, y and z; off: three.")
                        .changed();
                    if self.uniform {
                        let mut s = self.params.scale.x;
                        let r = ui.add(SCALE.slider(&mut s).logarithmic(true));
                        cx.widgets.mark("drift:scale", r.rect);
                        if r.changed() {
                            self.params.scale = Vec3::splat(s);
                            changed = true;
                        }
                    } else {
                        ui.horizontal(|ui| {
                            for c in 0..3 {
                                changed |= ui
                                    .add(drag(&mut self.params.scale[c], SCALE).speed(0.01))
                                    .changed();
                            }
                        });
                    }
                });
                ui.end_row();

                ui.label("turn per frame").on_hover_text("The rotation added every frame, about the axis below.");
                let r = ui.add(DEG.slider(&mut self.deg).logarithmic(true).suffix("°"));
                cx.widgets.mark("drift:deg", r.rect);
                changed |= r.changed();
                ui.end_row();

                ui.label("axis").on_hover_text("The axis of the turn (any length: it is normalized).");
                ui.vertical(|ui| {
                    ui.horizontal(|ui| {
                        for c in 0..3 {
                            let r = ui.add(drag(&mut self.params.axis[c], AXIS).speed(0.02));
                            cx.widgets.mark(&format!("drift:axis-{c}"), r.rect);
                            changed |= r.changed();
                        }
                    });
                    ui.horizontal(|ui| {
                        for (label, a) in [
                            ("X", Vec3::X),
                            ("Y", Vec3::Y),
                            ("Z", Vec3::Z),
                            ("1,2,3", Vec3::new(1.0, 2.0, 3.0)),
                        ] {
                            if ui.small_button(label).clicked() {
                                self.params.axis = a;
                                changed = true;
                            }
                        }
                    });
                    // The core's refusal (a zero axis is the only one the limits let
                    // through), at the field.
                    if let Some(e) = &self.error {
                        ui.colored_label(crate::style::ERROR, format!("nodrift: {e}"));
                    }
                });
                ui.end_row();

                ui.label("rotation source").on_hover_text("How each frame's rotation is made before it is set. It changes how fast the naive path drifts, not whether it does.");
                ui.vertical(|ui| {
                    let sources = [
                        (
                            RotationSource::FreshFromAngle,
                            "fresh f32 quaternion from the angle",
                            Some("As an engine makes it: Quat::from_axis_angle in f32 each frame"),
                        ),
                        (
                            RotationSource::FreshFromAngleF64,
                            "fresh quaternion made in f64",
                            Some("Computed in f64 and rounded once: unbiased errors, slower drift"),
                        ),
                        (
                            RotationSource::IncrementalProduct,
                            "incremental product q·Δq",
                            Some("The last frame's rotation times one small step, renormalized: what an animation that accumulates does"),
                        ),
                    ];
                    for (source, label, hover) in sources {
                        let mut r = ui.radio_value(&mut self.params.source, source, label);
                        if let Some(hover) = hover {
                            r = r.on_hover_text(hover);
                        }
                        changed |= r.changed();
                    }
                });
                ui.end_row();

                let grid_help = "The quantized-scale strategy rounds the scale it reads back to a multiple of this step, so a drift smaller than half a step is undone every frame. A coarse grid also rounds the scales you can have.";
                ui.label("quantize grid").on_hover_text(grid_help);
                changed |= ui
                    .add(
                        egui::Slider::new(&mut self.grid_log2, super::GRID_LOG2)
                            .custom_formatter(|v, _| format!("1/{}", 1_u64 << (v as u32))),
                    )
                    .on_hover_text(grid_help)
                    .changed();
                ui.end_row();
            });

        changed
    }

    /// The "exaggerate (not f32!)" switch and its mantissa bits. Returns whether one changed.
    fn exaggerate_controls(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        let mut changed = false;
        ui.separator();
        let r = ui.checkbox(
            &mut self.exaggerate,
            egui::RichText::new("Exaggerate (not f32!)")
                .strong()
                .color(crate::style::NOTE),
        )
        .on_hover_text("Round every matrix to fewer mantissa bits after each frame, so drift that takes f32 hours shows in seconds. A teaching aid: the numbers are then not f32's.");
        cx.widgets.mark("drift:exaggerate", r.rect);
        changed |= r.changed();
        ui.add_enabled_ui(self.exaggerate, |ui| {
            changed |= ui
                .add(egui::Slider::new(&mut self.bits, super::BITS).text("mantissa bits"))
                .on_hover_text("Bits kept after the leading 1: f32 keeps 23, f16 10, bfloat16 7. Fewer bits, faster drift.")
                .changed();
        });
        ui.label(
            egui::RichText::new(format!(
                "Rounds every matrix to {} mantissa bits after each frame (f32 has 23, f16 10, bf16 7), so the drift shows in seconds. The results then are NOT the f32 numbers of the note's table.",
                self.bits
            ))
            .small()
            .weak(),
        );

        changed
    }
}
