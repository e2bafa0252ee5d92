//! Conversions: type a quaternion, an axis-angle, Euler angles or a matrix and see all the
//! others live, with the seed's equations in their correct form and the round-trip errors.
//! Every conversion is a `nodrift` call.

use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Mat3, Mat4, Quat, Vec3};

use crate::route::{self, Params};
use crate::scene::{Scene, Shading, StaticMesh};
use crate::view3d::{Orbit, caption, colors, viewport};
use crate::views::common::{deg, error_text, header_row, order_picker, rad, rot4, sci};
use crate::views::{View, ViewContext, layout};

/// What the view is about (`layout::Frame::about`).
const ABOUT: &str = "One rotation, four ways to write it: a quaternion [x, y, z, w], an axis and an angle, three Euler angles in one of 24 orders, a 3x3 rotation matrix. Type or paste one on the left; nodrift computes the others, draws the rotation (the plane, and its axis in amber), and converts back to show each round trip's error. The equations are the source note's, with its typos corrected.";

/// Which representation the user types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Input {
    /// `[x, y, z, w]`.
    Quaternion,
    /// Axis and angle.
    AxisAngle,
    /// Three angles in an order.
    Euler,
    /// A 3x3 matrix.
    Matrix,
}

impl Input {
    const ALL: [Self; 4] = [Self::Quaternion, Self::AxisAngle, Self::Euler, Self::Matrix];
    const fn key(self) -> &'static str {
        match self {
            Self::Quaternion => "quat",
            Self::AxisAngle => "axisangle",
            Self::Euler => "euler",
            Self::Matrix => "matrix",
        }
    }
    const fn title(self) -> &'static str {
        match self {
            Self::Quaternion => "Quaternion",
            Self::AxisAngle => "Axis-angle",
            Self::Euler => "Euler angles",
            Self::Matrix => "Matrix",
        }
    }
}

/// The Conversions view.
pub(crate) struct ConversionsView {
    mode: Input,
    quat: [f32; 4],
    axis: [f32; 3],
    angle: f32,
    order: EulerOrder,
    euler: [f32; 3],
    /// Rows of the 3x3 (as printed: `m[row][col]`), column vectors (`p' = M p`).
    matrix: [[f32; 3]; 3],
    paste: String,
    paste_error: Option<String>,
    orbit: Orbit,
}

impl Default for ConversionsView {
    fn default() -> Self {
        let mut v = Self {
            mode: Input::Euler,
            quat: [0.0, 0.0, 0.0, 1.0],
            axis: [0.0, 0.0, 1.0],
            angle: 0.0,
            order: "ZYX".parse().unwrap_or(EulerOrder::ALL[5]),
            euler: [30.0, 45.0, 60.0],
            matrix: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            paste: String::new(),
            paste_error: None,
            orbit: Orbit::new(Vec3::ZERO, 3.4),
        };
        if let Ok(q) = v.rotation() {
            v.fill_from(q);
        }
        v
    }
}

fn mat_from_rows(m: &[[f32; 3]; 3]) -> Mat3 {
    Mat3::from_cols(
        Vec3::new(m[0][0], m[1][0], m[2][0]),
        Vec3::new(m[0][1], m[1][1], m[2][1]),
        Vec3::new(m[0][2], m[1][2], m[2][2]),
    )
}

fn rows_of(m: Mat3) -> [[f32; 3]; 3] {
    core::array::from_fn(|r| core::array::from_fn(|c| m.col(c)[r]))
}

impl ConversionsView {
    /// The rotation the typed input stands for, through the core.
    fn rotation(&self) -> nodrift::Result<Quat> {
        match self.mode {
            Input::Quaternion => nodrift::quat::normalize(Quat::from_array(self.quat)),
            Input::AxisAngle => {
                nodrift::quat::from_axis_angle(Vec3::from_array(self.axis), rad(self.angle))
            }
            Input::Euler => euler::try_from_euler(
                self.order,
                rad(self.euler[0]),
                rad(self.euler[1]),
                rad(self.euler[2]),
            ),
            Input::Matrix => nodrift::quat::from_mat3(&mat_from_rows(&self.matrix)),
        }
    }

