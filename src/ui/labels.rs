//! Where a view's labels go: a greedy placement that keeps every label inside its view and
//! away from the others (and from the title and the export button), with a leader line back
//! to its point when it had to move away from it.

use egui::{Pos2, Rect, Vec2};

/// Font size of the labels drawn over a view, in points (before the look's text factor).
pub const LABEL_SIZE: f32 = 13.0;

/// Screen position of a world point in `rect`, when in front of the camera.
pub fn screen_of(clip_from_world: glam::Mat4, rect: Rect, point: glam::Vec3) -> Option<Pos2> {
    let ndc = crate::scene::camera::ndc_from_world(clip_from_world, point)?;
    Some(Pos2::new(
        rect.center().x + ndc.x * rect.width() * 0.5,
        rect.center().y - ndc.y * rect.height() * 0.5,
    ))
}

/// Gap between a label and its point, in points.
const GAP: f32 = 3.0;
/// How far (points) a label may be moved away from its point, ring by ring.
const RINGS: [f32; 4] = [0.0, 14.0, 28.0, 48.0];

/// A label to place: its point on screen and its text's size.
#[derive(Clone, Copy, Debug)]
pub struct Wanted {
    pub anchor: Pos2,
    pub size: Vec2,
}

/// Where a label went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placed {
    /// The index of the label in the list given to [`place`].
    pub index: usize,
    pub rect: Rect,
    pub anchor: Pos2,
    /// The label was moved away from its point: draw a line back to it.
    pub leader: bool,
}

/// Places `labels` inside `bounds`, in order (earlier labels get the better spots), avoiding
/// `avoid` and each other. A label whose point is outside `bounds` is left out (its point is
/// not in the picture either); one too big for the view is left out as well. Where no spot
/// is free, the label goes where it overlaps least.
pub fn place(bounds: Rect, labels: &[Wanted], avoid: &[Rect]) -> Vec<Placed> {
    // A gap around what is avoided, so that a label does not touch a title's chip either.
    let mut taken: Vec<Rect> = avoid.iter().map(|r| r.expand(GAP)).collect();
    let mut placed = Vec::new();
    for (index, label) in labels.iter().enumerate() {
        let fits = label.size.x <= bounds.width() && label.size.y <= bounds.height();
        if !bounds.contains(label.anchor) || !fits || !label.anchor.is_finite() {
            continue;
        }
        let mut best: Option<(f32, Rect, bool)> = None;
        'search: for (ring_index, ring) in RINGS.iter().enumerate() {
            for rect in candidates(label.anchor, label.size, *ring) {
                let rect = keep_inside(rect, bounds);
                let overlap: f32 = taken.iter().map(|t| overlap_area(*t, rect)).sum();
                let leader = ring_index > 0 || rect.distance_to_pos(label.anchor) > GAP * 2.0;
                // Prefer no overlap, then the nearest ring.
                let score = overlap * 1000.0 + ring_index as f32;
                if best.is_none_or(|(s, _, _)| score < s) {
                    best = Some((score, rect, leader));
                }
                if overlap == 0.0 {
                    break 'search;
                }
            }
        }
        if let Some((_, rect, leader)) = best {
            taken.push(rect.expand(1.0));
            placed.push(Placed {
                index,
                rect,
                anchor: label.anchor,
                leader,
            });
        }
    }
    placed
}

/// The markers of `scene`'s points seen through `layers`, as rectangles for [`place`] to keep
/// labels off: `screen_of` takes a point to the picture, `units_per_pixel` a marker's size
/// in pixels to the picture's units.
pub fn point_marks(
    scene: &crate::scene::Scene,
    layers: crate::scene::Layers,
    screen_of: impl Fn(glam::Vec3) -> Option<Pos2>,
    units_per_pixel: f32,
) -> Vec<Rect> {
    scene
        .points
        .iter()
        .filter(|p| p.layers & layers != 0)
        .filter_map(|p| {
            let side = p.size_px * units_per_pixel;
            Some(Rect::from_center_size(
                screen_of(p.position)?,
                Vec2::splat(side),
            ))
        })
        .filter(Rect::is_finite)
        .collect()
}

