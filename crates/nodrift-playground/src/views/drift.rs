//! Drift: the seed's experiment, live. `nodrift::drift::Simulator` runs every strategy side by
//! side; this view only picks parameters, steps it in chunks and draws what it measured.

use eframe::egui;
use egui_plot::{Corner, Legend, Line, MarkerShape, Plot, PlotPoints, Points};
use nodrift::drift::{
    self, Params, RotationSource, SEED_TABLE, Simulator, Strategy, human_duration,
};
use nodrift::glam::{Mat4, Vec3};

use crate::app::Frame;
use crate::render::{Scene, Shading, StaticMesh, paint_scene};
use crate::route::{self, Params as HashParams};
use crate::view3d::{Orbit, caption, viewport};
use crate::views::{header_row, sci};

/// log10 of the plot's floor: errors of exactly 0 are drawn here, labelled "0".
const FLOOR: f64 = -10.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Speed {
    Paused,
    RealTime,
    Hundred,
    TenThousand,
}

impl Speed {
    const ALL: [Self; 4] = [
        Self::Paused,
        Self::RealTime,
        Self::Hundred,
        Self::TenThousand,
    ];
    const fn frames(self) -> u64 {
        match self {
            Self::Paused => 0,
            Self::RealTime => 1,
            Self::Hundred => 100,
            Self::TenThousand => 10_000,
        }
    }
    const fn label(self) -> &'static str {
        match self {
            Self::Paused => "pause",
            Self::RealTime => "×1 (60 Hz)",
            Self::Hundred => "×100",
            Self::TenThousand => "×10 000",
        }
    }
    const fn key(self) -> &'static str {
        match self {
            Self::Paused => "0",
            Self::RealTime => "1",
            Self::Hundred => "100",
            Self::TenThousand => "10000",
        }
    }
}

/// Colour of a strategy in the plot, the table and the 3D view.
#[must_use]
pub fn strategy_color(s: Strategy) -> egui::Color32 {
    match s {
        Strategy::Naive => egui::Color32::from_rgb(240, 90, 80),
        Strategy::RotationAndScale => egui::Color32::from_rgb(110, 210, 120),
        Strategy::QuantizedScale => egui::Color32::from_rgb(80, 200, 200),
        Strategy::GramSchmidt => egui::Color32::from_rgb(245, 170, 60),
        Strategy::Trs => egui::Color32::from_rgb(110, 150, 255),
    }
}

fn strategy_title(s: Strategy) -> &'static str {
    match s {
        Strategy::Naive => "naive set_rotation",
        Strategy::RotationAndScale => "set_rotation_and_scale",
        Strategy::QuantizedScale => "quantized scale",
        Strategy::GramSchmidt => "Gram-Schmidt",
        Strategy::Trs => "Trs (T, R, S apart)",
    }
}

fn seed_verdict(s: Strategy) -> &'static str {
    match s {
        Strategy::Naive => "seed: drifts",
        Strategy::RotationAndScale => "seed: correct, user keeps the scale",
        Strategy::QuantizedScale => "seed: works, still smooth",
        Strategy::GramSchmidt => "seed: hard for interpolation",
        Strategy::Trs => "seed: correct (Pose)",
    }
}

/// The Drift view.
pub struct DriftView {
    params: Params,
    uniform: bool,
    exaggerate: bool,
    bits: u32,
    grid_log2: u32,
    sim: Result<Simulator, nodrift::Error>,
    speed: Speed,
    fast_forward: Option<(u64, u64)>,
    chunk: u64,
    sim_rate: f64,
    show_orthogonality: bool,
    orbit: Orbit,
}

impl Default for DriftView {
    fn default() -> Self {
        let params = Params::default();
        let mut v = Self {
            params,
            uniform: true,
            exaggerate: false,
            bits: 10,
            grid_log2: 10,
            sim: Simulator::new(params),
            speed: Speed::Hundred,
            fast_forward: None,
            chunk: 2_000,
            sim_rate: 0.0,
            show_orthogonality: false,
            orbit: Orbit::new(Vec3::ZERO, 3.2),
        };
        v.restart();
        v
    }
}

impl DriftView {
    fn restart(&mut self) {
        self.params.mantissa_bits = self.exaggerate.then_some(self.bits);
        self.params.quantize_grid = (-(self.grid_log2 as f32)).exp2();
        self.sim = Simulator::new(self.params);
        self.fast_forward = None;
    }

