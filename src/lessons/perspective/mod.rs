//! Lesson 1 — simple perspective projection (LESSONS.md §1), id `perspective`.
//!
//! Link keys: `d` (the plane z = d), `p` (the point x,y,z), `step` (0 = p, 1 = M·p,
//! 2 = after ÷w), `obj` (show the cube, 1/0), `o` (cube centre x,y,z), `track` (the
//! vertex followed through the chain: `p` or a cube corner `c1`…`c8`), `yaw`, `pitch`,
//! `dist` (world camera, degrees and units).

pub mod math;

use glam::{Mat4, Vec3, Vec4};

use self::math::{closed_form, project, simple_perspective, Degenerate, Projection, Side};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::{OrbitParams, Scalar, Vector3, XYZ};
use crate::lesson::Lesson;
use crate::numfmt::{num, vec3};
use crate::report::{vertex_stages, ChainEntry, Fact, MatrixEntry, Notice, Report};
use crate::scene::{
    Camera, Layers, Material, MeshKind, OrbitCamera, Rgba, Scene, ShadowDraw, ShadowPaint, View,
    LAYER_IMAGE, LAYER_WORLD,
};
use crate::url_state::{StateReader, StateWriter, Warning};

/// Lesson-specific layers: labels that only the top or the side view shows.
const LAYER_TOP: Layers = 4;
const LAYER_SIDE: Layers = 8;
/// Long labels that only the world view has room for.
const LAYER_WORLD_TEXT: Layers = 16;
const LAYER_PLANAR: Layers = LAYER_WORLD | LAYER_TOP | LAYER_SIDE;

const D: Scalar = Scalar {
    key: "d",
    min: -10.0,
    max: 10.0,
    default: -2.0,
    step: 0.01,
    unit: "",
};
const P: Vector3 = Vector3 {
    key: "p",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::new(1.0, 0.5, -4.0),
    step: 0.01,
    unit: "",
};
const O: Vector3 = Vector3 {
    key: "o",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::new(-1.2, -0.6, -5.0),
    step: 0.01,
    unit: "",
};
const STEPS: usize = 2;
const CHAIN: &str = "Mp";
const HANDLE_P: u32 = 0;
const HANDLE_CUBE: u32 = 1;
/// Cube corner i has handle `HANDLE_CORNER + i`.
const HANDLE_CORNER: u32 = 10;
/// Link names of the vertex the chain follows.
const TRACK_OPTIONS: [(&str, Option<u8>); 9] = [
    ("p", None),
    ("c1", Some(0)),
    ("c2", Some(1)),
    ("c3", Some(2)),
    ("c4", Some(3)),
    ("c5", Some(4)),
    ("c6", Some(5)),
    ("c7", Some(6)),
    ("c8", Some(7)),
];
/// Cube corners closer than this to the centre plane (in w = z/d) are not projected.
const MIN_CUBE_W: f32 = 0.1;
const CUBE_SIZE: f32 = 1.0;
const CAMERA_TARGET: Vec3 = Vec3::new(0.0, 0.0, -2.0);

const BACKGROUND: Rgba = Rgba::rgb(0.12, 0.15, 0.18);
const POINT_COLOR: Rgba = Rgba::rgb(1.0, 0.6, 0.1);
/// The projected point p' (tests look for this colour).
pub const IMAGE_COLOR: Rgba = Rgba::rgb(0.95, 0.3, 0.85);
const PROJECTOR_COLOR: Rgba = Rgba::rgb(0.98, 0.85, 0.3);
const PLANE_COLOR: Rgba = Rgba::rgb(0.45, 0.7, 1.0);
const PLANE_EDGE: Rgba = Rgba::rgb(0.55, 0.78, 1.0);
const CUBE_COLOR: Rgba = Rgba::rgb(0.3, 0.75, 0.7);
const CUBE_IMAGE_COLOR: Rgba = Rgba::rgb(0.22, 0.6, 0.56);
const CORNER_COLOR: Rgba = Rgba::rgb(0.1, 0.3, 0.28);
const HELPER_COLOR: Rgba = Rgba::rgb(0.7, 0.72, 0.75);
const TEXT_COLOR: Rgba = Rgba::rgb(0.92, 0.93, 0.95);

