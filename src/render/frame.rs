//! One drawing of the canvas as plain, GPU-ready data: the passes a frame is made of, each with
//! its uniforms and instances already in the layout the shaders read, and a byte encoding of
//! it. The page builds a [`Frame`] on its main thread and hands the bytes to the worker that
//! owns the GPU (docs/model.md §9, the page draws off its main thread), which decodes and draws it,
//! so that the browser's wait for the GPU never falls on the thread that handles input.

use bytemuck::{Pod, Zeroable};

use super::scene::{Primitive, Shape};
use super::{Scene, View};
use crate::model::obstacle::MAX_OBSTACLES;

/// The capsule shader's uniform block (`Globals` in `shaders/capsule.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Globals {
    /// World (cm) to clip space: clip = world · xy + zw.
    pub transform: [f32; 4],
    /// x: physical pixels per cm.
    pub params: [f32; 4],
}

/// One primitive as the capsule shader's vertex stage reads it (`Primitive` in
/// `shaders/capsule.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Instance {
    pub p0: [f32; 2],
    pub p1: [f32; 2],
    /// radius, angle, outline, kind (0 capsule, 1 rectangle)
    pub shape: [f32; 4],
    /// Premultiplied, already encoded for the target's format.
    pub color: [f32; 4],
}

impl Instance {
    /// `primitive` for a target that is sRGB-encoded (`srgb_target`) or plain.
    pub fn new(primitive: &Primitive, srgb_target: bool) -> Self {
        let outline = primitive.outline as f32;
        let (p0, p1, shape) = match primitive.shape {
            Shape::Capsule { a, b, radius } => (a, b, [radius as f32, 0.0, outline, 0.0]),
            Shape::Rect {
                center,
                half,
                angle,
            } => (center, half, [0.0, angle as f32, outline, 1.0]),
        };
        Self {
            p0: p0.as_vec2().to_array(),
            p1: p1.as_vec2().to_array(),
            shape,
            color: primitive.color.for_target(srgb_target),
        }
    }
}

/// The configuration-space shader's uniform block (`Uniforms` in `shaders/cspace.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MapUniforms {
    pub rect: [f32; 4],
    pub ranges: [f32; 4],
    pub hip: [f32; 4],
    pub lengths: [f32; 4],
    pub count: [f32; 4],
    pub free: [f32; 4],
    pub blocked: [f32; 4],
    pub obstacles: [[f32; 4]; 2 * MAX_OBSTACLES],
}

/// Where a pass draws: over the whole target, clipped to a pixel rectangle of it, or into a
/// viewport (a rectangle with a view of its own), each rectangle [x, y, width, height].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    Whole,
    Clip([u32; 4]),
    Viewport([u32; 4]),
}

/// One pass of the capsule shader: what it starts from (a clear to a colour, or what the
/// target holds) and the primitives it draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// The colour to clear to first, encoded for the target; `None` keeps what is there.
    pub clear: Option<[f32; 4]>,
    pub place: Place,
    pub globals: Globals,
    pub instances: Vec<Instance>,
}

impl Batch {
    /// `scene` through `view` at `place`, for a target that is sRGB-encoded or plain; a pass
    /// over the whole target clears it to the scene's background first.
    pub fn new(scene: &Scene, view: &View, place: Place, srgb_target: bool) -> Self {
        Self {
            clear: (place == Place::Whole).then(|| scene.background.for_target(srgb_target)),
            place,
            globals: Globals {
                transform: view.clip_transform(),
                params: [view.scale as f32, 0.0, 0.0, 0.0],
            },
            instances: scene
                .primitives
                .iter()
                .map(|p| Instance::new(p, srgb_target))
                .collect(),
        }
    }
}

/// One pass of a frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Pass {
    Primitives(Batch),
    /// The configuration-space map (Fig. 8), drawn into the rectangle its uniforms name.
    SpaceMap(Box<MapUniforms>),
}

/// A whole drawing of a target of `size` physical pixels: its passes, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub size: [u32; 2],
    pub passes: Vec<Pass>,
}

/// Marks the start of an encoded frame (and its layout's version).
const MAGIC: u32 = 0x5245_4631;
/// The most instances one pass may carry: far more than any scene draws (a frame of them is
/// 48 MB), so that a corrupt length cannot ask for an absurd allocation.
pub const MAX_INSTANCES: usize = 1 << 20;

impl Frame {
    /// The frame as bytes: a header (magic, width, height, pass count), then each pass, its
    /// kind first; numbers little-endian as the GPU wants them.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        put(&mut out, MAGIC);
        put(&mut out, self.size[0]);
        put(&mut out, self.size[1]);
        put(&mut out, self.passes.len() as u32);
        for pass in &self.passes {
            match pass {
                Pass::Primitives(batch) => {
                    put(&mut out, 0);
                    let (kind, rect) = match batch.place {
                        Place::Whole => (0, [0; 4]),
                        Place::Clip(r) => (1, r),
                        Place::Viewport(r) => (2, r),
                    };
                    put(&mut out, kind);
                    rect.iter().for_each(|&v| put(&mut out, v));
                    put(&mut out, u32::from(batch.clear.is_some()));
                    out.extend_from_slice(bytemuck::bytes_of(&batch.clear.unwrap_or_default()));
                    out.extend_from_slice(bytemuck::bytes_of(&batch.globals));
                    put(&mut out, batch.instances.len() as u32);
                    out.extend_from_slice(bytemuck::cast_slice(&batch.instances));
                }
                Pass::SpaceMap(uniforms) => {
                    put(&mut out, 1);
                    out.extend_from_slice(bytemuck::bytes_of(&**uniforms));
                }
            }
        }
        out
    }

    /// Reads a frame back from [`Frame::to_bytes`]; bytes that are not one say what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let mut r = Reader { bytes, at: 0 };
        if r.word()? != MAGIC {
            return Err("not an encoded frame (wrong magic number)".into());
        }
        let size = [r.word()?, r.word()?];
        let count = r.word()? as usize;
        let mut passes = Vec::new();
        for _ in 0..count {
            passes.push(match r.word()? {
                0 => Pass::Primitives(r.batch()?),
                1 => Pass::SpaceMap(Box::new(r.pod()?)),
                kind => return Err(format!("unknown pass kind {kind}")),
            });
        }
        if r.at != bytes.len() {
            return Err(format!("{} bytes left after the frame", bytes.len() - r.at));
        }
        Ok(Self { size, passes })
    }
}

