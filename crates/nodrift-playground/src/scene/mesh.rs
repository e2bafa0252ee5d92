//! Mesh generation for the 3D views: the "plane" object, rings, spheres, rods, cones and
//! tubes along paths. Geometry only; no rotation math.

use std::f32::consts::TAU;

use nodrift::glam::Vec3;

/// A vertex: position, normal and colour (linear RGB).
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub(crate) struct Vertex {
    /// Position.
    pub(crate) pos: [f32; 3],
    /// Normal.
    pub(crate) normal: [f32; 3],
    /// Colour.
    pub(crate) color: [f32; 3],
}

impl Vertex {
    /// A vertex from vectors.
    #[must_use]
    pub(crate) fn new(pos: Vec3, normal: Vec3, color: [f32; 3]) -> Self {
        Self {
            pos: pos.to_array(),
            normal: normal.to_array(),
            color,
        }
    }
}

/// An indexed triangle mesh.
#[derive(Clone, Debug, Default)]
pub(crate) struct Mesh {
    /// Vertices.
    pub(crate) vertices: Vec<Vertex>,
    /// Triangle indices.
    pub(crate) indices: Vec<u32>,
}

/// White: the static meshes take their colour from the draw.
pub(crate) const WHITE: [f32; 3] = [1.0, 1.0, 1.0];

impl Mesh {
    fn base(&self) -> u32 {
        self.vertices.len() as u32
    }

    fn quad(&mut self, corners: [Vec3; 4], normal: Vec3, color: [f32; 3]) {
        let b = self.base();
        for c in corners {
            self.vertices.push(Vertex::new(c, normal, color));
        }
        self.indices
            .extend_from_slice(&[b, b + 1, b + 2, b, b + 2, b + 3]);
    }

    /// An axis-aligned box.
    pub(crate) fn add_box(&mut self, center: Vec3, half: Vec3, color: [f32; 3]) {
        let faces = [
            (Vec3::X, Vec3::Y, Vec3::Z),
            (Vec3::Y, Vec3::Z, Vec3::X),
            (Vec3::Z, Vec3::X, Vec3::Y),
        ];
        for (n, u, v) in faces {
            for sign in [1.0, -1.0] {
                let n = n * sign;
                let (u, v) = if sign > 0.0 { (u, v) } else { (v, u) };
                let c = center + n * half;
                let (du, dv) = (u * half, v * half);
                self.quad(
                    [c - du - dv, c + du - dv, c + du + dv, c - du + dv],
                    n,
                    color,
                );
            }
        }
    }

    /// A cylinder (or a cone when `r1 == 0`) from `a` to `b`, with caps.
    pub(crate) fn add_frustum(
        &mut self,
        a: Vec3,
        b: Vec3,
        r0: f32,
        r1: f32,
        segments: u32,
        color: [f32; 3],
    ) {
        let axis = (b - a).normalize_or_zero();
        if axis == Vec3::ZERO {
            return;
        }
        let helper = if axis.z.abs() < 0.9 { Vec3::Z } else { Vec3::X };
        let x = helper.cross(axis).normalize();
        let y = axis.cross(x);
        let len = (b - a).length();
        let slope = (r0 - r1) / len;
        let base = self.base();
        for i in 0..=segments {
            let t = i as f32 / segments as f32 * TAU;
            let radial = x * t.cos() + y * t.sin();
            let normal = (radial + axis * slope).normalize();
            self.vertices
                .push(Vertex::new(a + radial * r0, normal, color));
            self.vertices
                .push(Vertex::new(b + radial * r1, normal, color));
        }
        for i in 0..segments {
            let k = base + i * 2;
            self.indices
                .extend_from_slice(&[k, k + 2, k + 1, k + 1, k + 2, k + 3]);
        }
        for (center, r, n) in [(a, r0, -axis), (b, r1, axis)] {
            if r <= 0.0 {
                continue;
            }
            let c = self.base();
            self.vertices.push(Vertex::new(center, n, color));
            for i in 0..=segments {
                let t = i as f32 / segments as f32 * TAU;
                self.vertices.push(Vertex::new(
                    center + (x * t.cos() + y * t.sin()) * r,
                    n,
                    color,
                ));
            }
            for i in 0..segments {
                self.indices.extend_from_slice(&[c, c + 1 + i, c + 2 + i]);
            }
        }
    }