/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
const CAMERA: OrbitParams = OrbitParams {
    target: CAMERA_TARGET,
    yaw_deg: 55.0,
    pitch_deg: 20.0,
    distance: 10.0,
    min_distance: 1.0,
};

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("perspective.toml")
}

/// The lesson and its state.
pub struct Perspective {
    d: f32,
    p: Vec3,
    step: usize,
    show_cube: bool,
    cube_center: Vec3,
    camera: OrbitCamera,
    /// The vertex followed through the chain: p (`None`) or a cube corner.
    tracked: Option<u8>,
    /// The last d with a defined projection: the picture keeps it while d = 0.
    last_valid_d: f32,
}

impl Default for Perspective {
    fn default() -> Self {
        Self {
            d: D.default,
            p: P.default,
            step: STEPS,
            show_cube: true,
            cube_center: O.default,
            camera: CAMERA.default_camera(),
            tracked: None,
            last_valid_d: D.default,
        }
    }
}

impl Perspective {
    /// Rounds everything to its step and remembers the last valid d.
    fn settle(&mut self) {
        self.d = D.settle(self.d);
        self.p = P.settle(self.p);
        self.cube_center = O.settle(self.cube_center);
        self.step = self.step.min(STEPS);
        self.camera = CAMERA.settle(self.camera);
        if simple_perspective(self.d).is_ok() {
            self.last_valid_d = self.d;
        }
        if !self.show_cube {
            self.tracked = None;
        }
    }

    /// The followed vertex: its name in the chain and its position.
    fn tracked_vertex(&self) -> (String, Vec3) {
        match self.tracked {
            Some(i) if self.show_cube => (
                format!("v{}", i + 1),
                self.cube_corners()[usize::from(i) % 8],
            ),
            _ => ("p".to_owned(), self.p),
        }
    }

    /// The d the picture is drawn with (the last valid one while d = 0).
    fn picture_d(&self) -> f32 {
        if simple_perspective(self.d).is_ok() {
            self.d
        } else {
            self.last_valid_d
        }
    }

    fn world_from_cube(&self) -> Mat4 {
        Mat4::from_translation(self.cube_center)
            * Mat4::from_rotation_y(30f32.to_radians())
            * Mat4::from_scale(Vec3::splat(CUBE_SIZE))
    }

    /// The cube's eight corners in world space.
    fn cube_corners(&self) -> [Vec3; 8] {
        crate::scene::mesh::cube_corners(self.world_from_cube())
    }

    /// Whether every cube corner is clearly in front of the centre (so its image is finite).
    fn cube_projects(&self, d: f32) -> bool {
        self.cube_corners()
            .iter()
            .all(|corner| corner.z / d > MIN_CUBE_W)
    }

