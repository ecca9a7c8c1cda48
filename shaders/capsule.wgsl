// Capsules (thick round-capped segments and discs) drawn as instanced quads, each shaded by its
// exact distance to the segment so that edges are anti-aliased over one pixel at any zoom.
// Works on WebGPU and on WebGL2 (no storage buffers: instances come as vertex attributes).

struct Globals {
    // world (cm) -> clip space: clip = world * transform.xy + transform.zw
    transform: vec4<f32>,
    // x: physical pixels per cm; yzw unused
    params: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

struct Capsule {
    @location(0) a: vec2<f32>,
    @location(1) b: vec2<f32>,
    @location(2) radius: f32,
    // premultiplied, already encoded for the target format
    @location(3) color: vec4<f32>,
};

struct Varyings {
    @builtin(position) position: vec4<f32>,
    @location(0) world: vec2<f32>,
    @location(1) @interpolate(flat) a: vec2<f32>,
    @location(2) @interpolate(flat) b: vec2<f32>,
    @location(3) @interpolate(flat) radius: f32,
    @location(4) @interpolate(flat) color: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, capsule: Capsule) -> Varyings {
    // Two triangles covering the capsule plus one pixel of anti-aliasing ramp, oriented along it.
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(0.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    let corner = corners[vertex];
    let margin = capsule.radius + 1.0 / globals.params.x;
    let axis = capsule.b - capsule.a;
    let len = length(axis);
    var u = vec2<f32>(1.0, 0.0);
    if len > 0.0 {
        u = axis / len;
    }
    let v = vec2<f32>(-u.y, u.x);
    let along = mix(capsule.a - u * margin, capsule.b + u * margin, corner.x);
    let world = along + v * (margin * corner.y);

    var out: Varyings;
    out.position = vec4<f32>(world * globals.transform.xy + globals.transform.zw, 0.0, 1.0);
    out.world = world;
    out.a = capsule.a;
    out.b = capsule.b;
    out.radius = capsule.radius;
    out.color = capsule.color;
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let ab = in.b - in.a;
    let denom = dot(ab, ab);
    var t = 0.0;
    if denom > 0.0 {
        t = clamp(dot(in.world - in.a, ab) / denom, 0.0, 1.0);
    }
    let distance = length(in.world - (in.a + ab * t));
    let coverage = clamp((in.radius - distance) * globals.params.x + 0.5, 0.0, 1.0);
    if coverage <= 0.0 {
        discard;
    }
    return in.color * coverage;
}
