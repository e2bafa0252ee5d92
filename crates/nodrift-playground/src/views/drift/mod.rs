//! Drift: the seed's experiment, live. `nodrift::drift::Simulator` runs every strategy side by
//! side; this view only picks parameters, steps it in chunks and draws what it measured.
//!
//! - `mod.rs` (here): the view's state, its URL, stepping the simulator within a time budget,
//!   the layout, and how each strategy is labelled;
//! - `controls.rs`: the left panel;
//! - `viewports.rs`: naive and Trs side by side in 3D;
//! - `plot.rs`: error against frame;
//! - `table.rs`: the seed's table recomputed, and the strategies' maximum errors.

use nodrift::drift::{Params, RotationSource, Simulator, Strategy};
use nodrift::glam::Vec3;

use crate::input::{Limit, Notes};
use crate::route::{self, Params as HashParams};
use crate::view3d::Orbit;
use crate::views::{View, ViewContext, layout};

mod controls;
mod export;
mod plot;
mod table;
mod viewports;

/// The scale (uniform or per axis): the range of its slider, its fields and its URL value.
pub(super) const SCALE: Limit = Limit::new("scale", 0.001, 1000.0);
/// The turn per frame in degrees: its slider's and its URL value's range.
pub(super) const DEG: Limit = Limit::new("turn per frame (degrees)", 0.001, 10.0);
/// Each component of the axis (the core refuses a zero axis).
pub(super) const AXIS: Limit = Limit::new("axis component", -1000.0, 1000.0);
/// The quantize grid's exponent (a grid of 2^-n) and the exaggerated mantissa bits.
const GRID_LOG2: core::ops::RangeInclusive<u32> = 1..=20;
const BITS: core::ops::RangeInclusive<u32> = 2..=22;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Speed {
    Paused,
    RealTime,
    Hundred,
    TenThousand,
}

impl Speed {
    const ALL: [Self; 4] = [
        Self::Paused,
        Self::RealTime,
        Self::Hundred,
        Self::TenThousand,
    ];
    const fn frames(self) -> u64 {
        match self {
            Self::Paused => 0,
            Self::RealTime => 1,
            Self::Hundred => 100,
            Self::TenThousand => 10_000,
        }
    }
    const fn label(self) -> &'static str {
        match self {
            Self::Paused => "pause",
            Self::RealTime => "×1 (60 Hz)",
            Self::Hundred => "×100",
            Self::TenThousand => "×10 000",
        }
    }
    const fn key(self) -> &'static str {
        match self {
            Self::Paused => "0",
            Self::RealTime => "1",
            Self::Hundred => "100",
            Self::TenThousand => "10000",
        }
    }
}

/// Colour of a strategy in the plot, the table and the 3D view.
#[must_use]
pub(crate) const fn strategy_color(s: Strategy) -> egui::Color32 {
    match s {
        Strategy::Naive => egui::Color32::from_rgb(240, 90, 80),
        Strategy::RotationAndScale => egui::Color32::from_rgb(110, 210, 120),
        Strategy::QuantizedScale => egui::Color32::from_rgb(80, 200, 200),
        Strategy::GramSchmidt => egui::Color32::from_rgb(245, 170, 60),
        Strategy::Trs => egui::Color32::from_rgb(110, 150, 255),
    }
}

fn strategy_title(s: Strategy) -> &'static str {
    match s {
        Strategy::Naive => "naive set_rotation",
        Strategy::RotationAndScale => "set_rotation_and_scale",
        Strategy::QuantizedScale => "quantized scale",
        Strategy::GramSchmidt => "Gram-Schmidt",
        Strategy::Trs => "Trs (T, R, S apart)",
    }
}

fn seed_verdict(s: Strategy) -> &'static str {
    match s {
        Strategy::Naive => "note: drifts",
        Strategy::RotationAndScale => "note: correct, user keeps the scale",
        Strategy::QuantizedScale => "note: works, still smooth",
        Strategy::GramSchmidt => "note: hard for interpolation",
        Strategy::Trs => "note: correct (Pose)",
    }
}

