// The one shader of the 3D views (scene/gpu.rs): lit, flat or translucent meshes and lines.
// One uniform record per draw (`DrawUniform` in gpu.rs, bound with a dynamic offset).

struct DrawU {
    mvp: mat4x4<f32>,
    model: mat4x4<f32>,
    normal: mat4x4<f32>,
    color: vec4<f32>,
    eye: vec4<f32>,
    params: vec4<f32>,
};
@group(0) @binding(0) var<uniform> u: DrawU;

struct VsIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
};
struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) world: vec3<f32>,
};

@vertex
fn vs_main(v: VsIn) -> VsOut {
    var o: VsOut;
    o.clip = u.mvp * vec4<f32>(v.pos, 1.0);
    o.normal = (u.normal * vec4<f32>(v.normal, 0.0)).xyz;
    o.color = vec4<f32>(v.color, 1.0) * u.color;
    o.world = (u.model * vec4<f32>(v.pos, 1.0)).xyz;
    return o;
}

@fragment
fn fs_main(i: VsOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let lit = u.params.x;
    var n = normalize(i.normal);
    if (!front) { n = -n; }
    let view = normalize(u.eye.xyz - i.world);
    let key = normalize(vec3<f32>(0.45, -0.35, 0.8));
    let fill = normalize(vec3<f32>(-0.6, 0.5, 0.2));
    let diffuse = max(dot(n, key), 0.0) * 0.75 + max(dot(n, fill), 0.0) * 0.25;
    let h = normalize(key + view);
    let spec = pow(max(dot(n, h), 0.0), 40.0) * 0.35;
    let rim = pow(1.0 - max(dot(n, view), 0.0), 3.0) * 0.15;
    let shaded = i.color.rgb * (0.28 + diffuse) + vec3<f32>(spec + rim);
    let rgb = mix(i.color.rgb, shaded, lit);
    // egui's framebuffer is gamma space: encode linear light approximately.
    let gamma = pow(clamp(rgb, vec3<f32>(0.0), vec3<f32>(1.0)), vec3<f32>(1.0 / 2.2));
    let a = i.color.a;
    return vec4<f32>(gamma * a, a);
}
