//! The app shell: tabs, hash routing, frame-time readout, keyboard shortcuts, test hook.

use eframe::egui;

use crate::route::{Params, Route, Tab};
use crate::views::{
    conversions::ConversionsView, drift::DriftView, gimbal::GimbalView, interp::InterpView,
};

/// Named screen rectangles of widgets, published for the end-to-end tests.
#[derive(Default)]
pub struct Widgets(pub Vec<(String, egui::Rect)>);

impl Widgets {
    /// Records a widget's rectangle under a name.
    pub fn mark(&mut self, name: &str, rect: egui::Rect) {
        self.0.push((name.to_owned(), rect));
    }
}

/// What the views get from the shell each frame.
pub struct Frame<'a> {
    /// Whether the 3D renderer is available.
    pub has_3d: bool,
    /// Widget rectangles for the test hook.
    pub widgets: &'a mut Widgets,
    /// Seconds since the last frame.
    pub dt: f32,
    /// A wall clock in milliseconds, for budgeting work within a frame.
    pub now_ms: fn() -> f64,
}

/// Smoothed frame timings.
#[derive(Default)]
struct Stats {
    frames: u64,
    interval_ms: f32,
    cpu_ms: f32,
    worst_interval_ms: f32,
    window: Vec<f32>,
}

impl Stats {
    fn update(&mut self, dt: f32, cpu: Option<f32>) {
        self.frames += 1;
        let ms = dt * 1000.0;
        let k = 0.1;
        self.interval_ms = if self.frames <= 2 {
            ms
        } else {
            self.interval_ms + (ms - self.interval_ms) * k
        };
        if let Some(cpu) = cpu {
            let cpu = cpu * 1000.0;
            self.cpu_ms = if self.frames <= 2 {
                cpu
            } else {
                self.cpu_ms + (cpu - self.cpu_ms) * k
            };
        }
        self.window.push(ms);
        if self.window.len() > 120 {
            self.window.remove(0);
        }
        self.worst_interval_ms = self.window.iter().copied().fold(0.0, f32::max);
    }
}

/// The playground.
pub struct PlaygroundApp {
    tab: Tab,
    drift: DriftView,
    gimbal: GimbalView,
    interp: InterpView,
    conversions: ConversionsView,
    stats: Stats,
    has_3d: bool,
    backend: String,
    last_hash: String,
    hash_written_at: f64,
    widgets: Widgets,
}