    /// Fills the fields of the other representations from `q`, so switching the input keeps
    /// the orientation.
    fn fill_from(&mut self, q: Quat) {
        self.fill(q, Some(self.mode));
    }

    /// Fills every representation's fields from `q` except `keep`'s.
    fn fill(&mut self, q: Quat, keep: Option<Input>) {
        let skip = |m: Input| keep == Some(m);
        if !skip(Input::Quaternion) {
            self.quat = q.to_array();
        }
        if !skip(Input::AxisAngle)
            && let Ok((axis, angle)) = nodrift::quat::to_axis_angle(q)
        {
            self.axis = axis.to_array();
            self.angle = deg(angle);
        }
        if !skip(Input::Euler)
            && let Ok(e) = euler::to_euler(self.order, q)
        {
            self.euler = e.map(deg);
        }
        if !skip(Input::Matrix)
            && let Ok(m) = nodrift::quat::to_mat3(q)
        {
            self.matrix = rows_of(m);
        }
    }

    fn apply_paste(&mut self) {
        let nums: Result<Vec<f32>, _> = self
            .paste
            .split(|c: char| c == ',' || c.is_whitespace() || c == '[' || c == ']' || c == ';')
            .filter(|s| !s.is_empty())
            .map(str::parse::<f32>)
            .collect();
        self.paste_error = None;
        match nums {
            Ok(n) if n.len() == 4 => {
                self.mode = Input::Quaternion;
                self.quat = [n[0], n[1], n[2], n[3]];
            }
            Ok(n) if n.len() == 3 => {
                self.mode = Input::Euler;
                self.euler = [n[0], n[1], n[2]];
            }
            Ok(n) if n.len() == 9 => {
                // Column-major, as glam, WebGL and three.js store it.
                self.mode = Input::Matrix;
                let m = Mat3::from_cols_slice(&n);
                self.matrix = rows_of(m);
            }
            Ok(n) if n.len() == 16 => match nodrift::quat::from_mat4(&Mat4::from_cols_slice(&n)) {
                Ok(_) => {
                    self.mode = Input::Matrix;
                    self.matrix = rows_of(Mat3::from_mat4(Mat4::from_cols_slice(&n)));
                }
                Err(e) => self.paste_error = Some(error_text(&e)),
            },
            Ok(n) => {
                self.paste_error = Some(format!(
                    "{} numbers: expected 3 (Euler, degrees), 4 (quaternion x y z w), 9 (3x3) or 16 (4x4), column-major",
                    n.len()
                ));
            }
            Err(e) => self.paste_error = Some(format!("not a number: {e}")),
        }
        if let Ok(q) = self.rotation() {
            self.fill_from(q);
        }
    }

