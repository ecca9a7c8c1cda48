//! Colours, given in sRGB as a person picks them, converted for the render target's format.

/// An sRGB colour with straight (not premultiplied) alpha, 8 bits per channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color(pub [u8; 4]);

impl Color {
    /// An opaque colour from its sRGB hex code, as in CSS: `Color::hex(0x2b4c7e)`.
    pub const fn hex(rgb: u32) -> Self {
        Self([(rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8, 255])
    }

    /// The colour as CSS writes it: `#rrggbb` when opaque, else `rgba(r, g, b, a)`.
    pub fn css(self) -> String {
        let [r, g, b, a] = self.0;
        if a == 255 {
            format!("#{r:02x}{g:02x}{b:02x}")
        } else {
            format!("rgba({r}, {g}, {b}, {})", f64::from(a) / 255.0)
        }
    }

    /// The colour as the shader must write it into a target of the given kind, premultiplied by
    /// alpha: an sRGB target encodes on write, so it is given linear values; a plain (unorm)
    /// target stores what it is given, so it gets the sRGB values themselves.
    pub fn for_target(self, srgb_target: bool) -> [f32; 4] {
        let alpha = f32::from(self.0[3]) / 255.0;
        let channel = |c: u8| {
            let encoded = f32::from(c) / 255.0;
            let value = if srgb_target {
                srgb_to_linear(encoded)
            } else {
                encoded
            };
            value * alpha
        };
        [
            channel(self.0[0]),
            channel(self.0[1]),
            channel(self.0[2]),
            alpha,
        ]
    }
}

/// The sRGB transfer function's inverse (IEC 61966-2-1).
fn srgb_to_linear(encoded: f32) -> f32 {
    if encoded <= 0.04045 {
        encoded / 12.92
    } else {
        ((encoded + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_splits_the_channels() {
        assert_eq!(Color::hex(0x2b4c7e).0, [0x2b, 0x4c, 0x7e, 255]);
    }

    #[test]
    fn css_writes_hex_codes_and_rgba() {
        assert_eq!(Color::hex(0x2b4c7e).css(), "#2b4c7e");
        assert_eq!(Color([255, 0, 0, 51]).css(), "rgba(255, 0, 0, 0.2)");
    }

    #[test]
    fn srgb_targets_get_linear_values_and_unorm_targets_the_codes() {
        let mid = Color::hex(0x808080);
        let unorm = mid.for_target(false);
        assert!((unorm[0] - 128.0 / 255.0).abs() < 1e-6);
        let linear = mid.for_target(true);
        assert!((linear[0] - 0.2158605).abs() < 1e-4, "{}", linear[0]);
        assert_eq!(Color::hex(0xffffff).for_target(true), [1.0; 4]);
    }

    #[test]
    fn colours_are_premultiplied() {
        let half = Color([255, 0, 0, 51]).for_target(false);
        assert!((half[0] - 0.2).abs() < 1e-6 && (half[3] - 0.2).abs() < 1e-6);
    }
}
