//! Views and cameras. Every projection here follows the OpenGL convention (canonical cube
//! `[-1, 1]³`); the renderer appends [`crate::math::wgpu_from_gl_clip`] as one visible
//! extra factor.

use glam::{Mat4, Vec2, Vec3, Vec4};

use super::{Layers, Rgba};
use crate::math::wgpu_from_gl_clip;

/// One picture of the scene: which layers, through which camera.
#[derive(Clone, Debug)]
pub struct View {
    /// Stable id (`world`, `top`, ...), used by the command line and tests.
    pub id: &'static str,
    /// Title in the current language.
    pub title: String,
    pub camera: Camera,
    pub layers: Layers,
    pub background: Rgba,
}

impl View {
    /// A view on the lessons' usual background ([`crate::scene::palette::BACKGROUND`]).
    pub fn new(id: &'static str, title: impl Into<String>, camera: Camera, layers: Layers) -> Self {
        Self {
            id,
            title: title.into(),
            camera,
            layers,
            background: crate::scene::palette::BACKGROUND,
        }
    }

    /// The world view every lesson has ([`WORLD_VIEW`](crate::scene::WORLD_VIEW)), from its
    /// orbiting camera.
    pub fn world(title: impl Into<String>, camera: OrbitCamera, layers: Layers) -> Self {
        Self::new(
            crate::scene::WORLD_VIEW,
            title,
            Camera::Orbit(camera),
            layers,
        )
    }
}

/// How a view looks at the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Camera {
    /// A perspective camera the student can turn (drag) and zoom (wheel, pinch).
    Orbit(OrbitCamera),
    /// A fixed orthographic camera; its width follows the view's aspect ratio.
    Ortho {
        eye_from_world: Mat4,
        /// Half of the visible height in world units.
        half_height: f32,
        near: f32,
        far: f32,
    },
    /// A lesson's own projection, used exactly as given (the view stretches it to its shape,
    /// as a viewport does).
    Projection {
        eye_from_world: Mat4,
        clip_from_eye: Mat4,
    },
}

impl Camera {
    /// The eye at the world's origin looking down −z through exactly `clip_from_eye` (what
    /// glOrtho or glFrustum puts in the window).
    pub fn through(clip_from_eye: Mat4) -> Self {
        Camera::Projection {
            eye_from_world: Mat4::IDENTITY,
            clip_from_eye,
        }
    }

    /// An orthographic camera at `eye` looking at `target`, `up` pointing up on screen.
    pub fn ortho_looking_at(
        eye: Vec3,
        target: Vec3,
        up: Vec3,
        half_height: f32,
        depth: f32,
    ) -> Self {
        Camera::Ortho {
            eye_from_world: Mat4::look_at_rh(eye, target, up),
            half_height: half_height.max(1e-3),
            near: -depth,
            far: depth,
        }
    }

    pub fn eye_from_world(&self) -> Mat4 {
        match self {
            Camera::Orbit(orbit) => orbit.eye_from_world(),
            Camera::Ortho { eye_from_world, .. } | Camera::Projection { eye_from_world, .. } => {
                *eye_from_world
            }
        }
    }

    /// The projection (OpenGL convention) for a view of the given width / height.
    pub fn clip_from_eye(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 1e-3 {
            aspect
        } else {
            1.0
        };
        match self {
            Camera::Orbit(orbit) => orbit.clip_from_eye(aspect),
            Camera::Ortho {
                half_height,
                near,
                far,
                ..
            } => {
                let h = *half_height;
                let w = h * aspect;
                Mat4::orthographic_rh_gl(-w, w, -h, h, *near, *far)
            }
            Camera::Projection { clip_from_eye, .. } => *clip_from_eye,
        }
    }

