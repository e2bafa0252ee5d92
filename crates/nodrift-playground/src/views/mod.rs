//! The views, and the contract between them and the shell (`app.rs`), after egui's demo app:
//! every view implements [`View`]; the shell keeps the list [`all`] returns, shows one at a
//! time and hands it a [`ViewContext`] each frame.
//!
//! Adding a view: a module here that implements [`View`], one line in [`all`], and its
//! characters in the font test (`fonts.rs`).

use crate::route::{Params, Route};
use crate::scene::Scene;

pub(crate) mod clipboard;
pub(crate) mod common;
pub(crate) mod conversions;
pub(crate) mod drift;
pub(crate) mod gimbal;
pub(crate) mod interp;
pub(crate) mod layout;
pub(crate) mod worlds;

/// One view of the playground: a tab, a URL (`#key?k=v&...`) and what it shows.
pub(crate) trait View {
    /// The hash key that selects it (`#drift`), also its name in the test hook.
    fn key(&self) -> &'static str;

    /// The tab's title.
    fn title(&self) -> &'static str;

    /// Applies the parameters of a link; unknown or invalid ones are ignored.
    fn apply(&mut self, params: &Params);

    /// The parameters that bring a link back to the current state.
    fn params(&self) -> Params;

    /// The link (`#key?params`) that brings back the current state.
    fn route(&self) -> Route {
        Route {
            view: self.key().to_owned(),
            params: self.params(),
        }
    }

    /// A few numbers describing the state, for the test hook's `state`.
    fn hook_state(&self) -> Vec<(&'static str, f64)>;

    /// Frames of the drift simulation this view has run (the test hook's `framesSimulated`);
    /// 0 for views without a simulator.
    fn frames_simulated(&self) -> u64 {
        0
    }

    /// Shows the view; returns whether it animates (the shell then asks for the next frame).
    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool;
}

/// The views in tab order; the first one is shown for an empty or unknown hash.
pub(crate) fn all() -> Vec<Box<dyn View>> {
    vec![
        Box::new(drift::DriftView::default()),
        Box::new(gimbal::GimbalView::default()),
        Box::new(interp::InterpView::default()),
        Box::new(conversions::ConversionsView::default()),
        Box::new(worlds::WorldsView::default()),
    ]
}

/// The index of the view with hash key `key`; the first view for an unknown key.
pub(crate) fn find(views: &[Box<dyn View>], key: &str) -> usize {
    views.iter().position(|v| v.key() == key).unwrap_or(0)
}

/// Draws a scene into a rectangle of a `Ui` (the GPU renderer's paint callback, in the app).
pub(crate) type ScenePainter = fn(&egui::Ui, egui::Rect, Scene);

/// What a view gets from the shell each frame.
pub(crate) struct ViewContext<'a> {
    /// Paints the 3D viewports; `None` without a 3D renderer, and then views build no scenes.
    pub(crate) painter: Option<ScenePainter>,
    /// Widget rectangles for the test hook.
    pub(crate) widgets: &'a mut Widgets,
    /// Seconds since the last frame.
    pub(crate) dt: f32,
    /// A wall clock in milliseconds, for budgeting work within a frame.
    pub(crate) now_ms: fn() -> f64,
    /// The last text an export button copied (kept by the shell for the test hook).
    pub(crate) copied: &'a mut Option<String>,
    /// Saves a text as a file (`name`, `text`); `None` where the host cannot.
    pub(crate) download: Option<fn(&str, &str)>,
    /// The window is narrower than [`layout::NARROW`]: controls at the bottom, tiles stacked.
    pub(crate) narrow: bool,
    /// On a narrow window: whether the controls are shown (the top bar's "Controls" button).
    pub(crate) controls_open: bool,
}

/// Named screen rectangles of widgets, published for the end-to-end tests.
#[derive(Default)]
pub(crate) struct Widgets(pub(crate) Vec<(String, egui::Rect)>);

impl Widgets {
    /// Records a widget's rectangle under a name.
    pub(crate) fn mark(&mut self, name: &str, rect: egui::Rect) {
        self.0.push((name.to_owned(), rect));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // No `all()` here: its `Box<dyn View>`s would make every view's widgets reachable, and the
    // test binary would compile all of egui's UI code for them (seconds on every test run).

    /// The keys are the URLs people share: they must not change.
    #[test]
    fn the_views_keep_their_keys_and_titles() {
        let names = [
            name_of(&drift::DriftView::default()),
            name_of(&gimbal::GimbalView::default()),
            name_of(&interp::InterpView::default()),
            name_of(&conversions::ConversionsView::default()),
            name_of(&worlds::WorldsView::default()),
        ];
        assert_eq!(
            names,
            [
                ("drift", "Matrix drift"),
                ("gimbal", "Gimbal lock"),
                ("interpolation", "Interpolation"),
                ("conversions", "Conversions"),
                ("worlds", "Large worlds"),
            ]
        );
    }

    fn name_of(view: &impl View) -> (&'static str, &'static str) {
        (view.key(), view.title())
    }

    /// A view that is only a key.
    struct Stub(&'static str);

    impl View for Stub {
        fn key(&self) -> &'static str {
            self.0
        }
        fn title(&self) -> &'static str {
            self.0
        }
        fn apply(&mut self, _: &Params) {}
        fn params(&self) -> Params {
            Params::default()
        }
        fn hook_state(&self) -> Vec<(&'static str, f64)> {
            Vec::new()
        }
        fn ui(&mut self, _: &mut egui::Ui, _: &mut ViewContext<'_>) -> bool {
            false
        }
    }

    #[test]
    fn unknown_key_is_the_first_view() {
        let views: Vec<Box<dyn View>> = vec![Box::new(Stub("a")), Box::new(Stub("b"))];
        assert_eq!(find(&views, "b"), 1);
        assert_eq!(find(&views, "nope"), 0);
        assert_eq!(find(&views, ""), 0);
    }
}