/// Appends `v` to an encoded frame.
fn put(out: &mut Vec<u8>, v: u32) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// Reads an encoded frame from the front.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end =
            end.ok_or_else(|| format!("the frame ends early, at byte {}", self.bytes.len()))?;
        let taken = &self.bytes[self.at..end];
        self.at = end;
        Ok(taken)
    }

    fn word(&mut self) -> Result<u32, String> {
        self.pod()
    }

    fn pod<T: Pod>(&mut self) -> Result<T, String> {
        Ok(bytemuck::pod_read_unaligned(self.take(size_of::<T>())?))
    }

    fn batch(&mut self) -> Result<Batch, String> {
        let kind = self.word()?;
        let rect = [self.word()?, self.word()?, self.word()?, self.word()?];
        let place = match kind {
            0 => Place::Whole,
            1 => Place::Clip(rect),
            2 => Place::Viewport(rect),
            other => return Err(format!("unknown place {other}")),
        };
        let cleared = self.word()? != 0;
        let colour: [f32; 4] = self.pod()?;
        let globals = self.pod()?;
        let count = self.word()? as usize;
        if count > MAX_INSTANCES {
            return Err(format!(
                "{count} instances in one pass (at most {MAX_INSTANCES})"
            ));
        }
        let instances = self
            .take(count * size_of::<Instance>())?
            .chunks_exact(size_of::<Instance>())
            .map(bytemuck::pod_read_unaligned)
            .collect();
        Ok(Batch {
            clear: cleared.then_some(colour),
            place,
            globals,
            instances,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::Color;
    use glam::DVec2;

    fn frame() -> Frame {
        let mut scene = Scene::new(Color::hex(0xf8f6f1));
        scene.line(
            DVec2::new(1.0, 2.0),
            DVec2::new(3.0, 4.0),
            0.5,
            Color::hex(0x2b4c7e),
        );
        scene.rect(
            DVec2::new(5.0, 6.0),
            DVec2::new(2.0, 1.0),
            30.0,
            0.3,
            Color::hex(0xd55e00),
        );
        let view = View {
            size_px: [640, 480],
            scale: 2.5,
            origin_px: DVec2::new(100.0, 400.0),
        };
        let mut map = MapUniforms::zeroed();
        map.count[0] = 1.0;
        map.obstacles[1] = [0.5, 1.5, 2.5, 3.5];
        Frame {
            size: [640, 480],
            passes: vec![
                Pass::Primitives(Batch::new(
                    &Scene::new(scene.background),
                    &view,
                    Place::Whole,
                    false,
                )),
                Pass::Primitives(Batch::new(
                    &scene,
                    &view,
                    Place::Viewport([10, 20, 300, 200]),
                    true,
                )),
                Pass::SpaceMap(Box::new(map)),
                Pass::Primitives(Batch::new(
                    &scene,
                    &view,
                    Place::Clip([0, 0, 64, 48]),
                    false,
                )),
            ],
        }
    }

    #[test]
    fn a_frame_reads_back_as_it_was_written() {
        let frame = frame();
        assert_eq!(Frame::from_bytes(&frame.to_bytes()), Ok(frame));
    }

    #[test]
    fn only_a_pass_over_the_whole_target_clears_it() {
        let passes = frame().passes;
        let clears: Vec<bool> = passes
            .iter()
            .filter_map(|p| match p {
                Pass::Primitives(b) => Some(b.clear.is_some()),
                Pass::SpaceMap(_) => None,
            })
            .collect();
        assert_eq!(clears, [true, false, false]);
    }

    #[test]
    fn every_cut_or_corrupted_frame_is_refused_without_a_panic() {
        let bytes = frame().to_bytes();
        for end in 0..bytes.len() {
            assert!(Frame::from_bytes(&bytes[..end]).is_err(), "cut at {end}");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(Frame::from_bytes(&longer).is_err());
        for at in 0..bytes.len() {
            let mut changed = bytes.clone();
            changed[at] ^= 0xff;
            let _ = Frame::from_bytes(&changed);
        }
        let mut huge = MAGIC.to_le_bytes().to_vec();
        for v in [1u32, 1, 1, 0, 0, 0, 0, 0, 0, 0] {
            huge.extend_from_slice(&v.to_le_bytes());
        }
        huge.extend_from_slice(&[0; 48]);
        huge.extend_from_slice(&u32::MAX.to_le_bytes());
        assert!(
            Frame::from_bytes(&huge)
                .unwrap_err()
                .contains("instances in one pass")
        );
    }
}