    /// `clip_from_eye · eye_from_world` (OpenGL convention).
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        self.clip_from_eye(aspect) * self.eye_from_world()
    }

    /// What is uploaded: `Z · clip_from_eye · eye_from_world`.
    pub fn gpu_clip_from_world(&self, aspect: f32) -> Mat4 {
        wgpu_from_gl_clip() * self.clip_from_world(aspect)
    }

    /// The eye for specular lighting: a position (w = 1) or, for orthographic views, the
    /// direction towards the viewer (w = 0).
    pub fn eye_in_world(&self) -> Vec4 {
        let world_from_eye = self.eye_from_world().inverse();
        // An affine projection (w stays 1) looks along a direction; a perspective one from
        // a point.
        let looks_along_a_direction = match self {
            Camera::Ortho { .. } => true,
            Camera::Projection { clip_from_eye, .. } => clip_from_eye.row(3) == Vec4::W,
            Camera::Orbit(_) => false,
        };
        if looks_along_a_direction {
            world_from_eye
                .transform_vector3(Vec3::Z)
                .normalize_or(Vec3::Z)
                .extend(0.0)
        } else {
            world_from_eye.transform_point3(Vec3::ZERO).extend(1.0)
        }
    }

    /// Whether this camera can be turned by dragging.
    pub fn is_orbit(&self) -> bool {
        matches!(self, Camera::Orbit(_))
    }
}

/// A perspective camera circling a target (angles in degrees, as in links and sliders).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    pub target: Vec3,
    /// Rotation about the vertical axis, degrees; 0 looks along −z.
    pub yaw_deg: f32,
    /// Elevation, degrees, within ±[`OrbitCamera::MAX_PITCH_DEG`].
    pub pitch_deg: f32,
    /// Distance from the target.
    pub distance: f32,
    /// Vertical field of view, degrees.
    pub fov_y_deg: f32,
}

impl OrbitCamera {
    pub const MAX_PITCH_DEG: f32 = 89.0;
    pub const MIN_DISTANCE: f32 = 0.2;
    pub const MAX_DISTANCE: f32 = 100.0;

    pub fn new(target: Vec3, yaw_deg: f32, pitch_deg: f32, distance: f32) -> Self {
        Self {
            target,
            yaw_deg,
            pitch_deg,
            distance,
            fov_y_deg: 45.0,
        }
        .clamped()
    }

    /// The camera with its angles and distance brought into range.
    pub fn clamped(mut self) -> Self {
        self.yaw_deg = if self.yaw_deg.is_finite() {
            (self.yaw_deg + 180.0).rem_euclid(360.0) - 180.0
        } else {
            0.0
        };
        self.pitch_deg = if self.pitch_deg.is_finite() {
            self.pitch_deg
                .clamp(-Self::MAX_PITCH_DEG, Self::MAX_PITCH_DEG)
        } else {
            0.0
        };
        self.distance = if self.distance.is_finite() {
            self.distance.clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE)
        } else {
            10.0
        };
        self
    }

    pub fn eye_position(&self) -> Vec3 {
        let (yaw, pitch) = (self.yaw_deg.to_radians(), self.pitch_deg.to_radians());
        let offset = Vec3::new(
            pitch.cos() * yaw.sin(),
            pitch.sin(),
            pitch.cos() * yaw.cos(),
        );
        self.target + offset * self.distance
    }

    pub fn eye_from_world(&self) -> Mat4 {
        Mat4::look_at_rh(self.eye_position(), self.target, Vec3::Y)
    }

    pub fn clip_from_eye(&self, aspect: f32) -> Mat4 {
        let (near, far) = self.clip_planes();
        Mat4::perspective_rh_gl(self.fov_y_deg.to_radians(), aspect, near, far)
    }

    /// The near and far planes of [`OrbitCamera::clip_from_eye`] (gluPerspective's last two
    /// arguments): they follow the distance, so that zooming keeps the depth precision.
    pub fn clip_planes(&self) -> (f32, f32) {
        ((self.distance * 0.02).max(0.05), self.distance * 4.0 + 60.0)
    }

    /// Turned by a pointer drag of `delta` pixels.
    pub fn dragged(self, delta: Vec2) -> Self {
        Self {
            yaw_deg: self.yaw_deg - delta.x * 0.4,
            pitch_deg: self.pitch_deg + delta.y * 0.4,
            ..self
        }
        .clamped()
    }

    /// Zoomed by a factor (> 1 moves closer).
    pub fn zoomed(self, factor: f32) -> Self {
        if !factor.is_finite() || factor <= 0.0 {
            return self;
        }
        Self {
            distance: self.distance / factor,
            ..self
        }
        .clamped()
    }
}

/// The ray under a pointer: origin and direction in world space, from a point in
/// normalized device coordinates. `None` when the view matrix cannot be inverted.
pub fn pointer_ray(clip_from_world: Mat4, ndc: Vec2) -> Option<(Vec3, Vec3)> {
    if clip_from_world.determinant().abs() < 1e-12 {
        return None;
    }
    let world_from_clip = clip_from_world.inverse();
    let near = world_from_clip * Vec4::new(ndc.x, ndc.y, -1.0, 1.0);
    let far = world_from_clip * Vec4::new(ndc.x, ndc.y, 1.0, 1.0);
    let near = crate::math::divide_by_w(near)?;
    let far = crate::math::divide_by_w(far)?;
    let direction = (far - near).try_normalize()?;
    Some((near, direction))
}

