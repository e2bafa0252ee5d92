//! Large worlds: a small robot arm in a `nodrift::tree::TransformTree`, far from the origin,
//! drawn twice. Left: plain `f32` world matrices (`world_matrix(id, 0)`), with the camera
//! position subtracted in `f32` afterwards, the way an engine does it. Right: nodrift's anchored
//! matrices (`world_matrix(id, camera)`: the camera subtracted in `f64`, then rounded once).
//!
//! The errors are each path's node positions against the tree's `f64` world transforms
//! (`world_affine`), relative to the camera.

use nodrift::glam::{DVec3, Mat4, Quat, Vec3, Vec4};
use nodrift::tree::{NodeTrs, TransformTree};

use crate::route::Params;
use crate::scene::{Camera, Scene, Shading, StaticMesh};
use crate::view3d::{Orbit, caption, overlay, viewport};
use crate::views::{View, ViewContext, layout};

/// What the view is about (`layout::Frame::about`).
const ABOUT: &str = "f32 has 24 bits of mantissa: at 10^7 m neighbouring f32 numbers are 1 m apart, so every position in a plain f32 world matrix snaps to a 1 m grid. Left: the tree's f32 world matrices, the camera subtracted afterwards in f32 (as an engine does): the arm jumps in 1 m steps, and the translucent ghost is where it really is. Right: world_matrix(id, anchor = camera): the anchor is subtracted in f64 before rounding to f32, so the small numbers sent to the GPU are exact to micrometres.";

/// The distance range of the slider, the URL and the plot, metres.
const MIN_DISTANCE: f64 = 1.0;
/// See [`MIN_DISTANCE`].
const MAX_DISTANCE: f64 = 1.0e8;
/// The default distance: 10^7 m, where `f32` positions are quantized to 1 m.
const DEFAULT_DISTANCE: f64 = 1.0e7;
/// The point the camera orbits, relative to the arm's base.
const TARGET: Vec3 = Vec3::new(0.0, 0.0, 3.5);
/// The camera's default distance from [`TARGET`].
const CAMERA_DISTANCE: f32 = 18.0;
/// Animation phases the plot's errors are the maximum over.
const PHASES: usize = 8;
/// Plot samples per decade of distance.
const PER_DECADE: usize = 4;
/// The decades from [`MIN_DISTANCE`] to [`MAX_DISTANCE`].
const DECADES: usize = 8;
/// The ratio of neighbouring plot samples: 10^(1/4).
const STEP: f64 = 1.778_279_410_038_922_8;
/// log10 of the plot's floor: an error of exactly 0 is drawn there.
const FLOOR: f64 = -9.0;
/// Frames the update-time median is taken over.
const TIMING_FRAMES: usize = 31;

/// The plain f32 path's colour (captions, plot).
pub(crate) const PLAIN: egui::Color32 = egui::Color32::from_rgb(240, 90, 80);
/// The anchored path's colour.
pub(crate) const ANCHORED: egui::Color32 = egui::Color32::from_rgb(110, 150, 255);

/// The direction from the origin to the arm: every coordinate non-zero, so that none is exact.
fn direction() -> DVec3 {
    DVec3::new(0.8, 0.52, 0.3).normalize()
}

/// The arm's nodes: a pad, a turntable, shoulder, elbow, wrist, hand (each the parent of the
/// next).
const NODES: usize = 6;

/// The arm in a transform tree.
pub(crate) struct Arm {
    tree: TransformTree,
    ids: [u32; NODES],
}

/// Each path's largest position error over the arm's nodes, metres.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Errors {
    /// `f32` world matrices, camera subtracted in `f32`.
    pub(crate) plain: f64,
    /// Anchored at the camera (subtracted in `f64`).
    pub(crate) anchored: f64,
}

impl Errors {
    fn max(self, o: Self) -> Self {
        Self {
            plain: self.plain.max(o.plain),
            anchored: self.anchored.max(o.anchored),
        }
    }
}

fn rotation(axis: Vec3, angle: f32) -> Quat {
    nodrift::quat::from_axis_angle(axis, angle).unwrap_or(Quat::IDENTITY)
}