/// What a strategy does, for its tooltip.
fn strategy_help(s: Strategy) -> &'static str {
    match s {
        Strategy::Naive => {
            "Reads the scale back out of the 4x4 matrix (the length of each column), builds the 3x3 from the new rotation and multiplies the scale back in. Each read has f32 rounding in it, and the next frame reads the rounded result: the error accumulates."
        }
        Strategy::RotationAndScale => {
            "Sets rotation and scale together from a scale the caller keeps: nothing is read back from the matrix, so nothing accumulates. The burden is on the caller."
        }
        Strategy::QuantizedScale => {
            "Reads the scale back like the naive path, then rounds it to the quantize grid: drift smaller than half a grid step is undone every frame."
        }
        Strategy::GramSchmidt => {
            "The rotation lives in the matrix: every frame the 3x3 part is turned by the frame's step, then re-orthonormalized by Gram-Schmidt (the column directions made perpendicular one after the other, x first; each column keeps its length). That keeps the axes perpendicular, but not the scale, and a matrix is hard to interpolate."
        }
        Strategy::Trs => {
            "Keeps translation, rotation (a quaternion) and scale apart and composes the matrix when it is needed (the note's Pose): setting the rotation never touches the scale."
        }
    }
}

/// The simulator's speed, frames per second of stepping. A chunk of 100 frames takes less than
/// a browser's clock resolution (0.1 ms), so a rate from one chunk jumps between about 1 M and
/// 100 M. The meter sums the clock readings instead, and gives a rate once they add up to
/// [`RateMeter::MIN_MS`] (a few percent of error at 0.1 ms ticks); past [`RateMeter::WINDOW_MS`]
/// it halves both sums, so the rate follows changes.
#[derive(Debug, Default)]
struct RateMeter {
    frames: f64,
    ms: f64,
}

impl RateMeter {
    const MIN_MS: f64 = 2.0;
    const WINDOW_MS: f64 = 100.0;

    /// `frames` frames stepped in `ms` milliseconds (as the clock read them).
    fn add(&mut self, frames: u64, ms: f64) {
        self.frames += frames as f64;
        self.ms += ms.max(0.0);
        if self.ms > Self::WINDOW_MS {
            self.frames *= 0.5;
            self.ms *= 0.5;
        }
    }

    /// Frames per second; `None` until enough time was measured.
    fn rate(&self) -> Option<f64> {
        (self.ms >= Self::MIN_MS).then(|| self.frames / self.ms * 1000.0)
    }
}

/// What the view is about, in a few sentences (`layout::Frame::about`).
const ABOUT: &str = "The source note nodrift started from describes an experiment: set the rotation of a scaled 4x4 matrix once per frame, in f32, the way engines do it (read the scale back out of the matrix, rebuild the 3x3 part from a quaternion, scale it again), and count the frames until the scale is off by 0.001 %, 0.01 %, ... 1 %. Here the five strategies the note weighs run that experiment side by side. The 3D views show the naive object (white) over its true size (the blue ghost) and the Trs object; the plot shows each strategy's scale error against the frame, with the note's table as white diamonds; the tables recompute the note's table and each strategy's worst errors.";

/// The Drift view.
pub(crate) struct DriftView {
    params: Params,
    /// The turn per frame in degrees, as typed or linked: the source of `params`'s radians,
    /// kept so that the URL gets back exactly the number it gave.
    deg: f32,
    uniform: bool,
    exaggerate: bool,
    bits: u32,
    grid_log2: u32,
    /// The simulator of the last parameters the core accepted (`None` only if it never
    /// accepted any).
    sim: Option<Simulator>,
    /// Why the core refused the current parameters; the results shown are then stale.
    error: Option<nodrift::Error>,
    /// What a link's values needed (refused or moved into their limits).
    notes: Notes,
    speed: Speed,
    fast_forward: Option<(u64, u64)>,
    chunk: u64,
    rate: RateMeter,
    show_orthogonality: bool,
    orbit: Orbit,
}

impl Default for DriftView {
    fn default() -> Self {
        let params = Params::default();
        let mut v = Self {
            params,
            deg: params.angle_per_frame.to_degrees(),
            uniform: true,
            exaggerate: false,
            bits: 10,
            grid_log2: 10,
            sim: None,
            error: None,
            notes: Notes::default(),
            speed: Speed::Hundred,
            fast_forward: None,
            chunk: 2_000,
            rate: RateMeter::default(),
            show_orthogonality: false,
            orbit: Orbit::new(Vec3::ZERO, 3.2),
        };
        v.restart();
        v
    }
}

impl DriftView {
    fn restart(&mut self) {
        self.params.mantissa_bits = self.exaggerate.then_some(self.bits);
        self.params.quantize_grid = (-(self.grid_log2 as f32)).exp2();
        // The radians follow the degrees only when these were changed: no f32 in degrees
        // converts back to the seed's 0.02 rad exactly, and the default run is the seed's.
        if self.deg != self.params.angle_per_frame.to_degrees() {
            self.params.angle_per_frame = self.deg.to_radians();
        }
        // A refusal keeps the last accepted simulator: its results stay on screen, greyed.
        match Simulator::new(self.params) {
            Ok(sim) => {
                self.sim = Some(sim);
                self.error = None;
            }
            Err(e) => self.error = Some(e),
        }
        self.fast_forward = None;
    }