/// Where the ray meets the plane through `point` with `normal`, if it does.
pub fn intersect_plane(origin: Vec3, direction: Vec3, point: Vec3, normal: Vec3) -> Option<Vec3> {
    let denom = direction.dot(normal);
    if denom.abs() < 1e-6 {
        return None;
    }
    let t = (point - origin).dot(normal) / denom;
    let hit = origin + direction * t;
    hit.is_finite().then_some(hit)
}

/// A world point projected to normalized device coordinates (x, y in [-1, 1] when visible),
/// or `None` when it is behind the camera.
pub fn ndc_from_world(clip_from_world: Mat4, point: Vec3) -> Option<Vec2> {
    let clip = clip_from_world * point.extend(1.0);
    if clip.w <= 1e-6 {
        return None;
    }
    let ndc = clip.truncate() / clip.w;
    ndc.is_finite().then(|| ndc.truncate())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_camera_looks_at_its_target() {
        let cam = OrbitCamera::new(Vec3::new(1.0, 2.0, 3.0), 30.0, 20.0, 8.0);
        let eye_from_world = cam.eye_from_world();
        let target_in_eye = eye_from_world.transform_point3(cam.target);
        assert!(target_in_eye.truncate().length() < 1e-4);
        assert!((target_in_eye.z + 8.0).abs() < 1e-4);
        let ndc = ndc_from_world(Camera::Orbit(cam).clip_from_world(1.5), cam.target);
        assert!(ndc.is_some_and(|p| p.length() < 1e-4));
    }

    #[test]
    fn orbit_limits_hold() {
        let cam = OrbitCamera::new(Vec3::ZERO, 350.0, 120.0, 1000.0);
        assert_eq!(cam.pitch_deg, OrbitCamera::MAX_PITCH_DEG);
        assert_eq!(cam.distance, OrbitCamera::MAX_DISTANCE);
        assert!((cam.yaw_deg + 10.0).abs() < 1e-3);
        let nan = OrbitCamera::new(Vec3::ZERO, f32::NAN, f32::NAN, f32::NAN);
        assert!(nan.eye_position().is_finite());
        assert_eq!(cam.zoomed(0.0), cam);
    }

    #[test]
    fn top_view_maps_x_right_and_minus_z_up() {
        let cam = Camera::ortho_looking_at(Vec3::Y * 10.0, Vec3::ZERO, Vec3::NEG_Z, 5.0, 20.0);
        let m = cam.clip_from_world(1.0);
        let right = ndc_from_world(m, Vec3::X).unwrap_or_default();
        let up = ndc_from_world(m, Vec3::NEG_Z).unwrap_or_default();
        assert!((right - Vec2::new(0.2, 0.0)).length() < 1e-5);
        assert!((up - Vec2::new(0.0, 0.2)).length() < 1e-5);
    }

    #[test]
    fn pointer_ray_hits_what_was_projected() {
        let cam = Camera::Orbit(OrbitCamera::new(Vec3::ZERO, 40.0, 25.0, 9.0));
        let m = cam.clip_from_world(1.3);
        let p = Vec3::new(0.7, -0.4, 1.1);
        let ndc = ndc_from_world(m, p).unwrap_or_default();
        let (origin, dir) = pointer_ray(m, ndc).unwrap_or((Vec3::ZERO, Vec3::X));
        let hit = intersect_plane(origin, dir, p, Vec3::Y).unwrap_or(Vec3::ZERO);
        assert!((hit - p).length() < 1e-3, "{hit} vs {p}");
        assert!(pointer_ray(Mat4::ZERO, Vec2::ZERO).is_none());
    }

    #[test]
    fn uploaded_matrix_is_the_remap_times_the_shown_one() {
        let cam = Camera::Orbit(OrbitCamera::new(Vec3::ZERO, 0.0, 0.0, 5.0));
        assert_eq!(
            cam.gpu_clip_from_world(2.0),
            wgpu_from_gl_clip() * cam.clip_from_eye(2.0) * cam.eye_from_world()
        );
    }
}
