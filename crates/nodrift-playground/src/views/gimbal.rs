//! Gimbal lock: three nested rings driven by Euler angles in any of the 24 orders, next to the
//! same object driven by a quaternion (arcball drag), which has no singular point.
//!
//! Ring orientations are `nodrift::euler::from_euler` with the inner angles zeroed; the lock
//! test is `nodrift::euler::gimbal_lock_distance` / `is_gimbal_locked`; the arcball composes
//! with `nodrift::quat::mul` and `nodrift::interp::from_rotation_arc`.

use nodrift::euler::{self, Axis, EulerOrder};
use nodrift::glam::{Mat4, Quat, Vec3};

use crate::input::{Limit, Notes};
use crate::route::{self, Params};
use crate::scene::{Scene, Shading, StaticMesh};
use crate::view3d::{Orbit, caption, colors, overlay, viewport};
use crate::views::common::{LOCK, LOCK_BANNER, deg, order_picker, rad, rot4, rotate};
use crate::views::{View, ViewContext, layout};

/// What the view is about (`layout::Frame::about`).
const ABOUT: &str = "Left: a gimbal, three nested rings turned by three Euler angles a, b and c in the chosen order; each ring carries the ones inside it, and the plane rides in the innermost. When the middle angle b reaches its singular value (90° for orders like ZYX, 0° or 180° for orders like ZXZ), the outer and inner rings turn about the same line: a and c then do the same thing, and one direction of turning, the red arrow, cannot be reached by small changes of the angles. That is gimbal lock. Right: the same plane driven by a quaternion; drag it to turn it (an arcball). A quaternion has no such point.";

/// The Gimbal view.
pub(crate) struct GimbalView {
    order: EulerOrder,
    /// Slider values, degrees.
    angles: [f32; 3],
    ball: Quat,
    follow: bool,
    animate: bool,
    phase: f32,
    orbit: Orbit,
    drag_from: Option<Vec3>,
    /// What a link's values needed (refused or moved into their limits).
    notes: Notes,
}

impl Default for GimbalView {
    fn default() -> Self {
        let order = "ZYX".parse().unwrap_or(EulerOrder::ALL[5]);
        let angles = [30.0, 60.0, 20.0];
        Self {
            order,
            angles,
            ball: euler::from_euler(order, rad(angles[0]), rad(angles[1]), rad(angles[2])),
            follow: true,
            animate: false,
            phase: 0.0,
            orbit: Orbit::new(Vec3::ZERO, 4.6),
            drag_from: None,
            notes: Notes::default(),
        }
    }
}

fn axis_color(a: Axis) -> [f32; 4] {
    match a {
        Axis::X => [0.9, 0.3, 0.28, 1.0],
        Axis::Y => [0.35, 0.8, 0.35, 1.0],
        Axis::Z => [0.35, 0.5, 0.95, 1.0],
    }
}

/// The range of angle `i` (0, 1, 2 = a, b, c) in `order`, degrees: its slider's and its
/// link value's. The middle angle covers its singular values at the ends: -90 to 90 for
/// Tait-Bryan orders, 0 to 180 for proper Euler ones.
fn angle_limit(order: EulerOrder, i: usize) -> Limit {
    match (i, order.is_proper()) {
        (1, true) => Limit::new("b (degrees)", 0.0, 180.0),
        (1, false) => Limit::new("b (degrees)", -90.0, 90.0),
        _ => Limit::new(["a (degrees)", "", "c (degrees)"][i], -180.0, 180.0),
    }
}

fn angle_letter(i: usize) -> &'static str {
    ["a", "b", "c"][i]
}

/// One ring of the gimbal, outermost first.
struct Ring {
    /// Orientation of the ring (and everything inside it).
    frame: Quat,
    /// Its hinge axis in world space.
    axis_world: Vec3,
    /// Its axis letter.
    axis: Axis,
    /// Which angle turns it (0, 1, 2 = a, b, c).
    angle: usize,
}

