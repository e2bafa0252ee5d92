//! The 3D renderer: lit meshes through an `egui_wgpu` paint callback with WGSL shaders.
//!
//! Every 3D viewport of the playground builds a [`Scene`] (a camera and a list of draws) each
//! frame and hands it to [`paint_scene`], which adds a paint callback for the viewport's rect.
//! The GPU side ([`Renderer3d`], kept in egui-wgpu's callback resources) holds three pipelines
//! (opaque, translucent, lines), the static meshes uploaded once, and per-viewport "slots" with a
//! uniform buffer (one 256-byte record per draw, bound with a dynamic offset) and a vertex
//! buffer for geometry that changes every frame (paths, arrows).
//!
//! Nothing here computes rotations: models arrive as matrices built from what `nodrift`
//! returned.

use std::collections::HashMap;

use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use nodrift::glam::{Mat3, Mat4, Vec3};

use crate::mesh::{Mesh, Vertex};

/// The meshes uploaded once at start-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StaticMesh {
    /// The "plane": a body along +X (the nose), wings along ±Y, a fin along +Z.
    Plane,
    /// A unit cube centred at the origin (half extent 0.5).
    Cube,
    /// A torus of radius 1 around the Z axis, thin tube.
    Ring,
    /// A unit sphere.
    Sphere,
    /// A cylinder of radius 1 from z = 0 to z = 1.
    Rod,
    /// A cone of base radius 1 from z = 0 to the tip at z = 1.
    Cone,
}

const STATIC_MESHES: [StaticMesh; 6] = [
    StaticMesh::Plane,
    StaticMesh::Cube,
    StaticMesh::Ring,
    StaticMesh::Sphere,
    StaticMesh::Rod,
    StaticMesh::Cone,
];

/// What a draw takes its vertices from.
#[derive(Clone, Debug)]
pub enum Geometry {
    /// One of the static meshes.
    Static(StaticMesh),
    /// A range of [`Scene::dynamic`] drawn as triangles.
    Triangles(std::ops::Range<u32>),
    /// A range of [`Scene::dynamic`] drawn as lines (pairs of vertices).
    Lines(std::ops::Range<u32>),
}

/// How a draw is shaded and blended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shading {
    /// Lit, opaque, depth-tested and written.
    Lit,
    /// Unlit flat colour, opaque.
    Flat,
    /// Lit and translucent (alpha from the colour), drawn after the opaque ones, no depth write.
    Glass,
}

/// One object to draw.
#[derive(Clone, Debug)]
pub struct Draw {
    /// The vertices.
    pub geometry: Geometry,
    /// Model matrix (object to world).
    pub model: Mat4,
    /// Colour (linear RGBA, multiplied with the vertex colour).
    pub color: [f32; 4],
    /// Shading and blending.
    pub shading: Shading,
}

/// A camera looking at a point.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    /// Eye position.
    pub eye: Vec3,
    /// Point looked at.
    pub target: Vec3,
    /// Up direction.
    pub up: Vec3,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Camera {
    /// The view-projection matrix for an aspect ratio (wgpu depth range 0..1).
    #[must_use]
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let dist = (self.eye - self.target).length().max(1e-3);
        // In a viewport taller than wide, keep the horizontal field of view at `fov_y` so the
        // scene still fits.
        let fov_y = if aspect < 1.0 {
            2.0 * ((self.fov_y * 0.5).tan() / aspect.max(0.2)).atan()
        } else {
            self.fov_y
        };
        // wgpu's clip space: z in [0, 1], y up (glam calls that the DirectX convention).
        let proj = nodrift::glam::camera::rh::proj::directx::perspective(
            fov_y,
            aspect.max(1e-3),
            dist * 0.05,
            dist * 8.0,
        );
        proj * nodrift::glam::camera::rh::view::look_at_mat4(self.eye, self.target, self.up)
    }
}

/// Everything one viewport draws in a frame.
#[derive(Clone, Debug)]
pub struct Scene {
    /// A small number naming the viewport: each one gets its own GPU buffers.
    pub slot: u32,
    /// The camera.
    pub camera: Camera,
    /// The draws, in any order (translucent ones are sorted after opaque ones).
    pub draws: Vec<Draw>,
    /// Vertices of the per-frame geometry referenced by [`Geometry::Triangles`] and
    /// [`Geometry::Lines`].
    pub dynamic: Vec<Vertex>,
}

