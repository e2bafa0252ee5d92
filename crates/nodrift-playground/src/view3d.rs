//! Camera and input plumbing shared by the 3D viewports.

use nodrift::glam::Vec3;

use crate::scene::Camera;

/// An orbit camera around a target, Z up. Drag to orbit (a mouse or one finger: eframe turns
/// the first touch into the pointer), scroll or pinch to zoom.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Orbit {
    /// Angle around Z, radians.
    pub(crate) yaw: f32,
    /// Elevation, radians.
    pub(crate) pitch: f32,
    /// Distance to the target.
    pub(crate) distance: f32,
    /// The point orbited.
    pub(crate) target: Vec3,
}

impl Orbit {
    /// A camera looking at `target` from `distance`, from the front-right and a bit above.
    #[must_use]
    pub(crate) fn new(target: Vec3, distance: f32) -> Self {
        Self {
            yaw: 0.65,
            pitch: 0.42,
            distance,
            target,
        }
    }

    /// Orbits with a drag and zooms with the scroll wheel while hovered.
    pub(crate) fn interact(&mut self, ui: &egui::Ui, response: &egui::Response) {
        if response.dragged() {
            let d = response.drag_delta();
            self.yaw -= d.x * 0.01;
            self.pitch = (self.pitch + d.y * 0.01).clamp(-1.45, 1.45);
        }
        if response.hovered() {
            // The wheel, and on a touch screen two fingers pinching (egui's zoom delta).
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            if scroll != 0.0 || zoom != 1.0 {
                let d = self.distance * (-scroll * 0.002).exp() / zoom.max(0.01);
                self.distance = d.clamp(0.5, 100.0);
            }
        }
    }

    /// The camera.
    #[must_use]
    pub(crate) fn camera(&self) -> Camera {
        let dir = Vec3::new(
            self.pitch.cos() * self.yaw.cos(),
            self.pitch.cos() * self.yaw.sin(),
            self.pitch.sin(),
        );
        Camera {
            eye: self.target + dir * self.distance,
            target: self.target,
            up: Vec3::Z,
            fov_y: 0.75,
        }
    }
}

/// Allocates a viewport of `size` (clamped to the available width) that senses drags.
pub(crate) fn viewport(ui: &mut egui::Ui, size: egui::Vec2) -> (egui::Rect, egui::Response) {
    let width = size.x.min(ui.available_width()).max(60.0);
    ui.allocate_exact_size(
        egui::vec2(width, size.y.max(60.0)),
        egui::Sense::click_and_drag(),
    )
}

/// A caption drawn in the top-left corner of a viewport.
pub(crate) fn caption(ui: &egui::Ui, rect: egui::Rect, text: &str, color: egui::Color32) {
    overlay(
        ui,
        rect,
        egui::Align2::LEFT_TOP,
        text,
        egui::FontId::proportional(14.0),
        color,
    );
}

/// Text in a corner of a viewport (`corner`: which one), wrapped to the viewport's width, on a
/// dark box: legible over whatever the scene draws there (the white plane included).
/// Returns the box.
pub(crate) fn overlay(
    ui: &egui::Ui,
    rect: egui::Rect,
    corner: egui::Align2,
    text: impl Into<String>,
    font: egui::FontId,
    color: egui::Color32,
) -> egui::Rect {
    let pad = egui::vec2(5.0, 3.0);
    let margin = egui::vec2(6.0, 5.0);
    let wrap = (rect.width() - 2.0 * (pad.x + margin.x)).max(40.0);
    let galley = ui.painter().layout(text.into(), font, color, wrap);
    let size = galley.size() + 2.0 * pad;
    let inner = rect.shrink2(margin);
    let boxed = corner.align_size_within_rect(size, inner);
    let painter = ui.painter().with_clip_rect(rect);
    painter.rect_filled(boxed, 4.0, crate::style::OVERLAY_BOX);
    painter.galley(boxed.min + pad, galley, color);
    boxed
}

/// Linear colour helpers for the scene.
pub(crate) mod colors {
    /// Naive strategy / warnings.
    pub(crate) const RED: [f32; 4] = [0.9, 0.28, 0.25, 1.0];
    /// Highlight.
    pub(crate) const AMBER: [f32; 4] = [1.0, 0.7, 0.15, 1.0];
    /// Plain white (keeps vertex colours).
    pub(crate) const WHITE: [f32; 4] = [1.0, 1.0, 1.0, 1.0];
}