/// The rings for angles (radians): nested as the rotation is composed, outermost = leftmost
/// factor of the product (`q1` for intrinsic orders, `q3` for extrinsic ones).
fn rings(order: EulerOrder, [a, b, c]: [f32; 3]) -> [Ring; 3] {
    let axes = order.axes();
    let (outer, middle, inner, idx) = if order.is_extrinsic() {
        (
            euler::from_euler(order, 0.0, 0.0, c),
            euler::from_euler(order, 0.0, b, c),
            euler::from_euler(order, a, b, c),
            [2, 1, 0],
        )
    } else {
        (
            euler::from_euler(order, a, 0.0, 0.0),
            euler::from_euler(order, a, b, 0.0),
            euler::from_euler(order, a, b, c),
            [0, 1, 2],
        )
    };
    let frames = [outer, middle, inner];
    core::array::from_fn(|k| {
        let axis = axes[idx[k]];
        let parent = if k == 0 {
            Quat::IDENTITY
        } else {
            frames[k - 1]
        };
        Ring {
            frame: frames[k],
            axis_world: rotate(parent, axis.unit()),
            axis,
            angle: idx[k],
        }
    })
}

fn mix(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    core::array::from_fn(|i| a[i] + (b[i] - a[i]) * t)
}

impl GimbalView {
    fn q(&self) -> Quat {
        euler::from_euler(
            self.order,
            rad(self.angles[0]),
            rad(self.angles[1]),
            rad(self.angles[2]),
        )
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        ui.heading("Gimbal lock");
        ui.label("Three rings, one per Euler angle. Each ring turns about its axis and carries the rings inside it; the plane rides in the innermost.");
        ui.add_space(6.0);
        self.notes.ui(ui);
        let mut changed = false;
        ui.horizontal(|ui| {
            ui.label("order");
            let r = order_picker(ui, "gimbal_order", &mut self.order)
                .on_hover_text("Which axes the three angles turn about, in which order. Intrinsic: each turn about the body's axes as turned so far; extrinsic: about the fixed world axes.");
            cx.widgets.mark("gimbal:order", r.rect);
            changed |= r.changed();
            ui.label(
                egui::RichText::new(if self.order.is_extrinsic() {
                    "extrinsic: world axes"
                } else {
                    "intrinsic: body axes"
                })
                .small()
                .weak(),
            );
        });
        let axes = self.order.axes();
        let [lo, hi] = self.order.singular_middle_angles().map(deg);
        for (i, axis) in axes.into_iter().enumerate() {
            // No step: a typed 89.9 (just off lock) stays 89.9.
            let r = ui.add(
                angle_limit(self.order, i)
                    .slider(&mut self.angles[i])
                    .suffix("°")
                    .max_decimals(3)
                    .text(format!("{} about {}", angle_letter(i), axis.letter())),
            )
            .on_hover_text(match i {
                0 => "The first angle of the order: it turns about the order's first axis (the outer ring for an intrinsic order). Click the number to type one.",
                1 => "The middle angle: at its singular value the outer and inner rings line up (gimbal lock). Click the number to type one, e.g. 89.9 for just off lock.",
                _ => "The last angle of the order: it turns about the order's last axis. Click the number to type one.",
            });
            cx.widgets
                .mark(&format!("gimbal:slider-{}", angle_letter(i)), r.rect);
            changed |= r.changed();
        }
        ui.horizontal(|ui| {
            let r = ui
                .button(format!("b = {hi:.0}° (lock)"))
                .on_hover_text("Set the middle angle to its singular value: gimbal lock.");
            cx.widgets.mark("gimbal:lock", r.rect);
            if r.clicked() {
                self.angles[1] = hi;
                self.animate = false;
                changed = true;
            }
            if ui.button(format!("b = {lo:.0}°")).clicked() {
                self.angles[1] = lo;
                self.animate = false;
                changed = true;
            }
            let r = ui
                .toggle_value(&mut self.animate, "animate b")
                .on_hover_text("Move b to lock and back, over and over.");
            cx.widgets.mark("gimbal:animate", r.rect);
        });
        if changed && self.follow {
            self.ball = self.q();
        }

        self.distances(ui);
        ui.separator();
        ui.label(egui::RichText::new("Quaternion (right view)").strong());
        ui.label("Drag the quaternion view to turn the plane with an arcball: each drag composes a small rotation onto a quaternion. Every orientation is reachable in every direction; there is no singular point.");
        changed = ui
            .checkbox(&mut self.follow, "follow the sliders")
            .on_hover_text("Set the quaternion from the three angles whenever they change; a drag on the quaternion view turns this off.")
            .changed();
        if changed && self.follow {
            self.ball = self.q();
        }
        let b = self.ball;
        ui.monospace(format!(
            "q = [{:+.4}, {:+.4}, {:+.4}, {:+.4}]",
            b.x, b.y, b.z, b.w
        ));
        match euler::to_euler(self.order, b) {
            Ok(e) => {
                ui.monospace(format!(
                    "{} angles: {:+.2}° {:+.2}° {:+.2}°",
                    self.order,
                    deg(e[0]),
                    deg(e[1]),
                    deg(e[2])
                ));
            }
            Err(e) => {
                ui.colored_label(crate::style::ERROR, crate::views::common::error_text(&e));
            }
        }
        ui.label(
            egui::RichText::new("(its Euler readout: near lock a and c jump as you drag; the quaternion moves smoothly)").small().weak(),
        );
        ui.horizontal(|ui| {
            if ui
                .button("sliders to quaternion")
                .on_hover_text("Set the quaternion to the rotation of the three angles.")
                .clicked()
            {
                self.ball = self.q();
            }
            let r = ui
                .button("quaternion to sliders")
                .on_hover_text("Set the angles from the quaternion (nodrift::euler::to_euler): near lock, a and c can jump far for a small turn.");
            if r.clicked()
                && let Ok(e) = euler::to_euler(self.order, self.ball)
            {
                self.angles = e.map(deg);
                self.follow = false;
            }
        });
        self.status(ui);
    }

