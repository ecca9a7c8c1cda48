// The configuration-space map (thesis Fig. 8): each fragment is one shoulder × elbow posture at
// the hip angle given, shaded where some segment of the body (torso, upper arm, forearm, a tool)
// would touch an obstacle. The same geometry as the model's collision test (src/model/obstacle.rs):
// segments thickened by the limb radius against solid circles and rotated rectangles. WebGL2
// compatible: everything comes in one uniform block.

const MAX_OBSTACLES: u32 = 32u;

struct Space {
    // the map's rectangle in clip space: x0, y0, x1, y1
    rect: vec4<f32>,
    // shoulder range and elbow range (degrees): low, high, low, high
    ranges: vec4<f32>,
    // hip x, hip y (cm), hip angle θ1 (degrees), limb radius (cm)
    hip: vec4<f32>,
    // torso, upper arm, forearm + hand, tool (cm)
    lengths: vec4<f32>,
    // x: the number of obstacles
    count: vec4<f32>,
    free: vec4<f32>,
    blocked: vec4<f32>,
    // two entries per obstacle: (kind 0 circle / 1 rectangle, centre x, centre y, radius or
    // half width), (half height, angle in radians, unused, unused)
    obstacles: array<vec4<f32>, 64>,
};

@group(0) @binding(0) var<uniform> space: Space;

struct Varyings {
    @builtin(position) position: vec4<f32>,
    // (shoulder, elbow) in degrees
    @location(0) angles: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32) -> Varyings {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 0.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    let c = corners[vertex];
    var out: Varyings;
    out.position = vec4<f32>(mix(space.rect.xy, space.rect.zw, c), 0.0, 1.0);
    out.angles = vec2<f32>(mix(space.ranges.x, space.ranges.y, c.x), mix(space.ranges.z, space.ranges.w, c.y));
    return out;
}

fn direction(degrees: f32) -> vec2<f32> {
    let r = radians(degrees);
    return vec2<f32>(cos(r), sin(r));
}

fn point_to_segment(p: vec2<f32>, a: vec2<f32>, b: vec2<f32>) -> f32 {
    let ab = b - a;
    let d = dot(ab, ab);
    var t = 0.0;
    if d > 0.0 {
        t = clamp(dot(p - a, ab) / d, 0.0, 1.0);
    }
    return length(p - (a + ab * t));
}

// Distance from the segment a–b to the axis-aligned box of half-size `half` at the origin:
// 0 if they meet (Liang–Barsky clipping), else the least distance between an end and the box
// or a corner and the segment.
fn segment_to_box(a: vec2<f32>, b: vec2<f32>, half: vec2<f32>) -> f32 {
    let d = b - a;
    var t0 = 0.0;
    var t1 = 1.0;
    var meets = true;
    for (var axis = 0; axis < 2; axis++) {
        let p = a[axis];
        let q = d[axis];
        let h = half[axis];
        if abs(q) < 1e-12 {
            if abs(p) > h {
                meets = false;
            }
        } else {
            var ta = (-h - p) / q;
            var tb = (h - p) / q;
            if ta > tb {
                let s = ta;
                ta = tb;
                tb = s;
            }
            t0 = max(t0, ta);
            t1 = min(t1, tb);
        }
    }
    if meets && t0 <= t1 {
        return 0.0;
    }
    let outside_a = length(max(abs(a) - half, vec2<f32>(0.0, 0.0)));
    let outside_b = length(max(abs(b) - half, vec2<f32>(0.0, 0.0)));
    var best = min(outside_a, outside_b);
    best = min(best, point_to_segment(vec2<f32>(half.x, half.y), a, b));
    best = min(best, point_to_segment(vec2<f32>(-half.x, half.y), a, b));
    best = min(best, point_to_segment(vec2<f32>(half.x, -half.y), a, b));
    best = min(best, point_to_segment(vec2<f32>(-half.x, -half.y), a, b));
    return best;
}

fn touches(a: vec2<f32>, b: vec2<f32>) -> bool {
    let n = u32(space.count.x);
    for (var i = 0u; i < min(n, MAX_OBSTACLES); i++) {
        let o = space.obstacles[2u * i];
        let r = space.obstacles[2u * i + 1u];
        let centre = o.yz;
        var gap: f32;
        if o.x < 0.5 {
            gap = point_to_segment(centre, a, b) - o.w;
        } else {
            let c = cos(-r.y);
            let s = sin(-r.y);
            let la = vec2<f32>(c * (a.x - centre.x) - s * (a.y - centre.y), s * (a.x - centre.x) + c * (a.y - centre.y));
            let lb = vec2<f32>(c * (b.x - centre.x) - s * (b.y - centre.y), s * (b.x - centre.x) + c * (b.y - centre.y));
            gap = segment_to_box(la, lb, vec2<f32>(o.w, r.x));
        }
        if gap <= space.hip.w {
            return true;
        }
    }
    return false;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let hip = space.hip.xy;
    let phi1 = space.hip.z;
    let phi2 = phi1 + in.angles.x;
    let phi3 = phi2 + in.angles.y;
    let shoulder = hip + space.lengths.x * direction(phi1);
    let elbow = shoulder + space.lengths.y * direction(phi2);
    let tip = elbow + space.lengths.z * direction(phi3);
    var blocked = touches(hip, shoulder) || touches(shoulder, elbow) || touches(elbow, tip);
    if space.lengths.w > 0.0 {
        blocked = blocked || touches(tip, tip + space.lengths.w * direction(phi3));
    }
    if blocked {
        return space.blocked;
    }
    return space.free;
}