    fn step(&mut self, cx: &ViewContext<'_>) {
        let Some(sim) = &mut self.sim else { return };
        if self.error.is_some() {
            return;
        }
        if let Some((_, target)) = self.fast_forward {
            // Fast-forward in chunks sized to about 10 ms per UI frame.
            let budget = 10.0;
            let start = (cx.now_ms)();
            let mut done = 0;
            while sim.frames_done() < target {
                let n = self.chunk.min(target - sim.frames_done());
                let t0 = (cx.now_ms)();
                sim.step(n);
                done += n;
                let spent = ((cx.now_ms)() - t0).max(0.01);
                // Aim each chunk at about 2 ms.
                let ideal = (n as f64 * 2.0 / spent) as u64;
                self.chunk = ideal.clamp(500, 5_000_000);
                if (cx.now_ms)() - start > budget {
                    break;
                }
            }
            self.rate.add(done, (cx.now_ms)() - start);
            if sim.frames_done() >= target {
                self.fast_forward = None;
            }
        } else {
            let n = self.speed.frames();
            if n > 0 {
                let t0 = (cx.now_ms)();
                sim.step(n);
                self.rate.add(n, (cx.now_ms)() - t0);
            }
        }
    }

    /// The right side: 3D, plot, tables.
    fn results(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) {
        let Some(sim) = &self.sim else { return };
        if let Some(e) = &self.error {
            // Same layout, greyed: the last results the core computed, marked as such.
            ui.colored_label(
                crate::style::ERROR,
                format!(
                    "stale: results of the last accepted parameters (nodrift: {})",
                    crate::views::common::error_text(e)
                ),
            );
            ui.multiply_opacity(0.4);
        }
        let h3d = (ui.available_height() * 0.36).clamp(200.0, 340.0);
        viewports::show(ui, cx, &mut self.orbit, sim, h3d);
        plot::show(ui, cx, sim, &mut self.show_orthogonality);
        export::buttons(ui, cx, "curves", || export::curves_csv(sim));
        ui.add_space(6.0);
        table::seed_table(ui, sim, self.exaggerate.then_some(self.bits));
        export::buttons(ui, cx, "seed-table", || export::seed_table_csv(sim));
        ui.add_space(6.0);
        table::summary(ui, sim);
    }
}