impl Scene {
    /// An empty scene for a slot and camera.
    #[must_use]
    pub fn new(slot: u32, camera: Camera) -> Self {
        Self {
            slot,
            camera,
            draws: Vec::new(),
            dynamic: Vec::new(),
        }
    }

    /// Adds a static mesh.
    pub fn mesh(&mut self, mesh: StaticMesh, model: Mat4, color: [f32; 4], shading: Shading) {
        self.draws.push(Draw {
            geometry: Geometry::Static(mesh),
            model,
            color,
            shading,
        });
    }

    /// Adds per-frame triangles (world coordinates).
    pub fn triangles(&mut self, mesh: &Mesh, color: [f32; 4], shading: Shading) {
        let start = self.dynamic.len() as u32;
        self.dynamic
            .extend(mesh.indices.iter().map(|&i| mesh.vertices[i as usize]));
        let end = self.dynamic.len() as u32;
        self.draws.push(Draw {
            geometry: Geometry::Triangles(start..end),
            model: Mat4::IDENTITY,
            color,
            shading,
        });
    }

    /// Adds line segments (pairs of points, world coordinates) in one colour.
    pub fn lines(&mut self, points: &[Vec3], color: [f32; 4]) {
        let start = self.dynamic.len() as u32;
        self.dynamic
            .extend(points.iter().map(|p| Vertex::new(*p, Vec3::Z, [1.0; 3])));
        let end = self.dynamic.len() as u32;
        self.draws.push(Draw {
            geometry: Geometry::Lines(start..end),
            model: Mat4::IDENTITY,
            color,
            shading: Shading::Flat,
        });
    }

    /// A rod (cylinder) from `a` to `b` of the given radius.
    pub fn rod(&mut self, a: Vec3, b: Vec3, radius: f32, color: [f32; 4], shading: Shading) {
        if let Some(model) = segment_model(a, b, radius) {
            self.mesh(StaticMesh::Rod, model, color, shading);
        }
    }

    /// An arrow from `from` along `dir` (its length is the arrow's length).
    pub fn arrow(&mut self, from: Vec3, dir: Vec3, radius: f32, color: [f32; 4]) {
        let len = dir.length();
        if len < 1e-6 {
            return;
        }
        let head = (radius * 4.0).min(len * 0.4);
        let shaft_end = from + dir * ((len - head) / len);
        self.rod(from, shaft_end, radius, color, Shading::Lit);
        if let Some(model) = segment_model(shaft_end, from + dir, radius * 2.5) {
            self.mesh(StaticMesh::Cone, model, color, Shading::Lit);
        }
    }

    /// World axes: red X, green Y, blue Z, as thin arrows.
    pub fn axes(&mut self, length: f32) {
        let r = length * 0.012;
        self.arrow(Vec3::ZERO, Vec3::X * length, r, [0.85, 0.25, 0.25, 1.0]);
        self.arrow(Vec3::ZERO, Vec3::Y * length, r, [0.3, 0.75, 0.3, 1.0]);
        self.arrow(Vec3::ZERO, Vec3::Z * length, r, [0.3, 0.45, 0.9, 1.0]);
    }
}

/// The model matrix that maps the unit rod/cone (z from 0 to 1, radius 1) onto `a -> b`.
fn segment_model(a: Vec3, b: Vec3, radius: f32) -> Option<Mat4> {
    let d = b - a;
    let len = d.length();
    if len.is_nan() || len <= 1e-7 {
        return None;
    }
    let z = d / len;
    let helper = if z.z.abs() < 0.9 { Vec3::Z } else { Vec3::X };
    let x = helper.cross(z).normalize();
    let y = z.cross(x);
    let basis = Mat3::from_cols(x * radius, y * radius, z * len);
    Some(Mat4::from_translation(a) * Mat4::from_mat3(basis))
}

/// Paints `scene` into `rect` of `ui` (with a background fill) and returns nothing; the GPU
/// work happens in the callback.
pub fn paint_scene(ui: &egui::Ui, rect: egui::Rect, scene: Scene) {
    ui.painter()
        .rect_filled(rect, 6.0, egui::Color32::from_rgb(24, 27, 33));
    let aspect = rect.width() / rect.height().max(1.0);
    let callback = SceneCallback {
        view_proj: scene.camera.view_proj(aspect),
        scene,
    };
    ui.painter()
        .add(egui_wgpu::Callback::new_paint_callback(rect, callback));
}

