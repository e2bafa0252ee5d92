//! The drift view's 3D viewports: the naive strategy's object next to the Trs one, with the
//! true size as a ghost over the naive one.

use nodrift::drift::{Simulator, Strategy};
use nodrift::glam::{Mat4, Vec3};

use super::{strategy_color, strategy_title};
use crate::scene::{Scene, Shading, StaticMesh};
use crate::view3d::{Orbit, caption, overlay, viewport};
use crate::views::ViewContext;
use crate::views::common::sci;
use crate::views::layout;

/// Both viewports `h3d` high, one camera: side by side, or one under the other when they would
/// be narrower than 300 px.
pub(super) fn show(
    ui: &mut egui::Ui,
    cx: &mut ViewContext<'_>,
    orbit: &mut Orbit,
    sim: &Simulator,
    h3d: f32,
) {
    // 3D: naive next to Trs, each in its own viewport, one camera.
    let trs = sim.result(Strategy::Trs);
    let k = 1.0 / sim.params().scale.abs().max_element();
    let display = Mat4::from_scale(Vec3::splat(k));
    let tiles = [
        (0, Strategy::Naive, Some(trs.matrix)),
        (1, Strategy::Trs, None),
    ];
    layout::tiles(ui, tiles.len(), 300.0, |ui, i, w| {
        let (slot, strat, ghost) = tiles[i];
        {
            let (rect, response) = viewport(ui, egui::vec2(w, h3d));
            cx.widgets.mark(
                if slot == 0 {
                    "drift:view-naive"
                } else {
                    "drift:view-trs"
                },
                rect,
            );
            orbit.interact(ui, &response);
            let r = sim.result(strat);
            if let Some(paint) = cx.painter {
                let mut scene = Scene::new(slot, orbit.camera());
                scene.axes(1.2);
                scene.mesh(
                    StaticMesh::Plane,
                    display * r.matrix,
                    crate::view3d::colors::WHITE,
                    Shading::Lit,
                );
                if let Some(g) = ghost {
                    scene.mesh(
                        StaticMesh::Plane,
                        display * Mat4::from_scale(Vec3::splat(1.001)) * g,
                        [0.55, 0.75, 1.0, 0.22],
                        Shading::Glass,
                    );
                }
                paint(ui, rect, scene);
            }
            let color = strategy_color(strat);
            caption(ui, rect, strategy_title(strat), color);
            let rel = r.scale_error;
            let text = format!(
                "scale {:.6} {:.6} {:.6}\nrelative error {}",
                r.scale.x,
                r.scale.y,
                r.scale.z,
                sci(rel)
            );
            overlay(
                ui,
                rect,
                egui::Align2::LEFT_BOTTOM,
                text,
                egui::FontId::monospace(12.0),
                crate::style::OVERLAY_TEXT,
            );
            if slot == 0 {
                let r = overlay(
                    ui,
                    rect,
                    egui::Align2::RIGHT_TOP,
                    "ghost = true size (Trs)",
                    egui::FontId::proportional(12.0),
                    GHOST,
                );
                ui.interact(r, ui.scope_id().with("ghost"), egui::Sense::hover())
                    .on_hover_text("The translucent blue plane is the Trs object's size, which stays exact: where the white naive plane sticks out of it or sinks into it, its scale has drifted.");
            }
        }
    });
}

/// The ghost's note (the ghost's own blue, lighter).
pub(crate) const GHOST: egui::Color32 = egui::Color32::from_rgb(140, 180, 255);
