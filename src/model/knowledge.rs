//! The knowledge base of stored postures (docs/model.md §2): drawn uniformly within the joint ranges
//! by a seeded, portable generator (ChaCha8, whose output is the same on every platform), or
//! given explicitly.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::body::Rotations;
use super::job::Job;
use super::{Body, InputError, Posture};

/// Default number of stored postures m.
pub const DEFAULT_COUNT: usize = 600;
/// Default seed of the generator.
pub const DEFAULT_SEED: u64 = 1;
/// The most stored postures accepted: the knowledge base and a plan's working memory take
/// about 120 bytes a posture, so that a plan stays under 100 MB (docs/model.md §9).
pub const MAX_COUNT: usize = 500_000;

/// Draws postures uniformly within a body's joint ranges, reproducibly from a seed.
#[derive(Clone, Debug)]
pub struct PostureSource {
    rng: ChaCha8Rng,
}

impl PostureSource {
    /// A generator started from `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    /// The next posture: each angle uniform within its joint's range.
    pub fn draw(&mut self, body: &Body) -> Posture {
        let limits = body.limits();
        Posture(std::array::from_fn(|j| {
            let [low, high] = limits[j];
            low + (high - low) * self.rng.random::<f64>()
        }))
    }
}

/// The stored postures P1 … Pm, each with its joints' rotations (see [`Body::joints_from`]).
#[derive(Clone, Debug, PartialEq)]
pub struct KnowledgeBase {
    postures: Vec<Posture>,
    rotations: Vec<Rotations>,
}

impl KnowledgeBase {
    /// `count` postures drawn from `source` (1 ≤ count ≤ [`MAX_COUNT`]).
    pub fn random(
        body: &Body,
        count: usize,
        source: &mut PostureSource,
    ) -> Result<Self, InputError> {
        check_count(count, "knowledge.count")?;
        let mut postures = reserve(count)?;
        postures.extend((0..count).map(|_| source.draw(body)));
        Self::with_rotations(postures)
    }

    /// An explicit list of postures, each within the body's joint ranges.
    pub fn from_postures(body: &Body, postures: Vec<Posture>) -> Result<Self, InputError> {
        check_count(postures.len(), "knowledge.postures")?;
        body.check_postures(&postures, "knowledge.postures")?;
        Self::with_rotations(postures)
    }

    fn with_rotations(postures: Vec<Posture>) -> Result<Self, InputError> {
        let mut rotations = reserve(postures.len())?;
        rotations.extend(postures.iter().map(Posture::rotations));
        Ok(Self {
            postures,
            rotations,
        })
    }

    /// Each stored posture's joint rotations, in order.
    pub fn rotations(&self) -> &[Rotations] {
        &self.rotations
    }

    /// The stored postures, in order.
    pub fn postures(&self) -> &[Posture] {
        &self.postures
    }

    /// The number of stored postures m.
    pub fn len(&self) -> usize {
        self.postures.len()
    }

    /// Always false: a knowledge base holds at least one posture.
    pub fn is_empty(&self) -> bool {
        self.postures.is_empty()
    }

    /// Replaces stored posture `i` (learning, docs/model.md §6).
    pub(crate) fn replace(&mut self, i: usize, posture: Posture) {
        self.postures[i] = posture;
        self.rotations[i] = posture.rotations();
    }
}

/// Stored postures a [`KnowledgeRun`] step draws: a few milliseconds in the page.
pub const BUILD_STEP: usize = 2_000;

/// A random knowledge base built a step at a time ([`Job`]), so that the page builds a large
/// one between frames: the same postures, in the same order, as [`KnowledgeBase::random`].
#[derive(Clone, Debug)]
pub struct KnowledgeRun {
    body: Body,
    count: usize,
    source: PostureSource,
    postures: Vec<Posture>,
    rotations: Vec<Rotations>,
}

impl KnowledgeRun {
    /// The build of `count` postures drawn from `source` (1 ≤ count ≤ [`MAX_COUNT`]).
    pub fn new(body: &Body, count: usize, source: PostureSource) -> Result<Self, InputError> {
        check_count(count, "knowledge.count")?;
        Ok(Self {
            body: body.clone(),
            count,
            source,
            postures: reserve(count)?,
            rotations: reserve(count)?,
        })
    }

