//! The responsive frame every view is shown in: its controls and its main area (3D, plots,
//! tables), and the short "what am I looking at" over the main area.
//!
//! Wide (the shell's [`NARROW`] or more): the controls are a resizable panel on the left.
//! Narrow (a phone, a small window): the main area gets the whole width, and the controls are
//! a resizable panel at the bottom that the top bar's "Controls" button shows and hides.
//! Either way the main area scrolls on its own, so the controls never scroll out of reach.

use crate::views::ViewContext;

/// Below this width (points = CSS pixels) the layout is narrow.
pub(crate) const NARROW: f32 = 900.0;

/// Gap between tiles (viewports side by side or stacked).
pub(crate) const GAP: f32 = 8.0;

/// What the layout helper needs to know about a view.
pub(crate) struct Frame {
    /// Panel ids derive from it (the view's key).
    pub(crate) id: &'static str,
    /// The controls' default width when they are on the left.
    pub(crate) width: f32,
    /// The "what am I looking at" text.
    pub(crate) about: &'static str,
}

/// Shows the controls and the main area of a view; see the module's comment.
pub(crate) fn show<T: ?Sized>(
    ui: &mut egui::Ui,
    cx: &mut ViewContext<'_>,
    state: &mut T,
    frame: &Frame,
    controls: impl FnOnce(&mut T, &mut egui::Ui, &mut ViewContext<'_>),
    main: impl FnOnce(&mut T, &mut egui::Ui, &mut ViewContext<'_>),
) {
    if !cx.narrow {
        egui::Panel::left((frame.id, "controls"))
            .default_size(frame.width)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt((frame.id, "controls"))
                    .show(ui, |ui| controls(state, ui, cx));
            });
    } else if cx.controls_open {
        let h = ui.available_height();
        let r = egui::Panel::bottom((frame.id, "controls-bottom"))
            .default_size(h * 0.45)
            .min_size(80.0)
            .max_size(h * 0.8)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt((frame.id, "controls"))
                    .show(ui, |ui| controls(state, ui, cx));
            });
        cx.widgets.mark("layout:controls", r.response.rect);
    }
    egui::CentralPanel::no_frame().show(ui, |ui| {
        egui::ScrollArea::vertical()
            .id_salt((frame.id, "main"))
            .show(ui, |ui| {
                // Room on the right for the scroll bar, which floats over the content.
                egui::Frame::NONE
                    .inner_margin(egui::Margin {
                        right: 10,
                        ..egui::Margin::ZERO
                    })
                    .show(ui, |ui| {
                        about(ui, cx, frame);
                        main(state, ui, cx);
                    });
            });
    });
}

/// The collapsible "what am I looking at": open at first on a wide screen, closed on a narrow
/// one (where it would push the view down).
fn about(ui: &mut egui::Ui, cx: &mut ViewContext<'_>, frame: &Frame) {
    let r = egui::CollapsingHeader::new(egui::RichText::new("What am I looking at?").strong())
        .id_salt((frame.id, "about"))
        .default_open(!cx.narrow)
        .show(ui, |ui| {
            ui.label(frame.about);
        });
    cx.widgets
        .mark(&format!("{}:about", frame.id), r.header_response.rect);
    ui.add_space(4.0);
}

/// How `n` tiles share a width: as many columns as keep each at least `min_width` wide
/// (all `n` in a row, or 2 when `n` is even, else 1 per row), and the tiles' width.
#[must_use]
pub(crate) fn columns(width: f32, n: usize, min_width: f32) -> (usize, f32) {
    let fits = |cols: usize| (width - GAP * (cols as f32 - 1.0)) / cols as f32 >= min_width;
    let cols = if fits(n) {
        n
    } else if n.is_multiple_of(2) && n > 2 && fits(2) {
        2
    } else {
        1
    };
    let w = (width - GAP * (cols as f32 - 1.0)) / cols as f32;
    (cols, w.max(1.0))
}

/// Lays out `n` tiles of height `height` in rows of [`columns`]; `tile(ui, i, width)` draws
/// tile `i` (allocating its own `width` x `height`).
pub(crate) fn tiles(
    ui: &mut egui::Ui,
    n: usize,
    min_width: f32,
    mut tile: impl FnMut(&mut egui::Ui, usize, f32),
) {
    let (cols, w) = columns(ui.available_width(), n, min_width);
    for row in 0..n.div_ceil(cols) {
        if row > 0 {
            ui.add_space(GAP);
        }
        ui.horizontal(|ui| {
            ui.spacing_mut().item_spacing.x = GAP;
            for i in row * cols..((row + 1) * cols).min(n) {
                tile(ui, i, w);
            }
        });
    }
}

/// Two tiles side by side, or one under the other when side by side they would be narrower
/// than `min_width`: the layout to put them in, each one's width, and whether they are stacked.
#[must_use]
pub(crate) fn pair(ui: &egui::Ui, min_width: f32) -> (egui::Layout, f32, bool) {
    let (cols, w) = columns(ui.available_width(), 2, min_width);
    if cols == 1 {
        (egui::Layout::top_down(egui::Align::Min), w, true)
    } else {
        (egui::Layout::left_to_right(egui::Align::Min), w, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_stack_when_they_would_be_too_narrow() {
        // Two 3D views on a phone (374 px): one under the other, full width.
        assert_eq!(columns(374.0, 2, 300.0), (1, 374.0));
        // On a desktop: side by side.
        let (cols, w) = columns(960.0, 2, 300.0);
        assert_eq!(cols, 2);
        assert!((w - 476.0).abs() < 1e-3);
        // Four interpolation views: a row of four, else two rows of two, else one column.
        assert_eq!(columns(960.0, 4, 200.0).0, 4);
        assert_eq!(columns(784.0, 4, 200.0).0, 2);
        assert_eq!(columns(374.0, 4, 200.0).0, 1);
        // Three never make 2 + 1.
        assert_eq!(columns(500.0, 3, 200.0).0, 1);
    }
}