    /// The distances from lock (a fixed number of lines).
    fn distances(&self, ui: &mut egui::Ui) {
        ui.separator();
        let q = self.q();
        let dist = euler::gimbal_lock_distance(self.order, q).unwrap_or(f32::NAN);
        let rs = rings(self.order, self.angles.map(rad));
        // atan2 of cross and dot: acos of the dot reads the last 0.02 degrees before lock as 0.
        let outer_inner =
            nodrift::quat::vector_angle(rs[0].axis_world, rs[2].axis_world).unwrap_or(f32::NAN);
        let outer_inner = deg(outer_inner.min(core::f32::consts::PI - outer_inner));
        ui.label(format!(
            "distance from lock (middle angle): {:.3}°",
            deg(dist)
        ));
        ui.label(format!(
            "angle between ring 1 and ring 3 axes: {outer_inner:.3}°"
        ));
    }

    /// Whether it is locked, and what that means. Last in the panel: its height changes with
    /// the state, and nothing under it should move.
    fn status(&self, ui: &mut egui::Ui) {
        ui.separator();
        let q = self.q();
        let dist = euler::gimbal_lock_distance(self.order, q).unwrap_or(f32::NAN);
        let locked = euler::is_gimbal_locked(self.order, q);
        let rs = rings(self.order, self.angles.map(rad));
        let [lo, hi] = self.order.singular_middle_angles().map(deg);
        if locked {
            egui::Frame::group(ui.style()).fill(LOCK_BANNER).show(ui, |ui| {
                ui.colored_label(LOCK, egui::RichText::new("GIMBAL LOCK").strong());
                let (o, i) = (&rs[0], &rs[2]);
                // Same direction: turning either ring by +x turns the plane alike, so only the
                // sum counts; opposite: only the difference.
                let combo = if o.axis_world.dot(i.axis_world) > 0.0 { "a + c" } else { "a - c" };
                ui.label(format!(
                    "Ring 1 ({}, angle {}) and ring 3 ({}, angle {}) now turn about the same line. Moving {} or {} does the same thing; only {combo} matters. Three sliders, two degrees of freedom.",
                    o.axis.letter(),
                    angle_letter(o.angle),
                    i.axis.letter(),
                    angle_letter(i.angle),
                    angle_letter(o.angle),
                    angle_letter(i.angle),
                ));
                ui.label("The red arrow is the turn no small slider move can make from here: it needs a large jump of all three angles.");
                ui.label(
                    egui::RichText::new(format!(
                        "nodrift::euler::is_gimbal_locked = true (middle angle within {} rad of {:.0}° or {:.0}°).",
                        euler::GIMBAL_LOCK_THRESHOLD,
                        lo,
                        hi
                    ))
                    .small(),
                );
            });
        } else if deg(dist) < 15.0 {
            ui.colored_label(
                crate::style::NOTE,
                "Near lock: rings 1 and 3 are almost parallel. Turning about the red direction now takes big, fast changes of a and c.",
            );
        } else {
            ui.label(
                egui::RichText::new(format!(
                    "Move b to {hi:.0}° (or press the button) to line up rings 1 and 3."
                ))
                .weak(),
            );
        }
    }

