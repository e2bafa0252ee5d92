//! The drift view's exports: the plotted curves and the seed-table comparison as CSV, at full
//! precision (shortest round-trip numbers), for the clipboard or a file.

use core::fmt::Write as _;

use nodrift::drift::{SEED_TABLE, Simulator, Strategy};

use crate::input::format_f64;
use crate::views::ViewContext;
use crate::views::clipboard::{copy_button, download_button};

/// "copy CSV" and "download CSV" for one table; `what` names the widgets and the file.
pub(super) fn buttons(
    ui: &mut egui::Ui,
    cx: &mut ViewContext<'_>,
    what: &str,
    csv: impl Fn() -> String,
) {
    ui.horizontal(|ui| {
        copy_button(ui, cx, &format!("drift:copy-{what}"), "copy CSV", &csv);
        download_button(
            ui,
            cx,
            &format!("drift:download-{what}"),
            &format!("nodrift-drift-{what}.csv"),
            &csv,
        );
    });
}

/// Every strategy's series as plotted: one row per strategy and point, long format (the
/// strategies' points need not fall on the same frames).
pub(super) fn curves_csv(sim: &Simulator) -> String {
    let mut s = String::from("strategy,frame,relative_scale_error,orthogonality_error\n");
    for r in sim.strategy_results() {
        for p in &r.series {
            let _ = writeln!(
                s,
                "{},{},{},{}",
                r.strategy.name(),
                p.frame,
                format_f64(p.scale_error),
                format_f64(p.orthogonality_error)
            );
        }
    }
    s
}

/// The seed's table next to the frames at which each strategy reached each rate (empty:
/// not reached yet).
pub(super) fn seed_table_csv(sim: &Simulator) -> String {
    let strategies = [
        Strategy::Naive,
        Strategy::GramSchmidt,
        Strategy::RotationAndScale,
        Strategy::QuantizedScale,
        Strategy::Trs,
    ];
    let tables = strategies.map(|st| sim.result(st).table());
    let mut s = String::from("rate,seed_frame,seed_time_at_60hz");
    for st in strategies {
        let _ = write!(s, ",{}_frame", st.name());
    }
    s.push('\n');
    for (i, seed) in SEED_TABLE.iter().enumerate() {
        let _ = write!(s, "{},{},{}", format_f64(seed.rate), seed.frame, seed.time);
        for t in &tables {
            s.push(',');
            if let Some(f) = t[i].frame {
                let _ = write!(s, "{f}");
            }
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_curves_csv_holds_every_plotted_point_at_full_precision() {
        let mut sim =
            Simulator::new(nodrift::drift::Params::default()).unwrap_or_else(|e| panic!("{e}"));
        sim.step(5_000);
        let csv = curves_csv(&sim);
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        let points: usize = sim.strategy_results().iter().map(|r| r.series.len()).sum();
        assert_eq!(rows.len(), points);
        // The naive strategy's last point reads back to the same f64 bits.
        let naive = sim.result(Strategy::Naive);
        let last = naive
            .series
            .last()
            .copied()
            .unwrap_or_else(|| panic!("no series"));
        let row = rows
            .iter()
            .rfind(|r| r.starts_with(&format!("{},", Strategy::Naive.name())))
            .unwrap_or_else(|| panic!("no naive row"));
        let cols: Vec<&str> = row.split(',').collect();
        assert_eq!(cols[1], last.frame.to_string());
        assert_eq!(
            cols[2].parse::<f64>().map(f64::to_bits),
            Ok(last.scale_error.to_bits())
        );
        assert!(last.scale_error > 0.0);
    }

    #[test]
    fn the_seed_table_csv_has_the_seed_and_what_each_strategy_reached() {
        let mut sim =
            Simulator::new(nodrift::drift::Params::default()).unwrap_or_else(|e| panic!("{e}"));
        sim.step(1_000);
        let csv = seed_table_csv(&sim);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 1 + SEED_TABLE.len());
        assert_eq!(lines[0].split(',').count(), 8);
        // 1e-5: the seed's frame 202; the naive strategy reached it within 1000 frames, Trs
        // never does.
        let first: Vec<&str> = lines[1].split(',').collect();
        assert_eq!(&first[..3], ["1e-5", "202", "3 s"]);
        let naive = sim.result(Strategy::Naive).table()[0].frame;
        assert_eq!(first[3], naive.map(|f| f.to_string()).unwrap_or_default());
        assert!(naive.is_some());
        assert_eq!(first[7], "");
    }
}
