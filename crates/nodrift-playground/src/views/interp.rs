//! Interpolation: the same keys played by Euler-angle lerp, slerp, nlerp and squad side by
//! side, with the nose's path traced on a sphere, the angular speed over t, and each path's
//! length against the geodesic.
//!
//! Orientations come from `nodrift::euler::from_euler` (keys, Euler lerp) and
//! `nodrift::interp::{slerp, nlerp, squad}`; speeds and lengths from
//! `nodrift::quat::angle_between`.

use egui_plot::{Corner, Legend, Line, Plot, PlotPoints, VLine};
use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Mat4, Quat, Vec3};

use crate::input::{Limit, Notes, drag};
use crate::route::{self, Params};
use crate::scene::mesh::Mesh;
use crate::scene::{Scene, Shading, StaticMesh};
use crate::view3d::{Orbit, caption, colors, overlay, viewport};
use crate::views::common::{header_row, order_picker, rad, rgba, rot4, rotate, signed};
use crate::views::{View, ViewContext, layout};

/// What the view is about (`layout::Frame::about`).
const ABOUT: &str = "The same keys (orientations, typed as Euler angles) played four ways, one view each. The plane's nose draws its path on the glass sphere: the view's own method as a tube, the others as faint lines, the keys as white dots. Euler lerp blends the three angles and takes a longer, bent path (the long way round when an angle wraps); slerp follows the great circle at constant speed; nlerp the same circle at a varying speed; squad bends smoothly through every key. The plot shows how fast each one turns, the table how far each travels against the shortest path.";

/// How the keys are interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Method {
    /// Linear interpolation of the three Euler angles.
    EulerLerp,
    /// Spherical linear interpolation.
    Slerp,
    /// Normalized linear interpolation.
    Nlerp,
    /// Spherical cubic (Shoemake's squad), smooth through the keys.
    Squad,
}

impl Method {
    const ALL: [Self; 4] = [Self::EulerLerp, Self::Slerp, Self::Nlerp, Self::Squad];

    /// What the method is, for its tooltip.
    const fn help(self) -> &'static str {
        match self {
            Self::EulerLerp => {
                "Interpolates each of the three Euler angles linearly, as a naive animation system does. The path depends on the order and bends; an angle going from 170° to -170° sweeps 340° the long way."
            }
            Self::Slerp => {
                "Spherical linear interpolation of the quaternions: the shortest arc between two keys, at constant angular speed."
            }
            Self::Nlerp => {
                "Normalized linear interpolation: blends the quaternions' four numbers and normalizes. The same shortest arc as slerp, cheaper, but faster in the middle than at the ends."
            }
            Self::Squad => {
                "Spherical quadrangle interpolation (Shoemake): a spherical cubic through the keys, with tangents from the neighbouring keys, so the turn has no kink at a key. Slightly longer than slerp."
            }
        }
    }

    const fn name(self) -> &'static str {
        match self {
            Self::EulerLerp => "Euler lerp",
            Self::Slerp => "slerp",
            Self::Nlerp => "nlerp",
            Self::Squad => "squad",
        }
    }

    pub(crate) const fn color(self) -> egui::Color32 {
        match self {
            Self::EulerLerp => egui::Color32::from_rgb(240, 95, 85),
            Self::Slerp => egui::Color32::from_rgb(100, 210, 120),
            Self::Nlerp => egui::Color32::from_rgb(100, 160, 255),
            Self::Squad => egui::Color32::from_rgb(200, 130, 250),
        }
    }
}

/// Each key angle, degrees: the range of the key fields and of the link's `k0`..`k3`.
const KEY: Limit = Limit::new("key angle (degrees)", -720.0, 720.0);
/// The time along the keys.
const T: Limit = Limit::new("t", 0.0, 1.0);
/// The URL keys of the keys; also how many there can be.
const KEY_NAMES: [&str; 4] = ["k0", "k1", "k2", "k3"];

const SAMPLES: usize = 240;
const SPHERE: f32 = 1.25;

/// The Interpolation view.
pub(crate) struct InterpView {
    order: EulerOrder,
    /// Keys as Euler angles in `order`, degrees.
    keys: Vec<[f32; 3]>,
    t: f32,
    playing: bool,
    seconds_per_pass: f32,
    /// What a link's values needed (refused or moved into their limits).
    notes: Notes,
    orbit: Orbit,
}

