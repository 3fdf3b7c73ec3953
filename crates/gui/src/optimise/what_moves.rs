//! The "What moves this?" block under the selected term's bell: the coordinates and grouped
//! moves with most effect on it (per mm, in its unit) and the single moves that bring it to
//! its limits or target alone, from [`super::sensitivity`].

use super::sensitivity::{Goal, Sensitivity, TermSensitivity};
use super::term_name;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_characteristics::display;
use hardpoint_optim::Problem;

/// How many coordinates, grouped moves and single moves are listed.
pub const LISTED: usize = 6;

/// Draws what moves term `k` of `p`, asking `sens` for it.
pub(super) fn what_moves(ui: &mut Ui, sens: &mut Sensitivity, p: &Problem, k: usize) {
    let Some(term) = p.terms.get(k) else {
        return;
    };
    sens.request(ui.ctx(), p, k);
    let name = term_name(term, p.suspension.axle);
    ui.label(RichText::new(format!("What moves {name}?")).strong());
    match sens.result(p, k) {
        None => {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label("computing the sensitivities at the start design…");
            });
        }
        Some(Err(e)) => {
            ui.colored_label(Color32::from_rgb(255, 110, 100), format!("✖ {e}"));
        }
        Some(Ok(s)) => show(ui, s),
    }
}

fn show(ui: &mut Ui, s: &TermSensitivity) {
    let per_mm = format!("{}/mm", s.unit);
    ui.label(
        RichText::new(format!(
            "{} = {} {} at the start design; derivatives per mm of each free coordinate \
             (the suspension's frame)",
            s.label,
            display::fixed(s.value, 4),
            s.unit
        ))
        .small(),
    );
    egui::Grid::new("what-moves-grid")
        .striped(true)
        .num_columns(5)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for h in ["coordinate", &per_mm, "", "moved together", &per_mm] {
                ui.label(RichText::new(h).strong().small());
            }
            ui.end_row();
            for row in 0..LISTED {
                for (list, gap) in [(&s.coordinates, true), (&s.groups, false)] {
                    match list.get(row) {
                        Some(m) => {
                            ui.label(&m.label);
                            ui.label(RichText::new(format!("{:+.4e}", m.per_mm)).monospace());
                        }
                        None => {
                            ui.label("");
                            ui.label("");
                        }
                    }
                    if gap {
                        ui.label("");
                    }
                }
                ui.end_row();
            }
        });
    let goal = match &s.goal {
        Goal::Met => {
            ui.label(RichText::new("it meets its limits and has no target").weak());
            return;
        }
        Goal::IntoLimits { min, max } => format!(
            "into its limits [{}, {}]",
            min.map_or("−∞".into(), |m| m.to_string()),
            max.map_or("∞".into(), |m| m.to_string())
        ),
        Goal::ToTarget(t) => format!("to its target {t}"),
    };
    if s.single.is_empty() {
        ui.label(format!(
            "No single free coordinate or pair brings it {goal} within the bounds."
        ));
        return;
    }
    ui.label(format!(
        "Single moves that bring it {goal} alone (within the bounds, smallest first):"
    ));
    egui::Grid::new("single-moves-grid")
        .striped(true)
        .num_columns(2)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for h in ["move (mm)", &format!("{} after", s.unit)] {
                ui.label(RichText::new(h).strong().small());
            }
            ui.end_row();
            for m in s.single.iter().take(LISTED) {
                ui.label(RichText::new(moves_text(&m.moves)).monospace());
                let after = m.value_after.map_or("—".into(), |v| display::fixed(v, 4));
                ui.label(RichText::new(after).monospace());
                ui.end_row();
            }
        });
}

/// `UCA1.z +0.0479, UCA2.z +0.0479`: each coordinate a move changes, with its move (mm).
pub fn moves_text(moves: &[(String, f64)]) -> String {
    moves
        .iter()
        .map(|(c, d)| format!("{c} {d:+.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}