impl View for DriftView {
    fn key(&self) -> &'static str {
        "drift"
    }

    fn title(&self) -> &'static str {
        "Matrix drift"
    }

    fn frames_simulated(&self) -> u64 {
        self.sim.as_ref().map_or(0, Simulator::frames_done)
    }

    fn hook_state(&self) -> Vec<(&'static str, f64)> {
        let mut v = vec![
            (
                "running",
                f64::from(u8::from(
                    self.speed != Speed::Paused || self.fast_forward.is_some(),
                )),
            ),
            ("exaggerate", f64::from(u8::from(self.exaggerate))),
            ("simRate", self.rate.rate().unwrap_or(0.0)),
            ("scaleX", f64::from(self.params.scale.x)),
            ("scaleY", f64::from(self.params.scale.y)),
            ("scaleZ", f64::from(self.params.scale.z)),
            ("deg", f64::from(self.deg)),
            ("axisX", f64::from(self.params.axis.x)),
            ("axisY", f64::from(self.params.axis.y)),
            ("axisZ", f64::from(self.params.axis.z)),
            ("stale", f64::from(u8::from(self.error.is_some()))),
            ("notes", self.notes.0.len() as f64),
        ];
        if let Some(sim) = &self.sim {
            v.push(("naiveMaxError", sim.result(Strategy::Naive).max_scale_error));
            v.push(("trsMaxError", sim.result(Strategy::Trs).max_scale_error));
        }
        if let Some((start, target)) = self.fast_forward {
            let done = self.frames_simulated().saturating_sub(start) as f64;
            v.push(("fastForward", done / (target - start).max(1) as f64));
        }
        v
    }

    fn params(&self) -> HashParams {
        let mut p = HashParams::default();
        let s = self.params.scale;
        if self.uniform {
            p.push_f32("scale", s.x);
        } else {
            p.push("scale", route::join_f32(&s.to_array()));
        }
        p.push_f32("deg", self.deg);
        p.push("axis", route::join_f32(&self.params.axis.to_array()));
        p.push("source", self.params.source.name());
        p.push("grid", self.grid_log2);
        if self.exaggerate {
            p.push("bits", self.bits);
        }
        p.push("speed", self.speed.key());
        p
    }

    fn apply(&mut self, p: &HashParams) {
        // From the defaults, as a fresh load: keys the link does not have do not keep the
        // values of an earlier link. Only the camera stays.
        *self = Self {
            orbit: self.orbit,
            ..Self::default()
        };
        let mut notes = Notes::default();
        if p.raw("scale").is_some_and(|s| s.contains(',')) {
            if let Some(s) = p.floats_in::<3>("scale", SCALE, &mut notes) {
                self.params.scale = Vec3::from_array(s);
                self.uniform = s[0] == s[1] && s[1] == s[2];
            }
        } else if let Some(s) = p.f32_in("scale", SCALE, &mut notes) {
            self.params.scale = Vec3::splat(s);
            self.uniform = true;
        }
        if let Some(d) = p.f32_in("deg", DEG, &mut notes) {
            self.deg = d;
        }
        if let Some(a) = p.floats_in::<3>("axis", AXIS, &mut notes) {
            self.params.axis = Vec3::from_array(a);
        }
        if let Some(source) = p.get::<RotationSource>("source") {
            self.params.source = source;
        }
        if let Some(g) = p.get::<u32>("grid") {
            self.grid_log2 = g.clamp(*GRID_LOG2.start(), *GRID_LOG2.end());
        }
        if let Some(b) = p.get::<u32>("bits") {
            self.exaggerate = true;
            self.bits = b.clamp(*BITS.start(), *BITS.end());
        }
        if let Some(s) = p
            .raw("speed")
            .and_then(|k| Speed::ALL.into_iter().find(|s| s.key() == k))
        {
            self.speed = s;
        }
        self.notes = notes;
        self.restart();
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut ViewContext<'_>) -> bool {
        if !ui.ctx().egui_wants_keyboard_input() {
            let (space, key_f, key_r) = ui.input(|i| {
                (
                    i.key_pressed(egui::Key::Space),
                    i.key_pressed(egui::Key::F),
                    i.key_pressed(egui::Key::R),
                )
            });
            if space {
                self.speed = if self.speed == Speed::Paused {
                    Speed::Hundred
                } else {
                    Speed::Paused
                };
            }
            if key_f && self.fast_forward.is_none() {
                let now = self.frames_simulated();
                self.fast_forward = Some((now, now + 1_000_000));
            }
            if key_r {
                self.restart();
            }
        }
        self.step(cx);

        let frame = layout::Frame {
            id: "drift",
            width: 310.0,
            about: ABOUT,
        };
        layout::show(
            ui,
            cx,
            self,
            &frame,
            |v, ui, cx| v.controls(ui, cx),
            |v, ui, cx| v.results(ui, cx),
        );
        self.speed != Speed::Paused || self.fast_forward.is_some()
    }
}

