//! Forward kinematics (thesis eq. 1–2, Fig. 2) over random bodies and postures.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use reach::model::{Body, Posture};

fn posture_within(limits: [[f64; 2]; 3]) -> impl Strategy<Value = Posture> {
    let [h, s, e] = limits;
    (h[0]..=h[1], s[0]..=s[1], e[0]..=e[1]).prop_map(|(a, b, c)| Posture([a, b, c]))
}

proptest! {
    #[test]
    fn each_joint_lies_at_its_segment_length_from_the_one_before(
        segments in prop::array::uniform3(1.0..100.0f64),
        hip in prop::array::uniform2(-50.0..50.0f64),
        posture in posture_within(reach::model::body::DEFAULT_LIMITS),
    ) {
        let body = Body::new(segments, reach::model::body::DEFAULT_LIMITS, hip).unwrap();
        let joints = body.joints(&posture);
        prop_assert_eq!(joints.hip(), body.hip());
        for (k, (a, b)) in joints.segments().into_iter().enumerate() {
            prop_assert!(((b - a).length() - segments[k]).abs() < 1e-9);
        }
    }

    #[test]
    fn each_segment_points_along_the_sum_of_the_angles_before_it(
        posture in posture_within(reach::model::body::DEFAULT_LIMITS),
    ) {
        let joints = Body::default().joints(&posture);
        let mut direction = 0.0f64;
        for (k, (a, b)) in joints.segments().into_iter().enumerate() {
            direction += posture.0[k];
            let d = (b - a).normalize();
            let expected = glam::DVec2::from_angle(direction.to_radians());
            prop_assert!((d - expected).length() < 1e-9, "segment {}: {} vs {}", k, d, expected);
        }
    }
}

#[test]
fn forward_kinematics_matches_the_digits_the_browser_test_expects() {
    let tip = Body::default()
        .joints(&Posture([61.25, 247.5, 38.75]))
        .fingertip();
    let expected = glam::DVec2::new(88.63823334844031, 8.360367216095652);
    assert!((tip - expected).length() < 1e-12, "{:?} {:?}", tip.x, tip.y);
}