impl Arm {
    /// The arm with its pad at `distance` from the origin, in the pose of `phase`.
    pub(crate) fn new(distance: f64, phase: f32) -> Result<Self, nodrift::Error> {
        let mut tree = TransformTree::new(NODES)?;
        let offsets = [
            direction() * distance,
            DVec3::ZERO,
            DVec3::new(0.0, 0.0, 1.2),
            DVec3::new(0.0, 0.0, 4.0),
            DVec3::new(0.0, 0.0, 3.5),
            DVec3::new(0.0, 0.0, 1.4),
        ];
        let mut ids = [0; NODES];
        let mut parent = None;
        for (id, t) in ids.iter_mut().zip(offsets) {
            *id = tree.add(parent, NodeTrs::from_translation(t))?;
            parent = Some(*id);
        }
        let mut arm = Self { tree, ids };
        arm.set_pose(phase)?;
        arm.tree.update();
        Ok(arm)
    }

    /// Moves the pad to `distance` from the origin.
    pub(crate) fn set_distance(&mut self, distance: f64) -> Result<(), nodrift::Error> {
        self.tree
            .set_translation(self.ids[0], direction() * distance)
    }

    /// Sets the joints' rotations for an animation phase (seconds).
    pub(crate) fn set_pose(&mut self, p: f32) -> Result<(), nodrift::Error> {
        let joints = [
            rotation(Vec3::Z, 0.4 * p),
            rotation(Vec3::Y, 0.5 + 0.35 * (0.8 * p).sin()),
            rotation(Vec3::Y, 1.0 + 0.45 * (1.1 * p + 1.0).sin()),
            rotation(Vec3::Y, 0.6 * (1.5 * p).sin()),
            rotation(Vec3::Z, 1.2 * p),
        ];
        for (&id, q) in self.ids[1..].iter().zip(joints) {
            self.tree.set_rotation(id, q)?;
        }
        Ok(())
    }

    /// The world position of the pad (`f64`).
    pub(crate) fn center(&mut self) -> DVec3 {
        self.tree
            .world_affine(self.ids[0])
            .map_or(DVec3::ZERO, |a| a.translation)
    }

    /// Node `k`'s matrix relative to `camera`, both ways: plain `f32` world matrix minus the
    /// camera in `f32`, and anchored at the camera.
    fn matrices(&mut self, k: usize, camera: DVec3) -> (Mat4, Mat4) {
        let id = self.ids[k];
        let mut plain = self
            .tree
            .world_matrix(id, DVec3::ZERO)
            .unwrap_or(Mat4::IDENTITY);
        plain.w_axis -= camera.as_vec3().extend(0.0);
        let anchored = self.tree.world_matrix(id, camera).unwrap_or(Mat4::IDENTITY);
        (plain, anchored)
    }

    /// Each path's largest position error over the nodes, seen from `camera`.
    pub(crate) fn errors(&mut self, camera: DVec3) -> Errors {
        let mut e = Errors::default();
        for k in 0..NODES {
            let truth = self
                .tree
                .world_affine(self.ids[k])
                .map_or(DVec3::ZERO, |a| a.translation)
                - camera;
            let (plain, anchored) = self.matrices(k, camera);
            let err = |m: Mat4| (m.w_axis.truncate().as_dvec3() - truth).length();
            e = e.max(Errors {
                plain: err(plain),
                anchored: err(anchored),
            });
        }
        e
    }

    /// Times `reps` frames of work (set the five rotations, `update()`); milliseconds.
    fn time_updates(&mut self, phase: f32, reps: u32, now_ms: fn() -> f64) -> f64 {
        let t0 = now_ms();
        for _ in 0..reps {
            let _ = self.set_pose(phase);
            self.tree.update();
        }
        now_ms() - t0
    }
}

/// The errors at `distance`, the maximum over [`PHASES`] poses, with the camera at
/// `eye` from the pad.
pub(crate) fn sampled_errors(distance: f64, eye: DVec3) -> Errors {
    let Ok(mut arm) = Arm::new(distance, 0.0) else {
        return Errors::default();
    };
    let mut e = Errors::default();
    for i in 0..PHASES {
        let _ = arm.set_pose(i as f32 * 1.7);
        let camera = arm.center() + eye;
        e = e.max(arm.errors(camera));
    }
    e
}

/// The plot's curve: `(log10 distance, errors)` from 10^0 to 10^8 m.
pub(crate) fn error_curve(eye: DVec3) -> Vec<(f64, Errors)> {
    let mut d = MIN_DISTANCE;
    (0..=DECADES * PER_DECADE)
        .map(|i| {
            let e = (i as f64 / PER_DECADE as f64, sampled_errors(d, eye));
            d *= STEP;
            e
        })
        .collect()
}

