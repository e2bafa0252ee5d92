//! What the 3D viewports draw: every viewport builds a [`Scene`] (a camera and a list of
//! draws) each frame and hands it to the shell's scene painter
//! ([`crate::views::ViewContext::painter`]), which is [`gpu`]'s paint callback in the app.
//!
//! - `mod.rs` (here): the scene description, plain data the views fill in;
//! - [`mesh`]: the triangle meshes (geometry only);
//! - `gpu.rs` (with the `app` feature): the wgpu pipelines and buffers, and `scene.wgsl`.
//!
//! Nothing here computes rotations: models arrive as matrices built from what `nodrift`
//! returned.

use nodrift::glam::{Mat3, Mat4, Vec3};

pub(crate) mod mesh;

#[cfg(feature = "app")]
pub(crate) mod gpu;

use mesh::{Mesh, Vertex};

/// The meshes uploaded once at start-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum StaticMesh {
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

impl StaticMesh {
    /// All of them, in the order the renderer uploads them.
    pub(crate) const ALL: [Self; 6] = [
        Self::Plane,
        Self::Cube,
        Self::Ring,
        Self::Sphere,
        Self::Rod,
        Self::Cone,
    ];

    /// The mesh's triangles.
    #[must_use]
    pub(crate) fn build(self) -> Mesh {
        let mut m = Mesh::default();
        match self {
            Self::Plane => m.add_plane(),
            Self::Cube => m.add_box(Vec3::ZERO, Vec3::splat(0.5), mesh::WHITE),
            Self::Ring => m.add_torus(1.0, 0.035, 96, 12, mesh::WHITE),
            Self::Sphere => m.add_sphere(Vec3::ZERO, 1.0, 24, 48, mesh::WHITE),
            Self::Rod => m.add_frustum(Vec3::ZERO, Vec3::Z, 1.0, 1.0, 16, mesh::WHITE),
            Self::Cone => m.add_frustum(Vec3::ZERO, Vec3::Z, 1.0, 0.0, 20, mesh::WHITE),
        }
        m
    }
}

/// What a draw takes its vertices from.
#[derive(Clone, Debug)]
pub(crate) enum Geometry {
    /// One of the static meshes.
    Static(StaticMesh),
    /// A range of [`Scene::dynamic`] drawn as triangles.
    Triangles(std::ops::Range<u32>),
    /// A range of [`Scene::dynamic`] drawn as lines (pairs of vertices).
    Lines(std::ops::Range<u32>),
}

/// How a draw is shaded and blended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Shading {
    /// Lit, opaque, depth-tested and written.
    Lit,
    /// Unlit flat colour, opaque.
    Flat,
    /// Lit and translucent (alpha from the colour), drawn after the opaque ones, no depth write.
    Glass,
}

/// One object to draw.
#[derive(Clone, Debug)]
pub(crate) struct Draw {
    /// The vertices.
    pub(crate) geometry: Geometry,
    /// Model matrix (object to world).
    pub(crate) model: Mat4,
    /// Colour (linear RGBA, multiplied with the vertex colour).
    pub(crate) color: [f32; 4],
    /// Shading and blending.
    pub(crate) shading: Shading,
}

/// A camera looking at a point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Camera {
    /// Eye position.
    pub(crate) eye: Vec3,
    /// Point looked at.
    pub(crate) target: Vec3,
    /// Up direction.
    pub(crate) up: Vec3,
    /// Vertical field of view, radians.
    pub(crate) fov_y: f32,
}

impl Camera {
    /// The view-projection matrix for an aspect ratio (wgpu depth range 0..1).
    #[must_use]
    pub(crate) fn view_proj(&self, aspect: f32) -> Mat4 {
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
pub(crate) struct Scene {
    /// A small number naming the viewport: each one gets its own GPU buffers.
    pub(crate) slot: u32,
    /// The camera.
    pub(crate) camera: Camera,
    /// The draws, in any order (translucent ones are sorted after opaque ones).
    pub(crate) draws: Vec<Draw>,
    /// Vertices of the per-frame geometry referenced by [`Geometry::Triangles`] and
    /// [`Geometry::Lines`].
    pub(crate) dynamic: Vec<Vertex>,
}

impl Scene {
    /// An empty scene for a slot and camera.
    #[must_use]
    pub(crate) fn new(slot: u32, camera: Camera) -> Self {
        Self {
            slot,
            camera,
            draws: Vec::new(),
            dynamic: Vec::new(),
        }
    }

    /// Adds a static mesh.
    pub(crate) fn mesh(
        &mut self,
        mesh: StaticMesh,
        model: Mat4,
        color: [f32; 4],
        shading: Shading,
    ) {
        self.draws.push(Draw {
            geometry: Geometry::Static(mesh),
            model,
            color,
            shading,
        });
    }

    /// Adds per-frame triangles (world coordinates).
    pub(crate) fn triangles(&mut self, mesh: &Mesh, color: [f32; 4], shading: Shading) {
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
    pub(crate) fn lines(&mut self, points: &[Vec3], color: [f32; 4]) {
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
    pub(crate) fn rod(&mut self, a: Vec3, b: Vec3, radius: f32, color: [f32; 4], shading: Shading) {
        if let Some(model) = segment_model(a, b, radius) {
            self.mesh(StaticMesh::Rod, model, color, shading);
        }
    }

    /// An arrow from `from` along `dir` (its length is the arrow's length).
    pub(crate) fn arrow(&mut self, from: Vec3, dir: Vec3, radius: f32, color: [f32; 4]) {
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
    pub(crate) fn axes(&mut self, length: f32) {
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
