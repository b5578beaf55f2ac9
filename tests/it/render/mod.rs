//! Rendering on a software adapter (lavapipe or llvmpipe), checked by pixel probes where
//! the math says things must land, and by colours computed on the CPU. One file per
//! subject; the helpers every file uses are here.
#![expect(
    clippy::expect_used,
    reason = "helpers of tests stop at the line that failed, as the tests do"
)]

mod hierarchy;
mod normalization;
mod particles;
mod perspective;
mod renderer;
mod shading;
mod shadow;

use glam::Vec3;
use lousa::app::link::AppLink;
use lousa::i18n::Language;
use lousa::lesson::Lesson;
use lousa::lessons::registry;
use lousa::render::headless::HeadlessGpu;
use lousa::render::readback::Picture;
use lousa::scene::camera::ndc_from_world;
use lousa::scene::palette;
use lousa::scene::View;

/// The size of most test pictures.
const SIZE: [u32; 2] = [400, 300];

/// The followed point's colour (p′, q, the tracked corner, the robot's tip) as it appears in
/// a picture.
fn followed() -> [u8; 3] {
    palette::FOLLOWED.to_srgb_u8()
}

/// The views' background as it appears in a picture.
fn background() -> [u8; 3] {
    palette::BACKGROUND.to_srgb_u8()
}

fn gpu() -> HeadlessGpu {
    HeadlessGpu::new()
        .expect("a wgpu adapter: install mesa-vulkan-drivers (lavapipe) for a software one")
}

/// A lesson opened at a link (`#<id>?<state>`), which must have nothing to complain about.
fn lesson_at(link: &str) -> Box<dyn Lesson> {
    let mut lessons = registry();
    let (parsed, mut warnings) = AppLink::parse(link);
    let opened = parsed.open(&mut lessons);
    warnings.extend(opened.warnings);
    assert!(warnings.is_empty(), "{link}: {warnings:?}");
    lessons.swap_remove(opened.index)
}

/// Where a world point lands in a picture of `size` rendered through `view`.
fn pixel_of(view: &View, size: [u32; 2], point: Vec3) -> (u32, u32) {
    let aspect = size[0] as f32 / size[1] as f32;
    let ndc =
        ndc_from_world(view.camera.clip_from_world(aspect), point).expect("in front of the camera");
    let x = (ndc.x * 0.5 + 0.5) * size[0] as f32;
    let y = (0.5 - ndc.y * 0.5) * size[1] as f32;
    (x as u32, y as u32)
}

fn assert_pixel(
    picture: &Picture,
    (x, y): (u32, u32),
    expected: [u8; 3],
    tolerance: u8,
    what: &str,
) {
    let p = picture
        .pixel(x, y)
        .unwrap_or_else(|| panic!("{what}: ({x}, {y}) is outside the picture"));
    let ok = (0..3).all(|i| p[i].abs_diff(expected[i]) <= tolerance);
    assert!(
        ok,
        "{what}: pixel ({x}, {y}) is {:?}, expected {expected:?} ± {tolerance}",
        &p[..3]
    );
}

fn count_color(picture: &Picture, color: [u8; 3], tolerance: u8) -> usize {
    picture
        .rgba
        .chunks(4)
        .filter(|p| (0..3).all(|i| p[i].abs_diff(color[i]) <= tolerance))
        .count()
}

/// A lesson's view `view_id` and its picture at [`SIZE`].
fn render_view(gpu: &mut HeadlessGpu, lesson: &dyn Lesson, view_id: &str) -> (Picture, View) {
    let view = lesson
        .views(Language::Pt)
        .into_iter()
        .find(|v| v.id == view_id)
        .expect("view exists");
    let picture = gpu
        .render(&lesson.scene(Language::Pt), &view, SIZE)
        .expect("renders");
    (picture, view)
}
