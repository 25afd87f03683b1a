// Instanced rounded boxes with anti-aliased edges: every wall, object, disk, path segment,
// marker and density cell of the scene is one instance of this shader.
//
// World units are meters. Each instance is a quad around a rounded box, expanded by a
// pixel and a half for the anti-aliasing ramp; the fragment shader evaluates the box's signed
// distance and turns it into coverage (fill, then an outline band inside the edge).
// Colors arrive in gamma space with straight alpha; the output is premultiplied, as the blend
// state expects.

struct View {
    // World point at the viewport's center, meters; clip-space scale per meter (x, y).
    center_scale: vec4<f32>,
    // Physical pixels per meter, in x; the rest is padding.
    px_per_m: vec4<f32>,
};

@group(0) @binding(0) var<uniform> view: View;

struct Instance {
    @location(0) center: vec2<f32>,
    @location(1) half_size: vec2<f32>,
    // x: corner radius (m), y: angle (rad), z: outline width (m), w: unused.
    @location(2) params: vec4<f32>,
    @location(3) fill: vec4<f32>,
    @location(4) outline: vec4<f32>,
};

struct Varyings {
    @builtin(position) position: vec4<f32>,
    // The fragment's position in the box's own frame, meters.
    @location(0) local: vec2<f32>,
    @location(1) half_size: vec2<f32>,
    @location(2) radius_outline: vec2<f32>,
    @location(3) fill: vec4<f32>,
    @location(4) outline: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, inst: Instance) -> Varyings {
    // Two triangles: corners (-1,-1) (1,-1) (1,1) | (-1,-1) (1,1) (-1,1).
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let margin = 1.5 / max(view.px_per_m.x, 1e-6);
    let local = corners[vertex] * (inst.half_size + vec2<f32>(margin, margin));
    let c = cos(inst.params.y);
    let s = sin(inst.params.y);
    let world = inst.center + vec2<f32>(c * local.x - s * local.y, s * local.x + c * local.y);
    var out: Varyings;
    let clip = (world - view.center_scale.xy) * view.center_scale.zw;
    out.position = vec4<f32>(clip, 0.0, 1.0);
    out.local = local;
    out.half_size = inst.half_size;
    out.radius_outline = inst.params.xz;
    out.fill = inst.fill;
    out.outline = inst.outline;
    return out;
}

// Signed distance from p to a rounded box centered at the origin, meters (negative inside).
fn rounded_box_distance(p: vec2<f32>, half_size: vec2<f32>, radius: f32) -> f32 {
    let q = abs(p) - half_size + vec2<f32>(radius, radius);
    return length(max(q, vec2<f32>(0.0, 0.0))) + min(max(q.x, q.y), 0.0) - radius;
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    let px = view.px_per_m.x;
    let d = rounded_box_distance(v.local, v.half_size, v.radius_outline.x);
    let coverage = clamp(0.5 - d * px, 0.0, 1.0);
    // Premultiplied, so that a transparent fill inside an outline stays transparent.
    var color = vec4<f32>(v.fill.rgb * v.fill.a, v.fill.a);
    if v.radius_outline.y > 0.0 {
        let inner = clamp(0.5 - (d + v.radius_outline.y) * px, 0.0, 1.0);
        let edge = vec4<f32>(v.outline.rgb * v.outline.a, v.outline.a);
        color = mix(edge, color, inner);
    }
    return color * coverage;
}
