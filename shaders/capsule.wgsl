// The scene's primitives drawn as instanced quads, each shaded by its exact signed distance so
// that edges are anti-aliased over one pixel at any zoom:
// - kind 0, a capsule: the segment p0–p1 thickened by `radius` (a disc when p0 = p1);
// - kind 1, a rectangle: centre p0, half-size p1, turned by `angle` radians.
// With `outline` > 0 only a band of that width inside the edge is drawn (a ring or a frame).
// Works on WebGPU and on WebGL2 (no storage buffers: instances come as vertex attributes).

struct Globals {
    // world (cm) -> clip space: clip = world * transform.xy + transform.zw
    transform: vec4<f32>,
    // x: physical pixels per cm; yzw unused
    params: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

struct Primitive {
    @location(0) p0: vec2<f32>,
    @location(1) p1: vec2<f32>,
    // radius, angle, outline, kind
    @location(2) shape: vec4<f32>,
    // premultiplied, already encoded for the target format
    @location(3) color: vec4<f32>,
};

struct Varyings {
    @builtin(position) position: vec4<f32>,
    @location(0) world: vec2<f32>,
    @location(1) @interpolate(flat) p0: vec2<f32>,
    @location(2) @interpolate(flat) p1: vec2<f32>,
    @location(3) @interpolate(flat) shape: vec4<f32>,
    @location(4) @interpolate(flat) color: vec4<f32>,
};

fn rotate(v: vec2<f32>, angle: f32) -> vec2<f32> {
    let c = cos(angle);
    let s = sin(angle);
    return vec2<f32>(c * v.x - s * v.y, s * v.x + c * v.y);
}

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, primitive: Primitive) -> Varyings {
    // Two triangles covering the shape plus one pixel of anti-aliasing ramp, oriented along it.
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let corner = corners[vertex];
    let pixel = 1.0 / globals.params.x;
    var world: vec2<f32>;
    if primitive.shape.w < 0.5 {
        let margin = primitive.shape.x + pixel;
        let axis = primitive.p1 - primitive.p0;
        let len = length(axis);
        var u = vec2<f32>(1.0, 0.0);
        if len > 0.0 {
            u = axis / len;
        }
        let v = vec2<f32>(-u.y, u.x);
        let middle = (primitive.p0 + primitive.p1) * 0.5;
        world = middle + u * (corner.x * (len * 0.5 + margin)) + v * (corner.y * margin);
    } else {
        let half = primitive.p1 + vec2<f32>(pixel, pixel);
        world = primitive.p0 + rotate(corner * half, primitive.shape.y);
    }

    var out: Varyings;
    out.position = vec4<f32>(world * globals.transform.xy + globals.transform.zw, 0.0, 1.0);
    out.world = world;
    out.p0 = primitive.p0;
    out.p1 = primitive.p1;
    out.shape = primitive.shape;
    out.color = primitive.color;
    return out;
}

/// Signed distance from `p` to the primitive's edge: negative inside.
fn signed_distance(p: vec2<f32>, p0: vec2<f32>, p1: vec2<f32>, shape: vec4<f32>) -> f32 {
    if shape.w < 0.5 {
        let ab = p1 - p0;
        let denom = dot(ab, ab);
        var t = 0.0;
        if denom > 0.0 {
            t = clamp(dot(p - p0, ab) / denom, 0.0, 1.0);
        }
        return length(p - (p0 + ab * t)) - shape.x;
    }
    let local = rotate(p - p0, -shape.y);
    let q = abs(local) - p1;
    return length(max(q, vec2<f32>(0.0, 0.0))) + min(max(q.x, q.y), 0.0);
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let d = signed_distance(in.world, in.p0, in.p1, in.shape);
    let px = globals.params.x;
    var coverage = clamp(0.5 - d * px, 0.0, 1.0);
    let outline = in.shape.z;
    if outline > 0.0 {
        coverage = min(coverage, clamp(0.5 + (d + outline) * px, 0.0, 1.0));
    }
    if coverage <= 0.0 {
        discard;
    }
    return in.color * coverage;
}
