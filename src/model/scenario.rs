//! The scenario file (JSON): every field optional, with the defaults of docs/model.md; unknown fields are
//! errors. `reach plan` reads it, the page exports and imports it. The field names are part of
//! the interface: scripts written against them keep working.
//!
//! ```json
//! {
//!   "body": { "segments": [50, 33, 45], "limits": [[30, 110], [120, 360], [0, 150]], "hip": [0, 0] },
//!   "start": [90, 180, 90],
//!   "target": [60, 45],
//!   "contact": { "segment": 2, "fraction": 1.0 },
//!   "knowledge": { "count": 600, "seed": 1 },
//!   "params": { "w_d": 0.79, "expense": [207.2, 135.1, 196.9], "acceptable_distance": 1.14,
//!               "beta": 0.5, "max_cycles": 20, "refine": "instance_generation",
//!               "refine_budget": 300, "movement_time": null, "mode": "covert" },
//!   "obstacles": [ { "circle": { "center": [50, 60], "radius": 8 } },
//!                  { "rect": { "center": [70, 20], "size": [10, 30], "angle": 15 } } ],
//!   "avoidance": { "clearance": 5, "clearance_step": 5, "max_clearance": 40, "delay": null,
//!                  "limb_thickness": 0, "partition_by": "total_cost", "anticipation": true }
//! }
//! ```

use std::sync::Arc;

use glam::DVec2;
use serde::de::IgnoredAny;
use serde::{Deserialize, Serialize};

use super::avoidance::AvoidanceParams;
use super::body::{ContactPoint, DEFAULT_LIMITS, DEFAULT_SEGMENTS, DEFAULT_START, JOINT_COUNT};
use super::cost::{CostParams, DEFAULT_EXPENSE, DEFAULT_W_D};
use super::knowledge::{DEFAULT_COUNT, DEFAULT_SEED, KnowledgeRun, PostureSource};
use super::obstacle::Obstacle;
use super::planning::{
    Correction, DEFAULT_ACCEPTABLE_DISTANCE, DEFAULT_BETA, DEFAULT_MAX_CYCLES,
    DEFAULT_REFINE_BUDGET, Refine,
};
use super::task::{Mode, Task};
use super::{Body, InputError, KnowledgeBase, Posture};

/// The target when a scenario names none (cm): comfortably within reach, in front of the chest.
pub const DEFAULT_TARGET: [f64; 2] = [60.0, 45.0];

/// A whole scenario as written in the file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    pub body: BodySpec,
    /// Start posture (degrees).
    pub start: [f64; JOINT_COUNT],
    /// Target location (cm).
    pub target: [f64; 2],
    pub contact: ContactSpec,
    pub knowledge: KnowledgeSpec,
    pub params: ParamsSpec,
    pub obstacles: Vec<ObstacleSpec>,
    /// `avoidance`: the via-point search's settings (docs/model.md §7): `clearance`,
    /// `clearance_step`, `max_clearance` (cm), `delay` (0 to 1, or null to search),
    /// `limb_thickness` (cm), `partition_by` (`"spatial_error"`, `"travel_cost"` or
    /// `"total_cost"`) and `anticipation` (the via posture planned for the whole reach, eq. 20).
    pub avoidance: AvoidanceParams,
}

impl Default for Scenario {
    fn default() -> Self {
        Self {
            body: BodySpec::default(),
            start: DEFAULT_START.0,
            target: DEFAULT_TARGET,
            contact: ContactSpec::default(),
            knowledge: KnowledgeSpec::default(),
            params: ParamsSpec::default(),
            obstacles: Vec::new(),
            avoidance: AvoidanceParams::default(),
        }
    }
}