/// Spots around `anchor` at `distance`: right-above (the usual one), right-below, left-above,
/// left-below, above, below.
fn candidates(anchor: Pos2, size: Vec2, distance: f32) -> [Rect; 6] {
    let d = GAP + distance;
    let at = |min: Pos2| Rect::from_min_size(min, size);
    [
        at(Pos2::new(anchor.x + d, anchor.y - d - size.y)),
        at(Pos2::new(anchor.x + d, anchor.y + d)),
        at(Pos2::new(anchor.x - d - size.x, anchor.y - d - size.y)),
        at(Pos2::new(anchor.x - d - size.x, anchor.y + d)),
        at(Pos2::new(anchor.x - size.x * 0.5, anchor.y - d - size.y)),
        at(Pos2::new(anchor.x - size.x * 0.5, anchor.y + d)),
    ]
}

/// `rect` moved (not resized) to lie inside `bounds`.
fn keep_inside(rect: Rect, bounds: Rect) -> Rect {
    let mut shift = Vec2::ZERO;
    if rect.min.x < bounds.min.x {
        shift.x = bounds.min.x - rect.min.x;
    } else if rect.max.x > bounds.max.x {
        shift.x = bounds.max.x - rect.max.x;
    }
    if rect.min.y < bounds.min.y {
        shift.y = bounds.min.y - rect.min.y;
    } else if rect.max.y > bounds.max.y {
        shift.y = bounds.max.y - rect.max.y;
    }
    rect.translate(shift)
}

fn overlap_area(a: Rect, b: Rect) -> f32 {
    let i = a.intersect(b);
    if i.is_positive() {
        i.area()
    } else {
        0.0
    }
}

/// The labels placed in each view seen this frame (views scrolled out of sight are not
/// drawn, so not recorded), for tests.
#[derive(Clone, Debug, Default)]
pub struct LabelAudit {
    pub pass: u64,
    pub views: Vec<ViewLabels>,
}

/// One view's labels: its id, its rectangle, and each label's rectangle and text.
pub type ViewLabels = (String, Rect, Vec<(Rect, String)>);

const AUDIT_ID: &str = "lousa.label_audit";

/// Records a view's placed labels for this frame.
pub fn record(ctx: &egui::Context, view: &str, rect: Rect, labels: Vec<(Rect, String)>) {
    let pass = ctx.cumulative_pass_nr();
    ctx.data_mut(|d| {
        let audit = d.get_temp_mut_or_default::<LabelAudit>(egui::Id::unique(AUDIT_ID));
        if audit.pass != pass {
            *audit = LabelAudit {
                pass,
                views: Vec::new(),
            };
        }
        audit.views.push((view.to_owned(), rect, labels));
    });
}

/// The labels placed in the last frame drawn.
pub fn audit(ctx: &egui::Context) -> LabelAudit {
    ctx.data(|d| d.get_temp(egui::Id::unique(AUDIT_ID)))
        .unwrap_or_default()
}

/// The colour a label is drawn in: its own, made readable on the chip behind it.
pub fn readable_label_color(label: &crate::scene::Label, chip: egui::Color32) -> egui::Color32 {
    let [r, g, b] = label.color.to_srgb_u8();
    crate::ui::theme::readable_on(egui::Color32::from_rgb(r, g, b), chip, 4.5)
}

/// The colour a laid-out label was given.
pub fn galley_color(galley: &egui::Galley) -> egui::Color32 {
    galley
        .job
        .sections
        .first()
        .map_or(egui::Color32::WHITE, |s| s.format.color)
}

