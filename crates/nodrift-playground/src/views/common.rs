//! Small helpers the views share: core calls for drawing, degree/radian widgets, number
//! formats, the Euler-order picker, table headers.

use nodrift::glam::{Mat4, Quat, Vec3};

/// The rotation matrix of `q` as a 4x4, through `nodrift::quat::to_mat3` (identity for an
/// invalid `q`, which the views never pass).
#[must_use]
pub(crate) fn rot4(q: Quat) -> Mat4 {
    nodrift::quat::to_mat3(q).map_or(Mat4::IDENTITY, Mat4::from_mat3)
}

/// `q` applied to `v` through `nodrift::quat::rotate_vec3`.
#[must_use]
pub(crate) fn rotate(q: Quat, v: Vec3) -> Vec3 {
    nodrift::quat::rotate_vec3(q, v).unwrap_or(v)
}

/// Degrees to radians and back, for the widgets (angles are radians everywhere else).
#[must_use]
pub(crate) fn rad(deg: f32) -> f32 {
    deg.to_radians()
}

/// Radians to degrees.
#[must_use]
pub(crate) fn deg(rad: f32) -> f32 {
    rad.to_degrees()
}

/// A number in scientific notation for error readouts: `0` when exactly zero.
#[must_use]
pub(crate) fn sci(v: f64) -> String {
    if v == 0.0 {
        "0 (exact)".to_owned()
    } else {
        format!("{v:.2e}")
    }
}

/// `s` without the minus of a number that printed as zero: "-0.00" is "0.00", "-0" is "0".
#[must_use]
pub(crate) fn no_negative_zero(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_owned(),
        _ => s,
    }
}

/// A number for people: "-1", "0.25", "1234.5", "2.5e-8" (up to 4 significant digits, no
/// "1e0", no "-0").
#[must_use]
pub(crate) fn people(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return no_negative_zero(format!("{x}"));
    }
    let trim = |m: &str| -> String {
        if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            m.to_owned()
        }
    };
    if (1e-3..1e5).contains(&x.abs()) {
        // Four significant digits.
        let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
        no_negative_zero(trim(&format!("{x:.decimals$}")))
    } else {
        let s = format!("{x:.3e}");
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim(m)),
            None => s,
        }
    }
}

/// A core error's message with its numbers written by [`people`] ("determinant -1", not
/// "determinant -1e0").
#[must_use]
pub(crate) fn error_text(e: &nodrift::Error) -> String {
    let mut out = String::new();
    // Writing into a String cannot fail.
    let _ = e.write_message(&mut out, &|x| people(f64::from(x)));
    out
}

/// `v` with `decimals` decimals and a sign, except for a zero ("+1.50", "-0.25", "0.00").
#[must_use]
pub(crate) fn signed(v: f64, decimals: usize) -> String {
    let s = no_negative_zero(format!("{v:.decimals$}"));
    if s.starts_with('-') || s.chars().all(|c| c == '0' || c == '.') {
        s
    } else {
        format!("+{s}")
    }
}

/// The playground's name in the top bar.
pub(crate) const TITLE: egui::Color32 = egui::Color32::from_rgb(255, 190, 90);

/// Gimbal lock warnings.
pub(crate) const LOCK: egui::Color32 = egui::Color32::from_rgb(255, 170, 80);

/// The gimbal lock banner's background.
pub(crate) const LOCK_BANNER: egui::Color32 = egui::Color32::from_rgb(70, 30, 20);

/// The colours the views write text in, other than the style's and `style::{NOTE, ERROR}`
/// (`style.rs` tests their contrast).
#[cfg(test)]
pub(crate) const TEXT_ACCENTS: [(&str, egui::Color32); 12] = {
    use super::drift::strategy_color;
    use super::interp::Method;
    use nodrift::drift::Strategy;
    [
        ("naive", strategy_color(Strategy::Naive)),
        (
            "set_rotation_and_scale",
            strategy_color(Strategy::RotationAndScale),
        ),
        ("quantized", strategy_color(Strategy::QuantizedScale)),
        ("Gram-Schmidt", strategy_color(Strategy::GramSchmidt)),
        ("Trs", strategy_color(Strategy::Trs)),
        ("Euler lerp", Method::EulerLerp.color()),
        ("slerp", Method::Slerp.color()),
        ("nlerp", Method::Nlerp.color()),
        ("squad", Method::Squad.color()),
        ("lock", LOCK),
        ("plain f32", super::worlds::PLAIN),
        ("anchored", super::worlds::ANCHORED),
    ]
};

/// A combo box of the 24 Euler orders.
pub(crate) fn order_picker(
    ui: &mut egui::Ui,
    id: &str,
    order: &mut nodrift::euler::EulerOrder,
) -> egui::Response {
    let mut changed = false;
    let mut r = egui::ComboBox::from_id_salt(id)
        .selected_text(order.to_string())
        .width(90.0)
        .show_ui(ui, |ui| {
            ui.label(egui::RichText::new("intrinsic (body axes)").weak());
            for o in nodrift::euler::EulerOrder::ALL
                .iter()
                .filter(|o| !o.is_extrinsic())
            {
                changed |= ui.selectable_value(order, *o, o.to_string()).changed();
            }
            ui.separator();
            ui.label(egui::RichText::new("extrinsic (world axes)").weak());
            for o in nodrift::euler::EulerOrder::ALL
                .iter()
                .filter(|o| o.is_extrinsic())
            {
                changed |= ui.selectable_value(order, *o, o.to_string()).changed();
            }
        })
        .response;
    if changed {
        r.mark_changed();
    }
    r
}

/// A colour for the scene from an egui colour.
#[must_use]
pub(crate) fn rgba(c: egui::Color32) -> [f32; 4] {
    // The scene shader works in linear light and encodes gamma at the end.
    let [r, g, b, a] = c.to_array();
    let lin = |v: u8| (f32::from(v) / 255.0).powf(2.2);
    [lin(r), lin(g), lin(b), f32::from(a) / 255.0]
}

/// The header row of a results table (an `egui::Grid`): small bold labels, then the row end.
pub(crate) fn header_row(ui: &mut egui::Ui, headers: &[&str]) {
    for h in headers {
        ui.label(egui::RichText::new(*h).strong().small());
    }
    ui.end_row();
}