    /// Frames the simulator has run.
    #[must_use]
    pub fn frames_simulated(&self) -> u64 {
        self.sim.as_ref().map_or(0, Simulator::frames_done)
    }

    /// Numbers for the test hook.
    #[must_use]
    pub fn hook_state(&self) -> Vec<(&'static str, f64)> {
        let mut v = vec![
            (
                "running",
                f64::from(u8::from(
                    self.speed != Speed::Paused || self.fast_forward.is_some(),
                )),
            ),
            ("exaggerate", f64::from(u8::from(self.exaggerate))),
            ("simRate", self.sim_rate),
        ];
        if let Ok(sim) = &self.sim {
            v.push(("naiveMaxError", sim.result(Strategy::Naive).max_scale_error));
            v.push(("trsMaxError", sim.result(Strategy::Trs).max_scale_error));
        }
        if let Some((start, target)) = self.fast_forward {
            let done = self.frames_simulated().saturating_sub(start) as f64;
            v.push(("fastForward", done / (target - start).max(1) as f64));
        }
        v
    }

    /// The shareable parameters.
    #[must_use]
    pub fn params(&self) -> HashParams {
        let mut p = HashParams::default();
        let s = self.params.scale;
        if self.uniform {
            p.push_f32("scale", s.x);
        } else {
            p.push("scale", route::join_f32(&s.to_array()));
        }
        p.push_f32("deg", self.params.angle_per_frame.to_degrees());
        p.push("axis", route::join_f32(&self.params.axis.to_array()));
        p.push("source", self.params.source.name());
        p.push("grid", self.grid_log2);
        if self.exaggerate {
            p.push("bits", self.bits);
        }
        p.push("speed", self.speed.key());
        p
    }

    /// Applies shared parameters (unknown or invalid ones are ignored).
    pub fn apply(&mut self, p: &HashParams) {
        if let Some(s) = p.floats::<3>("scale") {
            self.params.scale = Vec3::from_array(s);
            self.uniform = s[0] == s[1] && s[1] == s[2];
        } else if let Some(s) = p.f32("scale") {
            self.params.scale = Vec3::splat(s);
            self.uniform = true;
        }
        if let Some(d) = p.f32("deg") {
            self.params.angle_per_frame = d.to_radians();
        }
        if let Some(a) = p.floats::<3>("axis") {
            self.params.axis = Vec3::from_array(a);
        }
        if let Some(source) = p.get::<RotationSource>("source") {
            self.params.source = source;
        }
        if let Some(g) = p.get::<u32>("grid") {
            self.grid_log2 = g.clamp(1, 20);
        }
        if let Some(b) = p.get::<u32>("bits") {
            self.exaggerate = true;
            self.bits = b.clamp(2, 22);
        } else {
            self.exaggerate = false;
        }
        if let Some(s) = p
            .raw("speed")
            .and_then(|k| Speed::ALL.into_iter().find(|s| s.key() == k))
        {
            self.speed = s;
        }
        self.restart();
    }

