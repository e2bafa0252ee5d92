//! Conversions: type a quaternion, an axis-angle, Euler angles or a matrix and see all the
//! others live, with the source note's equations in their correct form and the round-trip errors.
//! Every conversion is a `nodrift` call.
//!
//! - `mod.rs` (here): the state, the input side and the URL;
//! - `parse.rs`: the fields' limits, the paste box, what makes a typed matrix a rotation;
//! - `output.rs`: the other representations, their copy buttons, the round trips.

use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Quat, Vec3};

use crate::input::{Limit, Notes, drag};
use crate::route::{self, Params};
use crate::view3d::Orbit;
use crate::views::common::{deg, error_text, order_picker, rad};
use crate::views::{View, ViewContext, layout};

/// What the view is about (`layout::Frame::about`).
const ABOUT: &str = "One rotation, four ways to write it: a quaternion [x, y, z, w], an axis and an angle, three Euler angles in one of 24 orders, a 4x4 matrix (its 3x3 rotation part and a translation). Type or paste one on the left; nodrift computes the others, draws the rotation (the plane, and its axis in amber), and converts back to show each round trip's error. The equations are the source note's, with its typos corrected.";

mod output;
mod parse;

use parse::{ANGLE, AXIS, ENTRY, EULER, Matrix, Pasted, QUAT, TRANSLATION};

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
    /// The typed 4x4 (its 3x3 rows as printed, column vectors: `p' = M p`).
    matrix: Matrix,
    paste: String,
    /// Why the paste box refused its text (the fields then keep their values).
    paste_error: Option<String>,
    /// What a link's values needed (refused or moved into their limits).
    notes: Notes,
    /// The rotation of the last valid input: what the outputs show, greyed and marked stale,
    /// while the input is invalid.
    last_valid: Quat,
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
            matrix: Matrix::default(),
            paste: String::new(),
            paste_error: None,
            notes: Notes::default(),
            last_valid: Quat::IDENTITY,
            orbit: Orbit::new(Vec3::ZERO, 3.4),
        };
        if let Ok(q) = v.rotation() {
            v.fill_from(q);
            v.last_valid = q;
        }
        v
    }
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
            Input::Matrix => self.matrix.rotation(),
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
            // The rotation's matrix, keeping the translation typed before.
            self.matrix = Matrix {
                translation: self.matrix.translation,
                ..Matrix::from_mat3(m)
            };
        }
    }

    /// Applies the paste box. Numbers it refuses (not finite, out of a field's limits, the
    /// wrong count) leave the fields as they were, with the message under the box; numbers
    /// it takes go into the fields, and the core then judges them as if typed (a mirror or a
    /// zero quaternion shows at the fields, with the outputs stale).
    fn apply_paste(&mut self) {
        self.paste_error = None;
        match parse::parse_paste(&self.paste) {
            Ok(Pasted::Euler(e)) => {
                self.mode = Input::Euler;
                self.euler = e;
            }
            Ok(Pasted::Quat(q)) => {
                self.mode = Input::Quaternion;
                self.quat = q;
            }
            Ok(Pasted::Matrix(m)) => {
                self.mode = Input::Matrix;
                self.matrix = m;
            }
            Err(e) => self.paste_error = Some(e),
        }
        if let Ok(q) = self.rotation() {
            self.fill_from(q);
        }
    }

    /// A row of drag values over `values`, each with its limit and widget name.
    fn fields(
        ui: &mut egui::Ui,
        cx: &mut ViewContext<'_>,
        values: &mut [f32],
        limit: Limit,
        names: &[&str],
        prefix: bool,
    ) -> bool {
        let mut changed = false;
        for (v, name) in values.iter_mut().zip(names) {
            let mut d = drag(v, limit).speed(0.005).max_decimals(6);
            if prefix {
                // "qx" is shown as "x".
                d = d.prefix(format!("{} ", &name[name.len() - 1..]));
            }
            let r = ui.add(d);
            cx.widgets.mark(&format!("conv:{name}"), r.rect);
            changed |= r.changed();
        }
        changed
    }

    fn input_ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        ui.heading("Conversions");
        ui.label("Type one representation; the others follow, each computed by nodrift.");
        ui.add_space(6.0);
        self.notes.ui(ui);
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
                    changed |= Self::fields(
                        ui,
                        cx,
                        &mut self.quat,
                        QUAT,
                        &["qx", "qy", "qz", "qw"],
                        true,
                    );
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
                    changed |=
                        Self::fields(ui, cx, &mut self.axis, AXIS, &["ax", "ay", "az"], true);
                });
                let r = ui.add(ANGLE.slider(&mut self.angle).suffix("°").text("angle"));
                cx.widgets.mark("conv:angle", r.rect);
                changed |= r.changed();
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
                    let r = ui.add(EULER.slider(&mut self.euler[i]).suffix("°").text(format!(
                        "{} about {}",
                        ["a", "b", "c"][i],
                        axes[i].letter()
                    )));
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
                // The 4x4 as printed: the 3x3, the translation column, the bottom row.
                egui::Grid::new("mat_in")
                    .spacing([6.0, 4.0])
                    .show(ui, |ui| {
                        let m = &mut self.matrix;
                        for r in 0..3 {
                            let names = [0, 1, 2].map(|c| format!("m{r}{c}"));
                            let names = names.each_ref().map(String::as_str);
                            changed |= Self::fields(ui, cx, &mut m.rows[r], ENTRY, &names, false);
                            let name = format!("m{r}3");
                            changed |= Self::fields(
                                ui,
                                cx,
                                &mut m.translation[r..=r],
                                TRANSLATION,
                                &[&name],
                                false,
                            );
                            ui.end_row();
                        }
                        changed |= Self::fields(
                            ui,
                            cx,
                            &mut m.bottom,
                            ENTRY,
                            &["m30", "m31", "m32", "m33"],
                            false,
                        );
                        ui.end_row();
                    });
                ui.label(egui::RichText::new("Rows as printed, for column vectors (p' = M p); the last column is the translation. Scaled or slightly drifted matrices are accepted; singular, mirrored, projective and sheared ones are refused.").small());
            }
        }
        // The core's refusal of what the fields hold, at the fields.
        if let Err(e) = self.rotation() {
            ui.colored_label(
                crate::style::ERROR,
                format!("{}: {}", parse::kind(&e), error_text(&e)),
            );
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
            ui.colored_label(crate::style::ERROR, format!("refused: {e}"));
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
        // The rotation the outputs show: the input's, or the last valid one (stale).
        let valid = self.rotation();
        let q = valid.as_ref().map_or(self.last_valid, |q| *q);
        let t = self.matrix.translation;
        vec![
            ("mode", mode),
            ("valid", f64::from(u8::from(valid.is_ok()))),
            ("stale", f64::from(u8::from(valid.is_err()))),
            (
                "pasteError",
                f64::from(u8::from(self.paste_error.is_some())),
            ),
            ("notes", self.notes.0.len() as f64),
            ("qx", f64::from(q.x)),
            ("qy", f64::from(q.y)),
            ("qz", f64::from(q.z)),
            ("qw", f64::from(q.w)),
            ("tx", f64::from(t[0])),
            ("ty", f64::from(t[1])),
            ("tz", f64::from(t[2])),
        ]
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
            Input::Matrix => {
                p.push("m", route::join_f32(&self.matrix.rows.concat()));
                if self.matrix.translation != [0.0; 3] {
                    p.push("t", route::join_f32(&self.matrix.translation));
                }
                if self.matrix.bottom != Matrix::default().bottom {
                    p.push("bottom", route::join_f32(&self.matrix.bottom));
                }
            }
        }
        if self.mode != Input::Euler {
            p.push("order", self.order);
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
        if let Some(m) = p
            .raw("input")
            .and_then(|k| Input::ALL.into_iter().find(|m| m.key() == k))
        {
            self.mode = m;
        }
        if let Some(o) = p.raw("order").and_then(|s| s.parse().ok()) {
            self.order = o;
        }
        if let Some(q) = p.floats_in::<4>("q", QUAT, &mut notes) {
            self.quat = q;
        }
        if let Some(a) = p.floats_in::<3>("axis", AXIS, &mut notes) {
            self.axis = a;
        }
        if let Some(a) = p.f32_in("angle", ANGLE, &mut notes) {
            self.angle = a;
        }
        if let Some(e) = p.floats_in::<3>("angles", EULER, &mut notes) {
            self.euler = e;
        }
        if let Some(m) = p.floats_in::<9>("m", ENTRY, &mut notes) {
            self.matrix.rows = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
        }
        if let Some(t) = p.floats_in::<3>("t", TRANSLATION, &mut notes) {
            self.matrix.translation = t;
        }
        if let Some(b) = p.floats_in::<4>("bottom", ENTRY, &mut notes) {
            self.matrix.bottom = b;
        }
        self.notes = notes;
        if let Ok(q) = self.rotation() {
            self.fill_from(q);
            self.last_valid = q;
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        if let Ok(q) = self.rotation() {
            self.last_valid = q;
        }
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
mod tests;