/// The default camera's eye relative to the pad.
fn default_eye() -> DVec3 {
    Orbit::new(TARGET, CAMERA_DISTANCE).camera().eye.as_dvec3()
}

/// The median of some values (0 for none; the upper one of an even count). By counting, not
/// sorting: a few dozen values, and no sort code in the wasm for them.
pub(crate) fn median(values: &[f64]) -> f64 {
    let half = values.len() / 2;
    values
        .iter()
        .copied()
        .find(|&v| {
            let below = values.iter().filter(|&&w| w < v).count();
            let at_most = values.iter().filter(|&&w| w <= v).count();
            below <= half && half < at_most
        })
        .unwrap_or(0.0)
}

/// A distance for the URL: the shortest text that reads back to the same f64 (`1e7`,
/// `2500`, `31622.776601683792`), so that a link reloads exactly where the slider was.
pub(crate) fn format_distance(d: f64) -> String {
    crate::input::format_f64(d)
}

/// The Large worlds view.
pub(crate) struct WorldsView {
    distance: f64,
    paused: bool,
    phase: f32,
    arm: Option<Arm>,
    orbit: Orbit,
    /// The plot's curve (computed once: it does not depend on the state).
    curve: Vec<(f64, Errors)>,
    /// [`sampled_errors`] at `distance`, and the distance it is for.
    sampled: (f64, Errors),
    /// This frame's errors, as drawn.
    now: Errors,
    /// Milliseconds per frame of tree work, recent frames.
    timings: Vec<f64>,
    reps: u32,
}

impl Default for WorldsView {
    fn default() -> Self {
        Self {
            distance: DEFAULT_DISTANCE,
            paused: false,
            phase: 0.0,
            arm: Arm::new(DEFAULT_DISTANCE, 0.0).ok(),
            orbit: Orbit::new(TARGET, CAMERA_DISTANCE),
            curve: Vec::new(),
            sampled: (f64::NAN, Errors::default()),
            now: Errors::default(),
            timings: Vec::new(),
            reps: 100,
        }
    }
}

impl WorldsView {
    /// Sets the distance (clamped to the slider's range) and moves the arm there.
    fn set_distance(&mut self, d: f64) {
        self.distance = if d.is_finite() {
            d.clamp(MIN_DISTANCE, MAX_DISTANCE)
        } else {
            DEFAULT_DISTANCE
        };
        if let Some(arm) = &mut self.arm {
            let _ = arm.set_distance(self.distance);
        }
        self.measure();
    }

    /// This frame's errors, seen from the orbit camera.
    fn measure(&mut self) {
        if let Some(arm) = &mut self.arm {
            let camera = arm.center() + self.orbit.camera().eye.as_dvec3();
            self.now = arm.errors(camera);
        }
    }

    /// The sampled errors at the current distance (recomputed when it changed).
    fn sampled(&mut self) -> Errors {
        if self.sampled.0 != self.distance {
            self.sampled = (self.distance, sampled_errors(self.distance, default_eye()));
        }
        self.sampled.1
    }

