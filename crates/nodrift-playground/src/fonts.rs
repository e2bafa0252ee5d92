//! Fonts: one text font for all text (proportional and monospace), a subset of egui's Ubuntu
//! Light (`fonts/subset.py`: ASCII, Greek and the symbols the views show, 39 KB instead of
//! 362 KB). egui's defaults would add three more fonts (0.6 MB), and its icon font only has
//! five logos the playground does not show.

use std::sync::Arc;

use egui::{FontData, FontDefinitions, FontFamily};

/// The text font: Ubuntu Light reduced to the characters the playground needs (see
/// `fonts/subset.py`; licence in `fonts/UFL.txt`).
pub(crate) const TEXT_FONT: &[u8] = include_bytes!("../fonts/UbuntuLight-nodrift.ttf");

/// The font definitions the app uses.
#[must_use]
pub(crate) fn definitions() -> FontDefinitions {
    let mut defs = FontDefinitions::empty();
    defs.font_data.insert(
        "text".to_owned(),
        Arc::new(FontData::from_static(TEXT_FONT)),
    );
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        defs.families.insert(family, vec!["text".to_owned()]);
    }
    defs
}

/// Installs the fonts into `ctx`.
pub(crate) fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every character the playground's source shows is in the subset font: a character
    /// outside it would be drawn as a replacement box.
    #[test]
    fn the_fonts_cover_every_character_in_the_source() {
        // Every file with text that reaches the screen.
        let sources = [
            include_str!("app.rs"),
            include_str!("route.rs"),
            include_str!("input.rs"),
            include_str!("style.rs"),
            include_str!("view3d.rs"),
            include_str!("views/mod.rs"),
            include_str!("views/common.rs"),
            include_str!("views/layout.rs"),
            include_str!("views/clipboard.rs"),
            include_str!("views/conversions/mod.rs"),
            include_str!("views/conversions/parse.rs"),
            include_str!("views/conversions/output.rs"),
            include_str!("views/drift/mod.rs"),
            include_str!("views/drift/controls.rs"),
            include_str!("views/drift/export.rs"),
            include_str!("views/drift/plot.rs"),
            include_str!("views/drift/table.rs"),
            include_str!("views/drift/viewports.rs"),
            include_str!("views/gimbal.rs"),
            include_str!("views/interp.rs"),
            include_str!("views/worlds.rs"),
        ];
        let ctx = egui::Context::default();
        install(&ctx);
        // Fonts load on the first pass; its font-atlas upload has no renderer to go to.
        ctx.run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
        let font = egui::FontId::proportional(14.0);
        let mut missing: Vec<char> = sources
            .iter()
            .flat_map(|s| s.chars())
            .filter(|c| !c.is_control())
            .filter(|&c| !ctx.fonts_mut(|f| f.has_glyph(&font, c)))
            .collect();
        missing.sort_unstable();
        missing.dedup();
        assert!(
            missing.is_empty(),
            "characters missing from the fonts: {missing:?}"
        );
        // And the test can see a missing one.
        assert!(!ctx.fonts_mut(|f| f.has_glyph(&font, '\u{4e2d}')));
    }
}