    /// A UV sphere.
    pub(crate) fn add_sphere(
        &mut self,
        center: Vec3,
        r: f32,
        rings: u32,
        sectors: u32,
        color: [f32; 3],
    ) {
        let base = self.base();
        for i in 0..=rings {
            let phi = i as f32 / rings as f32 * std::f32::consts::PI;
            for j in 0..=sectors {
                let theta = j as f32 / sectors as f32 * TAU;
                let n = Vec3::new(phi.sin() * theta.cos(), phi.sin() * theta.sin(), phi.cos());
                self.vertices.push(Vertex::new(center + n * r, n, color));
            }
        }
        let w = sectors + 1;
        for i in 0..rings {
            for j in 0..sectors {
                let k = base + i * w + j;
                self.indices
                    .extend_from_slice(&[k, k + w, k + 1, k + 1, k + w, k + w + 1]);
            }
        }
    }

    /// A torus around the Z axis.
    pub(crate) fn add_torus(
        &mut self,
        major: f32,
        minor: f32,
        segments: u32,
        sides: u32,
        color: [f32; 3],
    ) {
        let base = self.base();
        for i in 0..=segments {
            let u = i as f32 / segments as f32 * TAU;
            let radial = Vec3::new(u.cos(), u.sin(), 0.0);
            for j in 0..=sides {
                let v = j as f32 / sides as f32 * TAU;
                let n = radial * v.cos() + Vec3::Z * v.sin();
                self.vertices
                    .push(Vertex::new(radial * major + n * minor, n, color));
            }
        }
        let w = sides + 1;
        for i in 0..segments {
            for j in 0..sides {
                let k = base + i * w + j;
                self.indices
                    .extend_from_slice(&[k, k + w, k + 1, k + 1, k + w, k + w + 1]);
            }
        }
    }

    /// A tube of radius `r` along a polyline, with a per-point colour.
    pub(crate) fn add_tube(&mut self, points: &[Vec3], colors: &[[f32; 3]], r: f32, sides: u32) {
        if points.len() < 2 {
            return;
        }
        let base = self.base();
        let mut prev_x = None::<Vec3>;
        for (i, &p) in points.iter().enumerate() {
            let ahead = points[(i + 1).min(points.len() - 1)];
            let behind = points[i.saturating_sub(1)];
            let t = (ahead - behind).normalize_or_zero();
            let t = if t == Vec3::ZERO { Vec3::X } else { t };
            // Parallel transport of the frame keeps the tube from twisting.
            let x = match prev_x {
                Some(px) => (px - t * px.dot(t)).normalize_or_zero(),
                None => Vec3::ZERO,
            };
            let x = if x == Vec3::ZERO {
                let helper = if t.z.abs() < 0.9 { Vec3::Z } else { Vec3::X };
                helper.cross(t).normalize()
            } else {
                x
            };
            prev_x = Some(x);
            let y = t.cross(x);
            let color = colors.get(i).copied().unwrap_or(WHITE);
            for j in 0..=sides {
                let a = j as f32 / sides as f32 * TAU;
                let n = x * a.cos() + y * a.sin();
                self.vertices.push(Vertex::new(p + n * r, n, color));
            }
        }
        let w = sides + 1;
        for i in 0..points.len() as u32 - 1 {
            for j in 0..sides {
                let k = base + i * w + j;
                self.indices
                    .extend_from_slice(&[k, k + w, k + 1, k + 1, k + w, k + w + 1]);
            }
        }
    }

    /// The object every view turns: a small aeroplane, nose along +X, wings along Y, fin up
    /// +Z. Port wing tip red, starboard green (navigation lights), nose orange, so every
    /// orientation reads at a glance.
    pub(crate) fn add_plane(&mut self) {
        let m = self;
        let body = [0.82, 0.84, 0.88];
        let nose = [1.0, 0.55, 0.1];
        let wing = [0.62, 0.68, 0.78];
        let fin = [0.35, 0.55, 0.95];
        m.add_frustum(
            Vec3::new(-0.75, 0.0, 0.0),
            Vec3::new(0.45, 0.0, 0.0),
            0.09,
            0.12,
            20,
            body,
        );
        m.add_frustum(
            Vec3::new(0.45, 0.0, 0.0),
            Vec3::new(0.85, 0.0, 0.0),
            0.12,
            0.0,
            20,
            nose,
        );
        m.add_box(Vec3::new(0.05, 0.0, 0.0), Vec3::new(0.17, 0.62, 0.02), wing);
        m.add_box(
            Vec3::new(0.05, 0.66, 0.0),
            Vec3::new(0.1, 0.05, 0.03),
            [0.95, 0.2, 0.2],
        );
        m.add_box(
            Vec3::new(0.05, -0.66, 0.0),
            Vec3::new(0.1, 0.05, 0.03),
            [0.2, 0.9, 0.3],
        );
        m.add_box(
            Vec3::new(-0.64, 0.0, 0.0),
            Vec3::new(0.09, 0.24, 0.015),
            wing,
        );
        m.add_box(
            Vec3::new(-0.64, 0.0, 0.14),
            Vec3::new(0.1, 0.015, 0.14),
            fin,
        );
    }
}
