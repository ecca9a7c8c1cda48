//! Which parts of the page still show an older state, and how many of them one frame brings
//! up to date (docs/model.md §9). A change that touches every part at once (a plan committed
//! for a link with thirty-two obstacles: a new picture, new labels, new plots, and a hundred
//! new entries in the controls' lists) would otherwise cost one frame all of it, and the
//! browser's restyling and layout of everything it changed on top. Here the parts are shown in
//! order, and a frame stops once those it showed have taken [`SHOW_BUDGET_MS`]; the rest wait
//! for the next frame. The controls come first, so that a control answers its click or key in
//! the same frame (its value, a panel's focus), then the picture, then what is read beside it.
//! A fast machine shows them all in one frame.

use super::state::Change;

/// A part of the page that shows the state, in the order a frame shows them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// The controls and the learning panel.
    Controls,
    /// The picture: the frame built and sent to the drawing worker.
    Scene,
    /// The labels over the canvas and the legend under it.
    Labels,
    /// The speed and joint-angle plots.
    Plots,
}

impl Part {
    /// Every part, in the order a frame shows them.
    pub const ALL: [Part; 4] = [Part::Controls, Part::Scene, Part::Labels, Part::Plots];
}

/// Once the parts shown in a frame have taken this long (ms), the rest wait for the next
/// frame; a frame always shows at least one.
pub const SHOW_BUDGET_MS: f64 = 4.0;

/// The parts that still show an older state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Due([bool; 4]);

impl Due {
    /// Marks what `change` made stale: everything, or (when only the progress of work under
    /// way changed) the controls, where that progress is shown.
    pub fn note(&mut self, change: Change) {
        match change {
            Change::Nothing => {}
            Change::Progress => self.0[Part::Controls as usize] = true,
            Change::All => self.0 = [true; 4],
        }
    }

    /// Whether every part shows the state.
    pub fn is_empty(&self) -> bool {
        self.0.iter().all(|due| !due)
    }

    /// Whether `part` still shows an older state.
    pub fn contains(&self, part: Part) -> bool {
        self.0[part as usize]
    }

    /// Shows the parts due, in order, with `show`, until those shown have taken
    /// [`SHOW_BUDGET_MS`] on `clock` (ms); returns whether every part now shows the state.
    pub fn show(&mut self, clock: impl Fn() -> f64, mut show: impl FnMut(Part)) -> bool {
        let started = clock();
        let mut shown_one = false;
        for part in Part::ALL {
            if !self.contains(part) {
                continue;
            }
            if shown_one && clock() - started >= SHOW_BUDGET_MS {
                return false;
            }
            show(part);
            self.0[part as usize] = false;
            shown_one = true;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    /// Shows the parts due on a clock that each part shown moves on by `cost` ms; returns the
    /// parts shown and whether the page is then up to date.
    fn frame(due: &mut Due, cost: f64) -> (Vec<Part>, bool) {
        let clock = Cell::new(0.0);
        let mut shown = Vec::new();
        let done = due.show(
            || clock.get(),
            |part| {
                shown.push(part);
                clock.set(clock.get() + cost);
            },
        );
        (shown, done)
    }

    #[test]
    fn a_change_of_everything_is_shown_in_one_frame_when_the_parts_are_cheap() {
        let mut due = Due::default();
        due.note(Change::All);
        assert_eq!(frame(&mut due, 0.5), (Part::ALL.to_vec(), true));
        assert!(due.is_empty());
    }

    #[test]
    fn costly_parts_are_spread_over_frames_controls_first() {
        let mut due = Due::default();
        due.note(Change::All);
        assert_eq!(frame(&mut due, 10.0), (vec![Part::Controls], false));
        assert_eq!(
            frame(&mut due, 3.0),
            (vec![Part::Scene, Part::Labels], false)
        );
        assert!(due.contains(Part::Plots) && !due.contains(Part::Scene));
        assert_eq!(frame(&mut due, 3.0), (vec![Part::Plots], true));
        assert!(due.is_empty());
    }

    #[test]
    fn progress_stales_only_the_controls() {
        let mut due = Due::default();
        due.note(Change::Progress);
        assert_eq!(frame(&mut due, 0.5), (vec![Part::Controls], true));
        due.note(Change::Nothing);
        assert!(due.is_empty());
    }

    #[test]
    fn a_change_during_a_spread_show_stales_every_part_again() {
        let mut due = Due::default();
        due.note(Change::All);
        frame(&mut due, 10.0);
        due.note(Change::All);
        assert_eq!(frame(&mut due, 10.0), (vec![Part::Controls], false));
        assert_eq!(frame(&mut due, 10.0), (vec![Part::Scene], false));
    }
}
