//! The look, chosen for legibility: no text under 11 px, and every text colour at least 4.5:1
//! against what it is drawn on (WCAG AA for normal text). The tests compute the contrasts, so
//! a colour edited below the line fails them.

use egui::Color32;

/// The panels' background.
pub(crate) const PANEL: Color32 = Color32::from_rgb(16, 18, 22);
/// Ordinary text (egui's dark default is gray 140, rather faint in a light font).
pub(crate) const TEXT: Color32 = Color32::from_gray(205);
/// Secondary text (`.weak()`): egui's default blends the text colour toward the background,
/// 2.7:1 here.
pub(crate) const WEAK: Color32 = Color32::from_gray(160);
/// Notes and warnings (a typo in the source note, "not f32!").
pub(crate) const NOTE: Color32 = Color32::from_rgb(255, 200, 110);
/// Errors.
pub(crate) const ERROR: Color32 = Color32::from_rgb(255, 128, 128);
/// The size of small print (`.small()`; egui's default is 9 px).
pub(crate) const SMALL: f32 = 11.5;
/// Behind text drawn over a 3D viewport: dark enough that the text stays legible over the
/// white plane (black at 90 %).
pub(crate) const OVERLAY_BOX: Color32 = Color32::from_black_alpha(230);
/// Text drawn over a 3D viewport.
pub(crate) const OVERLAY_TEXT: Color32 = Color32::from_gray(215);
/// A 3D viewport's background (`scene::gpu::paint_scene`).
pub(crate) const VIEWPORT: Color32 = Color32::from_rgb(24, 27, 33);

/// Sets text sizes and colours on `style` (egui's dark theme otherwise).
pub(crate) fn apply(style: &mut egui::Style) {
    style.visuals.panel_fill = PANEL;
    style.visuals.override_text_color = Some(TEXT);
    style.visuals.weak_text_color = Some(WEAK);
    if let Some(small) = style.text_styles.get_mut(&egui::TextStyle::Small) {
        small.size = SMALL;
    }
    // Sliders and drag values: "0°", not "-0°", for a value that rounds to zero.
    style.number_formatter = egui::style::NumberFormatter::new(|v, decimals| {
        crate::views::common::no_negative_zero(egui::emath::format_with_decimals_in_range(
            v, decimals,
        ))
    });
}

/// WCAG 2 relative luminance of an opaque colour (sRGB).
#[cfg(test)]
fn luminance(c: Color32) -> f64 {
    let lin = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.040_45 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b())
}