    fn step(&mut self, f: &Frame<'_>) {
        let Ok(sim) = &mut self.sim else { return };
        if let Some((_, target)) = self.fast_forward {
            // Fast-forward in chunks sized to about 10 ms per UI frame.
            let budget = 10.0;
            let start = (f.now_ms)();
            let mut done = 0;
            while sim.frames_done() < target {
                let n = self.chunk.min(target - sim.frames_done());
                let t0 = (f.now_ms)();
                sim.step(n);
                done += n;
                let spent = ((f.now_ms)() - t0).max(0.01);
                // Aim each chunk at about 2 ms.
                let ideal = (n as f64 * 2.0 / spent) as u64;
                self.chunk = ideal.clamp(500, 5_000_000);
                if (f.now_ms)() - start > budget {
                    break;
                }
            }
            let spent = ((f.now_ms)() - start).max(0.01);
            self.sim_rate = done as f64 / spent * 1000.0;
            if sim.frames_done() >= target {
                self.fast_forward = None;
            }
        } else {
            let n = self.speed.frames();
            if n > 0 {
                let t0 = (f.now_ms)();
                sim.step(n);
                let spent = ((f.now_ms)() - t0).max(0.001);
                self.sim_rate = n as f64 / spent * 1000.0;
            }
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, f: &mut Frame<'_>) {
        let mut changed = false;
        ui.heading("Matrix drift");
        ui.label("Every frame each strategy sets the rotation of its own 4x4 pose. The naive one reads the scale back from the matrix, so f32 rounding feeds on itself.");
        ui.add_space(6.0);

        ui.horizontal(|ui| {
            let playing = self.speed != Speed::Paused;
            let r = ui.button(if playing { "Pause" } else { "Run" });
            f.widgets.mark("drift:play", r.rect);
            if r.clicked() {
                self.speed = if playing {
                    Speed::Paused
                } else {
                    Speed::Hundred
                };
            }
            let r = ui.button("Reset");
            f.widgets.mark("drift:reset", r.rect);
            if r.clicked() {
                changed = true;
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("speed");
            for s in Speed::ALL.into_iter().skip(1) {
                ui.selectable_value(&mut self.speed, s, s.label());
            }
        });
        ui.horizontal(|ui| {
            ui.label("fast-forward");
            for (label, n, key) in [
                ("+100k", 100_000, "drift:ff100k"),
                ("+1M", 1_000_000, "drift:ff1m"),
                ("+10M", 10_000_000, "drift:ff10m"),
            ] {
                let r = ui.add_enabled(self.fast_forward.is_none(), egui::Button::new(label));
                f.widgets.mark(key, r.rect);
                if r.clicked() {
                    let now = self.frames_simulated();
                    self.fast_forward = Some((now, now + n));
                }
            }
        });
        if let Some((start, target)) = self.fast_forward {
            let done = self.frames_simulated().saturating_sub(start);
            let frac = done as f32 / (target - start).max(1) as f32;
            ui.horizontal(|ui| {
                let r = ui.add(
                    egui::ProgressBar::new(frac)
                        .desired_width(200.0)
                        .text(format!(
                            "{} / {} frames",
                            fmt_int(done),
                            fmt_int(target - start)
                        )),
                );
                f.widgets.mark("drift:progress", r.rect);
                if ui.button("stop").clicked() {
                    self.fast_forward = None;
                }
            });
        }
        ui.label(
            egui::RichText::new(format!(
                "{} frames simulated · {:.2} M frames/s",
                fmt_int(self.frames_simulated()),
                self.sim_rate / 1e6
            ))
            .monospace()
            .small(),
        );
        ui.label(
            egui::RichText::new(format!(
                "= {} at 60 Hz",
                human_duration(self.frames_simulated() as f64 / drift::FRAMES_PER_SECOND)
            ))
            .small()
            .weak(),
        );

        ui.separator();
        ui.label(egui::RichText::new("Parameters").strong());
        egui::Grid::new("drift_params")
            .num_columns(2)
            .spacing([8.0, 6.0])
            .show(ui, |ui| {
                ui.label("scale");
                ui.vertical(|ui| {
                    changed |= ui.checkbox(&mut self.uniform, "uniform").changed();
                    if self.uniform {
                        let mut s = self.params.scale.x;
                        if ui
                            .add(egui::Slider::new(&mut s, 0.01..=100.0).logarithmic(true))
                            .changed()
                        {
                            self.params.scale = Vec3::splat(s);
                            changed = true;
                        }
                    } else {
                        ui.horizontal(|ui| {
                            for c in 0..3 {
                                changed |= ui
                                    .add(
                                        egui::DragValue::new(&mut self.params.scale[c])
                                            .speed(0.01)
                                            .range(0.001..=1000.0),
                                    )
                                    .changed();
                            }
                        });
                    }
                });
                ui.end_row();

                ui.label("turn per frame");
                let mut d = self.params.angle_per_frame.to_degrees();
                if ui
                    .add(
                        egui::Slider::new(&mut d, 0.001..=10.0)
                            .logarithmic(true)
                            .suffix("°"),
                    )
                    .changed()
                {
                    self.params.angle_per_frame = d.to_radians();
                    changed = true;
                }
                ui.end_row();

                ui.label("axis");
                ui.vertical(|ui| {
                    ui.horizontal(|ui| {
                        for c in 0..3 {
                            changed |= ui
                                .add(egui::DragValue::new(&mut self.params.axis[c]).speed(0.02))
                                .changed();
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
                });
                ui.end_row();

                ui.label("rotation source");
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
                            None,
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

                ui.label("quantize grid");
                changed |= ui
                    .add(
                        egui::Slider::new(&mut self.grid_log2, 1..=20)
                            .custom_formatter(|v, _| format!("1/{}", 1_u64 << (v as u32))),
                    )
                    .changed();
                ui.end_row();
            });

        ui.separator();
        let r = ui.checkbox(
            &mut self.exaggerate,
            egui::RichText::new("Exaggerate (not f32!)")
                .strong()
                .color(egui::Color32::from_rgb(255, 200, 90)),
        );
        f.widgets.mark("drift:exaggerate", r.rect);
        changed |= r.changed();
        ui.add_enabled_ui(self.exaggerate, |ui| {
            changed |= ui
                .add(egui::Slider::new(&mut self.bits, 2..=22).text("mantissa bits"))
                .changed();
        });
        ui.label(
            egui::RichText::new(format!(
                "Rounds every matrix to {} mantissa bits after each frame (f32 has 23, f16 10, bf16 7), so the drift shows in seconds. The results then are NOT the seed's f32 numbers.",
                self.bits
            ))
            .small()
            .weak(),
        );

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

    /// Shows the view; returns whether it animates.
    pub fn ui(&mut self, ui: &mut egui::Ui, f: &mut Frame<'_>) -> bool {
        if !ui.ctx().egui_wants_keyboard_input() {
            let (space, key_f, key_r) = ui.input(|i| {
                (
                    i.key_pressed(egui::Key::Space),
                    i.key_pressed(egui::Key::F),
                    i.key_pressed(egui::Key::R),
                )
            });
            if space {
                self.speed = if self.speed == Speed::Paused {
                    Speed::Hundred
                } else {
                    Speed::Paused
                };
            }
            if key_f && self.fast_forward.is_none() {
                let now = self.frames_simulated();
                self.fast_forward = Some((now, now + 1_000_000));
            }
            if key_r {
                self.restart();
            }
        }
        self.step(f);

        egui::Panel::left("drift_controls")
            .default_size(310.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui, f));
            });
        egui::CentralPanel::no_frame().show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| match &self.sim {
                Err(e) => {
                    ui.colored_label(
                        egui::Color32::LIGHT_RED,
                        format!("nodrift rejected the parameters: {e}"),
                    );
                }
                Ok(_) => self.results(ui, f),
            });
        });
        self.speed != Speed::Paused || self.fast_forward.is_some()
    }