impl PlaygroundApp {
    /// Creates the app; installs the 3D renderer when wgpu is up. `initial_hash` selects the
    /// tab and parameters (`#gimbal?order=ZYX...`).
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, initial_hash: &str) -> Self {
        let mut backend = "none".to_owned();
        let has_3d = if let Some(rs) = cc.wgpu_render_state.as_ref() {
            let info = rs.adapter.get_info();
            backend = match info.backend {
                eframe::wgpu::Backend::Gl => {
                    if cfg!(target_arch = "wasm32") {
                        "WebGL2".to_owned()
                    } else {
                        "OpenGL".to_owned()
                    }
                }
                eframe::wgpu::Backend::BrowserWebGpu => "WebGPU".to_owned(),
                other => format!("{other:?}"),
            };
            crate::render::install(rs, Some(crate::DEPTH_FORMAT));
            true
        } else {
            false
        };
        crate::fonts::install(&cc.egui_ctx);
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        cc.egui_ctx.style_mut_of(egui::Theme::Dark, |style| {
            style.visuals.panel_fill = egui::Color32::from_rgb(16, 18, 22);
        });
        let mut app = Self {
            tab: Tab::Drift,
            drift: DriftView::default(),
            gimbal: GimbalView::default(),
            interp: InterpView::default(),
            conversions: ConversionsView::default(),
            stats: Stats::default(),
            has_3d,
            backend,
            last_hash: String::new(),
            hash_written_at: 0.0,
            widgets: Widgets::default(),
        };
        app.apply_hash(initial_hash);
        app.last_hash = initial_hash.to_owned();
        app
    }

    fn apply_hash(&mut self, hash: &str) {
        let route = Route::parse(hash);
        self.tab = route.tab;
        match route.tab {
            Tab::Drift => self.drift.apply(&route.params),
            Tab::Gimbal => self.gimbal.apply(&route.params),
            Tab::Interpolation => self.interp.apply(&route.params),
            Tab::Conversions => self.conversions.apply(&route.params),
        }
    }

    fn current_route(&self) -> Route {
        let params: Params = match self.tab {
            Tab::Drift => self.drift.params(),
            Tab::Gimbal => self.gimbal.params(),
            Tab::Interpolation => self.interp.params(),
            Tab::Conversions => self.conversions.params(),
        };
        Route {
            tab: self.tab,
            params,
        }
    }

    /// Keeps the URL hash and the app in step: an edited hash (or back/forward) is applied,
    /// and the app's state is written back (at most a few times a second).
    fn sync_hash(&mut self, ctx: &egui::Context) {
        let Some(location_hash) = crate::platform::read_hash() else {
            return;
        };
        let ours = self.current_route().format();
        if location_hash != self.last_hash {
            // Edited by hand, a link, or back/forward: apply it, then show the canonical form.
            if location_hash != ours {
                self.apply_hash(&location_hash);
            }
            let canonical = self.current_route().format();
            crate::platform::write_hash(&canonical);
            self.last_hash = canonical;
            return;
        }
        if ours != self.last_hash {
            // At most a few writes a second (while dragging or animating the state changes
            // every frame; browsers throttle history updates, and they are not free).
            let now = ctx.input(|i| i.time);
            if now - self.hash_written_at > 0.3 {
                crate::platform::write_hash(&ours);
                self.last_hash = ours;
                self.hash_written_at = now;
            } else {
                ctx.request_repaint_after_secs(0.3);
            }
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.heading(egui::RichText::new("nodrift").strong().color(egui::Color32::from_rgb(255, 190, 90)));
            ui.label(egui::RichText::new("playground").weak());
            ui.separator();
            for (i, tab) in Tab::ALL.into_iter().enumerate() {
                let label = format!("{} {}", i + 1, tab.title());
                let r = ui.selectable_label(self.tab == tab, label);
                self.widgets.mark(&format!("tab:{}", tab.key()), r.rect);
                if r.clicked() {
                    self.tab = tab;
                }
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                let fps = if self.stats.interval_ms > 0.0 { 1000.0 / self.stats.interval_ms } else { 0.0 };
                let text = format!(
                    "{} · frame {:.1} ms CPU · {:.1} ms interval ({fps:.0} fps)",
                    self.backend, self.stats.cpu_ms, self.stats.interval_ms
                );
                ui.label(egui::RichText::new(text).small().monospace())
                    .on_hover_text("CPU: time eframe spent on the last frames (UI, tessellation, GPU submit). Interval: time between frames, smoothed; the worst of the last 120 is in the test hook.");
            });
        });
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let keys = [
            egui::Key::Num1,
            egui::Key::Num2,
            egui::Key::Num3,
            egui::Key::Num4,
        ];
        for (key, tab) in keys.into_iter().zip(Tab::ALL) {
            if ctx.input(|i| i.key_pressed(key)) {
                self.tab = tab;
            }
        }
    }

    fn publish(&self) {
        let w = &self.widgets.0;
        let state = match self.tab {
            Tab::Drift => self.drift.hook_state(),
            Tab::Gimbal => self.gimbal.hook_state(),
            Tab::Interpolation => self.interp.hook_state(),
            Tab::Conversions => self.conversions.hook_state(),
        };
        crate::platform::publish_hook(&crate::platform::Hook {
            tab: self.tab.key(),
            frames: self.stats.frames,
            frames_simulated: self.drift.frames_simulated(),
            frame_ms: self.stats.interval_ms,
            worst_frame_ms: self.stats.worst_interval_ms,
            cpu_ms: self.stats.cpu_ms,
            backend: &self.backend,
            has_3d: self.has_3d,
            widgets: w,
            state: &state,
        });
    }
}

impl eframe::App for PlaygroundApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let dt = ctx.input(|i| i.unstable_dt).min(0.25);
        self.stats.update(dt, frame.info().cpu_usage);
        self.widgets.0.clear();
        self.sync_hash(&ctx);
        self.shortcuts(&ctx);

        egui::Panel::top("tabs").show(ui, |ui| {
            ui.add_space(4.0);
            self.top_bar(ui);
            ui.add_space(2.0);
        });
        egui::CentralPanel::default_margins().show(ui, |ui| {
            if !self.has_3d {
                ui.colored_label(
                    egui::Color32::LIGHT_RED,
                    "3D rendering is unavailable (no wgpu render state).",
                );
            }
            let mut f = Frame {
                has_3d: self.has_3d,
                widgets: &mut self.widgets,
                dt,
                now_ms: crate::platform::now_ms,
            };
            let animating = match self.tab {
                Tab::Drift => self.drift.ui(ui, &mut f),
                Tab::Gimbal => self.gimbal.ui(ui, &mut f),
                Tab::Interpolation => self.interp.ui(ui, &mut f),
                Tab::Conversions => self.conversions.ui(ui, &mut f),
            };
            if animating {
                ctx.request_repaint();
            }
        });
        self.publish();
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