    /// The frame's tree work: the pose, `update()`, and its timing.
    fn step(&mut self, cx: &ViewContext<'_>) {
        let Some(arm) = &mut self.arm else { return };
        let _ = arm.set_pose(self.phase);
        arm.tree.update();
        // This frame's errors, before the panel shows them and the viewports draw.
        self.measure();
        let Some(arm) = &mut self.arm else { return };
        // One update of six nodes is below the clock's resolution: time many, aiming at about
        // half a millisecond per frame.
        let spent = arm.time_updates(self.phase, self.reps, cx.now_ms);
        if spent > 0.0 {
            self.timings.push(spent / f64::from(self.reps));
            if self.timings.len() > TIMING_FRAMES {
                self.timings.remove(0);
            }
        }
        let ideal = f64::from(self.reps) * 0.5 / spent.max(0.01);
        self.reps = (ideal as u32).clamp(10, 200_000);
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        ui.heading("Large worlds");
        ui.label("A robot arm of six nodes in a nodrift TransformTree, placed far from the origin and animated. The camera is 18 m from it.");
        ui.add_space(6.0);
        let mut d = self.distance;
        let r = ui.add(
            egui::Slider::new(&mut d, MIN_DISTANCE..=MAX_DISTANCE)
                // Typed text as the link's value is read: NaN and infinities refused.
                .custom_parser(|s| crate::input::parse_f64(s).ok())
                .logarithmic(true)
                .suffix(" m")
                .text("distance from origin"),
        )
        .on_hover_text("How far the arm's base is from the world origin. f32's spacing grows with the distance: 1 m apart at 10^7 m.");
        cx.widgets.mark("worlds:distance", r.rect);
        if r.changed() {
            self.set_distance(d);
        }
        ui.horizontal(|ui| {
            for (e, d) in [(0, 1.0), (3, 1.0e3), (5, 1.0e5), (7, 1.0e7), (8, 1.0e8)] {
                let r = ui
                    .button(format!("10^{e} m"))
                    .on_hover_text("Move the arm to this distance from the origin.");
                cx.widgets.mark(&format!("worlds:d{e}"), r.rect);
                if r.clicked() {
                    self.set_distance(d);
                }
            }
        });
        let r = ui
            .add(
                egui::Button::new(if self.paused { "Play" } else { "Pause" })
                    .min_size(egui::vec2(56.0, 0.0)),
            )
            .on_hover_text("Animate the arm or hold it (key: space).");
        cx.widgets.mark("worlds:pause", r.rect);
        if r.clicked() {
            self.paused = !self.paused;
        }
        ui.separator();
        let sampled = self.sampled();
        ui.label(egui::RichText::new("Position error (largest over the nodes)").strong());
        egui::Grid::new("worlds_errors").show(ui, |ui| {
            crate::views::common::header_row(ui, &["", "this frame", "8 poses"]);
            ui.label("plain f32");
            ui.monospace(format!("{:.2e} m", self.now.plain));
            ui.monospace(format!("{:.2e} m", sampled.plain));
            ui.end_row();
            ui.label("anchored");
            ui.monospace(format!("{:.2e} m", self.now.anchored));
            ui.monospace(format!("{:.2e} m", sampled.anchored));
            ui.end_row();
        });
        ui.add_space(4.0);
        let us = median(&self.timings) * 1000.0;
        let r = ui
            .monospace(format!("update(): {us:.3} us per frame"))
            .on_hover_text("What the anchored matrices cost: TransformTree::update() recomputes the world transforms in f64.");
        cx.widgets.mark("worlds:update-time", r.rect);
        ui.label(
            egui::RichText::new(format!(
                "set five rotations + update() of the six nodes; median of the last {TIMING_FRAMES} frames, each timing {} calls",
                self.reps
            ))
            .small()
            .weak(),
        );
        ui.label(
            egui::RichText::new("Drag a view to orbit, scroll to zoom. Space pauses.")
                .small()
                .weak(),
        );
    }

    /// The two viewports: plain f32 on the left, anchored on the right.
    fn viewports(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        let Some(arm) = &mut self.arm else { return };
        let (dir, w, stacked) = layout::pair(ui, 300.0);
        let h = if stacked {
            (w * 0.8).min(460.0)
        } else {
            (ui.available_height() * 0.55).clamp(220.0, 460.0)
        };
        let orbit_cam = self.orbit.camera();
        let camera = arm.center() + orbit_cam.eye.as_dvec3();
        // Both cameras sit at the anchor, the origin of the matrices they get.
        let cam = Camera {
            eye: Vec3::ZERO,
            target: orbit_cam.target - orbit_cam.eye,
            up: orbit_cam.up,
            fov_y: orbit_cam.fov_y,
        };
        let mut plain = [Mat4::IDENTITY; NODES];
        let mut anchored = [Mat4::IDENTITY; NODES];
        for k in 0..NODES {
            (plain[k], anchored[k]) = arm.matrices(k, camera);
        }
        ui.with_layout(dir, |ui| {
            ui.spacing_mut().item_spacing = egui::vec2(layout::GAP, layout::GAP);
            for (slot, key, title) in [
                (50, "worlds:view-f32", "plain f32 world matrices"),
                (
                    51,
                    "worlds:view-anchored",
                    "nodrift: anchored at the camera (f64)",
                ),
            ] {
                let (rect, response) = viewport(ui, egui::vec2(w, h));
                cx.widgets.mark(key, rect);
                self.orbit.interact(ui, &response);
                let is_plain = slot == 50;
                if let Some(paint) = cx.painter {
                    let mut scene = Scene::new(slot, cam);
                    if is_plain {
                        draw_arm(&mut scene, &plain, None);
                        draw_arm(&mut scene, &anchored, Some([0.55, 0.75, 1.0, 0.25]));
                    } else {
                        draw_arm(&mut scene, &anchored, None);
                    }
                    paint(ui, rect, scene);
                }
                let color = if is_plain { PLAIN } else { ANCHORED };
                caption(ui, rect, title, color);
                let e = if is_plain {
                    self.now.plain
                } else {
                    self.now.anchored
                };
                overlay(
                    ui,
                    rect,
                    egui::Align2::LEFT_BOTTOM,
                    format!(
                        "{:.0} m from the origin\nposition error {:.2e} m",
                        self.distance, e
                    ),
                    egui::FontId::monospace(12.0),
                    crate::style::OVERLAY_TEXT,
                );
            }
        });
    }