    fn results(&mut self, ui: &mut egui::Ui, f: &mut Frame<'_>) {
        let Ok(sim) = &self.sim else { return };
        let full = ui.available_width();
        let h3d = (ui.available_height() * 0.36).clamp(200.0, 340.0);

        // 3D: naive next to Trs, each in its own viewport, one camera.
        ui.horizontal(|ui| {
            let w = (full - 12.0) / 2.0;
            let trs = sim.result(Strategy::Trs);
            let k = 1.0 / sim.params().scale.abs().max_element();
            let display = Mat4::from_scale(Vec3::splat(k));
            for (slot, strat, ghost) in [
                (0, Strategy::Naive, Some(trs.matrix)),
                (1, Strategy::Trs, None),
            ] {
                let (rect, response) = viewport(ui, egui::vec2(w, h3d));
                f.widgets.mark(
                    if slot == 0 {
                        "drift:view-naive"
                    } else {
                        "drift:view-trs"
                    },
                    rect,
                );
                self.orbit.interact(ui, &response);
                let r = sim.result(strat);
                if f.has_3d {
                    let mut scene = Scene::new(slot, self.orbit.camera());
                    scene.axes(1.2);
                    scene.mesh(
                        StaticMesh::Plane,
                        display * r.matrix,
                        crate::view3d::colors::WHITE,
                        Shading::Lit,
                    );
                    if let Some(g) = ghost {
                        scene.mesh(
                            StaticMesh::Plane,
                            display * Mat4::from_scale(Vec3::splat(1.001)) * g,
                            [0.55, 0.75, 1.0, 0.22],
                            Shading::Glass,
                        );
                    }
                    paint_scene(ui, rect, scene);
                }
                let color = strategy_color(strat);
                caption(ui, rect, strategy_title(strat), color);
                let rel = r.scale_error;
                let text = format!(
                    "scale {:.6} {:.6} {:.6}\nrelative error {}",
                    r.scale.x,
                    r.scale.y,
                    r.scale.z,
                    sci(rel)
                );
                ui.painter().text(
                    rect.left_bottom() + egui::vec2(8.0, -6.0),
                    egui::Align2::LEFT_BOTTOM,
                    text,
                    egui::FontId::monospace(12.0),
                    egui::Color32::from_gray(210),
                );
                if slot == 0 {
                    ui.painter().text(
                        rect.right_top() + egui::vec2(-8.0, 6.0),
                        egui::Align2::RIGHT_TOP,
                        "ghost = true size (Trs)",
                        egui::FontId::proportional(12.0),
                        egui::Color32::from_rgb(140, 180, 255),
                    );
                }
            }
        });

        ui.add_space(6.0);
        ui.horizontal(|ui| {
            ui.label(egui::RichText::new("Relative scale error vs frame (log-log)").strong());
            ui.checkbox(
                &mut self.show_orthogonality,
                "plot orthogonality error instead",
            );
        });
        let plot_h = (ui.available_height() * 0.55).clamp(180.0, 320.0);
        let show_ortho = self.show_orthogonality;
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
        f.widgets.mark("drift:plot", response.response.rect);

        ui.add_space(6.0);
        self.table(ui, sim);
        ui.add_space(6.0);
        self.summary(ui, sim);
    }