/// One entry of `obstacles`: `{"circle": {"center": [x, y], "radius": r}}` or
/// `{"rect": {"center": [x, y], "size": [w, h], "angle": degrees}}` (`angle` defaults to 0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum ObstacleSpec {
    Circle(CircleSpec),
    Rect(RectSpec),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CircleSpec {
    pub center: [f64; 2],
    pub radius: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RectSpec {
    pub center: [f64; 2],
    pub size: [f64; 2],
    #[serde(default)]
    pub angle: f64,
}

impl From<&ObstacleSpec> for Obstacle {
    fn from(spec: &ObstacleSpec) -> Self {
        match spec {
            ObstacleSpec::Circle(c) => Obstacle::Circle {
                center: DVec2::from_array(c.center),
                radius: c.radius,
            },
            ObstacleSpec::Rect(r) => Obstacle::Rect {
                center: DVec2::from_array(r.center),
                size: DVec2::from_array(r.size),
                angle: r.angle,
            },
        }
    }
}

impl From<&Obstacle> for ObstacleSpec {
    fn from(obstacle: &Obstacle) -> Self {
        match *obstacle {
            Obstacle::Circle { center, radius } => ObstacleSpec::Circle(CircleSpec {
                center: center.to_array(),
                radius,
            }),
            Obstacle::Rect {
                center,
                size,
                angle,
            } => ObstacleSpec::Rect(RectSpec {
                center: center.to_array(),
                size: size.to_array(),
                angle,
            }),
        }
    }
}

/// `body`: segment lengths (cm), joint ranges (degrees) and the hip's position (cm).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BodySpec {
    pub segments: [f64; JOINT_COUNT],
    pub limits: [[f64; 2]; JOINT_COUNT],
    pub hip: [f64; 2],
}

impl Default for BodySpec {
    fn default() -> Self {
        Self {
            segments: DEFAULT_SEGMENTS,
            limits: DEFAULT_LIMITS,
            hip: [0.0, 0.0],
        }
    }
}

/// `contact`: absent or `{}` for the fingertip; `{"segment": k, "fraction": f}` for the point
/// `f` of the way along segment `k` (0 torso, 1 upper arm, 2 forearm; `fraction` defaults to 1);
/// `{"tool": length}` for the tip of a hand-held tool extending the forearm.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactSpec {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub segment: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fraction: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tool: Option<f64>,
}

/// `knowledge`: `{"count": m, "seed": s}` for m random postures (defaults 600 and 1), or
/// `{"postures": [[h, s, e], …]}` for an explicit list.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KnowledgeSpec {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub count: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub postures: Option<Vec<[f64; JOINT_COUNT]>>,
}

/// `params`: the cost weights and factors (eq. 4–8), feedforward correction (eq. 12) and the
/// refinement after it (docs/model.md §4), an optional external movement time, and covert or
/// overt correction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ParamsSpec {
    pub w_d: f64,
    pub expense: [f64; JOINT_COUNT],
    pub acceptable_distance: f64,
    pub beta: f64,
    pub max_cycles: u32,
    /// `"instance_generation"` (Reach's refinement) or `"none"` (eq. 12 as printed).
    pub refine: Refine,
    /// The most postures instance generation generates for one blend (1 to 100 000).
    pub refine_budget: u32,
    pub movement_time: Option<f64>,
    /// `"covert"` or `"overt"`.
    pub mode: Mode,
}

impl Default for ParamsSpec {
    fn default() -> Self {
        Self {
            w_d: DEFAULT_W_D,
            expense: DEFAULT_EXPENSE,
            acceptable_distance: DEFAULT_ACCEPTABLE_DISTANCE,
            beta: DEFAULT_BETA,
            max_cycles: DEFAULT_MAX_CYCLES,
            refine: Refine::InstanceGeneration,
            refine_budget: DEFAULT_REFINE_BUDGET,
            movement_time: None,
            mode: Mode::Covert,
        }
    }
}

impl Scenario {
    /// Reads a scenario from JSON text; the error names the field (e.g. `params.w_d`). Every
    /// part written as an object in the file must be one: serde would also read an array into
    /// a struct, field by field in order, so that `[{}, [90, 180, 90], [70, 20]]` would be a
    /// scenario; such an array is refused, naming the part.
    pub fn from_json(text: &str) -> Result<Self, InputError> {
        let mut deserializer = serde_json::Deserializer::from_str(text);
        let scenario = serde_path_to_error::deserialize(&mut deserializer).map_err(|e| {
            let path = e.path().to_string();
            let field = if path == "." || path == "?" {
                "scenario".to_owned()
            } else {
                path
            };
            InputError::new(field, e.into_inner().to_string())
        })?;
        objects_where_expected(text)?;
        Ok(scenario)
    }