impl Default for InterpView {
    fn default() -> Self {
        Self {
            order: "ZYX".parse().unwrap_or(EulerOrder::ALL[5]),
            keys: vec![[0.0, 0.0, 0.0], [150.0, 70.0, 40.0], [-100.0, -20.0, 170.0]],
            t: 0.0,
            playing: true,
            seconds_per_pass: 6.0,
            notes: Notes::default(),
            orbit: Orbit::new(Vec3::ZERO, 3.9),
        }
    }
}

/// What the view computed from the core this frame.
struct Analysis {
    /// Per method: orientations at the samples.
    samples: Vec<Vec<Quat>>,
    /// Per method: path length (radians of rotation travelled).
    lengths: Vec<f32>,
    /// Per method: angular speed at the samples (radians per unit t).
    speeds: Vec<Vec<f32>>,
    /// Sum of the angles between consecutive keys.
    geodesic: f32,
    key_quats: Vec<Quat>,
}

impl InterpView {
    fn key_quats(&self) -> Vec<Quat> {
        self.keys
            .iter()
            .map(|k| euler::from_euler(self.order, rad(k[0]), rad(k[1]), rad(k[2])))
            .collect()
    }

    /// The orientation of `method` at global `t` in [0, 1].
    fn eval(&self, method: Method, keys: &[Quat], t: f32) -> Quat {
        let segments = keys.len().saturating_sub(1).max(1);
        let u = t.clamp(0.0, 1.0) * segments as f32;
        let i = (u.floor() as usize).min(segments - 1);
        let s = u - i as f32;
        let k = |j: usize| keys[j.min(keys.len() - 1)];
        let result = match method {
            Method::EulerLerp => {
                let a = self.keys[i];
                let b = self.keys[(i + 1).min(self.keys.len() - 1)];
                let e: [f32; 3] = core::array::from_fn(|c| rad(a[c] + (b[c] - a[c]) * s));
                Ok(euler::from_euler(self.order, e[0], e[1], e[2]))
            }
            Method::Slerp => nodrift::interp::slerp(k(i), k(i + 1), s),
            Method::Nlerp => nodrift::interp::nlerp(k(i), k(i + 1), s),
            Method::Squad => {
                nodrift::interp::squad(k(i.saturating_sub(1)), k(i), k(i + 1), k(i + 2), s)
            }
        };
        result.unwrap_or(Quat::IDENTITY)
    }

