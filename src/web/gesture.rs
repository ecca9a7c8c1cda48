//! Touch on the drawing: one finger drags what it lands on (or pans), as the mouse does; two
//! fingers pinch to zoom about their midpoint and pan as the midpoint moves. Pure data, so
//! that the state's handling of it is tested natively; the shell sends each touch pointer's
//! id and position.

use glam::DVec2;

/// The fingers on the drawing: pointer id and canvas pixel, in the order they came down.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Touches {
    down: Vec<(i32, DVec2)>,
}

/// What a touch does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gesture {
    /// The first finger came down here: press, as a mouse button does.
    Press(DVec2),
    /// The only finger moved here: drag or pan, as the mouse does.
    Drag(DVec2),
    /// A second finger came down: whatever the first was dragging stops.
    Cancel,
    /// Two fingers moved: zoom by `factor` about the new midpoint `at`, and pan so that the
    /// world point under the old midpoint `from` comes under `at`.
    Pinch { factor: f64, from: DVec2, at: DVec2 },
    /// Nothing to do (a third finger, or an unknown one).
    None,
}

impl Touches {
    /// Finger `id` came down at `at`.
    pub fn down(&mut self, id: i32, at: DVec2) -> Gesture {
        self.down.retain(|(i, _)| *i != id);
        self.down.push((id, at));
        match self.down.len() {
            1 => Gesture::Press(at),
            2 => Gesture::Cancel,
            _ => Gesture::None,
        }
    }

    /// Finger `id` moved to `at`.
    pub fn moved(&mut self, id: i32, at: DVec2) -> Gesture {
        let Some(k) = self.down.iter().position(|(i, _)| *i == id) else {
            return Gesture::None;
        };
        let before = self.pair();
        self.down[k].1 = at;
        match (self.down.len(), before, self.pair()) {
            (1, _, _) => Gesture::Drag(at),
            (_, Some([a0, b0]), Some([a1, b1])) if k < 2 => {
                let (was, now) = (a0.distance(b0), a1.distance(b1));
                let factor = if was > 0.0 && now > 0.0 {
                    now / was
                } else {
                    1.0
                };
                Gesture::Pinch {
                    factor,
                    from: a0.midpoint(b0),
                    at: a1.midpoint(b1),
                }
            }
            _ => Gesture::None,
        }
    }

    /// Finger `id` came up (or the browser took it over); how many are still down.
    pub fn up(&mut self, id: i32) -> usize {
        self.down.retain(|(i, _)| *i != id);
        self.down.len()
    }

    /// The first two fingers' positions.
    fn pair(&self) -> Option<[DVec2; 2]> {
        match self.down.as_slice() {
            [(_, a), (_, b), ..] => Some([*a, *b]),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_finger_presses_and_drags() {
        let mut t = Touches::default();
        assert_eq!(
            t.down(7, DVec2::new(10.0, 10.0)),
            Gesture::Press(DVec2::new(10.0, 10.0))
        );
        assert_eq!(
            t.moved(7, DVec2::new(12.0, 9.0)),
            Gesture::Drag(DVec2::new(12.0, 9.0))
        );
        assert_eq!(
            t.moved(8, DVec2::new(0.0, 0.0)),
            Gesture::None,
            "an unknown finger"
        );
        assert_eq!(t.up(7), 0);
    }

    #[test]
    fn two_fingers_spreading_apart_zoom_in_about_their_midpoint() {
        let mut t = Touches::default();
        t.down(1, DVec2::new(100.0, 100.0));
        assert_eq!(t.down(2, DVec2::new(200.0, 100.0)), Gesture::Cancel);
        let Gesture::Pinch { factor, from, at } = t.moved(2, DVec2::new(300.0, 100.0)) else {
            panic!("a pinch");
        };
        assert!((factor - 2.0).abs() < 1e-12);
        assert_eq!(from, DVec2::new(150.0, 100.0));
        assert_eq!(at, DVec2::new(200.0, 100.0));
        assert_eq!(t.up(1), 1);
        assert_eq!(
            t.moved(2, DVec2::new(310.0, 100.0)),
            Gesture::Drag(DVec2::new(310.0, 100.0))
        );
    }

    #[test]
    fn two_fingers_moving_together_pan_without_zooming() {
        let mut t = Touches::default();
        t.down(1, DVec2::new(0.0, 0.0));
        t.down(2, DVec2::new(0.0, 50.0));
        let Gesture::Pinch { factor, from, at } = t.moved(1, DVec2::new(0.0, 0.0)) else {
            panic!("a pinch");
        };
        assert_eq!(factor, 1.0);
        assert_eq!(from, at);
        assert_eq!(
            t.down(3, DVec2::ZERO),
            Gesture::None,
            "a third finger does nothing"
        );
    }
}
