//! The app shell: the tabs over the list of views, hash routing, the frame-time readout,
//! keyboard shortcuts, the test hook. What a view shows is the view's business
//! (`views::View`); the shell only picks which one and gives it a `ViewContext`.

use crate::route::Route;
use crate::views::{self, View, ViewContext, Widgets};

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
    /// In tab order (`views::all`).
    views: Vec<Box<dyn View>>,
    /// The index of the view shown.
    current: usize,
    stats: Stats,
    has_3d: bool,
    backend: String,
    last_hash: String,
    hash_written_at: f64,
    widgets: Widgets,
    /// The last text an export button copied, for the test hook.
    copied: Option<String>,
    /// On a narrow window: whether the views' controls are shown (under the view).
    controls_open: bool,
}

impl PlaygroundApp {
    /// Creates the app; installs the 3D renderer when wgpu is up. `initial_hash` selects the
    /// view and its parameters (`#gimbal?order=ZYX...`).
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
            crate::scene::gpu::install(rs);
            true
        } else {
            false
        };
        crate::fonts::install(&cc.egui_ctx);
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        cc.egui_ctx
            .style_mut_of(egui::Theme::Dark, crate::style::apply);
        let mut app = Self {
            views: views::all(),
            current: 0,
            stats: Stats::default(),
            has_3d,
            backend,
            last_hash: String::new(),
            hash_written_at: 0.0,
            widgets: Widgets::default(),
            copied: None,
            controls_open: true,
        };
        app.apply_hash(initial_hash);
        app.last_hash = initial_hash.to_owned();
        app
    }

    fn view(&self) -> &dyn View {
        self.views[self.current].as_ref()
    }

    fn apply_hash(&mut self, hash: &str) {
        let route = Route::parse(hash);
        self.current = views::find(&self.views, &route.view);
        self.views[self.current].apply(&route.params);
    }

    fn current_route(&self) -> Route {
        self.view().route()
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

    /// The title, the links, the tabs and the frame-time readout, wrapped onto more rows when
    /// the window is narrow, so that no tab is ever under another widget or off screen.
    fn top_bar(&mut self, ui: &mut egui::Ui, narrow: bool) {
        // Touch targets on a narrow screen: 32 px high (WCAG asks for at least 24).
        let min = egui::vec2(0.0, if narrow { 32.0 } else { 0.0 });
        ui.horizontal_wrapped(|ui| {
            let r = ui.heading(egui::RichText::new("nodrift").strong().color(crate::views::common::TITLE));
            self.widgets.mark("top:title", r.rect);
            if !narrow {
                ui.label(egui::RichText::new("playground").weak());
            }
            // Hyperlinks work on the web without eframe's `links` feature (that one is the
            // native browser launcher); a new tab keeps the playground's state.
            let repo = env!("CARGO_PKG_REPOSITORY");
            let r = ui
                .add(egui::Hyperlink::from_label_and_url("README", format!("{repo}#readme")).open_in_new_tab(true))
                .on_hover_text("What nodrift is, its JavaScript and Rust API, and the measurements behind this playground.");
            self.widgets.mark("top:readme", r.rect);
            let r = ui
                .add(egui::Hyperlink::from_label_and_url("npm package", "https://www.npmjs.com/package/nodrift").open_in_new_tab(true))
                .on_hover_text("The library as an npm package: the same core, compiled to WebAssembly, for JavaScript.");
            self.widgets.mark("top:npm", r.rect);
            self.copy_link_button(ui, min);
            if narrow {
                let r = ui
                    .add(egui::Button::selectable(self.controls_open, "Controls").min_size(min))
                    .on_hover_text("Show or hide this view's controls (under the view on a narrow screen).");
                self.widgets.mark("top:controls", r.rect);
                if r.clicked() {
                    self.controls_open = !self.controls_open;
                }
                ui.end_row();
            } else {
                ui.separator();
            }
            for (i, view) in self.views.iter().enumerate() {
                let label = format!("{} {}", i + 1, view.title());
                let r = ui.add(egui::Button::selectable(self.current == i, label).min_size(min));
                self.widgets.mark(&format!("tab:{}", view.key()), r.rect);
                if r.clicked() {
                    self.current = i;
                }
            }
            self.readout(ui, narrow);
        });
    }

    /// The backend and frame times: at the right end of the tabs' row when it fits there,
    /// else on a row of its own.
    fn readout(&mut self, ui: &mut egui::Ui, narrow: bool) {
        let fps = if self.stats.interval_ms > 0.0 {
            1000.0 / self.stats.interval_ms
        } else {
            0.0
        };
        let text = if narrow {
            format!("{} · {fps:.0} fps", self.backend)
        } else {
            format!(
                "{} · frame {:.1} ms CPU · {:.1} ms interval ({fps:.0} fps)",
                self.backend, self.stats.cpu_ms, self.stats.interval_ms
            )
        };
        let text = egui::RichText::new(text).small().weak();
        let width = egui::WidgetText::from(text.clone())
            .into_galley(
                ui,
                Some(egui::TextWrapMode::Extend),
                f32::INFINITY,
                egui::TextStyle::Small,
            )
            .size()
            .x;
        let hover = "CPU: time eframe spent on the last frames (UI, tessellation, GPU submit). Interval: time between frames, smoothed; the worst of the last 120 is in the test hook.";
        let spacing = ui.spacing().item_spacing.x;
        // What is left of this row (`available_width` is a whole row in a wrapping layout).
        let left = ui.available_size_before_wrap().x;
        let r = if left >= width + 2.0 * spacing {
            let height = ui.spacing().interact_size.y;
            ui.allocate_ui_with_layout(
                egui::vec2(left - spacing, height),
                egui::Layout::right_to_left(egui::Align::Center),
                |ui| ui.label(text).on_hover_text(hover),
            )
            .inner
        } else {
            ui.end_row();
            ui.label(text).on_hover_text(hover)
        };
        self.widgets.mark("top:stats", r.rect);
    }

    /// "copy link": the page's address with the canonical hash of what is shown now.
    fn copy_link_button(&mut self, ui: &mut egui::Ui, min: egui::Vec2) {
        let r = ui
            .add(egui::Button::new("copy link").min_size(min))
            .on_hover_text("Copies the address of exactly what is shown now: opening it gives the same view and values.");
        self.widgets.mark("copy-link", r.rect);
        if r.clicked() {
            let link = crate::platform::page_url() + &self.current_route().format();
            ui.ctx().copy_text(link.clone());
            self.copied = Some(link);
        }
    }

    /// Keys 1, 2, 3, ... pick the view at that place in the tab bar.
    fn shortcuts(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let keys = [
            egui::Key::Num1,
            egui::Key::Num2,
            egui::Key::Num3,
            egui::Key::Num4,
            egui::Key::Num5,
            egui::Key::Num6,
            egui::Key::Num7,
            egui::Key::Num8,
            egui::Key::Num9,
        ];
        for (i, key) in keys.into_iter().enumerate().take(self.views.len()) {
            if ctx.input(|input| input.key_pressed(key)) {
                self.current = i;
            }
        }
    }

    fn publish(&self) {
        let state = self.view().hook_state();
        let route = self.current_route().format();
        crate::platform::publish_hook(&crate::platform::Hook {
            tab: self.view().key(),
            frames: self.stats.frames,
            // Only the drift view simulates; its count stays while another view is shown.
            frames_simulated: self.views.iter().map(|v| v.frames_simulated()).sum(),
            frame_ms: self.stats.interval_ms,
            worst_frame_ms: self.stats.worst_interval_ms,
            cpu_ms: self.stats.cpu_ms,
            backend: &self.backend,
            has_3d: self.has_3d,
            widgets: &self.widgets.0,
            copied: self.copied.as_deref(),
            hash: (route == self.last_hash).then_some(route.as_str()),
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

        let narrow = ctx.content_rect().width() < views::layout::NARROW;
        egui::Panel::top("tabs").show(ui, |ui| {
            ui.add_space(4.0);
            self.top_bar(ui, narrow);
            ui.add_space(2.0);
        });
        egui::CentralPanel::default_margins().show(ui, |ui| {
            if !self.has_3d {
                ui.colored_label(
                    egui::Color32::LIGHT_RED,
                    "3D rendering is unavailable (no wgpu render state).",
                );
            }
            let painter: Option<views::ScenePainter> = if self.has_3d {
                Some(crate::scene::gpu::paint_scene)
            } else {
                None
            };
            let mut cx = ViewContext {
                painter,
                widgets: &mut self.widgets,
                dt,
                now_ms: crate::platform::now_ms,
                copied: &mut self.copied,
                download: crate::platform::DOWNLOAD,
                narrow,
                controls_open: self.controls_open,
            };
            if self.views[self.current].ui(ui, &mut cx) {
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