    fn text(&self, lang: Language, key: &'static str) -> &'static str {
        catalog().get(lang, key)
    }

    /// Half the side of the drawn plane: large enough for p, its image and the cube.
    fn plane_half(&self, projection: Option<&Projection>) -> f32 {
        let mut extent = self.p.x.abs().max(self.p.y.abs()).max(2.0);
        if let Some(image) = projection.and_then(|p| p.projected) {
            extent = extent.max(image.x.abs()).max(image.y.abs());
        }
        (extent * 1.25).min(15.0)
    }
}

impl Lesson for Perspective {
    fn id(&self) -> &'static str {
        "perspective"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.d = D.read(&mut r);
        self.p = P.read(&mut r);
        self.step = r.int("step", 0..=STEPS as i32, STEPS as i32) as usize;
        self.show_cube = r.boolean("obj", true);
        self.cube_center = O.read(&mut r);
        self.tracked = r.choice("track", &TRACK_OPTIONS, None);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    fn state_query(&self) -> String {
        let mut w = StateWriter::new();
        D.write(&mut w, self.d);
        P.write(&mut w, self.p);
        w.int("step", self.step as i32);
        w.boolean("obj", self.show_cube);
        O.write(&mut w, self.cube_center);
        let track = TRACK_OPTIONS
            .iter()
            .find(|(_, v)| *v == self.tracked)
            .map_or("p", |(name, _)| name);
        w.choice("track", track);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    fn report(&self, lang: Language) -> Report {
        let t = |key| self.text(lang, key);
        let m = simple_perspective(self.d)
            .map_err(|Degenerate::PlaneThroughCentre| t("undefined_d_zero").to_owned());
        let matrix = MatrixEntry::new("M", t("matrix_m"), "M(d)", m.clone()).with_cells([
            ["1", "0", "0", "0"],
            ["0", "1", "0", "0"],
            ["0", "0", "1", "0"],
            ["0", "0", "1/d", "0"],
        ]);
        let (vertex_name, vertex_position) = self.tracked_vertex();
        let chain = ChainEntry {
            id: CHAIN.to_owned(),
            name: t("chain_name").to_owned(),
            factors: vec!["M".to_owned()],
            divide: true,
            step: self.step,
            vertex_name,
            captions: vec![
                t("step_0").to_owned(),
                t("step_1").to_owned(),
                t("step_2").to_owned(),
            ],
        };
        let vertex = vertex_stages(
            &chain,
            std::slice::from_ref(&m),
            vertex_position.extend(1.0),
            t("at_infinity_short"),
        );

        let mut notices = Vec::new();
        let mut facts = Vec::new();
        let fill = |key, args: &[(&str, String)]| catalog().fill(lang, key, args);
        match project(self.p, self.d) {
            Err(Degenerate::PlaneThroughCentre) => notices.push(Notice::warning(fill(
                "notice_d_zero",
                &[("d", num(self.last_valid_d, 2))],
            ))),
            Ok(projection) => {
                match projection.side {
                    Side::AtInfinity => notices.push(Notice::warning(t("notice_at_infinity"))),
                    Side::Behind => notices.push(Notice::warning(t("notice_behind"))),
                    Side::InFront => {}
                }
                // The check runs on the followed vertex (p or a cube corner).
                let closed = closed_form(vertex_position, self.d);
                let tracked = project(vertex_position, self.d).ok();
                facts.push(Fact {
                    label: t("fact_closed_form").to_owned(),
                    value: closed.map_or_else(
                        || t("at_infinity_short").to_owned(),
                        |xy| format!("({}, {})", num(xy.x, 3), num(xy.y, 3)),
                    ),
                });
                facts.push(Fact {
                    label: t("fact_matrix_route").to_owned(),
                    value: tracked.and_then(|t| t.projected).map_or_else(
                        || t("at_infinity_short").to_owned(),
                        |p| format!("({}, {})", num(p.x, 3), num(p.y, 3)),
                    ),
                });
                facts.push(Fact {
                    label: "w = z/d".to_owned(),
                    value: num(tracked.map_or(0.0, |t| t.q.w), 3),
                });
            }
        }
        if self.d > 0.0 {
            notices.push(Notice::info(t("notice_d_positive")));
        }
        if self.show_cube && !self.cube_projects(self.picture_d()) {
            notices.push(Notice::info(t("notice_cube_not_projected")));
        }
        Report {
            matrices: vec![matrix],
            chains: vec![chain],
            vertex,
            facts,
            notices,
        }
    }

    fn scene(&self, lang: Language) -> Scene {
        let t = |key| self.text(lang, key);
        let d = self.picture_d();
        // `d` here is always valid, so the projection exists.
        let projection = project(self.p, d).ok();
        let mut scene = Scene::default();
        let half = self.plane_half(projection.as_ref());

        // Axes, the centre of projection and the plane z = d.
        scene.axes(1.5, LAYER_WORLD);
        scene.point(Vec3::ZERO, Rgba::WHITE, 12.0, LAYER_PLANAR);
        scene.label(
            Vec3::new(0.15, -0.35, 0.0),
            t("label_centre"),
            TEXT_COLOR,
            LAYER_WORLD_TEXT,
        );
        scene.label(
            Vec3::new(0.15, -0.15, 0.15),
            "C",
            TEXT_COLOR,
            LAYER_TOP | LAYER_SIDE,
        );
        let world_from_plane = Mat4::from_translation(Vec3::new(0.0, 0.0, d))
            * Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2)
            * Mat4::from_scale(Vec3::new(2.0 * half, 1.0, 2.0 * half));
        scene.mesh(
            MeshKind::Plane,
            world_from_plane,
            Material::unlit(PLANE_COLOR.with_alpha(0.22)),
            LAYER_WORLD,
        );
        let corners = [(-half, -half), (half, -half), (half, half), (-half, half)]
            .map(|(x, y)| Vec3::new(x, y, d));
        for i in 0..4 {
            scene.line(
                corners[i],
                corners[(i + 1) % 4],
                PLANE_EDGE,
                2.0,
                LAYER_PLANAR,
            );
        }
        scene.label(
            Vec3::new(half, half, d),
            t("label_plane"),
            PLANE_EDGE,
            LAYER_WORLD_TEXT,
        );
        scene.label(
            Vec3::new(half * 0.6, half * 0.6, d - 0.1),
            format!("d = {}", num(d, 2)),
            PLANE_EDGE,
            LAYER_TOP | LAYER_SIDE,
        );
        // z axis in the top and side views (the optical axis).
        scene
            .line(
                Vec3::new(0.0, 0.0, 2.0),
                Vec3::new(0.0, 0.0, -12.0),
                Rgba::AXIS_Z,
                1.5,
                LAYER_TOP | LAYER_SIDE,
            )
            .dash_px = 6.0;

        // The point p (draggable) and the projector through the centre.
        scene.point(self.p, POINT_COLOR, 16.0, LAYER_PLANAR).on_top = true;
        scene.handle(HANDLE_P, self.p, None, LAYER_PLANAR);
        let p_text = if self.step == 1 {
            format!(
                "q = (x, y, z, z/d) = {}",
                crate::numfmt::vec4(self.p.extend(self.p.z / d), 2)
            )
        } else {
            format!("p = {}", vec3(self.p, 2))
        };
        scene.label(
            self.p + Vec3::new(0.2, 0.25, 0.0),
            p_text,
            POINT_COLOR,
            LAYER_WORLD_TEXT,
        );
        scene.label(
            self.p + Vec3::new(0.15, 0.15, -0.15),
            "p",
            POINT_COLOR,
            LAYER_TOP | LAYER_SIDE,
        );

        if let Some(projection) = projection {
            let projector_width = if self.step >= 1 { 3.0 } else { 1.5 };
            let projector_dash = if self.step == 0 { 8.0 } else { 0.0 };
            let projector = |scene: &mut Scene, a: Vec3, b: Vec3| {
                scene
                    .line(a, b, PROJECTOR_COLOR, projector_width, LAYER_PLANAR)
                    .dash_px = projector_dash;
            };
            match (projection.side, projection.projected) {
                (Side::InFront, Some(image)) => {
                    let far = if image.length() > self.p.length() {
                        image
                    } else {
                        self.p
                    };
                    projector(&mut scene, Vec3::ZERO, far * 1.1);
                }
                (Side::Behind, Some(image)) => projector(&mut scene, self.p, image),
                _ => {
                    // Parallel to the plane: the projector runs off to infinity.
                    let direction = self.p.normalize_or(Vec3::X);
                    projector(&mut scene, Vec3::ZERO, direction * 30.0);
                }
            }
            if let (2, Some(image)) = (self.step, projection.projected) {
                scene
                    .point(image, IMAGE_COLOR, 16.0, LAYER_PLANAR | LAYER_IMAGE)
                    .on_top = true;
                scene.label(
                    image + Vec3::new(0.2, -0.35, 0.0),
                    format!("p' = {}", vec3(image, 2)),
                    IMAGE_COLOR,
                    LAYER_WORLD_TEXT | LAYER_IMAGE,
                );
                scene.label(
                    image + Vec3::new(0.15, 0.15, 0.15),
                    "p'",
                    IMAGE_COLOR,
                    LAYER_TOP | LAYER_SIDE,
                );
                // Similar triangles: x against z, x_p against d (top); y likewise (side).
                let helper = |scene: &mut Scene, from: Vec3, to: Vec3, layers| {
                    scene.line(from, to, HELPER_COLOR, 1.5, layers).dash_px = 4.0;
                };
                helper(
                    &mut scene,
                    self.p,
                    Vec3::new(0.0, self.p.y, self.p.z),
                    LAYER_TOP,
                );
                helper(
                    &mut scene,
                    image,
                    Vec3::new(0.0, image.y, image.z),
                    LAYER_TOP,
                );
                helper(
                    &mut scene,
                    self.p,
                    Vec3::new(self.p.x, 0.0, self.p.z),
                    LAYER_SIDE,
                );
                helper(
                    &mut scene,
                    image,
                    Vec3::new(image.x, 0.0, image.z),
                    LAYER_SIDE,
                );
                scene.label(
                    Vec3::new(self.p.x * 0.5, self.p.y, self.p.z + 0.3),
                    "x",
                    HELPER_COLOR,
                    LAYER_TOP,
                );
                scene.label(
                    Vec3::new(image.x * 0.5, image.y, image.z + 0.3),
                    "x_p",
                    IMAGE_COLOR,
                    LAYER_TOP,
                );
                scene.label(
                    Vec3::new(self.p.x, self.p.y * 0.5, self.p.z + 0.3),
                    "y",
                    HELPER_COLOR,
                    LAYER_SIDE,
                );
                scene.label(
                    Vec3::new(image.x, image.y * 0.5, image.z + 0.3),
                    "y_p",
                    IMAGE_COLOR,
                    LAYER_SIDE,
                );
            }
        }

        // The cube, and (after the division) its image, drawn flat on the plane by M.
        if self.show_cube {
            let world_from_cube = self.world_from_cube();
            scene.mesh(
                MeshKind::Cube,
                world_from_cube,
                Material::lit(CUBE_COLOR),
                LAYER_PLANAR,
            );
            scene.handle(HANDLE_CUBE, self.cube_center, None, LAYER_PLANAR);
            for (i, corner) in self.cube_corners().into_iter().enumerate() {
                let tracked = self.tracked == Some(i as u8);
                let size = if tracked { 14.0 } else { 7.0 };
                let color = if tracked { Rgba::WHITE } else { CORNER_COLOR };
                scene.point(corner, color, size, LAYER_PLANAR).on_top = tracked;
                scene.handle(HANDLE_CORNER + i as u32, corner, None, LAYER_PLANAR);
                if tracked {
                    scene.label(
                        corner + Vec3::new(0.12, 0.12, 0.0),
                        format!("v{}", i + 1),
                        Rgba::WHITE,
                        LAYER_PLANAR,
                    );
                    let image = project(corner, d).ok().and_then(|p| p.projected);
                    if let (2, Some(image), true) = (self.step, image, self.cube_projects(d)) {
                        scene
                            .point(image, Rgba::WHITE, 12.0, LAYER_PLANAR | LAYER_IMAGE)
                            .on_top = true;
                        scene
                            .line(
                                corner,
                                image,
                                Rgba::WHITE.with_alpha(0.6),
                                1.5,
                                LAYER_PLANAR,
                            )
                            .dash_px = 5.0;
                    }
                }
            }
            if let (2, Ok(m)) = (self.step, simple_perspective(d)) {
                if self.cube_projects(d) {
                    scene.shadows.push(ShadowDraw {
                        mesh: MeshKind::Cube,
                        world_from_object: world_from_cube,
                        shadow_from_world: m,
                        paint: ShadowPaint::Tint(CUBE_IMAGE_COLOR.with_alpha(0.85)),
                        pass: 0,
                        layers: LAYER_WORLD | LAYER_IMAGE,
                        only_on_receivers: false,
                    });
                }
            }
        }

        // The image plane as the eye sees it: axes x_p, y_p.
        let image_half = self.image_half(projection.as_ref(), d);
        if self.step < STEPS {
            let at = Vec3::new(-image_half * 0.9, -image_half * 0.8, d);
            scene.label(at, t("image_after_division"), TEXT_COLOR, LAYER_IMAGE);
        }
        scene.line(
            Vec3::new(-image_half * 2.0, 0.0, d),
            Vec3::new(image_half * 2.0, 0.0, d),
            Rgba::AXIS_X,
            1.5,
            LAYER_IMAGE,
        );
        scene.line(
            Vec3::new(0.0, -image_half * 2.0, d),
            Vec3::new(0.0, image_half * 2.0, d),
            Rgba::AXIS_Y,
            1.5,
            LAYER_IMAGE,
        );
        scene.label(
            Vec3::new(image_half * 0.85, 0.08 * image_half, d),
            "x_p",
            Rgba::AXIS_X,
            LAYER_IMAGE,
        );
        scene.label(
            Vec3::new(0.04 * image_half, image_half * 0.85, d),
            "y_p",
            Rgba::AXIS_Y,
            LAYER_IMAGE,
        );
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = |key| self.text(lang, key).to_owned();
        let d = self.picture_d();
        let projection = project(self.p, d).ok();
        // Fit the top and side views around the centre, p, its image and the plane.
        let mut lo = Vec3::new(-1.0, -1.0, d.min(0.0) - 0.5);
        let mut hi = Vec3::new(1.0, 1.0, d.max(0.0) + 0.5);
        let mut include = |v: Vec3| {
            if v.is_finite() && v.abs().max_element() < 50.0 {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        };
        include(self.p);
        if let Some(image) = projection.and_then(|p| p.projected) {
            include(image);
        }
        if self.show_cube {
            include(self.cube_center - Vec3::splat(0.8));
            include(self.cube_center + Vec3::splat(0.8));
        }
        let center = (lo + hi) * 0.5;
        let extent = (hi - lo) * 0.5;
        let top_half = extent.x.max(extent.z) * 1.2 + 0.3;
        let side_half = extent.y.max(extent.z) * 1.2 + 0.3;
        let image_half = self.image_half(projection.as_ref(), d);
        let view = |id, title, camera, layers| View {
            id,
            title,
            camera,
            layers,
            background: BACKGROUND,
        };
        vec![
            view(
                "world",
                t("view_world"),
                Camera::Orbit(self.camera),
                LAYER_WORLD | LAYER_WORLD_TEXT,
            ),
            view(
                "image",
                t("view_image"),
                // From the centre of projection, looking down −z: screen x = x_p, y = y_p.
                Camera::ortho_looking_at(
                    Vec3::ZERO,
                    Vec3::NEG_Z,
                    Vec3::Y,
                    image_half,
                    d.abs() + 20.0,
                ),
                LAYER_IMAGE,
            ),
            view(
                "top",
                t("view_top"),
                Camera::ortho_looking_at(
                    Vec3::new(center.x, 60.0, center.z),
                    Vec3::new(center.x, 0.0, center.z),
                    Vec3::NEG_Z,
                    top_half,
                    200.0,
                ),
                LAYER_WORLD | LAYER_TOP,
            ),
            view(
                "side",
                t("view_side"),
                Camera::ortho_looking_at(
                    Vec3::new(60.0, center.y, center.z),
                    Vec3::new(0.0, center.y, center.z),
                    Vec3::Y,
                    side_half,
                    200.0,
                ),
                LAYER_WORLD | LAYER_SIDE,
            ),
        ]
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        D.slider(ui, t("param_d"), &mut self.d);
        P.drag(ui, t("param_p"), &mut self.p);
        ui.checkbox(&mut self.show_cube, t("param_obj"));
        if self.show_cube {
            O.drag(ui, t("param_o"), &mut self.cube_center);
        }
        CAMERA.ui(ui, lang, &mut self.camera);
        ui.horizontal_wrapped(|ui| {
            ui.label(t("presets"));
            let presets: [(&str, f32, Vec3); 4] = [
                ("preset_lecture", -2.0, Vec3::new(1.0, 0.5, -4.0)),
                ("preset_far", -2.0, Vec3::new(3.0, 2.0, -9.0)),
                ("preset_infinity", -2.0, Vec3::new(1.5, 1.0, 0.0)),
                ("preset_behind", -2.0, Vec3::new(1.0, 0.8, 2.5)),
            ];
            for (key, d, p) in presets {
                if ui.button(t(key)).clicked() {
                    self.d = d;
                    self.p = p;
                }
            }
        });
        self.settle();
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            HANDLE_P => self.p = point_in_world,
            HANDLE_CUBE => self.cube_center = point_in_world,
            corner if (HANDLE_CORNER..HANDLE_CORNER + 8).contains(&corner) => {
                // Dragging a corner moves the whole cube with it.
                let i = (corner - HANDLE_CORNER) as usize;
                self.cube_center += point_in_world - self.cube_corners()[i];
            }
            _ => {}
        }
        self.settle();
    }