    /// The knowledge base, once the run is over (else the postures drawn so far).
    pub fn finish(self) -> KnowledgeBase {
        KnowledgeBase {
            postures: self.postures,
            rotations: self.rotations,
        }
    }
}

impl Job for KnowledgeRun {
    fn step(&mut self) -> bool {
        let n = BUILD_STEP.min(self.count - self.postures.len());
        for _ in 0..n {
            let posture = self.source.draw(&self.body);
            self.postures.push(posture);
            self.rotations.push(posture.rotations());
        }
        self.postures.len() == self.count
    }

    fn progress(&self) -> (usize, usize) {
        (self.postures.len(), self.count)
    }
}

fn check_count(count: usize, field: &str) -> Result<(), InputError> {
    if (1..=MAX_COUNT).contains(&count) {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            format!("a knowledge base holds from 1 to {MAX_COUNT} postures, got {count}"),
        ))
    }
}

/// Room for `count` items, or an error saying that memory ran out.
fn reserve<T>(count: usize) -> Result<Vec<T>, InputError> {
    let mut items = Vec::new();
    items.try_reserve_exact(count).map_err(|_| {
        InputError::new(
            "knowledge.count",
            format!(
                "not enough memory for {count} postures ({} MB); try fewer",
                count * size_of::<T>() / 1_000_000
            ),
        )
    })?;
    Ok(items)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_postures_and_another_seed_others() {
        let body = Body::default();
        let a = KnowledgeBase::random(&body, 50, &mut PostureSource::new(7)).unwrap();
        let b = KnowledgeBase::random(&body, 50, &mut PostureSource::new(7)).unwrap();
        let c = KnowledgeBase::random(&body, 50, &mut PostureSource::new(8)).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, c);
    }

    #[test]
    fn random_postures_fill_the_joint_ranges() {
        let body = Body::default();
        let kb = KnowledgeBase::random(&body, 5000, &mut PostureSource::new(1)).unwrap();
        for (j, [low, high]) in body.limits().into_iter().enumerate() {
            let angles: Vec<f64> = kb.postures().iter().map(|p| p.0[j]).collect();
            let min = angles.iter().copied().fold(f64::INFINITY, f64::min);
            let max = angles.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let mean = angles.iter().sum::<f64>() / angles.len() as f64;
            let span = high - low;
            assert!(min >= low && max <= high);
            assert!(min < low + 0.01 * span && max > high - 0.01 * span);
            assert!(
                (mean - (low + high) / 2.0).abs() < 0.02 * span,
                "joint {j}: mean {mean}"
            );
        }
    }

    #[test]
    fn a_knowledge_base_built_in_steps_is_the_one_built_at_once() {
        let body = Body::default();
        let count = 2 * BUILD_STEP + 17;
        let at_once = KnowledgeBase::random(&body, count, &mut PostureSource::new(3)).unwrap();
        let mut run = KnowledgeRun::new(&body, count, PostureSource::new(3)).unwrap();
        let mut steps = 1;
        while !run.step() {
            steps += 1;
        }
        assert_eq!(steps, 3);
        assert_eq!(run.progress(), (count, count));
        assert_eq!(run.finish(), at_once);
    }

    #[test]
    fn counts_outside_one_to_a_million_are_errors() {
        let body = Body::default();
        let err = KnowledgeBase::random(&body, 0, &mut PostureSource::new(1)).unwrap_err();
        assert_eq!(err.field, "knowledge.count");
        let err = KnowledgeBase::random(&body, MAX_COUNT + 1, &mut PostureSource::new(1));
        assert!(err.unwrap_err().problem.contains("500000"));
    }

    #[test]
    fn explicit_postures_outside_the_ranges_name_their_index() {
        let body = Body::default();
        let postures = vec![Posture([90.0, 180.0, 90.0]), Posture([90.0, 180.0, 200.0])];
        let err = KnowledgeBase::from_postures(&body, postures).unwrap_err();
        assert_eq!(err.field, "knowledge.postures[1][2]");
        assert!(KnowledgeBase::from_postures(&body, vec![]).is_err());
    }
}
