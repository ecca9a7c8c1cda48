//! The results as plain, serialisable data: what `reach plan` prints and the page exports.
//! Angles in degrees, positions in cm, times in ms, speeds in cm/s and degrees/s.

use serde::{Deserialize, Serialize};

use super::body::ContactPoint;
use super::movement::Trajectory;
use super::planning::{Cycle, Status};
use super::task::{Outcome, Task};
use super::{Body, KnowledgeBase};

/// The outcome of `reach plan`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanReport {
    /// `reached`, or `not_within_tolerance` when A was not met in `max_cycles` cycles.
    pub status: String,
    pub target: [f64; 2],
    /// The adopted target posture P̄ (eq. 11 after eq. 12).
    pub target_posture: [f64; 3],
    /// Where the target posture puts the contact point.
    pub contact: [f64; 2],
    /// Its distance from the target.
    pub spatial_error: f64,
    /// Target postures computed (the model's index of planning time).
    pub cycles: u32,
    pub acceptable_distance: f64,
    pub movement_time: f64,
    pub history: Vec<CycleReport>,
    pub trajectory: TrajectoryReport,
    /// Every stored posture's weight g (eq. 10) in the adopted cycle, with `--weights`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weights: Option<Vec<f64>>,
}

/// One feedforward-correction cycle (eq. 12).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CycleReport {
    pub virtual_target: [f64; 2],
    pub posture: [f64; 3],
    pub contact: [f64; 2],
    pub error: f64,
    pub sigma: f64,
}

/// A sampled movement, one array per quantity, all of the same length.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryReport {
    pub t_ms: Vec<f64>,
    pub postures: Vec<[f64; 3]>,
    /// Hip, shoulder, elbow and fingertip at each sample.
    pub joints: Vec<[[f64; 2]; 4]>,
    /// The contact point at each sample.
    pub contact: Vec<[f64; 2]>,
    /// The contact point's speed (cm/s).
    pub contact_speed: Vec<f64>,
    /// Joint angular velocities (degrees/s).
    pub joint_velocity: Vec<[f64; 3]>,
}

impl PlanReport {
    pub fn new(task: &Task, outcome: &Outcome) -> Self {
        let last = outcome.plan.final_cycle();
        Self {
            status: match outcome.plan.status {
                Status::Reached => "reached",
                Status::NotWithinTolerance => "not_within_tolerance",
            }
            .to_owned(),
            target: task.target.to_array(),
            target_posture: last.posture.0,
            contact: last.contact.to_array(),
            spatial_error: last.error,
            cycles: outcome.plan.cycles(),
            acceptable_distance: task.correction.acceptable_distance,
            movement_time: outcome.movement_time,
            history: outcome.plan.history.iter().map(CycleReport::from).collect(),
            trajectory: TrajectoryReport::from(&outcome.trajectory),
            weights: outcome.weights.clone(),
        }
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a report always serialises")
    }
}

impl From<&Cycle> for CycleReport {
    fn from(c: &Cycle) -> Self {
        Self {
            virtual_target: c.virtual_target.to_array(),
            posture: c.posture.0,
            contact: c.contact.to_array(),
            error: c.error,
            sigma: c.sigma,
        }
    }
}

impl From<&Trajectory> for TrajectoryReport {
    fn from(t: &Trajectory) -> Self {
        let s = &t.samples;
        Self {
            t_ms: s.iter().map(|s| s.t_ms).collect(),
            postures: s.iter().map(|s| s.posture.0).collect(),
            joints: s.iter().map(|s| s.joints.0.map(|p| p.to_array())).collect(),
            contact: s.iter().map(|s| s.contact.to_array()).collect(),
            contact_speed: s.iter().map(|s| s.contact_velocity.length()).collect(),
            joint_velocity: s.iter().map(|s| s.joint_velocity).collect(),
        }
    }
}

/// The knowledge base as `reach kb` prints it: each stored posture and where it puts the
/// contact point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct KnowledgeReport {
    pub postures: Vec<[f64; 3]>,
    pub contact: Vec<[f64; 2]>,
}

impl KnowledgeReport {
    pub fn new(body: &Body, knowledge: &KnowledgeBase, contact: &ContactPoint) -> Self {
        let postures = knowledge.postures();
        Self {
            postures: postures.iter().map(|p| p.0).collect(),
            contact: postures
                .iter()
                .map(|p| body.contact(p, contact).to_array())
                .collect(),
        }
    }

    /// One line per stored posture: `index,hip,shoulder,elbow,x,y`, after a header.
    pub fn to_csv(&self) -> String {
        let mut csv = String::from("index,hip,shoulder,elbow,x,y\n");
        for (i, (p, c)) in self.postures.iter().zip(&self.contact).enumerate() {
            csv.push_str(&format!(
                "{i},{},{},{},{},{}\n",
                p[0], p[1], p[2], c[0], c[1]
            ));
        }
        csv
    }
}
