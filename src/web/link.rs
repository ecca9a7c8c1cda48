//! The page's place in its address: the fragment `#s=<scenario>&l=<layers>` that a shared link
//! opens. The scenario is compact JSON with whole numbers written without a decimal point (a
//! link's `90` stays `90`, so a link is never rewritten longer than it came), percent-encoded as
//! `encodeURIComponent` does; the layers are their names, comma-separated (links from before,
//! with a string of 0s and 1s, still open). A fragment longer than [`MAX_LINK_CHARS`] is never
//! written: Chromium refuses addresses over 2 MiB.

use serde::Serialize;

use crate::model::Scenario;
use crate::render::layer::{LAYERS, layer_named};
use crate::render::reach::Layers;

/// The longest fragment the page writes (characters): below Chromium's limit of 2 MiB for a
/// whole address, with room for the rest of it.
pub const MAX_LINK_CHARS: usize = 2_000_000;

/// What a fragment holds.
#[derive(Debug, Default, PartialEq)]
pub struct Fragment {
    /// The scenario's JSON, decoded but not yet read.
    pub scenario: Option<String>,
    pub layers: Option<Layers>,
    /// A problem with the layers' part.
    pub problem: Option<String>,
}

/// Reads `#s=…&l=…` (the leading `#` optional).
pub fn read(hash: &str) -> Fragment {
    let mut fragment = Fragment::default();
    for part in hash
        .trim_start_matches('#')
        .split('&')
        .filter(|p| !p.is_empty())
    {
        let (key, value) = part.split_once('=').unwrap_or((part, ""));
        match key {
            "s" => fragment.scenario = Some(decode_component(value).unwrap_or_default()),
            "l" => match decode_layers(value) {
                Some(layers) => fragment.layers = Some(layers),
                None => {
                    fragment.problem =
                        Some("the link's layers could not be read; showing the usual ones".into())
                }
            },
            _ => {}
        }
    }
    fragment
}

/// The fragment for `scenario` and `layers`, or `None` when it would be longer than
/// [`MAX_LINK_CHARS`].
pub fn write(scenario: &Scenario, layers: &Layers) -> Option<String> {
    let hash = format!(
        "#s={}&l={}",
        encode_component(&scenario_json(scenario)),
        encode_layers(layers)
    );
    (hash.len() <= MAX_LINK_CHARS).then_some(hash)
}

/// The scenario as compact JSON with whole numbers written as integers.
pub fn scenario_json(scenario: &Scenario) -> String {
    let mut out = Vec::new();
    let mut serializer = serde_json::Serializer::with_formatter(&mut out, WholeNumbers);
    scenario
        .serialize(&mut serializer)
        .expect("a scenario always serialises");
    String::from_utf8(out).expect("JSON is UTF-8")
}

/// serde_json's compact formatter, but a whole number (below 2^53) is written as `90`, not
/// `90.0`: both read back as the same `f64`.
struct WholeNumbers;

impl serde_json::ser::Formatter for WholeNumbers {
    fn write_f64<W: ?Sized + std::io::Write>(
        &mut self,
        writer: &mut W,
        value: f64,
    ) -> std::io::Result<()> {
        const EXACT: f64 = 9_007_199_254_740_992.0;
        if value.fract() == 0.0
            && value.abs() < EXACT
            && !(value == 0.0 && value.is_sign_negative())
        {
            write!(writer, "{}", value as i64)
        } else {
            serde_json::ser::CompactFormatter.write_f64(writer, value)
        }
    }
}

/// The layers that are on, by name, comma-separated.
pub fn encode_layers(layers: &Layers) -> String {
    LAYERS
        .iter()
        .filter(|l| (l.get)(layers))
        .map(|l| l.name)
        .collect::<Vec<_>>()
        .join(",")
}