    fn pick_handle(&mut self, handle: u32) {
        match handle {
            HANDLE_P => self.tracked = None,
            corner if (HANDLE_CORNER..HANDLE_CORNER + 8).contains(&corner) => {
                self.tracked = Some((corner - HANDLE_CORNER) as u8);
            }
            _ => {}
        }
        self.settle();
    }

    fn set_orbit(&mut self, view: &str, camera: OrbitCamera) {
        if view == "world" {
            self.camera = camera;
            self.settle();
        }
    }

    fn set_step(&mut self, chain: &str, step: usize) {
        if chain == CHAIN {
            self.step = step.min(STEPS);
        }
    }
}

impl Perspective {
    /// Half height of the image view: room for p' and the cube's image.
    fn image_half(&self, projection: Option<&Projection>, d: f32) -> f32 {
        let mut extent: f32 = 1.5;
        if let Some(image) = projection.and_then(|p| p.projected) {
            if image.abs().max_element() < 40.0 {
                extent = extent.max(image.x.abs()).max(image.y.abs());
            }
        }
        if self.show_cube && self.cube_projects(d) {
            for corner in self.cube_corners() {
                if let Some(image) = project(corner, d).ok().and_then(|p| p.projected) {
                    extent = extent.max(image.x.abs()).max(image.y.abs());
                }
            }
        }
        (extent * 1.3).min(40.0)
    }
}

/// The projected point of the default state, for tests that probe pixels.
pub fn default_image_point() -> Option<Vec4> {
    let lesson = Perspective::default();
    project(lesson.p, lesson.d)
        .ok()
        .and_then(|p| p.projected)
        .map(|p| p.extend(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::Severity;

    #[test]
    fn state_round_trips_through_the_link() {
        let mut lesson = Perspective::default();
        let link = "d=-3.5&p=2,-1,-6&step=1&obj=1&o=1,1,-3&track=c3&yaw=10&pitch=-5&dist=20";
        let warnings = lesson.load_state(link);
        assert!(warnings.is_empty(), "{warnings:?}");
        let query = lesson.state_query();
        assert_eq!(query, link);
        let mut again = Perspective::default();
        assert!(again.load_state(&query).is_empty());
        assert_eq!(again.state_query(), query);
    }

    #[test]
    fn bad_values_fall_back_one_by_one() {
        let mut lesson = Perspective::default();
        let warnings = lesson.load_state("d=banana&p=1,2,3&step=7&pitch=400");
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert_eq!(lesson.d, D.default);
        assert_eq!(lesson.p, Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(lesson.step, STEPS);
    }

    #[test]
    fn d_zero_keeps_the_last_valid_picture_and_explains() {
        let mut lesson = Perspective::default();
        lesson.load_state("d=-3");
        lesson.d = 0.0;
        lesson.settle();
        assert_eq!(lesson.picture_d(), -3.0);
        for lang in Language::ALL {
            let report = lesson.report(lang);
            assert!(report.matrices[0].value.is_err());
            assert!(report
                .notices
                .iter()
                .any(|n| n.severity == Severity::Warning));
            assert!(report
                .vertex
                .iter()
                .all(|s| s.homogeneous.is_none_or(|h| h.is_finite())));
        }
    }

    #[test]
    fn every_notice_and_label_has_text_in_both_languages() {
        assert!(
            catalog().mismatched_keys().is_empty(),
            "{:?}",
            catalog().mismatched_keys()
        );
        let states = [
            "", "d=0", "p=1,1,0", "p=1,1,3", "d=2", "o=0,0,1", "step=0", "step=1",
        ];
        for state in states {
            let mut lesson = Perspective::default();
            lesson.load_state(state);
            for lang in Language::ALL {
                let report = lesson.report(lang);
                let texts = report
                    .notices
                    .iter()
                    .map(|n| n.text.clone())
                    .chain(report.chains[0].captions.iter().cloned())
                    .chain(report.facts.iter().map(|f| f.label.clone()))
                    .chain(lesson.views(lang).into_iter().map(|v| v.title))
                    .chain(lesson.scene(lang).labels.into_iter().map(|l| l.text));
                for text in texts {
                    assert!(
                        !text.contains('{') && !crate::i18n::looks_like_a_key(&text),
                        "{state}: {text}"
                    );
                    let tokens = text.split(|c: char| !c.is_alphanumeric());
                    assert!(
                        tokens.clone().all(|w| w != "NaN" && w != "inf"),
                        "{state}: {text}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_picked_corner_is_followed_through_the_chain() {
        let mut lesson = Perspective::default();
        lesson.pick_handle(HANDLE_CORNER + 2);
        let corner = lesson.cube_corners()[2];
        let report = lesson.report(Language::English);
        assert_eq!(report.chains[0].vertex_name, "v3");
        assert_eq!(report.vertex[0].homogeneous, Some(corner.extend(1.0)));
        let expected = project(corner, lesson.d).ok().and_then(|p| p.projected);
        assert_eq!(report.vertex[1].divided, expected);
        assert!(lesson.state_query().contains("track=c3"));
        lesson.pick_handle(HANDLE_P);
        assert!(lesson.state_query().contains("track=p"));
    }

    #[test]
    fn the_image_drawn_is_m_applied_to_the_cube() {
        let lesson = Perspective::default();
        let scene = lesson.scene(Language::Pt);
        let shadow = scene
            .shadows
            .first()
            .expect("the cube's image is drawn at step 2");
        assert_eq!(Ok(shadow.shadow_from_world), simple_perspective(lesson.d));
        let report = lesson.report(Language::Pt);
        assert_eq!(report.matrices[0].value, Ok(shadow.shadow_from_world));
    }
}
