//! The bounds on one plan's work (docs/model.md §9): what a task may ask for so that planning
//! it takes well under a second natively and a few tens of megabytes, whatever the input. A
//! task beyond them is refused, the error saying how far it may go, rather than planned on
//! luck.
//!
//! Two quantities are bounded, each by its worst case, counted before anything is planned:
//! the stored postures' costs computed (every target and via posture blends every stored
//! posture once per correction cycle), and the movements checked against obstacles, each
//! movement against each obstacle. The samples of each movement the search tries are then
//! spread so that the whole search checks at most [`MAX_SEARCH_SAMPLES`] samples.

use super::InputError;
use super::avoidance::{AvoidanceParams, DELAYS, via_stages};
use super::movement::MAX_SAMPLES;

/// The segments of a posture tested against each obstacle: the arm's three and a tool's.
pub const LIMBS: usize = 4;
/// The most stored-posture costs one plan may compute (one posture in one correction cycle
/// of one target or via posture, or one of its limbs, a tool too, tested against one
/// obstacle): about 25 ns each natively when the postures fit in the cache (about 60 ns for
/// 500,000), so that even a plan that used the whole bound would end within a second. The
/// worst plans found take half that (`cargo bench --bench plan -- worst`): 27,529 postures
/// around one obstacle at the default search, and 500,000 postures with no obstacle and a
/// target out of reach (docs/model.md §9).
pub const MAX_POSTURE_COSTS: f64 = 3.7e7;
/// The most (movement, obstacle) pairs the avoidance search may check: enough for the default
/// search among the most obstacles a scenario may hold (2 × (1 + 8 × 10 × 4) movements × 32
/// obstacles = 20,544), with the samples of all of them shared out of [`MAX_SEARCH_SAMPLES`].
pub const MAX_MOVEMENT_CHECKS: usize = 25_000;
/// The most samples, each checked against each obstacle, of all the movements one search
/// tries together.
pub const MAX_SEARCH_SAMPLES: usize = 4_000_000;

/// The most a search can do for `obstacles` obstacles with these settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SearchSize {
    /// Target and via postures planned, each over every stored posture: 1 with no obstacles;
    /// with obstacles, the first blend and the two classes' (Fig. 9, together one blend of
    /// every posture), the other side's class once more, then up to two per via point on
    /// each of the two searches (docs/model.md §7: the other side is searched when the first
    /// fails), for up to [`via_stages`] via points each.
    pub postures: usize,
    /// Movements tried on each of the two searches: the straight one, then every clearance and
    /// delay for each of up to [`via_stages`] via points.
    pub movements: usize,
}

impl SearchSize {
    pub fn new(obstacles: usize, avoidance: &AvoidanceParams) -> Self {
        if obstacles == 0 {
            return Self {
                postures: 1,
                movements: 1,
            };
        }
        let via_points = avoidance.clearances().len() * via_stages(obstacles);
        let delays = avoidance.delay.map_or(DELAYS.len(), |_| 1);
        Self {
            postures: 3 + 4 * via_points,
            movements: 2 * (1 + delays * via_points),
        }
    }

    /// The most samples of each movement the search tries: [`MAX_SEARCH_SAMPLES`] shared
    /// among every (movement, obstacle) pair, and no more than [`MAX_SAMPLES`].
    pub fn samples_per_movement(&self, obstacles: usize) -> usize {
        let pairs = (self.movements * obstacles).max(1);
        (MAX_SEARCH_SAMPLES / pairs).min(MAX_SAMPLES)
    }
}

/// The posture costs one stored posture adds to a plan of `max_cycles` correction cycles among
/// `obstacles` obstacles searched with `avoidance`: its cost in every cycle of every target and
/// via posture the search may plan, and each limb checked against each obstacle.
pub fn costs_per_posture(max_cycles: u32, obstacles: usize, avoidance: &AvoidanceParams) -> f64 {
    let size = SearchSize::new(obstacles, avoidance);
    f64::from(max_cycles) * size.postures as f64 + (LIMBS * obstacles) as f64
}

/// The most stored postures such a plan may have within [`MAX_POSTURE_COSTS`].
pub fn most_postures(max_cycles: u32, obstacles: usize, avoidance: &AvoidanceParams) -> usize {
    (MAX_POSTURE_COSTS / costs_per_posture(max_cycles, obstacles, avoidance)).floor() as usize
}

/// Checks that a task of `postures` stored postures, `max_cycles` correction cycles and
/// `obstacles` obstacles searched with `avoidance` stays within the bounds.
pub fn check(
    postures: usize,
    max_cycles: u32,
    obstacles: usize,
    avoidance: &AvoidanceParams,
) -> Result<(), InputError> {
    let size = SearchSize::new(obstacles, avoidance);
    let per_posture = costs_per_posture(max_cycles, obstacles, avoidance);
    if postures as f64 * per_posture > MAX_POSTURE_COSTS {
        let most = most_postures(max_cycles, obstacles, avoidance);
        return Err(InputError::new(
            "knowledge.count",
            format!(
                "with {max_cycles} correction cycles and up to {} target and via postures to \
                 plan, at most {most} stored postures are allowed (a plan computes at most \
                 {MAX_POSTURE_COSTS:e} posture costs), got {postures}; allow fewer cycles, \
                 fewer clearances or fewer postures",
                size.postures
            ),
        ));
    }
    if size.movements * obstacles > MAX_MOVEMENT_CHECKS {
        return Err(InputError::new(
            "avoidance.clearance_step",
            format!(
                "the search would check up to {} movements against {obstacles} obstacles, \
                 more than {MAX_MOVEMENT_CHECKS} checks in all; take a larger clearance step, \
                 a smaller largest clearance, a fixed delay or fewer obstacles",
                size.movements
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_search_is_well_within_the_bounds() {
        let avoidance = AvoidanceParams::default();
        let size = SearchSize::new(1, &avoidance);
        assert_eq!(
            size,
            SearchSize {
                postures: 67,
                movements: 322
            }
        );
        assert_eq!(size.samples_per_movement(1), MAX_SAMPLES);
        assert!(check(27_529, 20, 1, &avoidance).is_ok());
        assert!(check(27_530, 20, 1, &avoidance).is_err());
        assert!(check(250_000, 20, 0, &avoidance).is_ok());
        assert!(
            check(6_250, 20, 32, &avoidance).is_ok(),
            "the default search among the most obstacles a scenario may hold"
        );
    }

    #[test]
    fn a_search_beyond_the_bounds_is_refused_naming_what_to_change() {
        let wide = AvoidanceParams {
            clearance: 0.0,
            clearance_step: 10.1,
            max_clearance: 1000.0,
            ..AvoidanceParams::default()
        };
        let err = check(3000, 20, 32, &wide).unwrap_err();
        assert_eq!(err.field, "knowledge.count");
        assert!(
            err.problem.contains("at most 1149 stored postures"),
            "{}",
            err.problem
        );
        let err = check(20, 20, 32, &wide).unwrap_err();
        assert_eq!(err.field, "avoidance.clearance_step");
        let fixed = AvoidanceParams {
            delay: Some(0.5),
            ..wide
        };
        assert!(check(20, 20, 24, &fixed).is_ok());
        let size = SearchSize::new(24, &fixed);
        assert!(size.samples_per_movement(24) * size.movements * 24 <= MAX_SEARCH_SAMPLES);
    }
}