/// The layers named by [`encode_layers`]' string, or by the older string of one 0 or 1 per
/// layer in table order (from a table that may have had fewer layers: those added since are
/// off); `None` if it is neither.
pub fn decode_layers(text: &str) -> Option<Layers> {
    let mut layers = Layers::NONE;
    let flags =
        (1..=LAYERS.len()).contains(&text.len()) && text.chars().all(|c| c == '0' || c == '1');
    if flags {
        for (layer, c) in LAYERS.iter().zip(text.chars()) {
            (layer.set)(&mut layers, c == '1');
        }
        return Some(layers);
    }
    for name in text.split(',').filter(|n| !n.is_empty()) {
        (layer_named(name)?.set)(&mut layers, true);
    }
    Some(layers)
}

/// Percent-encodes as `encodeURIComponent`: every byte but `A–Z a–z 0–9 - _ . ! ~ * ' ( )`.
pub fn encode_component(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for &b in text.as_bytes() {
        if b.is_ascii_alphanumeric() || b"-_.!~*'()".contains(&b) {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Undoes percent-encoding, as `decodeURIComponent`; `None` for a malformed escape or bytes
/// that are not UTF-8.
pub fn decode_component(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_survive_the_link_by_name_and_old_links_still_open() {
        let layers = Layers {
            attempts: true,
            knowledge: false,
            ..Layers::FIRST
        };
        let text = encode_layers(&layers);
        assert!(
            text.starts_with("obstacles,construction,attempts"),
            "{text}"
        );
        assert_eq!(decode_layers(&text), Some(layers));
        let old = Layers {
            attempts: true,
            ghosts: false,
            refinement: false,
            truth: false,
            classes: false,
            within: false,
            scale: false,
            ..Layers::FIRST
        };
        assert_eq!(
            decode_layers("1111100111"),
            Some(old),
            "a link from 10 layers"
        );
        assert_eq!(decode_layers(""), Some(Layers::NONE));
        assert_eq!(decode_layers("knowledge,spaceships"), None);
        assert_eq!(decode_layers("10x"), None);
    }

    #[test]
    fn the_scenario_survives_the_link() {
        let mut scenario = Scenario::default();
        crate::web::interaction::add_obstacle(&mut scenario, true);
        scenario.params.w_d = 0.123456789;
        scenario.target = [-0.0, 1e-300];
        let hash = write(&scenario, &Layers::FIRST).unwrap();
        let fragment = read(&hash);
        assert_eq!(
            Scenario::from_json(fragment.scenario.as_deref().unwrap()).unwrap(),
            scenario
        );
        assert_eq!(fragment.layers, Some(Layers::FIRST));
    }

    #[test]
    fn whole_numbers_stay_whole_so_a_link_is_not_rewritten_longer() {
        let text = r#"{"knowledge":{"postures":[[90,180,90],[61.25,247.5,38.75]]}}"#;
        let json = scenario_json(&Scenario::from_json(text).unwrap());
        assert!(json.contains("[[90,180,90],[61.25,247.5,38.75]]"), "{json}");
        assert!(!json.contains("90.0"), "{json}");
    }

    #[test]
    fn a_link_too_long_for_the_browser_is_not_written() {
        let postures = vec![[61.25, 247.5, 38.75]; MAX_LINK_CHARS / 20];
        let mut scenario = Scenario::default();
        scenario.knowledge.count = None;
        scenario.knowledge.seed = None;
        scenario.knowledge.postures = Some(postures);
        assert_eq!(write(&scenario, &Layers::FIRST), None);
        assert!(write(&Scenario::default(), &Layers::FIRST).unwrap().len() < 2000);
    }

    #[test]
    fn percent_encoding_matches_encode_uri_component() {
        let text = "{\"a\": [1, -2.5e3]} é&=#%";
        let encoded = encode_component(text);
        assert_eq!(
            encoded,
            "%7B%22a%22%3A%20%5B1%2C%20-2.5e3%5D%7D%20%C3%A9%26%3D%23%25"
        );
        assert_eq!(decode_component(&encoded).as_deref(), Some(text));
        assert_eq!(decode_component("%7"), None);
        assert_eq!(decode_component("%FF"), None);
    }
}
