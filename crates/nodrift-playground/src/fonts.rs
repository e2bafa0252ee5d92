//! Fonts: egui's Ubuntu Light for all text (proportional and monospace) plus egui's small
//! icon font, instead of egui's defaults, which add the 0.3 MB Hack font for monospace.

use std::sync::Arc;

use eframe::egui::{self, FontData, FontDefinitions, FontFamily, FontTweak};

/// Installs the fonts into `ctx`.
pub fn install(ctx: &egui::Context) {
    let mut defs = FontDefinitions::empty();
    defs.font_data.insert(
        "Ubuntu-Light".to_owned(),
        Arc::new(FontData::from_static(epaint_default_fonts::UBUNTU_LIGHT)),
    );
    defs.font_data.insert(
        "egui-icons".to_owned(),
        Arc::new(
            FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(FontTweak {
                scale: 0.9,
                ..Default::default()
            }),
        ),
    );
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        defs.families.insert(
            family,
            vec!["Ubuntu-Light".to_owned(), "egui-icons".to_owned()],
        );
    }
    ctx.set_fonts(defs);
}