    /// The scenario as pretty JSON, in the same format [`Scenario::from_json`] reads.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a scenario always serialises")
    }

    /// The checked task this scenario describes.
    pub fn to_task(&self) -> Result<Task, InputError> {
        self.to_task_cached(&mut KnowledgeCache::default())
    }

    /// The checked task, reusing the knowledge base in `cache` when this scenario describes
    /// the same one (same `knowledge` and joint ranges), and keeping the new one there.
    pub fn to_task_cached(&self, cache: &mut KnowledgeCache) -> Result<Task, InputError> {
        let body = Body::new(self.body.segments, self.body.limits, self.body.hip)?;
        let contact = self.contact.to_contact()?;
        let key = knowledge_key(self);
        let knowledge = match &cache.stored {
            Some((stored_key, knowledge)) if *stored_key == key => Arc::clone(knowledge),
            _ => {
                let knowledge = Arc::new(self.knowledge.build(&body)?);
                cache.stored = Some((key, Arc::clone(&knowledge)));
                knowledge
            }
        };
        let p = &self.params;
        let task = Task {
            start: Posture(self.start),
            target: DVec2::from_array(self.target),
            contact,
            knowledge,
            params: CostParams {
                w_d: p.w_d,
                expense: p.expense,
                movement_time: p.movement_time,
            },
            correction: Correction {
                acceptable_distance: p.acceptable_distance,
                beta: p.beta,
                max_cycles: p.max_cycles,
                refine: p.refine,
                refine_budget: p.refine_budget,
            },
            mode: p.mode,
            obstacles: self.obstacles.iter().map(Obstacle::from).collect(),
            avoidance: self.avoidance,
            body,
        };
        task.validate()?;
        Ok(task)
    }
}

/// What kind of JSON value a part of a scenario is, read without keeping the value (a
/// knowledge base of explicit postures can be megabytes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Object,
    Other(&'static str),
}

impl<'de> Deserialize<'de> for Kind {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(KindVisitor)
    }
}

struct KindVisitor;

impl<'de> serde::de::Visitor<'de> for KindVisitor {
    type Value = Kind;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Kind, A::Error> {
        while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
        Ok(Kind::Object)
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Kind, A::Error> {
        while seq.next_element::<IgnoredAny>()?.is_some() {}
        Ok(Kind::Other("an array"))
    }

    fn visit_bool<E>(self, _: bool) -> Result<Kind, E> {
        Ok(Kind::Other("a boolean"))
    }

    fn visit_i64<E>(self, _: i64) -> Result<Kind, E> {
        Ok(Kind::Other("a number"))
    }

    fn visit_u64<E>(self, _: u64) -> Result<Kind, E> {
        Ok(Kind::Other("a number"))
    }

    fn visit_f64<E>(self, _: f64) -> Result<Kind, E> {
        Ok(Kind::Other("a number"))
    }

    fn visit_str<E>(self, _: &str) -> Result<Kind, E> {
        Ok(Kind::Other("a string"))
    }

    fn visit_unit<E>(self) -> Result<Kind, E> {
        Ok(Kind::Other("null"))
    }
}

/// The kinds of the parts of a scenario that are objects: its sections, each obstacle's
/// shape. Read only after the scenario itself was, so the other keys, which serde skips
/// unread, are known ones.
#[derive(Deserialize)]
struct Shape {
    body: Option<Kind>,
    contact: Option<Kind>,
    knowledge: Option<Kind>,
    params: Option<Kind>,
    avoidance: Option<Kind>,
    obstacles: Option<Vec<std::collections::BTreeMap<String, Kind>>>,
}

/// Checks that the scenario `text`, already read as a [`Scenario`], is an object, and so are
/// its sections and each obstacle's shape.
fn objects_where_expected(text: &str) -> Result<(), InputError> {
    let object = |kind: Option<Kind>, field: &str| match kind {
        Some(Kind::Other(what)) => Err(InputError::new(
            field,
            format!("must be an object {{\"name\": value, …}}, got {what}"),
        )),
        _ => Ok(()),
    };
    let unreadable = |e: serde_json::Error| InputError::new("scenario", e.to_string());
    object(
        Some(serde_json::from_str(text).map_err(unreadable)?),
        "scenario",
    )?;
    let shape: Shape = serde_json::from_str(text).map_err(unreadable)?;
    for (kind, section) in [
        (shape.body, "body"),
        (shape.contact, "contact"),
        (shape.knowledge, "knowledge"),
        (shape.params, "params"),
        (shape.avoidance, "avoidance"),
    ] {
        object(kind, section)?;
    }
    for (i, obstacle) in shape.obstacles.into_iter().flatten().enumerate() {
        for (name, kind) in obstacle {
            object(Some(kind), &format!("obstacles[{i}].{name}"))?;
        }
    }
    Ok(())
}

/// What a knowledge base is built from: its description and the joint ranges.
type KnowledgeKey = (KnowledgeSpec, [[f64; 2]; JOINT_COUNT]);

/// The last knowledge base built, kept for scenarios that describe it again.
#[derive(Clone, Debug, Default)]
pub struct KnowledgeCache {
    stored: Option<(KnowledgeKey, Arc<KnowledgeBase>)>,
}

impl KnowledgeCache {
    /// The build, a step at a time, of `scenario`'s knowledge base when it is a random one of
    /// more than `over` postures that is not the one kept; `None` when [`Scenario::to_task_cached`]
    /// may build it at once. Errors are those the scenario's body and count would give there.
    pub fn stepped_build(
        &self,
        scenario: &Scenario,
        over: usize,
    ) -> Result<Option<KnowledgeRun>, InputError> {
        let spec = &scenario.knowledge;
        let count = spec.count.unwrap_or(DEFAULT_COUNT);
        let kept = matches!(&self.stored, Some((key, _)) if *key == knowledge_key(scenario));
        if spec.postures.is_some() || count <= over || kept {
            return Ok(None);
        }
        let body = Body::new(
            scenario.body.segments,
            scenario.body.limits,
            scenario.body.hip,
        )?;
        let source = PostureSource::new(spec.seed.unwrap_or(DEFAULT_SEED));
        KnowledgeRun::new(&body, count, source).map(Some)
    }