    fn scenes(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        let (dir, w, stacked) = layout::pair(ui, 300.0);
        let h = if stacked {
            w.min(480.0)
        } else {
            (ui.available_height() - 8.0).clamp(240.0, 900.0)
        };
        let q = self.q();
        let locked = euler::is_gimbal_locked(self.order, q);
        let dist = deg(euler::gimbal_lock_distance(self.order, q).unwrap_or(90.0));
        let near = (1.0 - dist / 15.0).clamp(0.0, 1.0);
        let time = ui.input(|i| i.time) as f32;
        ui.with_layout(dir, |ui| {
            ui.spacing_mut().item_spacing = egui::vec2(layout::GAP, layout::GAP);
            // Left (or top): the gimbal.
            let (rect, response) = viewport(ui, egui::vec2(w, h));
            cx.widgets.mark("gimbal:view", rect);
            self.orbit.interact(ui, &response);
            if let Some(paint) = cx.painter {
                let mut scene = Scene::new(10, self.orbit.camera());
                scene.axes(0.6);
                let rs = rings(self.order, self.angles.map(rad));
                let radii = [1.75, 1.5, 1.25];
                // Locked: the aligned rings pulse in amber (brighter and darker); the arrow
                // stays a steady red, so "the red arrow" is always the arrow.
                let pulse = if locked {
                    0.5 + 0.5 * (time * 6.0).sin()
                } else {
                    0.0
                };
                for (k, ring) in rs.iter().enumerate() {
                    let align = nodrift::interp::from_rotation_arc(Vec3::Z, ring.axis.unit())
                        .unwrap_or(Quat::IDENTITY);
                    let model =
                        rot4(ring.frame) * rot4(align) * Mat4::from_scale(Vec3::splat(radii[k]));
                    let mut color = axis_color(ring.axis);
                    if k != 1 {
                        color = mix(color, colors::AMBER, near);
                        if locked {
                            color = mix(colors::AMBER, [0.55, 0.35, 0.05, 1.0], pulse);
                        }
                    }
                    scene.mesh(StaticMesh::Ring, model, color, Shading::Lit);
                    // The hinge axis, through the centre.
                    let half = ring.axis_world * (radii[k] + 0.12);
                    let rod_color = mix(color, [1.0, 1.0, 1.0, 1.0], 0.2);
                    scene.rod(-half, half, 0.018, rod_color, Shading::Lit);
                }
                scene.mesh(
                    StaticMesh::Plane,
                    rot4(q) * Mat4::from_scale(Vec3::splat(0.95)),
                    colors::WHITE,
                    Shading::Lit,
                );
                if near > 0.0 {
                    let lost = rs[0].axis_world.cross(rs[1].axis_world).normalize_or_zero();
                    // Long and thick enough to stick out of the plane and the rings.
                    let len = 2.0 * near.max(0.3);
                    scene.arrow(Vec3::ZERO, lost * len, 0.05, colors::RED);
                    scene.arrow(Vec3::ZERO, -lost * len, 0.05, colors::RED);
                }
                paint(ui, rect, scene);
            }
            caption(
                ui,
                rect,
                &format!("Euler angles, {} (drag to orbit)", self.order),
                egui::Color32::from_gray(220),
            );
            if locked {
                // At the bottom, wrapped: never under the caption, never cut off.
                overlay(
                    ui,
                    rect,
                    egui::Align2::CENTER_BOTTOM,
                    "GIMBAL LOCK: rings 1 and 3 aligned",
                    egui::FontId::proportional(18.0),
                    LOCK,
                );
            }

            // Right (or under it): the quaternion arcball.
            let (rect, response) = viewport(ui, egui::vec2(w, h));
            cx.widgets.mark("gimbal:arcball", rect);
            let cam = self.orbit.camera();
            if response.drag_started() {
                self.drag_from = response
                    .interact_pointer_pos()
                    .map(|p| arcball_vector(rect, p, &cam));
            }
            if response.dragged()
                && let (Some(from), Some(pos)) = (self.drag_from, response.interact_pointer_pos())
            {
                let to = arcball_vector(rect, pos, &cam);
                if let Ok(step) = nodrift::interp::from_rotation_arc(from, to)
                    && let Ok(next) = nodrift::quat::mul(step, self.ball)
                {
                    self.ball = next;
                    self.follow = false;
                }
                self.drag_from = Some(to);
            }
            if response.drag_stopped() {
                self.drag_from = None;
            }
            if let Some(paint) = cx.painter {
                let mut scene = Scene::new(11, cam);
                scene.axes(0.6);
                scene.mesh(
                    StaticMesh::Sphere,
                    Mat4::from_scale(Vec3::splat(1.45)),
                    [0.45, 0.6, 0.9, 0.12],
                    Shading::Glass,
                );
                scene.mesh(
                    StaticMesh::Plane,
                    rot4(self.ball) * Mat4::from_scale(Vec3::splat(0.95)),
                    colors::WHITE,
                    Shading::Lit,
                );
                // The body axes of the quaternion's frame.
                for (v, c) in [
                    (Vec3::X, axis_color(Axis::X)),
                    (Vec3::Y, axis_color(Axis::Y)),
                    (Vec3::Z, axis_color(Axis::Z)),
                ] {
                    scene.arrow(Vec3::ZERO, rotate(self.ball, v) * 1.3, 0.02, c);
                }
                paint(ui, rect, scene);
            }
            caption(
                ui,
                rect,
                "Quaternion (drag to turn: arcball)",
                egui::Color32::from_gray(220),
            );
        });
    }
}