/// `1234567` as `1 234 567`.
#[must_use]
pub(crate) fn fmt_int(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(ch);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats() {
        assert_eq!(fmt_int(1_234_567), "1,234,567");
        assert_eq!(fmt_int(12), "12");
        assert_eq!(plot::pow10_label(3.0), "1e3");
        assert_eq!(plot::pow10_label(2.5), "");
    }

    /// A clock that reads 0 or 0.1 ms for chunks of 1 us: the rate is still about right.
    #[test]
    fn the_rate_meter_averages_over_a_coarse_clock() {
        let mut m = RateMeter::default();
        // 100 frames of 1 us each per chunk (100 M frames/s), on a clock of 0.1 ms ticks:
        // one chunk in 100 reads 0.1 ms, the others 0.
        let mut t = 0.0_f64;
        for _ in 0..100_000 {
            let before = (t / 0.1).floor() * 0.1;
            t += 0.001;
            let after = (t / 0.1).floor() * 0.1;
            m.add(100, after - before);
        }
        let rate = m.rate().unwrap_or(0.0);
        assert!((rate / 1e8 - 1.0).abs() < 0.05, "{rate}");
        // Then 10 times slower: within a second the rate follows.
        for _ in 0..100_000 {
            m.add(100, 0.01);
        }
        let rate = m.rate().unwrap_or(0.0);
        assert!((rate / 1e7 - 1.0).abs() < 0.05, "{rate}");
        // Before enough time is measured there is no rate to show.
        let mut m = RateMeter::default();
        m.add(100, 0.0);
        m.add(100, 0.1);
        assert_eq!(m.rate(), None);
    }

    #[test]
    fn hash_round_trip() {
        let mut v = DriftView::default();
        let mut p = HashParams::default();
        p.push("scale", "2");
        p.push("bits", "8");
        p.push("deg", "0.5");
        v.apply(&p);
        assert!(v.exaggerate);
        assert_eq!(v.bits, 8);
        let back = v.params();
        assert_eq!(back.raw("bits"), Some("8"));
        assert_eq!(back.raw("scale"), Some("2"));
        assert_eq!(back.raw("deg"), Some("0.5"));
    }

    /// The default run turns by the seed's 0.02 rad exactly, fresh or reloaded from its own
    /// link (whose `deg=` is the nearest f32 in degrees, which does not convert back to it).
    #[test]
    fn the_default_run_is_the_seeds_and_its_link_keeps_it() {
        let seed = Params::default().angle_per_frame;
        let v = DriftView::default();
        assert_eq!(v.params.angle_per_frame.to_bits(), seed.to_bits());
        let mut again = DriftView::default();
        again.apply(&v.params());
        assert_eq!(again.params.angle_per_frame.to_bits(), seed.to_bits());
        // A changed turn does follow the degrees.
        let mut p = HashParams::default();
        p.push("deg", "0.5");
        again.apply(&p);
        assert_eq!(again.params.angle_per_frame, 0.5_f32.to_radians());
    }

    /// The links: each value ends inside its widget's limits, and the link written
    /// back reloads to the same state and the same link.
    #[test]
    fn hostile_links_land_inside_the_limits_and_round_trip() {
        for hash in [
            "#drift?scale=-5&deg=-1",
            "#drift?scale=1e30&deg=1e30",
            "#drift?scale=1e-30&deg=1e-30",
            "#drift?scale=NaN&deg=inf&axis=-inf,0,1",
            "#drift?scale=2,1e-7,3e38&axis=0,0,0",
            "#drift?scale=0.0573&deg=0.0573&axis=1e-7,2,3",
            "#drift?bits=99&grid=0&speed=7",
        ] {
            let mut v = DriftView::default();
            v.apply(&crate::route::Route::parse(hash).params);
            for c in 0..3 {
                assert!(
                    SCALE.check(v.params.scale[c]).is_ok(),
                    "{hash}: {:?}",
                    v.params.scale
                );
                assert!(AXIS.check(v.params.axis[c]).is_ok(), "{hash}");
            }
            assert!(DEG.check(v.deg).is_ok(), "{hash}: {}", v.deg);
            assert!(
                BITS.contains(&v.bits) && GRID_LOG2.contains(&v.grid_log2),
                "{hash}"
            );
            let link = v.route().format();
            assert!(!link.contains("inf") && !link.contains("NaN"), "{link}");
            let mut w = DriftView::default();
            w.apply(&crate::route::Route::parse(&link).params);
            assert_eq!(w.params, v.params, "{hash} -> {link}");
            assert_eq!(
                (w.deg.to_bits(), w.uniform, w.exaggerate, w.bits),
                (v.deg.to_bits(), v.uniform, v.exaggerate, v.bits)
            );
            let again = w.route().format();
            assert_eq!(again, link);
        }
    }

    #[test]
    fn a_link_on_an_open_view_gives_what_a_fresh_load_gives() {
        let mut open = DriftView::default();
        open.apply(&crate::route::Route::parse("#drift?scale=3&deg=2&bits=8&axis=0,1,0").params);
        open.apply(&crate::route::Route::parse("#drift?deg=1").params);
        let mut fresh = DriftView::default();
        fresh.apply(&crate::route::Route::parse("#drift?deg=1").params);
        assert_eq!(open.params, fresh.params);
        assert_eq!(open.params(), fresh.params());
    }

    #[test]
    fn a_refused_axis_keeps_the_last_results_and_marks_them_stale() {
        let mut v = DriftView::default();
        v.apply(&crate::route::Route::parse("#drift?axis=0,0,0").params);
        assert!(v.error.is_some());
        assert!(v.sim.is_some(), "the last valid results are kept");
        assert_eq!(
            v.hook_state()
                .iter()
                .find(|(k, _)| *k == "stale")
                .map(|x| x.1),
            Some(1.0)
        );
        let link = v.route().format();
        assert!(link.contains("axis=0,0,0"), "{link}");
    }

    #[test]
    fn link_notes_say_what_was_changed() {
        let mut v = DriftView::default();
        v.apply(&crate::route::Route::parse("#drift?scale=-5&deg=NaN").params);
        assert_eq!(v.notes.0.len(), 2, "{:?}", v.notes);
        assert!(
            v.notes.0[0].contains("scale -5 is outside 0.001 to 1000, set to 0.001"),
            "{:?}",
            v.notes
        );
    }
}
