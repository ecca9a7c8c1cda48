//! The `reach` command-line tool. Its subcommands come with the model's planning (issue 3).

fn main() {
    let body = reach::model::Body::default();
    let tip = body.joints(&reach::model::body::DEFAULT_START).fingertip();
    println!(
        "reach: fingertip at the default start posture: ({}, {})",
        tip.x, tip.y
    );
}