impl View for GimbalView {
    fn key(&self) -> &'static str {
        "gimbal"
    }

    fn title(&self) -> &'static str {
        "Gimbal lock"
    }

    fn hook_state(&self) -> Vec<(&'static str, f64)> {
        let q = self.q();
        vec![
            (
                "locked",
                f64::from(u8::from(euler::is_gimbal_locked(self.order, q))),
            ),
            (
                "lockDistance",
                f64::from(euler::gimbal_lock_distance(self.order, q).unwrap_or(f32::NAN)),
            ),
            ("a", f64::from(self.angles[0])),
            ("b", f64::from(self.angles[1])),
            ("c", f64::from(self.angles[2])),
            ("ballX", f64::from(self.ball.x)),
            ("ballY", f64::from(self.ball.y)),
            ("ballZ", f64::from(self.ball.z)),
            ("ballW", f64::from(self.ball.w)),
            ("orbitYaw", f64::from(self.orbit.yaw)),
        ]
    }

    fn params(&self) -> Params {
        let mut p = Params::default();
        p.push("order", self.order);
        p.push("angles", route::join_f32(&self.angles));
        if !self.follow {
            p.push("ball", route::join_f32(&self.ball.to_array()));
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
        // Each angle against its own slider's range (the middle one's depends on the order).
        let all = Limit::new("angle", -180.0, 180.0);
        if let Some(a) = p.floats_in::<3>("angles", all, &mut notes) {
            for (i, v) in a.into_iter().enumerate() {
                let limit = angle_limit(self.order, i);
                let c = limit.clamp(v);
                if let Err(e) = limit.check(v) {
                    notes.add(
                        "angles",
                        format_args!("{e}, set to {}", route::format_f32(c)),
                    );
                }
                self.angles[i] = c;
            }
        }
        if let Some(b) = p
            .floats_in::<4>("ball", Limit::new("ball component", -1e6, 1e6), &mut notes)
            .and_then(|b| nodrift::quat::normalize(Quat::from_array(b)).ok())
        {
            self.ball = b;
            self.follow = false;
        } else {
            self.follow = true;
            self.ball = self.q();
        }
        self.notes = notes;
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        let singular = self.order.singular_middle_angles();
        if self.animate {
            self.phase += cx.dt * 0.5;
            // Ease the middle angle from 0 to the singular value, hold there, come back.
            let s = ((1.0 - (self.phase).cos()) * 0.5 * 1.25).min(1.0);
            let target = deg(singular[1]);
            let start = if self.order.is_proper() { 90.0 } else { 0.0 };
            self.angles[1] = start + (target - start) * s;
            if self.follow {
                self.ball = self.q();
            }
        }
        let frame = layout::Frame {
            id: "gimbal",
            width: 330.0,
            about: ABOUT,
        };
        layout::show(
            ui,
            cx,
            self,
            &frame,
            |v, ui, cx| v.controls(ui, cx),
            |v, ui, cx| v.scenes(ui, cx),
        );
        self.animate
    }
}