    fn analyse(&self) -> Analysis {
        let key_quats = self.key_quats();
        let mut samples = Vec::new();
        let mut lengths = Vec::new();
        let mut speeds = Vec::new();
        for m in Method::ALL {
            let qs: Vec<Quat> = (0..=SAMPLES)
                .map(|j| self.eval(m, &key_quats, j as f32 / SAMPLES as f32))
                .collect();
            let steps: Vec<f32> = qs
                .windows(2)
                .map(|w| nodrift::quat::angle_between(w[0], w[1]).unwrap_or(0.0))
                .collect();
            lengths.push(steps.iter().sum());
            speeds.push(steps.iter().map(|a| a * SAMPLES as f32).collect());
            samples.push(qs);
        }
        let geodesic = key_quats
            .windows(2)
            .map(|w| nodrift::quat::angle_between(w[0], w[1]).unwrap_or(0.0))
            .sum();
        Analysis {
            samples,
            lengths,
            speeds,
            geodesic,
            key_quats,
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        ui.heading("Interpolation");
        ui.label("The same keys, four ways. Euler lerp blends the three angles; slerp follows the great circle at constant speed; nlerp follows it at varying speed; squad bends smoothly through every key.");
        ui.add_space(6.0);
        self.notes.ui(ui);
        ui.horizontal(|ui| {
            // One width for both labels: the t slider next to it stays put.
            let r = ui
                .add(
                    egui::Button::new(if self.playing { "Pause" } else { "Play" })
                        .min_size(egui::vec2(56.0, 0.0)),
                )
                .on_hover_text("Play or pause (key: space).");
            cx.widgets.mark("interp:play", r.rect);
            if r.clicked() {
                self.playing = !self.playing;
            }
            let r = ui
                .add(T.slider(&mut self.t).text("t"))
                .on_hover_text("How far along the keys: 0 is the first key, 1 the last (the keys are equally spaced in t).");
            cx.widgets.mark("interp:t", r.rect);
            if r.dragged() || r.changed() {
                self.playing = false;
            }
        });
        ui.add(
            egui::Slider::new(&mut self.seconds_per_pass, 1.0..=30.0)
                .text("seconds per pass")
                .logarithmic(true),
        )
        .on_hover_text("How long one play from the first key to the last takes.");
        ui.separator();
        ui.horizontal(|ui| {
            ui.label("keys as Euler angles, order");
            let r = order_picker(ui, "interp_order", &mut self.order)
                .on_hover_text("The order the keys' angles are read in; Euler lerp interpolates the angles in this order, so its path changes with it. The other methods only see the keys' rotations.");
            cx.widgets.mark("interp:order", r.rect);
        });
        let axes = self.order.axes().map(|a| format!("{a:?}"));
        let mut remove = None;
        for (i, key) in self.keys.iter_mut().enumerate() {
            ui.horizontal(|ui| {
                ui.label(format!("key {i}"))
                    .on_hover_text("A key orientation: three angles in the order above, about its first, second and third axis. Drag a number or click it to type.");
                for c in 0..3 {
                    let r = ui.add(
                        drag(&mut key[c], KEY)
                            .speed(1.0)
                            .suffix("°")
                            .prefix(format!("{} ", axes[c])),
                    );
                    cx.widgets.mark(&format!("interp:key-{i}-{c}"), r.rect);
                }
                if i >= 2 && ui.small_button("remove").clicked() {
                    remove = Some(i);
                }
            });
        }
        if let Some(i) = remove {
            self.keys.remove(i);
        }
        if self.keys.len() < KEY_NAMES.len() {
            let r = ui.button("add key");
            cx.widgets.mark("interp:add-key", r.rect);
            if r.clicked() {
                let last = self.keys.last().copied().unwrap_or_default();
                let next = [last[0] + 60.0, -last[1] * 0.5, last[2] - 45.0];
                self.keys.push(next.map(|v| KEY.clamp(v)));
            }
        }
        ui.label(egui::RichText::new("presets").strong());
        ui.horizontal_wrapped(|ui| {
            if ui.button("three keys").clicked() {
                *self = Self {
                    orbit: self.orbit,
                    ..Self::default()
                };
            }
            let r = ui.button("the long way round").on_hover_text(
                "Yaw 170° to -170°: 20° apart, but lerping the angle sweeps 340° the other way.",
            );
            cx.widgets.mark("interp:preset-long", r.rect);
            if r.clicked() {
                self.keys = vec![[170.0, 10.0, 0.0], [-170.0, 10.0, 0.0]];
            }
            if ui
                .button("near gimbal lock")
                .on_hover_text(
                    "Keys with the middle angle at 85°: Euler lerp swings a and c widely.",
                )
                .clicked()
            {
                self.keys = vec![[-60.0, 85.0, 30.0], [80.0, 85.0, -100.0]];
            }
            if ui
                .button("half turn")
                .on_hover_text(
                    "179° apart: close to where the shortest arc flips to the other side.",
                )
                .clicked()
            {
                self.keys = vec![[0.0, 0.0, 0.0], [0.0, 0.0, 179.0]];
            }
        });
        ui.add_space(6.0);
        ui.label(egui::RichText::new("\"The long way round\": yaw 170° to -170° is 20° apart, but lerping the angle sweeps 340° the other way.").small().weak());
        ui.label(egui::RichText::new("keys: space play/pause").small().weak());
    }

    fn content(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>, a: &Analysis) {
        let (_, w) = layout::columns(ui.available_width(), Method::ALL.len(), 200.0);
        let h = w.min(ui.available_height() * 0.5).max(160.0);
        let cur: Vec<Quat> = Method::ALL
            .iter()
            .map(|m| self.eval(*m, &a.key_quats, self.t))
            .collect();
        // Nose paths on the sphere, all methods (each view shows its own as a tube).
        let noses: Vec<Vec<Vec3>> = a
            .samples
            .iter()
            .map(|qs| qs.iter().map(|q| rotate(*q, Vec3::X) * SPHERE).collect())
            .collect();
        layout::tiles(ui, Method::ALL.len(), 200.0, |ui, mi, w| {
            let m = Method::ALL[mi];
            {
                let (rect, response) = viewport(ui, egui::vec2(w, h));
                cx.widgets.mark(&format!("interp:view-{mi}"), rect);
                self.orbit.interact(ui, &response);
                if let Some(paint) = cx.painter {
                    let mut scene = Scene::new(20 + mi as u32, self.orbit.camera());
                    scene.mesh(
                        StaticMesh::Plane,
                        rot4(cur[mi]) * Mat4::from_scale(Vec3::splat(0.95)),
                        colors::WHITE,
                        Shading::Lit,
                    );
                    let color = rgba(m.color());
                    let mut tube = Mesh::default();
                    let cols = vec![[color[0], color[1], color[2]]; noses[mi].len()];
                    tube.add_tube(&noses[mi], &cols, 0.022, 8);
                    scene.triangles(&tube, colors::WHITE, Shading::Lit);
                    for (oi, other) in noses.iter().enumerate() {
                        if oi != mi {
                            let segs: Vec<Vec3> =
                                other.windows(2).flat_map(|w| [w[0], w[1]]).collect();
                            let c = rgba(Method::ALL[oi].color());
                            scene.lines(&segs, [c[0] * 0.5, c[1] * 0.5, c[2] * 0.5, 0.5]);
                        }
                    }
                    for k in &a.key_quats {
                        let p = rotate(*k, Vec3::X) * SPHERE;
                        scene.mesh(
                            StaticMesh::Sphere,
                            Mat4::from_translation(p) * Mat4::from_scale(Vec3::splat(0.06)),
                            colors::WHITE,
                            Shading::Lit,
                        );
                    }
                    let nose = rotate(cur[mi], Vec3::X) * SPHERE;
                    scene.mesh(
                        StaticMesh::Sphere,
                        Mat4::from_translation(nose) * Mat4::from_scale(Vec3::splat(0.075)),
                        color,
                        Shading::Lit,
                    );
                    scene.mesh(
                        StaticMesh::Sphere,
                        Mat4::from_scale(Vec3::splat(SPHERE)),
                        [0.5, 0.6, 0.8, 0.13],
                        Shading::Glass,
                    );
                    paint(ui, rect, scene);
                }
                caption(ui, rect, m.name(), m.color());
                overlay(
                    ui,
                    rect,
                    egui::Align2::LEFT_BOTTOM,
                    format!("path {:.3} rad", a.lengths[mi]),
                    egui::FontId::monospace(12.0),
                    crate::style::OVERLAY_TEXT,
                );
            }
        });
        ui.add_space(6.0);
        ui.label(egui::RichText::new("Angular speed over t (radians per unit t)").strong())
            .on_hover_text("How fast the orientation turns at each t. Slerp is flat on each segment; nlerp bulges in the middle; Euler lerp and squad vary.");
        let t = self.t;
        let response = Plot::new("speed_plot")
            .height((ui.available_height() * 0.55).clamp(160.0, 300.0))
            .legend(Legend::default().position(Corner::RightTop))
            .x_axis_label("t")
            .y_axis_label("rad / unit t")
            .include_y(0.0)
            .include_x(0.0)
            .include_x(1.0)
            .allow_scroll(false)
            .show(ui, |plot| {
                for (mi, m) in Method::ALL.into_iter().enumerate() {
                    let pts: PlotPoints<'_> = a.speeds[mi]
                        .iter()
                        .enumerate()
                        .map(|(j, s)| [(j as f64 + 0.5) / SAMPLES as f64, f64::from(*s)])
                        .collect();
                    plot.line(Line::new(m.name(), pts).color(m.color()).width(2.0));
                }
                plot.vline(VLine::new("t", f64::from(t)).color(egui::Color32::from_gray(160)));
            });
        cx.widgets.mark("interp:plot", response.response.rect);
        ui.add_space(6.0);
        ui.label(egui::RichText::new("Path length against the geodesic").strong());
        egui::Grid::new("lengths")
            .striped(true)
            .spacing([16.0, 3.0])
            .show(ui, |ui| {
                header_row(
                    ui,
                    &[
                        "method",
                        "path (rad)",
                        "geodesic through the keys (rad)",
                        "excess",
                        "speed min to max",
                    ],
                );
                for (mi, m) in Method::ALL.into_iter().enumerate() {
                    ui.colored_label(m.color(), m.name())
                        .on_hover_text(m.help());
                    ui.monospace(format!("{:.4}", a.lengths[mi]));
                    ui.monospace(format!("{:.4}", a.geodesic));
                    let excess = if a.geodesic > 0.0 {
                        (a.lengths[mi] / a.geodesic - 1.0) * 100.0
                    } else {
                        0.0
                    };
                    ui.monospace(format!("{} %", signed(f64::from(excess), 2)));
                    let (lo, hi) = a.speeds[mi]
                        .iter()
                        .fold((f32::INFINITY, 0.0_f32), |(lo, hi), s| {
                            (lo.min(*s), hi.max(*s))
                        });
                    ui.monospace(format!("{lo:.3} to {hi:.3}"));
                    ui.end_row();
                }
            });
        ui.label(
            egui::RichText::new("Slerp's speed is constant on each segment and its path is the geodesic; nlerp takes the same path at a varying speed; Euler lerp takes a longer, curved path; squad trades a little length for a smooth turn through the keys.")
                .small()
                .weak(),
        );
    }
}

impl View for InterpView {
    fn key(&self) -> &'static str {
        "interpolation"
    }

