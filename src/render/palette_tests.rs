//! The palette against WCAG 2.1 AA, computed from the colours themselves: every layer and
//! every mark a reader needs at 3:1 over the drawing's background, every text colour at 4.5:1
//! over every surface it is written on (the drawing, the plots, the panels and the page).

use super::Color;
use super::cspace::{BLOCKED, FREE};
use super::layer::LAYERS;
use super::reach::palette;
use super::scene::{BACKGROUND, FINGERTIP, JOINT, LIMB, SCENERY};

/// AA for graphics and for text.
const GRAPHICS: f64 = 3.0;
const TEXT: f64 = 4.5;

fn assert_contrast(name: &str, colour: Color, on: Color, least: f64) {
    let ratio = colour.contrast_on(on);
    assert!(
        ratio >= least,
        "{name} ({}) on {}: {ratio:.2}:1, AA asks {least}:1",
        colour.css(),
        on.css()
    );
}

#[test]
fn every_layer_and_mark_shows_at_aa_contrast_on_the_drawing() {
    for layer in &LAYERS {
        assert_contrast(layer.name, layer.colour, BACKGROUND, GRAPHICS);
    }
    for (name, colour) in [
        ("collision", palette::COLLISION),
        ("start posture", palette::START),
        ("via posture", palette::VIA),
        ("JTO line", palette::JTO),
        ("stored postures below the JTO line", palette::BELOW),
        ("hip angle arc", palette::JOINT_LINES[0]),
        ("elbow angle arc", palette::JOINT_LINES[2]),
        ("first panel's plot line", palette::PANEL_LINES[0]),
        ("second panel's plot line", palette::PANEL_LINES[1]),
        ("third panel's plot line", palette::PANEL_LINES[2]),
        ("focus ring", palette::FOCUS),
        ("fingertip", FINGERTIP),
        ("thigh and shank", SCENERY),
        ("limb", LIMB),
        ("joint", JOINT),
    ] {
        assert_contrast(name, colour, BACKGROUND, GRAPHICS);
    }
    assert_contrast("blocked postures", BLOCKED, FREE, GRAPHICS);
}

#[test]
fn every_text_colour_reads_at_aa_contrast_on_every_surface() {
    let texts = [
        ("ink", JOINT),
        ("muted text and plot labels", palette::MUTED),
        ("errors", palette::ERROR),
        ("hip legend", palette::JOINT_LINES[0]),
        ("shoulder legend", palette::JOINT_LINES[1]),
        ("elbow legend", palette::JOINT_LINES[2]),
        ("links and pressed buttons' fill", LIMB),
    ];
    for surface in [BACKGROUND, palette::PANEL, palette::PAGE] {
        for (name, colour) in texts {
            assert_contrast(name, colour, surface, TEXT);
        }
    }
    assert_contrast("a pressed button's label", Color::hex(0xffffff), LIMB, TEXT);
    assert_contrast("the focus outline", palette::FOCUS, palette::PAGE, GRAPHICS);
}