struct SceneCallback {
    view_proj: Mat4,
    scene: Scene,
}

/// The per-draw uniform record (std140, 240 bytes; records sit 256 bytes apart).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DrawUniform {
    mvp: [[f32; 4]; 4],
    model: [[f32; 4]; 4],
    normal: [[f32; 4]; 4],
    color: [f32; 4],
    eye: [f32; 4],
    params: [f32; 4],
}

const RECORD: u64 = 256;

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    count: u32,
}

struct Slot {
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    capacity: u64,
    dynamic: Option<wgpu::Buffer>,
    dynamic_capacity: u64,
}

/// The GPU resources of the 3D views.
pub struct Renderer3d {
    opaque: wgpu::RenderPipeline,
    glass: wgpu::RenderPipeline,
    lines: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    meshes: Vec<GpuMesh>,
    slots: HashMap<u32, Slot>,
    record: u64,
}

const SHADER: &str = r"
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
";

impl Renderer3d {
    /// Creates the pipelines and uploads the static meshes.
    #[must_use]
    pub fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        depth_format: Option<wgpu::TextureFormat>,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("nodrift_scene"),
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("nodrift_draw"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: true,
                    min_binding_size: wgpu::BufferSize::new(size_of::<DrawUniform>() as u64),
                },
                count: None,
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("nodrift_scene"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let make = |topology: wgpu::PrimitiveTopology,
                    write_depth: bool,
                    blend: wgpu::BlendState| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("nodrift_scene"),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[Some(wgpu::VertexBufferLayout {
                        array_stride: size_of::<Vertex>() as u64,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3],
                    })],
                },
                primitive: wgpu::PrimitiveState { topology, cull_mode: None, ..Default::default() },
                depth_stencil: depth_format.map(|format| wgpu::DepthStencilState {
                    format,
                    depth_write_enabled: Some(write_depth),
                    depth_compare: Some(wgpu::CompareFunction::LessEqual),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_main"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: target_format,
                        blend: Some(blend),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let opaque = make(
            wgpu::PrimitiveTopology::TriangleList,
            true,
            wgpu::BlendState::REPLACE,
        );
        let glass = make(
            wgpu::PrimitiveTopology::TriangleList,
            false,
            wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING,
        );
        let lines = make(
            wgpu::PrimitiveTopology::LineList,
            true,
            wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING,
        );

        let meshes = STATIC_MESHES
            .iter()
            .map(|&m| {
                let mesh = crate::mesh::build(m);
                upload(device, &mesh)
            })
            .collect();
        let align = u64::from(device.limits().min_uniform_buffer_offset_alignment);
        let record = RECORD.max(align).next_multiple_of(align.max(1));
        Self {
            opaque,
            glass,
            lines,
            layout,
            meshes,
            slots: HashMap::new(),
            record,
        }
    }

    fn slot(
        &mut self,
        device: &wgpu::Device,
        slot: u32,
        draws: u64,
        dynamic_bytes: u64,
    ) -> &mut Slot {
        let needed = draws.max(1) * self.record;
        let layout = &self.layout;
        let record = self.record;
        let make_uniforms = |capacity: u64| {
            let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("nodrift_draws"),
                size: capacity,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("nodrift_draws"),
                layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &uniforms,
                        offset: 0,
                        size: wgpu::BufferSize::new(size_of::<DrawUniform>() as u64),
                    }),
                }],
            });
            (uniforms, bind_group)
        };
        let entry = self.slots.entry(slot).or_insert_with(|| {
            let capacity = needed.max(32 * record);
            let (uniforms, bind_group) = make_uniforms(capacity);
            Slot {
                uniforms,
                bind_group,
                capacity,
                dynamic: None,
                dynamic_capacity: 0,
            }
        });
        if entry.capacity < needed {
            let capacity = needed.next_power_of_two();
            let (uniforms, bind_group) = make_uniforms(capacity);
            entry.uniforms = uniforms;
            entry.bind_group = bind_group;
            entry.capacity = capacity;
        }
        if dynamic_bytes > entry.dynamic_capacity {
            let capacity = dynamic_bytes.next_power_of_two().max(64 * 1024);
            entry.dynamic = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("nodrift_dynamic"),
                size: capacity,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
            entry.dynamic_capacity = capacity;
        }
        entry
    }
}