/// WCAG 2 contrast ratio of two opaque colours, 1 to 21.
#[cfg(test)]
#[must_use]
pub(crate) fn contrast(a: Color32, b: Color32) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// `top` (premultiplied, as egui keeps colours) drawn over the opaque `under`.
#[cfg(test)]
#[must_use]
pub(crate) fn over(top: Color32, under: Color32) -> Color32 {
    let k = 1.0 - f32::from(top.a()) / 255.0;
    let mix = |t: u8, u: u8| (f32::from(t) + f32::from(u) * k).round().min(255.0) as u8;
    Color32::from_rgb(
        mix(top.r(), under.r()),
        mix(top.g(), under.g()),
        mix(top.b(), under.b()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const AA: f64 = 4.5;

    fn styled() -> egui::Style {
        let mut style = egui::Style {
            visuals: egui::Visuals::dark(),
            ..Default::default()
        };
        apply(&mut style);
        style
    }

    #[test]
    fn contrast_is_computed_as_wcag_does() {
        assert!((contrast(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-9);
        assert!((contrast(Color32::WHITE, Color32::WHITE) - 1.0).abs() < 1e-12);
        // WCAG's own example: #777 on white is 4.48, just under AA.
        assert!((contrast(Color32::from_gray(0x77), Color32::WHITE) - 4.48).abs() < 0.01);
        assert_eq!(
            over(Color32::from_black_alpha(128), Color32::WHITE),
            Color32::from_gray(127)
        );
    }

    /// The text colours of the installed style against every background egui puts text on.
    #[test]
    fn text_has_aa_contrast_on_every_background() {
        let style = styled();
        let v = &style.visuals;
        let backgrounds = [
            ("panel", v.panel_fill),
            ("tooltip / window", v.window_fill),
            ("striped row", over(v.faint_bg_color, v.panel_fill)),
            ("text field", v.extreme_bg_color),
        ];
        for (what, fg) in [
            ("text", v.text_color()),
            ("weak text", v.weak_text_color()),
            ("strong text", v.strong_text_color()),
        ] {
            for (on, bg) in backgrounds {
                let c = contrast(fg, bg);
                assert!(c >= AA, "{what} on {on}: {c:.2}");
            }
        }
        // Button text on a button.
        for w in [&v.widgets.inactive, &v.widgets.hovered, &v.widgets.active] {
            let c = contrast(w.text_color(), w.weak_bg_fill);
            assert!(c >= AA, "button text: {c:.2}");
        }
        // The gimbal lock banner.
        for fg in [v.text_color(), crate::views::common::LOCK] {
            let c = contrast(fg, crate::views::common::LOCK_BANNER);
            assert!(c >= AA, "on the lock banner: {c:.2}");
        }
        // And what egui does without `apply`: the 2.7:1.
        let plain = egui::Visuals::dark();
        assert!(contrast(plain.weak_text_color(), PANEL) < AA);
    }

    /// The accent colours the views write text in.
    #[test]
    fn accent_text_has_aa_contrast() {
        let mut colours = vec![
            ("note", NOTE),
            ("error", ERROR),
            ("heading", crate::views::common::TITLE),
        ];
        colours.extend(crate::views::common::TEXT_ACCENTS);
        for (what, c) in colours {
            let r = contrast(c, PANEL);
            assert!(r >= AA, "{what} on the panel: {r:.2}");
            // Captions are drawn on the viewport's background, in a box.
            let r = contrast(c, over(OVERLAY_BOX, VIEWPORT));
            assert!(r >= AA, "{what} on a viewport: {r:.2}");
        }
        // Over a viewport the box keeps the text legible even over the white plane.
        for (what, c) in [("overlay text", OVERLAY_TEXT)]
            .into_iter()
            .chain(crate::views::common::TEXT_ACCENTS)
        {
            let r = contrast(c, over(OVERLAY_BOX, Color32::WHITE));
            assert!(r >= AA, "{what} over the white plane: {r:.2}");
        }
    }

    #[test]
    fn numbers_show_no_negative_zero() {
        let style = styled();
        assert_eq!(style.number_formatter.format(-0.0001, 0..=0), "0");
        assert_eq!(style.number_formatter.format(-0.0, 0..=2), "0");
        assert_eq!(style.number_formatter.format(-0.5, 0..=2), "-0.5");
        assert_eq!(
            egui::Style::default()
                .number_formatter
                .format(-0.0001, 0..=0),
            "-0"
        );
        use crate::views::common::signed;
        assert_eq!(signed(-0.001, 2), "0.00");
        assert_eq!(signed(0.0, 2), "0.00");
        assert_eq!(signed(1.5, 2), "+1.50");
        assert_eq!(signed(-1.5, 1), "-1.5");
        use crate::views::common::{error_text, people};
        assert_eq!(people(-1.0), "-1");
        assert_eq!(people(-0.0), "0");
        assert_eq!(people(0.25), "0.25");
        assert_eq!(people(1234.6), "1235");
        assert_eq!(people(12.345_67), "12.35");
        assert_eq!(people(2.5e-8), "2.5e-8");
        assert_eq!(people(-3.0e7), "-3e7");
        assert_eq!(
            error_text(&nodrift::Error::Reflection { determinant: -1.0 }),
            "matrix is a reflection (determinant -1 < 0): no rotation equals it; decompose it into a transform with a negative scale instead"
        );
        assert!(
            nodrift::Error::Reflection { determinant: -1.0 }
                .to_string()
                .contains("-1e0")
        );
    }

    #[test]
    fn no_text_style_is_under_11_px() {
        for (style, font) in &styled().text_styles {
            assert!(font.size >= 11.0, "{style:?}: {} px", font.size);
        }
        assert!(egui::Style::default().text_styles[&egui::TextStyle::Small].size < 11.0);
    }
}
