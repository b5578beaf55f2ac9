//! What the panel shows: a notice for every light or material that cannot do what it seems
//! to, the sphere's triangle count, every vector and term at the picked point, and the
//! cylinder's model and normal matrices.

use glam::{Mat3, Mat4};

use super::lights::{LightKind, NO_CONE_DEG};
use super::phong::encode;
use super::picked::PointReport;
use super::state::{mode_key, SPHERE_RADIUS};
use super::Shading;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::{num, vec3};
use crate::report::{Fact, MatrixEntry, Notice, Report};
use crate::scene::ShadingMode;

impl Explain for Shading {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let mut facts = vec![Fact::new(
            t.get("fact_triangles"),
            format!("{} (4 · 4^{})", self.triangles(), self.level),
        )];
        let mut notices = self.notices(t);
        if let Some(at) = self.picked_point() {
            facts.extend(self.picked_point_facts(t, &at));
            if at.faces_away {
                notices.push(Notice::info(t.get("notice_pick_faces_away")));
            }
        }
        Report {
            matrices: self.cylinder_matrices(t),
            chains: Vec::new(),
            vertex: Vec::new(),
            facts,
            notices,
        }
    }
}

impl Shading {
    /// Each light's problems (in the panel's order), then the scene's.
    fn notices(&self, t: Text) -> Vec<Notice> {
        let mut notices = self.light_notices(t);
        if self.active_lights().is_empty() {
            notices.push(Notice::warning(t.get("notice_all_off")));
        }
        if self.alpha < 0.05 {
            notices.push(Notice::info(t.get("notice_alpha_zero")));
        }
        if self.camera.eye_position().length() < SPHERE_RADIUS {
            notices.push(Notice::warning(t.get("notice_inside_sphere")));
        }
        if self.mode == ShadingMode::Unlit {
            notices.push(Notice::info(t.get("notice_color_only")));
        }
        if self.clicked_cylinder {
            notices.push(Notice::info(t.get("notice_cylinder_not_pickable")));
        }
        notices
    }

    /// A zero direction, a spot's cone closed or fully open, a light inside the sphere.
    fn light_notices(&self, t: Text) -> Vec<Notice> {
        let mut notices = Vec::new();
        for (i, light) in self.lights.iter().enumerate() {
            let fill = |key| t.fill(key, &[("n", (i + 1).to_string())]);
            if light.to_light().is_err() {
                notices.push(Notice::warning(fill("notice_zero_direction")));
            }
            if light.kind == LightKind::Spot && light.on {
                if light.cutoff_deg < 0.05 {
                    notices.push(Notice::warning(fill("notice_cutoff_zero")));
                } else if light.cutoff_deg >= NO_CONE_DEG {
                    notices.push(Notice::info(fill("notice_cutoff_full")));
                } else if light.cutoff_deg > 90.0 {
                    let cutoff = num(light.cutoff_deg, 1);
                    let args = [("n", (i + 1).to_string()), ("cutoff", cutoff)];
                    notices.push(Notice::info(t.fill("notice_cutoff_beyond_gl", &args)));
                }
            }
            if light.on
                && light.kind != LightKind::Directional
                && light.position.length() < SPHERE_RADIUS
            {
                notices.push(Notice::warning(fill("notice_light_inside")));
            }
            // a = b = c = 0: 1/(a + b·d + c·d²) divides by zero at every distance.
            if light.on && light.kind.is_positioned() && light.attenuation == glam::Vec3::ZERO {
                notices.push(Notice::warning(fill("notice_attenuation_zero")));
            }
        }
        notices
    }