/// Draws a view's labels into an exported picture (`picture` is the view rendered at its
/// full size), placed as on screen, `pixels_per_label_point` pixels per point of label text
/// (2 for a 2× export). Text comes from egui's own font atlas, so it looks as on screen.
pub fn burn(
    ctx: &egui::Context,
    picture: &mut crate::render::readback::Picture,
    view: &crate::scene::View,
    scene: &crate::scene::Scene,
    pixels_per_label_point: f32,
    chip: egui::Color32,
) {
    let (w, h) = (picture.width as f32, picture.height as f32);
    let bounds = Rect::from_min_size(Pos2::ZERO, Vec2::new(w, h));
    let clip_from_world = view.camera.clip_from_world(w / h.max(1.0));
    let ppp = ctx.pixels_per_point().max(0.1);
    let font = egui::FontId::proportional(LABEL_SIZE * pixels_per_label_point / ppp);
    let labels: Vec<_> = scene
        .labels
        .iter()
        .filter(|l| l.layers & view.layers != 0)
        .filter_map(|l| Some((screen_of(clip_from_world, bounds, l.position)?, l)))
        .collect();
    let (galleys, atlas) = ctx.fonts_mut(|fonts| {
        let galleys: Vec<_> = labels
            .iter()
            .map(|(_, l)| {
                fonts.layout_no_wrap(l.text.clone(), font.clone(), readable_label_color(l, chip))
            })
            .collect();
        (galleys, fonts.image())
    });
    let pad = 2.0 * pixels_per_label_point;
    let wanted: Vec<Wanted> = labels
        .iter()
        .zip(&galleys)
        .map(|((at, _), g)| Wanted {
            anchor: *at,
            size: g.size() * ppp + Vec2::splat(2.0 * pad),
        })
        .collect();
    let marks = point_marks(
        scene,
        view.layers,
        |p| screen_of(clip_from_world, bounds, p),
        1.0,
    );
    for spot in place(bounds.shrink(2.0), &wanted, &marks) {
        let galley = &galleys[spot.index];
        let color = galley_color(galley);
        if spot.leader {
            stroke_line(picture, spot.anchor, spot.rect.clamp(spot.anchor), color);
        }
        fill_rect(picture, spot.rect, chip.gamma_multiply(0.82));
        let origin = spot.rect.min + Vec2::splat(pad);
        for row in &galley.rows {
            for glyph in &row.row.glyphs {
                let uv = glyph.uv_rect;
                if uv.is_nothing() {
                    continue;
                }
                let at = origin + (row.pos.to_vec2() + glyph.pos.to_vec2() + uv.offset) * ppp;
                blit_glyph(picture, &atlas, at, uv.min, uv.max, color);
            }
        }
    }
}

/// Blends `color` into the picture at `(x, y)` with coverage `alpha` (0…1).
fn blend(
    picture: &mut crate::render::readback::Picture,
    x: i64,
    y: i64,
    color: egui::Color32,
    alpha: f32,
) {
    if x < 0 || y < 0 || x >= i64::from(picture.width) || y >= i64::from(picture.height) {
        return;
    }
    let i = ((y as usize) * picture.width as usize + x as usize) * 4;
    let a = (alpha * f32::from(color.a()) / 255.0).clamp(0.0, 1.0);
    for (k, c) in [color.r(), color.g(), color.b()].into_iter().enumerate() {
        let old = f32::from(picture.rgba[i + k]);
        picture.rgba[i + k] = (old + (f32::from(c) - old) * a).round() as u8;
    }
}

fn fill_rect(picture: &mut crate::render::readback::Picture, rect: Rect, color: egui::Color32) {
    let unmultiplied = egui::Rgba::from(color);
    let alpha = unmultiplied.a();
    let solid = if alpha > 0.0 {
        egui::Color32::from(egui::Rgba::from_rgb(
            unmultiplied.r() / alpha,
            unmultiplied.g() / alpha,
            unmultiplied.b() / alpha,
        ))
    } else {
        return;
    };
    for y in rect.min.y.round() as i64..rect.max.y.round() as i64 {
        for x in rect.min.x.round() as i64..rect.max.x.round() as i64 {
            blend(picture, x, y, solid, alpha);
        }
    }
}

fn stroke_line(
    picture: &mut crate::render::readback::Picture,
    a: Pos2,
    b: Pos2,
    color: egui::Color32,
) {
    let steps = a.distance(b).ceil().max(1.0) as usize;
    for i in 0..=steps {
        let p = a.lerp(b, i as f32 / steps as f32);
        blend(picture, p.x.round() as i64, p.y.round() as i64, color, 1.0);
    }
}