    fn plot(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        use egui_plot::{Corner, Legend, Line, MarkerShape, Plot, PlotPoints, Points};
        if self.curve.is_empty() {
            self.curve = error_curve(default_eye());
        }
        ui.add_space(6.0);
        ui.label(egui::RichText::new("Position error vs distance from the origin (log-log, largest over nodes and 8 poses)").strong());
        let log = |e: f64| if e > 0.0 { e.log10().max(FLOOR) } else { FLOOR };
        let x_now = self.distance.log10();
        let now = self.now;
        let curve = &self.curve;
        let plain_color = PLAIN;
        let anchored_color = ANCHORED;
        let response = Plot::new("worlds_plot")
            .height((ui.available_height() - 8.0).clamp(180.0, 320.0))
            .legend(Legend::default().position(Corner::LeftTop))
            .x_axis_label("distance from the origin (m)")
            .y_axis_label("position error (m)")
            .x_axis_formatter(|m, _| pow10_label(m.value))
            .y_axis_formatter(|m, _| {
                if (m.value - FLOOR).abs() < 1e-9 {
                    "0".to_owned()
                } else {
                    pow10_label(m.value)
                }
            })
            .include_x(0.0)
            .include_x(8.0)
            .include_y(FLOOR)
            .include_y(1.0)
            .allow_scroll(false)
            .show(ui, |plot| {
                let plain: PlotPoints<'_> = curve.iter().map(|(x, e)| [*x, log(e.plain)]).collect();
                let anchored: PlotPoints<'_> =
                    curve.iter().map(|(x, e)| [*x, log(e.anchored)]).collect();
                plot.line(Line::new("plain f32", plain).color(plain_color).width(2.0));
                plot.line(
                    Line::new("anchored (nodrift)", anchored)
                        .color(anchored_color)
                        .width(2.0),
                );
                plot.line(
                    Line::new("current distance", vec![[x_now, FLOOR], [x_now, 1.0]])
                        .color(egui::Color32::from_gray(200)),
                );
                plot.points(
                    Points::new(
                        "this frame",
                        vec![[x_now, log(now.plain)], [x_now, log(now.anchored)]],
                    )
                    .shape(MarkerShape::Diamond)
                    .radius(5.0)
                    .filled(true)
                    .color(egui::Color32::WHITE),
                );
            });
        cx.widgets.mark("worlds:plot", response.response.rect);
    }
}

/// One of the arm's meshes: node, mesh, scale, height of the mesh's centre over the node, colour.
type Part = (usize, StaticMesh, [f32; 3], f32, [f32; 4]);