    /// The point, n, v, each active light's l, r, dot products and factor (numbered as in
    /// the panel), the three terms and the colour the mode writes.
    fn picked_point_facts(&self, t: Text, at: &PointReport) -> Vec<Fact> {
        let mut facts = vec![
            Fact::new(t.get("fact_point"), vec3(at.position, 3)),
            Fact::new("n", vec3(at.normal, 3)),
            Fact::new("v", vec3(at.terms.v, 3)),
        ];
        let numbers = self.numbered_active_lights();
        for (share, (n, _)) in at.terms.lights.iter().zip(numbers) {
            facts.extend([
                Fact::new(format!("l{n}"), vec3(share.l, 3)),
                Fact::new(format!("r{n}"), vec3(share.r, 3)),
                Fact::new(format!("l{n}·n"), num(share.l_dot_n, 3)),
                Fact::new(format!("r{n}·v"), num(share.r_dot_v, 3)),
                Fact::new(format!("cos^α φ ({n})"), num(share.cos_alpha, 4)),
                Fact::new(
                    t.fill("fact_factor", &[("n", n.to_string())]),
                    num(share.factor, 3),
                ),
            ]);
        }
        let [r, g, b] = encode(at.color);
        facts.extend([
            Fact::new(t.get("term_ambient"), vec3(at.terms.ambient, 3)),
            Fact::new(t.get("term_diffuse"), vec3(at.terms.diffuse, 3)),
            Fact::new(t.get("term_specular"), vec3(at.terms.specular, 3)),
            Fact::new(
                t.fill(
                    "fact_color",
                    &[("mode", t.get(mode_key(self.mode)).to_owned())],
                ),
                format!("{} → #{r:02x}{g:02x}{b:02x}", vec3(at.color, 3)),
            ),
        ]);
        if self.mode == ShadingMode::Gouraud {
            facts.push(Fact::new(
                t.get("fact_gouraud_note"),
                t.get("fact_gouraud_why"),
            ));
        }
        facts
    }

    /// The cylinder is scaled unevenly: its normals need (M⁻¹)ᵀ, not M.
    fn cylinder_matrices(&self, t: Text) -> Vec<MatrixEntry> {
        let [_, _, cylinder] = self.objects();
        let normal_matrix = Mat3::from_mat4(cylinder.world_from_object)
            .inverse()
            .transpose();
        vec![
            MatrixEntry::new(
                "M_cyl",
                t.get("matrix_cylinder"),
                "T · S(1.2, 2, 1.2)",
                Ok(cylinder.world_from_object),
            ),
            MatrixEntry::new(
                "N_cyl",
                t.get("matrix_normals"),
                "(M⁻¹)^T = transpose(inverse(M))",
                Ok(Mat4::from_mat3(normal_matrix)),
            ),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn degenerate_lights_and_materials_explain_themselves() {
        // Each case and the notice that must explain it (the notable states check that
        // every text exists and is finite).
        let cases = [
            ("l1=dir&l1d=0,0,0", "notice_zero_direction"),
            ("l1=spot&l1d=0,0,0", "notice_zero_direction"),
            ("l1=spot&l1cut=0", "notice_cutoff_zero"),
            ("l1=spot&l1cut=180", "notice_cutoff_full"),
            ("l1=spot&l1cut=120", "notice_cutoff_beyond_gl"),
            ("alpha=0", "notice_alpha_zero"),
            ("l1=point&l1p=0.2,0,0", "notice_light_inside"),
            ("l1=point&l1on=0", "notice_all_off"),
            ("dist=0.5", "notice_inside_sphere"),
            ("l1=point&l1k=0,0,0", "notice_attenuation_zero"),
            ("l1=spot&l1k=0,0,0", "notice_attenuation_zero"),
            ("pick=sphere,0,180", "notice_pick_faces_away"),
        ];
        for (case, key) in cases {
            let mut lesson = Shading::default();
            assert!(lesson.load_state(case).is_empty(), "{case}");
            for lang in Language::ALL {
                let report = lesson.report(lang);
                // The text up to its first placeholder (e.g. the light's number).
                let expected = lesson
                    .text(lang)
                    .get(key)
                    .split('{')
                    .next()
                    .unwrap_or_default()
                    .to_owned();
                assert!(
                    report.notices.iter().any(|n| n.text.starts_with(&expected)),
                    "{case}: no {key} in {:?}",
                    report.notices
                );
            }
            let scene = lesson.scene(Language::Pt);
            for light in &scene.lights {
                assert!(light.position.is_finite());
                assert!(light.spot.is_none_or(|s| s.direction.is_finite()));
            }
        }
    }
}