fn blit_glyph(
    picture: &mut crate::render::readback::Picture,
    atlas: &egui::ColorImage,
    at: Pos2,
    min: [u16; 2],
    max: [u16; 2],
    color: egui::Color32,
) {
    let (x0, y0) = (at.x.round() as i64, at.y.round() as i64);
    for ty in min[1]..max[1] {
        for tx in min[0]..max[0] {
            let Some(texel) = atlas.pixels.get(ty as usize * atlas.size[0] + tx as usize) else {
                continue;
            };
            let coverage = f32::from(texel.a()) / 255.0;
            if coverage > 0.0 {
                let x = x0 + i64::from(tx - min[0]);
                let y = y0 + i64::from(ty - min[1]);
                blend(picture, x, y, color, coverage);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bounds() -> Rect {
        Rect::from_min_size(Pos2::ZERO, Vec2::new(300.0, 200.0))
    }

    #[test]
    fn labels_at_one_point_do_not_overlap_and_stay_inside() {
        let labels = vec![
            Wanted {
                anchor: Pos2::new(150.0, 100.0),
                size: Vec2::new(60.0, 14.0),
            };
            6
        ];
        let placed = place(bounds(), &labels, &[]);
        assert_eq!(placed.len(), 6);
        for (i, a) in placed.iter().enumerate() {
            assert!(bounds().contains_rect(a.rect), "{a:?}");
            for b in &placed[i + 1..] {
                assert!(!a.rect.intersects(b.rect.shrink(0.5)), "{a:?} {b:?}");
            }
        }
        assert!(!placed[0].leader, "the first one sits at its point");
    }

    #[test]
    fn a_label_at_the_edge_is_pushed_inside_and_one_outside_is_left_out() {
        let labels = [
            Wanted {
                anchor: Pos2::new(295.0, 5.0),
                size: Vec2::new(80.0, 14.0),
            },
            Wanted {
                anchor: Pos2::new(400.0, 5.0),
                size: Vec2::new(20.0, 14.0),
            },
            Wanted {
                anchor: Pos2::new(f32::NAN, 5.0),
                size: Vec2::new(20.0, 14.0),
            },
        ];
        let placed = place(bounds(), &labels, &[]);
        assert_eq!(placed.len(), 1);
        assert!(bounds().contains_rect(placed[0].rect));
    }

    #[test]
    fn labels_keep_off_the_title() {
        let title = Rect::from_min_size(Pos2::ZERO, Vec2::new(120.0, 24.0));
        let labels = [Wanted {
            anchor: Pos2::new(20.0, 30.0),
            size: Vec2::new(40.0, 14.0),
        }];
        let placed = place(bounds(), &labels, &[title]);
        assert!(!placed[0].rect.intersects(title));
        // Nor touch it: a label just right of the title keeps a gap.
        let beside = [Wanted {
            anchor: Pos2::new(118.0, 20.0),
            size: Vec2::new(30.0, 14.0),
        }];
        let placed = place(bounds(), &beside, &[title]);
        assert!(placed[0].rect.distance_to_pos(title.right_center()) >= GAP - 0.01);
        assert!(!placed[0].rect.intersects(title.expand(GAP - 0.01)));
    }

    #[test]
    fn labels_keep_off_the_points_they_name() {
        use crate::scene::{Rgba, Scene, LAYER_ALL};
        let mut scene = Scene::default();
        scene.point(glam::Vec3::ZERO, Rgba::WHITE, 12.0, LAYER_ALL);
        let at = Pos2::new(100.0, 60.0);
        let marks = point_marks(&scene, LAYER_ALL, |_| Some(at), 1.0);
        assert_eq!(marks, vec![Rect::from_center_size(at, Vec2::splat(12.0))]);
        // A label a little right of its point would sit on the marker's edge: it moves off.
        let label = [Wanted {
            anchor: at + Vec2::new(2.0, 0.0),
            size: Vec2::new(60.0, 14.0),
        }];
        let placed = place(bounds(), &label, &marks);
        assert!(!placed[0].rect.intersects(marks[0]));
        // Points seen through other layers, or off the picture, are not in the way.
        assert!(point_marks(&scene, 0, |_| Some(at), 1.0).is_empty());
        assert!(point_marks(&scene, LAYER_ALL, |_| None, 1.0).is_empty());
    }
}