/// The arcball: a point of the viewport onto the unit sphere, in world coordinates.
fn arcball_vector(rect: egui::Rect, p: egui::Pos2, cam: &crate::scene::Camera) -> Vec3 {
    let r = rect.width().min(rect.height()) * 0.42;
    let x = (p.x - rect.center().x) / r;
    let y = -(p.y - rect.center().y) / r;
    let d2 = x * x + y * y;
    let (x, y, z) = if d2 <= 1.0 {
        (x, y, (1.0 - d2).sqrt())
    } else {
        (x / d2.sqrt(), y / d2.sqrt(), 0.0)
    };
    let forward = (cam.target - cam.eye).normalize();
    let right = forward.cross(cam.up).normalize();
    let up = right.cross(forward);
    (right * x + up * y - forward * z).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outer_and_inner_rings_align_at_lock_for_all_orders() {
        for order in EulerOrder::ALL {
            let [_, hi] = order.singular_middle_angles();
            let rs = rings(order, [0.4, hi, -0.7]);
            let cos = rs[0].axis_world.dot(rs[2].axis_world).abs();
            assert!((cos - 1.0).abs() < 1e-5, "{order}: {cos}");
            assert!(
                euler::is_gimbal_locked(order, euler::from_euler(order, 0.4, hi, -0.7)),
                "{order}"
            );
            // Away from it they are not aligned.
            let rs = rings(order, [0.4, hi - 0.5, -0.7]);
            assert!(
                rs[0].axis_world.dot(rs[2].axis_world).abs() < 0.99,
                "{order}"
            );
        }
    }

    #[test]
    fn innermost_ring_carries_the_full_rotation() {
        for order in EulerOrder::ALL {
            let rs = rings(order, [0.3, 0.5, 0.7]);
            let q = euler::from_euler(order, 0.3, 0.5, 0.7);
            assert!(
                nodrift::quat::angle_between(rs[2].frame, q).unwrap_or(1.0) < 1e-6,
                "{order}"
            );
        }
    }

    #[test]
    fn hash_round_trip() {
        let mut v = GimbalView::default();
        let mut p = Params::default();
        p.push("order", "XZX-ext");
        p.push("angles", "10,0,20");
        v.apply(&p);
        assert_eq!(v.order.to_string(), "XZX-ext");
        assert_eq!(v.params().raw("angles"), Some("10,0,20"));
        assert!(euler::is_gimbal_locked(v.order, v.q()));
    }

    #[test]
    fn hostile_angles_land_inside_the_sliders_and_round_trip() {
        for hash in [
            "#gimbal?order=ZYX&angles=1e30,-1e30,NaN",
            "#gimbal?order=ZYX&angles=1e30,-1e30,7",
            "#gimbal?order=ZXZ&angles=-200,-5,1e-30",
            "#gimbal?order=XYZ&angles=10,89.9,-0.1&ball=0,0,0,0",
            "#gimbal?angles=1,2,3&ball=1e-7,0,0,1",
        ] {
            let mut v = GimbalView::default();
            v.apply(&crate::route::Route::parse(hash).params);
            for i in 0..3 {
                assert!(
                    angle_limit(v.order, i).check(v.angles[i]).is_ok(),
                    "{hash}: {:?}",
                    v.angles
                );
            }
            let link = v.route().format();
            let mut w = GimbalView::default();
            w.apply(&crate::route::Route::parse(&link).params);
            assert_eq!(
                (w.order, w.angles, w.follow),
                (v.order, v.angles, v.follow),
                "{link}"
            );
            assert_eq!(
                w.ball.to_array().map(f32::to_bits),
                v.ball.to_array().map(f32::to_bits),
                "{link}"
            );
        }
    }
}
