//! The conversions view's output side: the typed rotation in every representation, each with
//! a copy button at full precision (shortest round-trip numbers, which the paste box reads
//! back), the round-trip errors and all 24 Euler orders. While the input is invalid it shows
//! the last valid rotation, greyed and marked stale, in the same layout.

use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Mat3, Mat4, Vec3};

use super::parse::{Matrix, kind};
use super::{ConversionsView, Input};
use crate::input::format_f32;
use crate::scene::{Scene, Shading, StaticMesh};
use crate::view3d::{caption, colors, viewport};
use crate::views::clipboard::copy_button;
use crate::views::common::{deg, error_text, header_row, order_picker, rot4, sci};
use crate::views::{ViewContext, layout};

/// `[a, b, c]` at full precision.
pub(super) fn list(values: &[f32]) -> String {
    format!(
        "[{}]",
        values
            .iter()
            .map(|v| format_f32(*v))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// `a, b, c` at full precision.
fn list_short(values: &[f32]) -> String {
    values
        .iter()
        .map(|v| format_f32(*v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A representation's heading with its copy button.
fn heading(
    ui: &mut egui::Ui,
    cx: &mut ViewContext<'_>,
    title: &str,
    name: &str,
    text: &dyn Fn() -> String,
) {
    ui.horizontal(|ui| {
        ui.label(egui::RichText::new(title).strong());
        copy_button(ui, cx, name, "copy", text);
    });
}

impl ConversionsView {
    pub(super) fn output_ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        // An invalid input keeps the layout: the last valid rotation, greyed, marked stale.
        let (q, stale) = match self.rotation() {
            Ok(q) => (q, false),
            Err(e) => {
                ui.colored_label(
                    crate::style::ERROR,
                    format!(
                        "stale: the input is {} (see the input side); showing the last valid rotation",
                        kind(&e)
                    ),
                );
                ui.multiply_opacity(0.4);
                (self.last_valid, true)
            }
        };
        let translation = (self.mode == Input::Matrix).then_some(self.matrix.translation);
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
            caption(
                ui,
                rect,
                if stale { "stale: the last valid rotation" } else { "the rotation (amber: its axis)" },
                egui::Color32::from_gray(220),
            );

            let ui = &mut cols[cols.len() - 1];
            heading(ui, cx, "Quaternion [x, y, z, w]", "conv:copy-quat", &|| list(&q.to_array()));
            ui.monospace(format!("[{:+.6}, {:+.6}, {:+.6}, {:+.6}]", q.x, q.y, q.z, q.w));
            ui.add_space(4.0);
            heading(ui, cx, "Axis-angle (nodrift::quat::to_axis_angle)", "conv:copy-axisangle", &|| {
                aa.as_ref().map_or_else(ToString::to_string, |(axis, angle)| {
                    format!("axis {} angle {} rad", list(&axis.to_array()), format_f32(*angle))
                })
            });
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
                    ui.colored_label(crate::style::ERROR, error_text(&e));
                }
            }
            ui.add_space(4.0);
            let order = self.order;
            let angles = euler::to_euler(order, q);
            ui.horizontal(|ui| {
                ui.label(egui::RichText::new("Euler angles (to_euler), order").strong());
                order_picker(ui, "conv_order_out", &mut self.order);
                let text = |unit: &str, f: fn(f32) -> f32| {
                    angles.as_ref().map_or_else(ToString::to_string, |e| {
                        format!("{order} {} {unit}", list(&e.map(f)))
                    })
                };
                copy_button(ui, cx, "conv:copy-euler-rad", "copy rad", &|| text("rad", |v| v));
                copy_button(ui, cx, "conv:copy-euler-deg", "copy °", &|| text("degrees", deg));
            });
            match angles {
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
                    ui.colored_label(crate::style::ERROR, error_text(&e));
                }
            }
            if euler::is_gimbal_locked(self.order, q) {
                ui.colored_label(
                    egui::Color32::from_rgb(255, 170, 80),
                    format!("gimbal lock in {}: only a combination of a and c is defined (c is set to 0)", self.order),
                );
            }
            ui.add_space(4.0);
            let m3 = nodrift::quat::to_mat3(q);
            heading(ui, cx, "Rotation matrix (to_mat3, column vectors)", "conv:copy-mat3", &|| {
                m3.as_ref().map_or_else(ToString::to_string, |m| list(&m.to_cols_array()))
            });
            if let Ok(m) = m3 {
                let rows = Matrix::from_mat3(m).rows;
                egui::Grid::new("mat_out").spacing([12.0, 2.0]).show(ui, |ui| {
                    for r in rows {
                        for v in r {
                            ui.monospace(format!("{v:+.6}"));
                        }
                        ui.end_row();
                    }
                });
                // With the typed 4x4's translation: what was pasted is not dropped.
                let mut m4 = Mat4::from_mat3(m);
                if let Some(t) = translation {
                    m4.w_axis = Vec3::from_array(t).extend(1.0);
                    ui.monospace(format!("translation [{}] (the 4x4's last column)", list_short(&t)));
                }
                let cm = m4.to_cols_array();
                ui.horizontal(|ui| {
                    ui.label(egui::RichText::new("as a WebGL / three.js Matrix4 (column-major):").small().weak());
                    copy_button(ui, cx, "conv:copy-mat4", "copy", &|| list(&cm));
                });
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
                        Err(e) => ui.colored_label(crate::style::ERROR, error_text(&e)),
                    };
                    ui.end_row();
                }
                if self.mode == Input::Matrix
                    && let Ok(m) = nodrift::quat::to_mat3(q)
                {
                    let input = Mat3::from_mat4(self.matrix.mat4());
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

#[cfg(test)]
mod tests {
    use super::super::parse::{Pasted, parse_paste};
    use super::*;
    use nodrift::glam::Quat;

    /// What the copy buttons give, pasted back, is the same value to the bit.
    #[test]
    fn copied_numbers_paste_back_to_the_same_bits() {
        let q = nodrift::quat::normalize(Quat::from_xyzw(0.1, -0.2, 0.3, 0.9))
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            parse_paste(&list(&q.to_array())),
            Ok(Pasted::Quat(q.to_array()))
        );
        let mut m4 = Mat4::from_quat(q);
        m4.w_axis = Vec3::new(1e-7, 2.5, -3e6).extend(1.0);
        let Ok(Pasted::Matrix(m)) = parse_paste(&list(&m4.to_cols_array())) else {
            panic!("not a matrix");
        };
        assert_eq!(
            m.mat4().to_cols_array().map(f32::to_bits),
            m4.to_cols_array().map(f32::to_bits)
        );
        assert_eq!(list(&[1e-7, 0.5, -0.0]), "[1e-7, 0.5, -0]");
    }
}
