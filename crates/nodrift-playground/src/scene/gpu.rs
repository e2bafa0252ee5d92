//! The GPU side of the 3D views: an `egui_wgpu` paint callback per viewport that draws a
//! [`Scene`] with the shader in `scene.wgsl`.
//!
//! [`Renderer3d`] (kept in egui-wgpu's callback resources) holds three pipelines (opaque,
//! translucent, lines), the static meshes uploaded once, and per-viewport "slots" with a
//! uniform buffer (one 256-byte record per draw, bound with a dynamic offset) and a vertex
//! buffer for geometry that changes every frame (paths, arrows).

use std::collections::HashMap;

use eframe::egui_wgpu::{self, wgpu};
use nodrift::glam::{Mat3, Mat4};

use super::mesh::{Mesh, Vertex};
use super::{Draw, Geometry, Scene, Shading, StaticMesh};

/// The depth buffer format the renderer's pipelines use (24 bits).
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

/// Depth bits to ask eframe for, matching `DEPTH_FORMAT`.
pub const DEPTH_BITS: u8 = 24;

/// Paints `scene` into `rect` of `ui` (a background fill now, the GPU work in the callback).
/// The shell hands this to the views as their [`crate::views::ScenePainter`].
pub(crate) fn paint_scene(ui: &egui::Ui, rect: egui::Rect, scene: Scene) {
    ui.painter().rect_filled(rect, 6.0, crate::style::VIEWPORT);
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
pub(crate) struct Renderer3d {
    opaque: wgpu::RenderPipeline,
    glass: wgpu::RenderPipeline,
    lines: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    meshes: Vec<GpuMesh>,
    slots: HashMap<u32, Slot>,
    record: u64,
}

/// The shader: the vertex layout is [`Vertex`], the uniform record [`DrawUniform`].
const SHADER: &str = include_str!("scene.wgsl");

impl Renderer3d {
    /// Creates the pipelines and uploads the static meshes.
    #[must_use]
    pub(crate) fn new(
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

        let meshes = StaticMesh::ALL
            .iter()
            .map(|m| upload(device, &m.build()))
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
                    let index = StaticMesh::ALL.iter().position(|m| m == mesh).unwrap_or(0);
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
pub(crate) fn install(render_state: &egui_wgpu::RenderState) {
    let renderer = Renderer3d::new(
        &render_state.device,
        render_state.target_format,
        Some(DEPTH_FORMAT),
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
}