    fn table(&self, ui: &mut egui::Ui, sim: &Simulator) {
        ui.label(egui::RichText::new("The seed's table, computed live").strong());
        if self.exaggerate {
            ui.colored_label(
                egui::Color32::from_rgb(255, 200, 90),
                format!("Exaggerated to {} mantissa bits: these frames are not comparable with the seed's (f32).", self.bits),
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
        egui::Grid::new("seed_table")
            .striped(true)
            .spacing([14.0, 3.0])
            .show(ui, |ui| {
                header_row(
                    ui,
                    &[
                        "rate",
                        "seed frame",
                        "seed time",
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
                        egui::RichText::new(row.frame.map_or("—".to_owned(), |f| f.to_string()))
                            .color(strategy_color(Strategy::Naive)),
                    );
                    ui.monospace(row.seconds_at_60hz.map_or("—".to_owned(), human_duration));
                    ui.monospace(
                        egui::RichText::new(gs[i].frame.map_or("—".to_owned(), |f| f.to_string()))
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
        ui.label(
            egui::RichText::new(format!(
                "— = not reached in the {} frames run so far. Fast-forward to fill the table.",
                fmt_int(sim.frames_done())
            ))
            .small()
            .weak(),
        );
    }

    fn summary(&self, ui: &mut egui::Ui, sim: &Simulator) {
        ui.label(egui::RichText::new("Strategies").strong());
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
                    ui.colored_label(strategy_color(r.strategy), strategy_title(r.strategy));
                    ui.label(egui::RichText::new(seed_verdict(r.strategy)).small());
                    ui.monospace(sci(r.max_scale_error));
                    ui.monospace(sci(r.max_matrix_scale_error));
                    ui.monospace(sci(r.max_orthogonality_error));
                    ui.end_row();
                }
            });
        ui.label(
            egui::RichText::new(
                "Scale error: the scale each strategy will use next frame, against frame 0. The matrix column error of the drift-free strategies is one rounding of the f32 matrix, not accumulated.",
            )
            .small()
            .weak(),
        );
    }
}

fn pow10_label(v: f64) -> String {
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

/// `1234567` as `1 234 567`.
#[must_use]
pub fn fmt_int(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(ch);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats() {
        assert_eq!(fmt_int(1_234_567), "1,234,567");
        assert_eq!(fmt_int(12), "12");
        assert_eq!(pow10_label(3.0), "1e3");
        assert_eq!(pow10_label(2.5), "");
    }

    #[test]
    fn hash_round_trip() {
        let mut v = DriftView::default();
        let mut p = HashParams::default();
        p.push("scale", "2");
        p.push("bits", "8");
        p.push("deg", "0.5");
        v.apply(&p);
        assert!(v.exaggerate);
        assert_eq!(v.bits, 8);
        let back = v.params();
        assert_eq!(back.raw("bits"), Some("8"));
        assert_eq!(back.raw("scale"), Some("2"));
        assert_eq!(back.raw("deg"), Some("0.5"));
    }
}