/// The arm's meshes.
const PARTS: [Part; 9] = [
    (
        0,
        StaticMesh::Cube,
        [8.0, 8.0, 0.3],
        -0.15,
        [0.3, 0.32, 0.36, 1.0],
    ),
    (
        1,
        StaticMesh::Rod,
        [1.1, 1.1, 1.2],
        0.0,
        [0.75, 0.5, 0.15, 1.0],
    ),
    (
        2,
        StaticMesh::Sphere,
        [0.55; 3],
        0.0,
        [0.85, 0.85, 0.9, 1.0],
    ),
    (
        2,
        StaticMesh::Rod,
        [0.32, 0.32, 4.0],
        0.0,
        [0.95, 0.65, 0.2, 1.0],
    ),
    (
        3,
        StaticMesh::Sphere,
        [0.45; 3],
        0.0,
        [0.85, 0.85, 0.9, 1.0],
    ),
    (
        3,
        StaticMesh::Rod,
        [0.26, 0.26, 3.5],
        0.0,
        [0.95, 0.65, 0.2, 1.0],
    ),
    (
        4,
        StaticMesh::Sphere,
        [0.35; 3],
        0.0,
        [0.85, 0.85, 0.9, 1.0],
    ),
    (
        4,
        StaticMesh::Rod,
        [0.2, 0.2, 1.4],
        0.0,
        [0.95, 0.65, 0.2, 1.0],
    ),
    (
        5,
        StaticMesh::Cube,
        [1.6, 0.35, 0.3],
        0.15,
        [0.4, 0.8, 0.9, 1.0],
    ),
];

/// Draws the arm with the nodes' matrices `m` (relative to the camera); `ghost`: translucent,
/// in that colour.
fn draw_arm(scene: &mut Scene, m: &[Mat4], ghost: Option<[f32; 4]>) {
    for (k, mesh, [x, y, z], h, color) in PARTS {
        let local = Mat4::from_cols(
            Vec4::X * x,
            Vec4::Y * y,
            Vec4::Z * z,
            Vec4::new(0.0, 0.0, h, 1.0),
        );
        let model = m.get(k).copied().unwrap_or(Mat4::IDENTITY) * local;
        match ghost {
            Some(g) => scene.mesh(mesh, model, g, Shading::Glass),
            None => scene.mesh(mesh, model, color, Shading::Lit),
        }
    }
}

/// An axis label at powers of ten ("1", "10", "1e3", "1e-6"), nothing between them.
fn pow10_label(v: f64) -> String {
    if (v - v.round()).abs() < 1e-6 {
        match v.round() as i32 {
            0 => "1".to_owned(),
            1 => "10".to_owned(),
            e => format!("1e{e}"),
        }
    } else {
        String::new()
    }
}