    /// Keeps `knowledge`, built (by [`Self::stepped_build`]'s run) for `scenario`.
    pub fn keep(&mut self, scenario: &Scenario, knowledge: KnowledgeBase) {
        self.stored = Some((knowledge_key(scenario), Arc::new(knowledge)));
    }
}

/// What a knowledge base is kept under: its description and the joint ranges it is drawn in.
fn knowledge_key(scenario: &Scenario) -> KnowledgeKey {
    (scenario.knowledge.clone(), scenario.body.limits)
}

impl ContactSpec {
    fn to_contact(&self) -> Result<ContactPoint, InputError> {
        match (self.segment, self.fraction, self.tool) {
            (None, None, None) => Ok(ContactPoint::Fingertip),
            (None, None, Some(length)) => Ok(ContactPoint::Tool { length }),
            (Some(segment), fraction, None) => Ok(ContactPoint::OnSegment {
                segment,
                fraction: fraction.unwrap_or(1.0),
            }),
            (None, Some(_), None) => Err(InputError::new(
                "contact.fraction",
                "a fraction needs the segment it lies on: add \"segment\": 0, 1 or 2",
            )),
            _ => Err(InputError::new(
                "contact.tool",
                "give either a point on a segment or a tool, not both",
            )),
        }
    }
}

impl KnowledgeSpec {
    fn build(&self, body: &Body) -> Result<KnowledgeBase, InputError> {
        match &self.postures {
            Some(_) if self.count.is_some() || self.seed.is_some() => Err(InputError::new(
                "knowledge",
                "give either \"count\" and \"seed\" or \"postures\", not both",
            )),
            Some(list) => {
                KnowledgeBase::from_postures(body, list.iter().map(|&p| Posture(p)).collect())
            }
            None => KnowledgeBase::random(
                body,
                self.count.unwrap_or(DEFAULT_COUNT),
                &mut PostureSource::new(self.seed.unwrap_or(DEFAULT_SEED)),
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_file_is_the_default_scenario() {
        assert_eq!(Scenario::from_json("{}").unwrap(), Scenario::default());
        let task = Scenario::default().to_task().unwrap();
        assert_eq!(task.knowledge.len(), DEFAULT_COUNT);
        assert_eq!(task.start, DEFAULT_START);
    }

    #[test]
    fn the_cache_keeps_the_knowledge_base_while_only_other_fields_change() {
        let mut cache = KnowledgeCache::default();
        let mut scenario = Scenario::default();
        let first = scenario.to_task_cached(&mut cache).unwrap();
        scenario.target = [70.0, 20.0];
        let second = scenario.to_task_cached(&mut cache).unwrap();
        assert!(Arc::ptr_eq(&first.knowledge, &second.knowledge));
        scenario.knowledge.seed = Some(2);
        let third = scenario.to_task_cached(&mut cache).unwrap();
        assert!(!Arc::ptr_eq(&first.knowledge, &third.knowledge));
        assert_ne!(*first.knowledge, *third.knowledge);
    }

    #[test]
    fn exported_json_reads_back_the_same() {
        let mut scenario = Scenario::default();
        scenario.params.mode = Mode::Overt;
        scenario.params.movement_time = Some(900.0);
        scenario.contact.tool = Some(12.5);
        scenario.params.refine = Refine::None;
        scenario.params.refine_budget = 50;
        assert_eq!(Scenario::from_json(&scenario.to_json()).unwrap(), scenario);
        let task = scenario.to_task().unwrap();
        assert_eq!(
            (task.correction.refine, task.correction.refine_budget),
            (Refine::None, 50)
        );
    }

    #[test]
    fn errors_name_the_field_by_its_path() {
        let field = |text: &str| Scenario::from_json(text).unwrap_err().field;
        assert_eq!(field(r#"{"params": {"w_d": "high"}}"#), "params.w_d");
        assert_eq!(
            field(r#"{"body": {"segments": [50, 33]}}"#),
            "body.segments"
        );
        assert_eq!(field(r#"{"params": {"wd": 0.5}}"#), "params.wd");
        assert_eq!(field(r#"{"obstacle": 1}"#), "obstacle");
        assert_eq!(field("3"), "scenario");
        assert_eq!(
            field(r#"{"params": {"refine": "annealing"}}"#),
            "params.refine"
        );
        assert_eq!(field("[]"), "scenario");
        assert_eq!(field("[{}, [90, 180, 90], [70, 20]]"), "scenario");
        assert_eq!(field(r#"{"params": [0.5]}"#), "params");
        assert_eq!(field(r#"{"contact": [2, 0.5]}"#), "contact");
        assert_eq!(field(r#"{"body": [[50, 33, 45]]}"#), "body");
        assert_eq!(field(r#"{"avoidance": [5]}"#), "avoidance");
        assert_eq!(field(r#"{"knowledge": [600]}"#), "knowledge");
        assert_eq!(
            field(r#"{"obstacles": [{"circle": [[50, 60], 8]}]}"#),
            "obstacles[0].circle"
        );
        let err = Scenario::from_json("[]").unwrap_err();
        assert!(err.problem.contains("got an array"), "{}", err.problem);
        assert_eq!(field("{not json"), "scenario");
        let err = Scenario::from_json(r#"{"params": {"wd": 0.5}}"#).unwrap_err();
        assert!(
            err.problem.contains("unknown field `wd`"),
            "{}",
            err.problem
        );
    }

    #[test]
    fn out_of_range_values_name_the_field_when_the_task_is_built() {
        let field = |text: &str| {
            Scenario::from_json(text)
                .unwrap()
                .to_task()
                .unwrap_err()
                .field
        };
        assert_eq!(
            field(r#"{"body": {"segments": [50, -33, 45]}}"#),
            "body.segments[1]"
        );
        assert_eq!(field(r#"{"start": [90, 400, 90]}"#), "start[1]");
        assert_eq!(field(r#"{"params": {"w_d": 1.2}}"#), "params.w_d");
        assert_eq!(field(r#"{"knowledge": {"count": 0}}"#), "knowledge.count");
        assert_eq!(
            field(r#"{"knowledge": {"postures": [[90, 180, 200]]}}"#),
            "knowledge.postures[0][2]"
        );
        assert_eq!(
            field(r#"{"knowledge": {"postures": [[90, 180, 90]], "count": 5}}"#),
            "knowledge"
        );
        assert_eq!(field(r#"{"contact": {"segment": 4}}"#), "contact.segment");
        assert_eq!(
            field(r#"{"params": {"max_cycles": 0}}"#),
            "params.max_cycles"
        );
        assert_eq!(field(r#"{"target": [1e9, 0]}"#), "target");
        assert_eq!(
            field(r#"{"params": {"refine_budget": 0}}"#),
            "params.refine_budget"
        );
    }
}