    fn input_ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        ui.heading("Conversions");
        ui.label("Type one representation; the others follow, each computed by nodrift.");
        ui.add_space(6.0);
        ui.horizontal_wrapped(|ui| {
            for m in Input::ALL {
                let r = ui
                    .selectable_label(self.mode == m, m.title())
                    .on_hover_text(
                        "Type the rotation in this form; the others are computed from it.",
                    );
                cx.widgets.mark(&format!("conv:mode-{}", m.key()), r.rect);
                if r.clicked() && self.mode != m {
                    // The new input starts from the same rotation.
                    if let Ok(q) = self.rotation() {
                        self.fill(q, None);
                    }
                    self.mode = m;
                }
            }
        });
        ui.add_space(4.0);
        let mut changed = false;
        match self.mode {
            Input::Quaternion => {
                ui.horizontal(|ui| {
                    for (i, name) in ["x", "y", "z", "w"].iter().enumerate() {
                        let r = ui.add(
                            egui::DragValue::new(&mut self.quat[i])
                                .speed(0.005)
                                .prefix(format!("{name} "))
                                .max_decimals(6),
                        );
                        cx.widgets.mark(&format!("conv:q{name}"), r.rect);
                        changed |= r.changed();
                    }
                });
                let len = Quat::from_array(self.quat).length();
                ui.label(
                    egui::RichText::new(format!(
                        "|q| = {len:.6} (normalized by nodrift::quat::normalize)"
                    ))
                    .small(),
                )
                .on_hover_text("Only unit quaternions are rotations: a typed one of another length is divided by its length first. q and -q are the same rotation.");
            }
            Input::AxisAngle => {
                ui.horizontal(|ui| {
                    ui.label("axis");
                    for (i, name) in ["x", "y", "z"].iter().enumerate() {
                        changed |= ui
                            .add(
                                egui::DragValue::new(&mut self.axis[i])
                                    .speed(0.01)
                                    .prefix(format!("{name} "))
                                    .max_decimals(6),
                            )
                            .changed();
                    }
                });
                changed |= ui
                    .add(
                        egui::Slider::new(&mut self.angle, -360.0..=360.0)
                            .suffix("°")
                            .text("angle"),
                    )
                    .changed();
                ui.label(
                    egui::RichText::new(
                        "Eq. 4: q = [cos(θ/2), sin(θ/2) v]; the axis need not be unit.",
                    )
                    .small(),
                );
            }
            Input::Euler => {
                ui.horizontal(|ui| {
                    ui.label("order");
                    changed |= order_picker(ui, "conv_order_in", &mut self.order).changed();
                });
                let axes = self.order.axes();
                for i in 0..3 {
                    let r = ui.add(
                        egui::Slider::new(&mut self.euler[i], -180.0..=180.0)
                            .suffix("°")
                            .text(format!("{} about {}", ["a", "b", "c"][i], axes[i].letter())),
                    );
                    cx.widgets.mark(&format!("conv:euler-{i}"), r.rect);
                    changed |= r.changed();
                }
                ui.label(
                    egui::RichText::new(
                        "Positional angles: a turns about the first axis of the order.",
                    )
                    .small(),
                );
            }
            Input::Matrix => {
                egui::Grid::new("mat_in")
                    .spacing([6.0, 4.0])
                    .show(ui, |ui| {
                        for r in 0..3 {
                            for c in 0..3 {
                                changed |= ui
                                    .add(
                                        egui::DragValue::new(&mut self.matrix[r][c])
                                            .speed(0.005)
                                            .max_decimals(6),
                                    )
                                    .changed();
                            }
                            ui.end_row();
                        }
                    });
                ui.label(egui::RichText::new("Rows as printed, for column vectors (p' = M p). Scaled or slightly drifted matrices are accepted; mirrors and singular ones are refused.").small());
            }
        }
        ui.add_space(8.0);
        ui.label(egui::RichText::new("or paste numbers (Enter):").small())
            .on_hover_text("3 numbers: Euler angles in degrees, in the order above; 4: a quaternion x, y, z, w; 9 or 16: a 3x3 or 4x4 matrix, column by column as WebGL and three.js store it. Commas, spaces, brackets and semicolons all separate.");
        let r = ui.add(
            egui::TextEdit::singleline(&mut self.paste)
                .hint_text("0.1, 0.2, 0.3, 0.927  or 9 / 16 column-major")
                .desired_width(f32::INFINITY),
        );
        cx.widgets.mark("conv:paste", r.rect);
        if r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
            self.apply_paste();
            changed = true;
        }
        if let Some(e) = &self.paste_error {
            ui.colored_label(egui::Color32::LIGHT_RED, e);
        }
        if changed && let Ok(q) = self.rotation() {
            self.fill_from(q);
        }

        ui.separator();
        self.equations(ui);
    }

    fn equations(&self, ui: &mut egui::Ui) {
        ui.label(egui::RichText::new("The source note's equations, corrected").strong())
            .on_hover_text("The note nodrift started from gives the quaternion formulas as Eq. 4-6 and Table 1; two of them have typos, fixed here.");
        let mono = |ui: &mut egui::Ui, s: &str| {
            ui.label(egui::RichText::new(s).monospace().size(12.0));
        };
        mono(ui, "v' = q v q^-1,   v = [0, v]");
        mono(ui, "Eq. 4   q = [cos(θ/2), sin(θ/2) v]");
        mono(
            ui,
            "Eq. 5   q = q_yaw q_pitch q_roll\n        q_roll  = [cos(φ/2), sin(φ/2), 0, 0]   about x\n        q_pitch = [cos(θ/2), 0, sin(θ/2), 0]   about y\n        q_yaw   = [cos(ψ/2), 0, 0, sin(ψ/2)]   about z\n      = from_euler(\"ZYX\", ψ, θ, φ)   (intrinsic ZYX)",
        );
        mono(
            ui,
            "Eq. 6   row vectors, v' = v M:\n | 1-2y²-2z²   2xy+2wz    2xz-2wy  |\n | 2xy-2wz    1-2x²-2z²   2yz+2wx  |\n | 2xz+2wy    2yz-2wx    1-2x²-2y² |",
        );
        ui.label(
            egui::RichText::new("The note prints entry (0,1) as 2yz + 2wx and entry (1,2) as 2yz - 2wx: typos. nodrift::quat::to_mat3 returns the transpose of this, for column vectors (M v), shown with the results.")
                .small()
                .color(crate::style::NOTE),
        );
        mono(ui, "Table 1  q q' = [w w' - v·v',  v×v' + w v' + w' v]");
        ui.label(egui::RichText::new("The note prints the vector part as v×v' + ww' + w'v: the first w multiplies v', not w'.").small().color(crate::style::NOTE));
        ui.label(egui::RichText::new("The note writes quaternions [w, x, y, z]; nodrift arrays are [x, y, z, w] (glam, three.js, gl-matrix).").small().weak());
    }

    fn output_ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        let q = match self.rotation() {
            Ok(q) => q,
            Err(e) => {
                ui.colored_label(
                    egui::Color32::LIGHT_RED,
                    format!("nodrift: {}", error_text(&e)),
                );
                return;
            }
        };
        // Side by side, or on a narrow screen one column: the view, then the readouts.
        let columns = layout::columns(ui.available_width(), 2, 300.0).0;
        ui.columns(columns, |cols| {
            let ui = &mut cols[0];
            let size = egui::vec2(ui.available_width(), (ui.available_width() * 0.8).min(420.0));
            let (rect, response) = viewport(ui, size);
            cx.widgets.mark("conv:view", rect);
            self.orbit.interact(ui, &response);
            let aa = nodrift::quat::to_axis_angle(q);
            if let Some(paint) = cx.painter {
                let mut scene = Scene::new(30, self.orbit.camera());
                scene.axes(1.3);
                scene.mesh(StaticMesh::Plane, rot4(q), colors::WHITE, Shading::Lit);
                if let Ok((axis, angle)) = aa
                    && angle > 1e-4
                {
                    scene.arrow(-axis * 1.4, axis * 2.8, 0.025, colors::AMBER);
                }
                paint(ui, rect, scene);
            }
            caption(ui, rect, "the rotation (amber: its axis)", egui::Color32::from_gray(220));

            let ui = &mut cols[cols.len() - 1];
            ui.label(egui::RichText::new("Quaternion [x, y, z, w]").strong());
            ui.monospace(format!("[{:+.6}, {:+.6}, {:+.6}, {:+.6}]", q.x, q.y, q.z, q.w));
            ui.add_space(4.0);
            ui.label(egui::RichText::new("Axis-angle (nodrift::quat::to_axis_angle)").strong());
            match aa {
                Ok((axis, angle)) => {
                    ui.monospace(format!(
                        "axis [{:+.6}, {:+.6}, {:+.6}]  angle {:.6} rad = {:.4}°",
                        axis.x,
                        axis.y,
                        axis.z,
                        angle,
                        deg(angle)
                    ));
                }
                Err(e) => {
                    ui.colored_label(egui::Color32::LIGHT_RED, error_text(&e));
                }
            }
            ui.add_space(4.0);
            ui.horizontal(|ui| {
                ui.label(egui::RichText::new("Euler angles (to_euler), order").strong());
                order_picker(ui, "conv_order_out", &mut self.order);
            });
            match euler::to_euler(self.order, q) {
                Ok(e) => {
                    ui.monospace(format!(
                        "a {:+.4}°  b {:+.4}°  c {:+.4}°   ({:+.6}, {:+.6}, {:+.6}) rad",
                        deg(e[0]),
                        deg(e[1]),
                        deg(e[2]),
                        e[0],
                        e[1],
                        e[2]
                    ));
                }
                Err(e) => {
                    ui.colored_label(egui::Color32::LIGHT_RED, error_text(&e));
                }
            }
            if euler::is_gimbal_locked(self.order, q) {
                ui.colored_label(
                    egui::Color32::from_rgb(255, 170, 80),
                    format!("gimbal lock in {}: only a combination of a and c is defined (c is set to 0)", self.order),
                );
            }
            ui.add_space(4.0);
            ui.label(egui::RichText::new("Rotation matrix (to_mat3, column vectors)").strong());
            if let Ok(m) = nodrift::quat::to_mat3(q) {
                let rows = rows_of(m);
                egui::Grid::new("mat_out").spacing([12.0, 2.0]).show(ui, |ui| {
                    for r in rows {
                        for v in r {
                            ui.monospace(format!("{v:+.6}"));
                        }
                        ui.end_row();
                    }
                });
                let cm = Mat4::from_mat3(m).to_cols_array();
                ui.label(egui::RichText::new("as a WebGL / three.js Matrix4 (column-major):").small().weak());
                ui.label(
                    egui::RichText::new(cm.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(", "))
                        .monospace()
                        .size(11.0),
                );
            }
        });

        ui.add_space(8.0);
        ui.label(
            egui::RichText::new(
                "Round trips (angle between the rotations, nodrift::quat::angle_between)",
            )
            .strong(),
        );
        let rt_euler =
            euler::to_euler(self.order, q).map(|e| euler::from_euler(self.order, e[0], e[1], e[2]));
        let rt_mat = nodrift::quat::to_mat3(q).and_then(|m| nodrift::quat::from_mat3(&m));
        let rt_aa =
            nodrift::quat::to_axis_angle(q).and_then(|(a, t)| nodrift::quat::from_axis_angle(a, t));
        egui::Grid::new("round_trips")
            .striped(true)
            .spacing([16.0, 3.0])
            .show(ui, |ui| {
                for (name, r) in [
                    (format!("q -> Euler {} -> q", self.order), rt_euler),
                    ("q -> matrix -> q".to_owned(), rt_mat),
                    ("q -> axis-angle -> q".to_owned(), rt_aa),
                ] {
                    ui.label(name);
                    match r.and_then(|back| nodrift::quat::angle_between(q, back)) {
                        Ok(err) => ui.monospace(format!("{} rad", sci(f64::from(err)))),
                        Err(e) => ui.colored_label(egui::Color32::LIGHT_RED, error_text(&e)),
                    };
                    ui.end_row();
                }
                if self.mode == Input::Matrix
                    && let Ok(m) = nodrift::quat::to_mat3(q)
                {
                    let input = mat_from_rows(&self.matrix);
                    let diff = (0..3)
                        .flat_map(|c| (0..3).map(move |r| (c, r)))
                        .fold(0.0_f32, |acc, (c, r)| {
                            acc.max((input.col(c)[r] - m.col(c)[r]).abs())
                        });
                    ui.label("typed matrix vs to_mat3(q)");
                    ui.monospace(format!(
                        "{} max |entry difference| (scale or drift in the input)",
                        sci(f64::from(diff))
                    ));
                    ui.end_row();
                }
            });

        ui.add_space(8.0);
        egui::CollapsingHeader::new("The same rotation in all 24 orders")
            .default_open(false)
            .show(ui, |ui| {
                egui::Grid::new("all_orders")
                    .striped(true)
                    .spacing([14.0, 2.0])
                    .show(ui, |ui| {
                        header_row(ui, &["order", "a", "b", "c", "round trip", "lock"]);
                        for order in EulerOrder::ALL {
                            ui.monospace(order.to_string());
                            if let Ok(e) = euler::to_euler(order, q) {
                                for v in e {
                                    ui.monospace(format!("{:+9.3}°", deg(v)));
                                }
                                let back = euler::from_euler(order, e[0], e[1], e[2]);
                                ui.monospace(
                                    nodrift::quat::angle_between(q, back)
                                        .map_or("-".to_owned(), |x| sci(f64::from(x))),
                                );
                                ui.label(if euler::is_gimbal_locked(order, q) {
                                    "locked"
                                } else {
                                    ""
                                });
                            }
                            ui.end_row();
                        }
                    });
            });
    }
}