    fn title(&self) -> &'static str {
        "Interpolation"
    }

    fn hook_state(&self) -> Vec<(&'static str, f64)> {
        let a = self.analyse();
        vec![
            ("t", f64::from(self.t)),
            ("playing", f64::from(u8::from(self.playing))),
            ("keys", self.keys.len() as f64),
            ("geodesic", f64::from(a.geodesic)),
            ("eulerLength", f64::from(a.lengths[0])),
            ("slerpLength", f64::from(a.lengths[1])),
            ("nlerpLength", f64::from(a.lengths[2])),
            ("squadLength", f64::from(a.lengths[3])),
            (
                "keyMaxAbs",
                f64::from(
                    self.keys
                        .iter()
                        .flatten()
                        .fold(0.0_f32, |m, v| m.max(v.abs())),
                ),
            ),
            ("notes", self.notes.0.len() as f64),
        ]
    }

    fn params(&self) -> Params {
        let mut p = Params::default();
        p.push("order", self.order);
        for (i, k) in self.keys.iter().enumerate() {
            p.push(KEY_NAMES[i], route::join_f32(k));
        }
        if !self.playing {
            p.push_f32("t", self.t);
        }
        p
    }

    fn apply(&mut self, p: &Params) {
        // From the defaults, as a fresh load (only the camera stays).
        *self = Self {
            orbit: self.orbit,
            ..Self::default()
        };
        let mut notes = Notes::default();
        if let Some(o) = p.raw("order").and_then(|s| s.parse().ok()) {
            self.order = o;
        }
        // The keys up to the first missing or refused one; fewer than two keep the default
        // keys, and the note says why.
        let keys: Vec<[f32; 3]> = KEY_NAMES
            .iter()
            .map_while(|k| p.floats_in::<3>(k, KEY, &mut notes))
            .collect();
        if keys.len() >= 2 {
            self.keys = keys;
        } else if KEY_NAMES.iter().any(|k| p.raw(k).is_some()) {
            notes.add(
                "k0, k1",
                "fewer than two valid keys: the default keys are shown",
            );
        }
        if let Some(t) = p.f32_in("t", T, &mut notes) {
            self.t = t;
            self.playing = false;
        }
        self.notes = notes;
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        if !ui.ctx().egui_wants_keyboard_input() && ui.input(|i| i.key_pressed(egui::Key::Space)) {
            self.playing = !self.playing;
        }
        if self.playing {
            self.t += cx.dt / self.seconds_per_pass;
            if self.t > 1.0 {
                self.t = 0.0;
            }
        }
        let frame = layout::Frame {
            id: "interp",
            width: 320.0,
            about: ABOUT,
        };
        let analysis = self.analyse();
        layout::show(
            ui,
            cx,
            self,
            &frame,
            |v, ui, cx| v.controls(ui, cx),
            |v, ui, cx| v.content(ui, cx, &analysis),
        );
        self.playing
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slerp_is_the_geodesic_and_euler_lerp_is_longer() {
        let v = InterpView::default();
        let a = v.analyse();
        assert!(
            (a.lengths[1] - a.geodesic).abs() < 1e-3,
            "{} vs {}",
            a.lengths[1],
            a.geodesic
        );
        assert!((a.lengths[2] - a.geodesic).abs() < 1e-3);
        assert!(a.lengths[0] > a.geodesic + 0.05);
    }

    #[test]
    fn slerp_speed_is_constant_per_segment_with_two_keys() {
        let v = InterpView {
            keys: vec![[0.0, 0.0, 0.0], [120.0, 40.0, 10.0]],
            ..Default::default()
        };
        let a = v.analyse();
        let (lo, hi) = a.speeds[1]
            .iter()
            .fold((f32::INFINITY, 0.0_f32), |(lo, hi), s| {
                (lo.min(*s), hi.max(*s))
            });
        assert!((hi - lo) / hi < 1e-3, "{lo} {hi}");
        let (lo, hi) = a.speeds[2]
            .iter()
            .fold((f32::INFINITY, 0.0_f32), |(lo, hi), s| {
                (lo.min(*s), hi.max(*s))
            });
        assert!((hi - lo) / hi > 0.05, "nlerp speed should vary: {lo} {hi}");
    }

    #[test]
    fn hostile_keys_land_inside_the_limits_and_round_trip() {
        for hash in [
            "#interpolation?k0=-inf,0,0&k1=3e38,0,0",
            "#interpolation?k0=1e30,-1e30,0&k1=1e-30,0,0&t=7",
            "#interpolation?k0=1,2,3&k1=NaN,0,0&k2=4,5,6",
            "#interpolation?k0=0.1,0.2,0.3&k1=170,10,0&k2=-170,1e-7,0&t=0.3333333",
        ] {
            let mut v = InterpView::default();
            v.apply(&crate::route::Route::parse(hash).params);
            assert!(v.keys.len() >= 2);
            assert!(
                v.keys.iter().flatten().all(|a| KEY.check(*a).is_ok()),
                "{hash}: {:?}",
                v.keys
            );
            assert!(T.check(v.t).is_ok());
            let link = v.route().format();
            // The widest key fits a field: no 39-digit numbers.
            assert!(
                link.split(['?', '=', ',', '&']).all(|x| x.len() < 16),
                "{link}"
            );
            let mut w = InterpView::default();
            w.apply(&crate::route::Route::parse(&link).params);
            assert_eq!(w.keys, v.keys, "{hash} -> {link}");
            assert!(
                w.notes.0.is_empty(),
                "{link} reloads with notes {:?}",
                w.notes
            );
            let again = w.route().format();
            assert_eq!(again, link);
        }
        // A refused middle key: the keys before it, and a note.
        let mut v = InterpView::default();
        v.apply(&crate::route::Route::parse("#interpolation?k0=1,2,3&k1=4,5,6&k2=NaN,0,0").params);
        assert_eq!(v.keys, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        assert_eq!(v.notes.0.len(), 1);
    }

    #[test]
    fn a_link_on_an_open_view_gives_what_a_fresh_load_gives() {
        let mut open = InterpView::default();
        open.apply(
            &crate::route::Route::parse("#interpolation?order=XYZ&k0=1,2,3&k1=4,5,6&t=0.5").params,
        );
        open.apply(&crate::route::Route::parse("#interpolation?k0=9,9,9&k1=8,8,8").params);
        let mut fresh = InterpView::default();
        fresh.apply(&crate::route::Route::parse("#interpolation?k0=9,9,9&k1=8,8,8").params);
        assert_eq!(open.params(), fresh.params());
        assert_eq!((open.order, open.playing), (fresh.order, fresh.playing));
    }

    #[test]
    fn long_way_round() {
        let v = InterpView {
            keys: vec![[170.0, 10.0, 0.0], [-170.0, 10.0, 0.0]],
            ..Default::default()
        };
        let a = v.analyse();
        assert!(a.geodesic < 0.4);
        assert!(a.lengths[0] > 5.0);
    }
}
