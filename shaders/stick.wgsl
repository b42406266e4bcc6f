// Anti-aliased capsules (thick links, joint discs, ground, paths) for the stick figure.
// One instance per capsule: segment a-b in world metres, a radius in pixels, a colour.
// The vertex shader expands a pixel-space quad around the segment; the fragment shader
// fades the edge by the distance to the segment, one pixel wide.

struct View {
    // world -> pixels: px = (world - center) * scale_px_per_m + viewport_px / 2 (y up)
    center_m: vec2<f32>,
    scale_px_per_m: f32,
    _pad0: f32,
    viewport_px: vec2<f32>,
    _pad1: vec2<f32>,
};

@group(0) @binding(0) var<uniform> view: View;

struct Instance {
    @location(0) a_m: vec2<f32>,
    @location(1) b_m: vec2<f32>,
    @location(2) radius_px: f32,
    @location(3) color: vec4<f32>,
};

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) pixel: vec2<f32>,
    @location(1) a_px: vec2<f32>,
    @location(2) b_px: vec2<f32>,
    @location(3) radius_px: f32,
    @location(4) color: vec4<f32>,
};

fn to_pixels(p: vec2<f32>) -> vec2<f32> {
    return (p - view.center_m) * view.scale_px_per_m + 0.5 * view.viewport_px;
}

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, inst: Instance) -> VsOut {
    let a = to_pixels(inst.a_m);
    let b = to_pixels(inst.b_m);
    let d = b - a;
    let len = length(d);
    var dir = vec2<f32>(1.0, 0.0);
    if (len > 1e-4) {
        dir = d / len;
    }
    let nrm = vec2<f32>(-dir.y, dir.x);
    let r = inst.radius_px + 1.5;
    // two triangles: corners (0,0) (1,0) (0,1) / (0,1) (1,0) (1,1)
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 0.0), vec2<f32>(0.0, 1.0),
        vec2<f32>(0.0, 1.0), vec2<f32>(1.0, 0.0), vec2<f32>(1.0, 1.0));
    let c = corners[vi];
    let along = mix(-r, len + r, c.x);
    let across = mix(-r, r, c.y);
    let pixel = a + dir * along + nrm * across;
    var out: VsOut;
    let ndc = pixel / view.viewport_px * 2.0 - vec2<f32>(1.0, 1.0);
    out.clip = vec4<f32>(ndc, 0.0, 1.0);
    out.pixel = pixel;
    out.a_px = a;
    out.b_px = b;
    out.radius_px = inst.radius_px;
    out.color = inst.color;
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let ab = in.b_px - in.a_px;
    let ap = in.pixel - in.a_px;
    let denom = max(dot(ab, ab), 1e-6);
    let h = clamp(dot(ap, ab) / denom, 0.0, 1.0);
    let dist = length(ap - ab * h);
    let coverage = clamp(in.radius_px - dist + 0.5, 0.0, 1.0);
    let alpha = in.color.a * coverage;
    if (alpha <= 0.0) {
        discard;
    }
    // premultiplied alpha, as egui's framebuffer expects
    return vec4<f32>(in.color.rgb * alpha, alpha);
}