fn upload(device: &wgpu::Device, mesh: &Mesh) -> GpuMesh {
    use wgpu::util::DeviceExt as _;
    let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("nodrift_mesh_vertices"),
        contents: bytemuck::cast_slice(&mesh.vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("nodrift_mesh_indices"),
        contents: bytemuck::cast_slice(&mesh.indices),
        usage: wgpu::BufferUsages::INDEX,
    });
    GpuMesh {
        vertices,
        indices,
        count: mesh.indices.len() as u32,
    }
}

fn cols(m: Mat4) -> [[f32; 4]; 4] {
    m.to_cols_array_2d()
}

impl SceneCallback {
    /// The draws in painting order: opaque first, then translucent.
    fn ordered(&self) -> impl Iterator<Item = (usize, &Draw)> {
        let opaque = self
            .scene
            .draws
            .iter()
            .enumerate()
            .filter(|(_, d)| d.shading != Shading::Glass);
        let glass = self
            .scene
            .draws
            .iter()
            .enumerate()
            .filter(|(_, d)| d.shading == Shading::Glass);
        opaque.chain(glass)
    }
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(renderer) = resources.get_mut::<Renderer3d>() else {
            return Vec::new();
        };
        let record = renderer.record;
        let dynamic_bytes = (self.scene.dynamic.len() * size_of::<Vertex>()) as u64;
        let slot = renderer.slot(
            device,
            self.scene.slot,
            self.scene.draws.len() as u64,
            dynamic_bytes,
        );
        let eye = self.scene.camera.eye;
        let mut bytes = vec![0_u8; self.scene.draws.len() * record as usize];
        for (i, draw) in self.scene.draws.iter().enumerate() {
            let normal = Mat4::from_mat3(Mat3::from_mat4(draw.model).inverse().transpose());
            let lit = if draw.shading == Shading::Flat {
                0.0
            } else {
                1.0
            };
            let u = DrawUniform {
                mvp: cols(self.view_proj * draw.model),
                model: cols(draw.model),
                normal: cols(if normal.is_finite() {
                    normal
                } else {
                    Mat4::IDENTITY
                }),
                color: draw.color,
                eye: [eye.x, eye.y, eye.z, 1.0],
                params: [lit, 0.0, 0.0, 0.0],
            };
            let at = i * record as usize;
            bytes[at..at + size_of::<DrawUniform>()].copy_from_slice(bytemuck::bytes_of(&u));
        }
        if !bytes.is_empty() {
            queue.write_buffer(&slot.uniforms, 0, &bytes);
        }
        if let Some(dynamic) = &slot.dynamic
            && !self.scene.dynamic.is_empty()
        {
            queue.write_buffer(dynamic, 0, bytemuck::cast_slice(&self.scene.dynamic));
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(renderer) = resources.get::<Renderer3d>() else {
            return;
        };
        let Some(slot) = renderer.slots.get(&self.scene.slot) else {
            return;
        };
        for (i, draw) in self.ordered() {
            let offset = (i as u64 * renderer.record) as u32;
            pass.set_pipeline(match (&draw.geometry, draw.shading) {
                (Geometry::Lines(_), _) => &renderer.lines,
                (_, Shading::Glass) => &renderer.glass,
                _ => &renderer.opaque,
            });
            pass.set_bind_group(0, &slot.bind_group, &[offset]);
            match &draw.geometry {
                Geometry::Static(mesh) => {
                    let index = STATIC_MESHES.iter().position(|m| m == mesh).unwrap_or(0);
                    let Some(gpu) = renderer.meshes.get(index) else {
                        continue;
                    };
                    pass.set_vertex_buffer(0, gpu.vertices.slice(..));
                    pass.set_index_buffer(gpu.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..gpu.count, 0, 0..1);
                }
                Geometry::Triangles(range) | Geometry::Lines(range) => {
                    let Some(dynamic) = &slot.dynamic else {
                        continue;
                    };
                    if range.is_empty() {
                        continue;
                    }
                    pass.set_vertex_buffer(0, dynamic.slice(..));
                    pass.draw(range.clone(), 0..1);
                }
            }
        }
    }
}

/// Creates the renderer and stores it where the paint callbacks find it.
pub fn install(render_state: &egui_wgpu::RenderState, depth_format: Option<wgpu::TextureFormat>) {
    let renderer = Renderer3d::new(
        &render_state.device,
        render_state.target_format,
        depth_format,
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
}
