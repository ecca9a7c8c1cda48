//! When the page sends its drawing worker the next frame (docs/model.md §9): at once when the
//! worker is idle and rested; while it draws, only the newest frame made meanwhile is kept; and
//! after each frame drawn the worker rests twice as long as the frame took. A slow GPU (one
//! emulated on the CPU) then shows fewer frames and leaves the page's thread most of the
//! machine; a fast one rests a millisecond or two, unseen within a display's frame.

/// How long the worker rests after a frame, in times the frame took.
pub const REST: f64 = 2.0;

/// The frames on their way to the worker (`F`: a frame as sent), on a clock in milliseconds.
#[derive(Debug)]
pub struct Pacing<F> {
    /// Frames sent and not yet drawn.
    in_flight: u32,
    /// The newest frame made while the worker was busy or resting.
    waiting: Option<F>,
    /// When the last frame was sent, and until when the worker rests after drawing it.
    sent_at: f64,
    rest_until: f64,
}

impl<F> Default for Pacing<F> {
    fn default() -> Self {
        Self {
            in_flight: 0,
            waiting: None,
            sent_at: 0.0,
            rest_until: f64::NEG_INFINITY,
        }
    }
}

impl<F> Pacing<F> {
    /// Keeps `frame` to send, in place of any frame waiting.
    pub fn hold(&mut self, frame: F) {
        self.waiting = Some(frame);
    }

    /// Keeps `frame` to send unless a newer one is already waiting (a frame sent again).
    pub fn hold_unless_newer(&mut self, frame: F) {
        self.waiting.get_or_insert(frame);
    }

    /// The frame to send at `now`, if one waits and the worker is idle and rested.
    pub fn due(&mut self, now: f64) -> Option<F> {
        if self.in_flight == 0 && now >= self.rest_until {
            self.waiting.take()
        } else {
            None
        }
    }

    /// The frame waiting, whatever the worker is doing (a frame asked for must not wait).
    pub fn take(&mut self) -> Option<F> {
        self.waiting.take()
    }

    /// Counts a frame sent at `now`.
    pub fn sent(&mut self, now: f64) {
        self.in_flight += 1;
        self.sent_at = now;
    }

    /// Counts a frame drawn at `now`: the worker rests [`REST`] times as long as it took.
    pub fn drawn(&mut self, now: f64) {
        self.in_flight = self.in_flight.saturating_sub(1);
        self.rest_until = now + REST * (now - self.sent_at).max(0.0);
    }

    /// Whether every frame made has been drawn (the canvas shows the newest).
    pub fn idle(&self) -> bool {
        self.in_flight == 0 && self.waiting.is_none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_made_while_the_worker_is_idle_is_sent_at_once() {
        let mut pacing = Pacing::default();
        pacing.hold(1);
        assert_eq!(pacing.due(0.0), Some(1));
        pacing.sent(0.0);
        assert!(!pacing.idle());
        pacing.drawn(1.0);
        assert!(pacing.idle());
    }

    #[test]
    fn while_the_worker_draws_only_the_newest_frame_waits() {
        let mut pacing = Pacing::default();
        pacing.hold(1);
        let first = pacing.due(0.0).unwrap();
        pacing.sent(0.0);
        for frame in 2..=5 {
            pacing.hold(frame);
            assert_eq!(
                pacing.due(f64::from(frame)),
                None,
                "the worker is drawing {first}"
            );
        }
        pacing.drawn(10.0);
        assert!(!pacing.idle(), "frame 5 is still to draw");
        assert_eq!(pacing.due(30.0), Some(5));
    }

    #[test]
    fn after_a_frame_the_worker_rests_twice_as_long_as_it_took() {
        let mut pacing = Pacing::default();
        pacing.hold(1);
        pacing.due(100.0).unwrap();
        pacing.sent(100.0);
        pacing.hold(2);
        pacing.drawn(140.0);
        assert_eq!(pacing.due(219.0), None, "resting until 220");
        assert_eq!(pacing.due(220.0), Some(2));
    }

    #[test]
    fn a_frame_sent_again_gives_way_to_a_newer_one() {
        let mut pacing = Pacing::default();
        pacing.hold_unless_newer(1);
        assert_eq!(
            pacing.take(),
            Some(1),
            "nothing newer: the old frame is sent again"
        );
        pacing.hold(2);
        pacing.hold_unless_newer(1);
        assert_eq!(
            pacing.take(),
            Some(2),
            "the newer frame is sent, not the old"
        );
    }

    #[test]
    fn a_frame_asked_for_is_taken_whatever_the_worker_does() {
        let mut pacing = Pacing::default();
        pacing.sent(0.0);
        pacing.hold(7);
        assert_eq!(pacing.due(1.0), None);
        assert_eq!(pacing.take(), Some(7));
        assert_eq!(pacing.take(), None);
    }
}