impl View for ConversionsView {
    fn key(&self) -> &'static str {
        "conversions"
    }

    fn title(&self) -> &'static str {
        "Conversions"
    }

    fn hook_state(&self) -> Vec<(&'static str, f64)> {
        let mode = Input::ALL.iter().position(|m| *m == self.mode).unwrap_or(0) as f64;
        match self.rotation() {
            Ok(q) => vec![
                ("mode", mode),
                ("valid", 1.0),
                ("qx", f64::from(q.x)),
                ("qy", f64::from(q.y)),
                ("qz", f64::from(q.z)),
                ("qw", f64::from(q.w)),
            ],
            Err(_) => vec![("mode", mode), ("valid", 0.0)],
        }
    }

    fn params(&self) -> Params {
        let mut p = Params::default();
        p.push("input", self.mode.key());
        match self.mode {
            Input::Quaternion => p.push("q", route::join_f32(&self.quat)),
            Input::AxisAngle => {
                p.push("axis", route::join_f32(&self.axis));
                p.push_f32("angle", self.angle);
            }
            Input::Euler => {
                p.push("order", self.order);
                p.push("angles", route::join_f32(&self.euler));
            }
            Input::Matrix => p.push("m", route::join_f32(&self.matrix.concat())),
        }
        if self.mode != Input::Euler {
            p.push("order", self.order);
        }
        p
    }

    fn apply(&mut self, p: &Params) {
        if let Some(m) = p
            .raw("input")
            .and_then(|k| Input::ALL.into_iter().find(|m| m.key() == k))
        {
            self.mode = m;
        }
        if let Some(o) = p.raw("order").and_then(|s| s.parse().ok()) {
            self.order = o;
        }
        if let Some(q) = p.floats::<4>("q") {
            self.quat = q;
        }
        if let Some(a) = p.floats::<3>("axis") {
            self.axis = a;
        }
        if let Some(a) = p.f32("angle") {
            self.angle = a;
        }
        if let Some(e) = p.floats::<3>("angles") {
            self.euler = e;
        }
        if let Some(m) = p.floats::<9>("m") {
            self.matrix = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
        }
        if let Ok(q) = self.rotation() {
            self.fill_from(q);
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        let frame = layout::Frame {
            id: "conv",
            width: 360.0,
            about: ABOUT,
        };
        layout::show(
            ui,
            cx,
            self,
            &frame,
            |v, ui, cx| v.input_ui(ui, cx),
            |v, ui, cx| v.output_ui(ui, cx),
        );
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switching_input_keeps_the_rotation() {
        let mut v = ConversionsView::default();
        let q0 = v.rotation().unwrap_or_default();
        for m in [
            Input::Matrix,
            Input::AxisAngle,
            Input::Quaternion,
            Input::Euler,
        ] {
            v.mode = m;
            let q = v.rotation().unwrap_or_default();
            assert!(
                nodrift::quat::angle_between(q0, q).unwrap_or(1.0) < 1e-5,
                "{m:?}"
            );
        }
    }

    #[test]
    fn paste_parses_quaternions_and_matrices() {
        let mut v = ConversionsView {
            paste: "[0, 0, 0.7071068, 0.7071068]".to_owned(),
            ..Default::default()
        };
        v.apply_paste();
        assert_eq!(v.mode, Input::Quaternion);
        v.paste = "0 1 0  -1 0 0  0 0 1".to_owned();
        v.apply_paste();
        assert_eq!(v.mode, Input::Matrix);
        let q = v.rotation().unwrap_or_default();
        assert!(
            nodrift::quat::angle_between(q, Quat::from_rotation_z(core::f32::consts::FRAC_PI_2))
                .unwrap_or(1.0)
                < 1e-6
        );
        v.paste = "1 2".to_owned();
        v.apply_paste();
        assert!(v.paste_error.is_some());
    }

    #[test]
    fn hash_round_trip() {
        let mut v = ConversionsView::default();
        let mut p = Params::default();
        p.push("input", "quat");
        p.push("q", "0,0,1,0");
        v.apply(&p);
        assert_eq!(v.mode, Input::Quaternion);
        assert_eq!(v.params().raw("q"), Some("0,0,1,0"));
    }
}