impl View for WorldsView {
    fn key(&self) -> &'static str {
        "worlds"
    }

    fn title(&self) -> &'static str {
        "Large worlds"
    }

    fn hook_state(&self) -> Vec<(&'static str, f64)> {
        // Brought up to date by every frame's controls, which run before the hook is published.
        let sampled = self.sampled.1;
        vec![
            ("distance", self.distance),
            ("paused", f64::from(u8::from(self.paused))),
            ("phase", f64::from(self.phase)),
            ("f32Error", sampled.plain),
            ("anchoredError", sampled.anchored),
            ("f32ErrorNow", self.now.plain),
            ("anchoredErrorNow", self.now.anchored),
            ("updateMs", median(&self.timings)),
        ]
    }

    fn params(&self) -> Params {
        let mut p = Params::default();
        p.push("distance", format_distance(self.distance));
        if self.paused {
            p.push("paused", 1);
        }
        p
    }

    fn apply(&mut self, p: &Params) {
        // A missing or refused distance is the default, as on a fresh load.
        let d = p
            .raw("distance")
            .and_then(|d| crate::input::parse_f64(d).ok())
            .unwrap_or(DEFAULT_DISTANCE);
        self.set_distance(d);
        self.paused = matches!(p.raw("paused"), Some("1" | "true"));
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        if !ui.ctx().egui_wants_keyboard_input() && ui.input(|i| i.key_pressed(egui::Key::Space)) {
            self.paused = !self.paused;
        }
        if !self.paused {
            self.phase += cx.dt;
        }
        self.step(cx);
        // The hook reads these; the controls that show them may be hidden (narrow screens).
        self.sampled();
        let frame = layout::Frame {
            id: "worlds",
            width: 320.0,
            about: ABOUT,
        };
        layout::show(
            ui,
            cx,
            self,
            &frame,
            |v, ui, cx| v.controls(ui, cx),
            |v, ui, cx| {
                v.viewports(ui, cx);
                v.plot(ui, cx);
            },
        );
        !self.paused
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_ten_million_metres_f32_snaps_and_the_anchor_does_not() {
        let e = sampled_errors(1.0e7, default_eye());
        assert!(e.plain >= 0.1, "{e:?}");
        assert!(e.plain < 4.0, "{e:?}");
        assert!(e.anchored <= 1e-4, "{e:?}");
        // Near the origin both are exact to the f32 rounding of small numbers.
        let near = sampled_errors(1.0, default_eye());
        assert!(near.plain < 1e-4 && near.anchored < 1e-4, "{near:?}");
    }

    #[test]
    fn the_curve_spans_the_range_and_the_f32_error_grows_with_distance() {
        let c = error_curve(default_eye());
        assert_eq!(c.len(), 8 * PER_DECADE + 1);
        assert_eq!(c[0].0, 0.0);
        assert_eq!(c[c.len() - 1].0, 8.0);
        // The samples step by 10^(1/4): 10^8 m at the end, to the rounding of 32 products.
        assert!((STEP.powi(4) - 10.0).abs() < 1e-14);
        // 10^8 m: f32 numbers are 8 m apart.
        assert!(c[c.len() - 1].1.plain > 1.0, "{c:?}");
        assert!(c.iter().all(|(_, e)| e.anchored <= 1e-4), "{c:?}");
        // Each decade's f32 error is far above the one 4 decades before.
        for i in 4 * PER_DECADE..c.len() {
            assert!(c[i].1.plain > 10.0 * c[i - 4 * PER_DECADE].1.plain, "{c:?}");
        }
    }

    #[test]
    fn the_arm_is_where_its_nodes_say() {
        let mut arm = Arm::new(1.0e7, 0.0).unwrap_or_else(|e| panic!("{e}"));
        let c = arm.center();
        assert!((c.length() - 1.0e7).abs() < 1e-6);
        // The anchored matrix at the pad's own position is the identity's translation.
        let (_, a) = arm.matrices(0, c);
        assert_eq!(a.w_axis, Vec4::W);
        arm.set_distance(5.0).unwrap_or_else(|e| panic!("{e}"));
        assert!((arm.center().length() - 5.0).abs() < 1e-12);
    }

    #[test]
    fn update_time_is_measured_per_call() {
        fn clock() -> f64 {
            use std::sync::atomic::{AtomicU64, Ordering};
            static T: AtomicU64 = AtomicU64::new(0);
            // 1 ms per reading.
            T.fetch_add(1, Ordering::Relaxed) as f64
        }
        let mut arm = Arm::new(1.0e7, 0.0).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(arm.time_updates(0.5, 10, clock), 1.0);
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[3.0, 1.0, 1.0, 2.0, 5.0]), 2.0);
        assert_eq!(median(&[2.0, 2.0, 2.0, 7.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0]), 4.0);
        assert_eq!(median(&[]), 0.0);
    }

    #[test]
    fn hash_round_trip_and_limits() {
        assert_eq!(format_distance(1.0e7), "1e7");
        assert_eq!(format_distance(2500.0), "2500");
        for d in [1.0, 31_622.776_601_683_792, 1.0e8, 123_456_789.0e-3] {
            assert_eq!(
                format_distance(d).parse::<f64>().map(f64::to_bits),
                Ok(d.to_bits())
            );
        }
        let mut v = WorldsView::default();
        assert_eq!(v.params().raw("distance"), Some("1e7"));
        assert_eq!(v.params().raw("paused"), None);
        let mut p = Params::default();
        p.push("distance", "1e3");
        p.push("paused", "1");
        v.apply(&p);
        assert_eq!(v.distance, 1000.0);
        assert!(v.paused);
        assert_eq!(v.params().raw("distance"), Some("1000"));
        assert_eq!(v.params().raw("paused"), Some("1"));
        // The slider's limits.
        let mut p = Params::default();
        p.push("distance", "1e12");
        v.apply(&p);
        assert_eq!(v.distance, MAX_DISTANCE);
        assert!(!v.paused);
        let mut p = Params::default();
        p.push("distance", "0.001");
        v.apply(&p);
        assert_eq!(v.distance, MIN_DISTANCE);
        // Moving the arm measures it again at once (the hook reads it in the same frame).
        v.set_distance(1.0);
        assert!(v.now.plain < 1e-4 && v.now.anchored < 1e-4, "{:?}", v.now);
        v.set_distance(1.0e8);
        assert!(v.now.plain > 0.1 && v.now.anchored < 1e-4, "{:?}", v.now);
        let mut p = Params::default();
        p.push("distance", "nan");
        v.apply(&p);
        assert_eq!(v.distance, DEFAULT_DISTANCE, "as a fresh load");
    }
}
