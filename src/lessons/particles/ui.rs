//! The controls: presets; play, one step, reset; dt, count (logarithmic), seed, integrator
//! and the comparison; each term of the field; the emitter; the arrows' slice; the camera.
//! Then the plots (energy over time, the tracked particle's phase) and the tracked
//! particle through every stage of the integrator's step.

use egui::RichText;
use egui_plot::{Legend, Line, Plot, PlotPoints};

use super::emitter::EmitterShape;
use super::integrator::Integrator;
use super::presets::PRESETS;
use super::report::integrator_key;
use super::scene::{HANDLE_ANCHOR, HANDLE_ATTRACTOR, HANDLE_EMITTER, HANDLE_VORTEX};
use super::state::{
    Config, ANCHOR, ATTRACTOR_POSITIONS, ATTRACTOR_SOFTENINGS, ATTRACTOR_STRENGTHS, CAMERA, COUNT,
    DRAG, DT, EMIT_CENTER, EMIT_DIRECTION, EMIT_SIZE, EMIT_SPEED, EMIT_SPREAD, GRAVITY, LIFETIME,
    RESTITUTION, SEED, SLICE, STIFFNESS, VORTEX_AXIS, VORTEX_CENTER, VORTEX_STRENGTH,
};
use super::trace::trace_step;
use super::Particles;
use crate::i18n::{Language, Text};
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};
use crate::numfmt::vec3;
use glam::Vec3;

/// The plots' colours, one per integrator (as the comparison views are ordered).
const LANE_COLORS: [egui::Color32; 4] = [
    egui::Color32::from_rgb(235, 110, 90),
    egui::Color32::from_rgb(110, 200, 120),
    egui::Color32::from_rgb(120, 160, 240),
    egui::Color32::from_rgb(230, 200, 90),
];

impl Controls for Particles {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        self.preset_buttons(ui, t);
        self.run_buttons(ui, t);
        let before = self.config.clone();
        integration_controls(ui, t, &mut self.config);
        field_controls(ui, t, &mut self.config);
        emitter_controls(ui, t, &mut self.config);
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut self.config.arrows, t.get("param_arrows"));
            if self.config.arrows {
                SLICE.slider(ui, t.get("param_slice"), &mut self.config.slice);
            }
        });
        self.apply(&before);
        CAMERA.ui(ui, lang, &mut self.camera);
        ui.add_space(6.0);
        self.energy_plot(ui, t);
        self.phase_plot(ui, t);
        self.stage_table(ui, t);
    }

    fn presets(&self, lang: Language) -> Vec<String> {
        let t = self.text(lang);
        PRESETS.iter().map(|p| t.get(p.key).to_owned()).collect()
    }

    /// A preset's field and emitter, keeping the camera.
    fn apply_preset(&mut self, index: usize) {
        if let Some(preset) = PRESETS.get(index) {
            let camera = self.camera;
            let _ = self.load_state(preset.query);
            self.camera = camera;
        }
    }

    /// A handle was dragged: the attractor, the anchor, the vortex's centre or the emitter
    /// moves there (moving the emitter emits the particles again).
    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        let before = self.config.clone();
        match handle {
            h if (HANDLE_ATTRACTOR..HANDLE_ATTRACTOR + 2).contains(&h) => {
                self.config.attractor_positions[(h - HANDLE_ATTRACTOR) as usize] = point_in_world;
            }
            HANDLE_ANCHOR => {
                if let Some((_, anchor)) = &mut self.config.spring {
                    *anchor = point_in_world;
                }
            }
            HANDLE_VORTEX => {
                if let Some((center, _, _)) = &mut self.config.vortex {
                    *center = point_in_world;
                }
            }
            HANDLE_EMITTER => self.config.emitter_center = point_in_world,
            _ => return,
        }
        self.apply(&before);
    }

    /// A picked ray: follows the particle nearest to it (within a small angle).
    fn click(&mut self, _view: &str, ray_origin: Vec3, ray_direction: Vec3) {
        let Some(ray_direction) = ray_direction.try_normalize() else {
            return;
        };
        let cloud = &self.run.cloud;
        let mut best: Option<(usize, f32)> = None;
        for i in 0..cloud.len() {
            let Some(position) = cloud.position(i) else {
                continue;
            };
            let to = position - ray_origin;
            let along = to.dot(ray_direction);
            if along <= 0.0 {
                continue;
            }
            let off = (to - ray_direction * along).length() / along;
            if off.is_finite() && off < 0.03 && best.is_none_or(|(_, b)| off < b) {
                best = Some((i, off));
            }
        }
        if let Some((index, _)) = best {
            self.track = index;
            self.run.phase = super::run::History::default();
        }
    }

    fn tick(&mut self, dt: f32) -> bool {
        self.run.advance(&self.config, self.track, self.axis, dt)
    }

    fn toggle_play(&mut self) -> bool {
        self.run.playing = !self.run.playing;
        true
    }

    fn has_own_animation(&self) -> bool {
        true
    }
}

impl Particles {
    fn preset_buttons(&mut self, ui: &mut egui::Ui, t: Text) {
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("presets"));
            for (index, preset) in PRESETS.iter().enumerate() {
                if ui.button(t.get(preset.key)).clicked() {
                    self.apply_preset(index);
                }
            }
        });
    }

    fn run_buttons(&mut self, ui: &mut egui::Ui, t: Text) {
        ui.horizontal_wrapped(|ui| {
            let play = if self.run.playing {
                t.get("pause")
            } else {
                t.get("play")
            };
            if ui
                .add_enabled(self.run.stop.is_none(), egui::Button::new(play))
                .clicked()
            {
                if self.run.playing {
                    self.run.pause();
                } else {
                    self.run.playing = true;
                }
            }
            if ui
                .add_enabled(
                    self.run.stop.is_none() && !self.run.playing,
                    egui::Button::new(t.get("one_step")),
                )
                .on_hover_text(t.get("one_step_hint"))
                .clicked()
            {
                self.run.step(&self.config, self.track, self.axis, 1);
            }
            if ui
                .button(t.get("reset"))
                .on_hover_text(t.get("reset_hint"))
                .clicked()
            {
                self.run = super::run::Run::new(&self.config);
            }
        });
    }

    /// Mean energy per particle over time: the main run, or each integrator when comparing.
    fn energy_plot(&self, ui: &mut egui::Ui, t: Text) {
        ui.label(RichText::new(t.get("plot_energy")).strong());
        let plot = Plot::new("particles_energy")
            .height(150.0)
            .legend(Legend::default())
            .x_axis_label(t.get("axis_time"))
            .y_axis_label(t.get("axis_energy"))
            .allow_scroll(false);
        plot.show(ui, |plot_ui| {
            if self.run.lanes.is_empty() {
                let color = LANE_COLORS[lane_index(self.config.integrator)];
                plot_ui.line(
                    Line::new(
                        t.get(integrator_key(self.config.integrator)),
                        PlotPoints::from(self.run.energy.points.clone()),
                    )
                    .color(color),
                );
            } else {
                for lane in &self.run.lanes {
                    plot_ui.line(
                        Line::new(
                            t.get(integrator_key(lane.integrator)),
                            PlotPoints::from(lane.energy.points.clone()),
                        )
                        .color(LANE_COLORS[lane_index(lane.integrator)]),
                    );
                }
            }
        });
    }

    /// The tracked particle's coordinate against its velocity along one axis.
    fn phase_plot(&mut self, ui: &mut egui::Ui, t: Text) {
        ui.horizontal_wrapped(|ui| {
            ui.label(
                RichText::new(t.fill("plot_phase", &[("index", self.track.to_string())])).strong(),
            );
            for (i, name) in ["x", "y", "z"].iter().enumerate() {
                if ui.selectable_label(self.axis == i, *name).clicked() && self.axis != i {
                    self.axis = i;
                    self.run.phase = super::run::History::default();
                }
            }
        });
        let axis = ["x", "y", "z"][self.axis.min(2)];
        Plot::new("particles_phase")
            .height(150.0)
            .data_aspect(1.0)
            .x_axis_label(axis)
            .y_axis_label(format!("v_{axis}"))
            .allow_scroll(false)
            .show(ui, |plot_ui| {
                plot_ui.line(
                    Line::new(
                        t.get("plot_phase_series"),
                        PlotPoints::from(self.run.phase.points.clone()),
                    )
                    .color(egui::Color32::from_rgb(242, 77, 217)),
                );
            });
    }

    /// The tracked particle's next step, stage by stage (as the vertex tracker does).
    fn stage_table(&self, ui: &mut egui::Ui, t: Text) {
        let Some((x, v)) = self.run.particle(self.track) else {
            return;
        };
        ui.label(
            RichText::new(t.fill("stages_title", &[("index", self.track.to_string())])).strong(),
        );
        ui.label(RichText::new(t.get("stages_hint")).weak());
        let stages = trace_step(
            &self.config.field(),
            self.config.integrator,
            self.config.dt,
            x,
            v,
        );
        egui::Grid::new("particle_stages")
            .striped(true)
            .spacing([10.0, 3.0])
            .show(ui, |ui| {
                ui.label(RichText::new(t.get("stage_column")).strong());
                ui.label(RichText::new("x").strong());
                ui.label(RichText::new("v").strong());
                ui.end_row();
                for stage in &stages {
                    ui.vertical(|ui| {
                        ui.label(t.get(stage.label));
                        ui.label(RichText::new(stage.formula).monospace().weak());
                    });
                    ui.label(RichText::new(vec3(stage.position, 4)).monospace());
                    ui.label(RichText::new(vec3(stage.velocity, 4)).monospace());
                    ui.end_row();
                }
            });
    }
}

fn lane_index(integrator: Integrator) -> usize {
    Integrator::ALL
        .iter()
        .position(|i| *i == integrator)
        .unwrap_or(0)
}

/// dt, the count (logarithmic slider), the seed, the integrator and the comparison.
fn integration_controls(ui: &mut egui::Ui, t: Text, config: &mut Config) {
    DT.slider(ui, t.get("param_dt"), &mut config.dt);
    ui.add(
        egui::Slider::new(&mut config.count, COUNT.min..=COUNT.max)
            .logarithmic(true)
            .integer()
            .text(t.get("param_count"))
            .clamping(egui::SliderClamping::Always),
    );
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(t.get("param_seed"));
        ui.add(egui::DragValue::new(&mut config.seed).range(SEED.min..=SEED.max))
            .labelled_by(label.id);
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(t.get("param_integrator"));
        for integrator in Integrator::ALL {
            ui.selectable_value(
                &mut config.integrator,
                integrator,
                t.get(integrator_key(integrator)),
            );
        }
    });
    ui.checkbox(&mut config.compare, t.get("param_compare"))
        .on_hover_text(t.get("param_compare_hint"));
}

/// A term's checkbox and, while it is on, its parameters.
fn term<T: Clone>(
    ui: &mut egui::Ui,
    label: &str,
    value: &mut Option<T>,
    default: T,
    body: impl FnOnce(&mut egui::Ui, &mut T),
) {
    let mut on = value.is_some();
    ui.checkbox(&mut on, label);
    match (on, value.as_mut()) {
        (true, Some(v)) => {
            ui.indent(label, |ui| body(ui, v));
        }
        (true, None) => *value = Some(default),
        (false, _) => *value = None,
    }
}

fn field_controls(ui: &mut egui::Ui, t: Text, config: &mut Config) {
    ui.label(RichText::new(t.get("field_title")).strong());
    term(
        ui,
        t.get("term_gravity"),
        &mut config.gravity,
        GRAVITY.default,
        |ui, g| {
            GRAVITY.drag(ui, "g", g);
        },
    );
    ui.horizontal_wrapped(|ui| {
        ui.label(t.get("term_attractors"));
        for n in 0..=2 {
            ui.selectable_value(&mut config.attractors, n, n.to_string());
        }
    });
    for i in 0..config.attractors.min(2) {
        ui.indent(("attractor", i), |ui| {
            let name = t.fill("label_attractor", &[("index", (i + 1).to_string())]);
            ATTRACTOR_POSITIONS[i].drag(ui, &name, &mut config.attractor_positions[i]);
            ATTRACTOR_STRENGTHS[i].slider(
                ui,
                t.get("param_strength"),
                &mut config.attractor_strengths[i],
            );
            ATTRACTOR_SOFTENINGS[i].slider(
                ui,
                t.get("param_softening"),
                &mut config.attractor_softenings[i],
            );
        });
    }
    let vortex_default = (
        VORTEX_CENTER.default,
        VORTEX_AXIS.default,
        VORTEX_STRENGTH.default,
    );
    term(
        ui,
        t.get("term_vortex"),
        &mut config.vortex,
        vortex_default,
        |ui, v| {
            VORTEX_CENTER.drag(ui, t.get("param_center"), &mut v.0);
            VORTEX_AXIS.drag(ui, t.get("param_axis"), &mut v.1);
            VORTEX_STRENGTH.slider(ui, t.get("param_strength"), &mut v.2);
        },
    );
    term(
        ui,
        t.get("term_drag"),
        &mut config.drag,
        DRAG.default,
        |ui, c| {
            DRAG.slider(ui, "c", c);
        },
    );
    let spring_default = (STIFFNESS.default, ANCHOR.default);
    term(
        ui,
        t.get("term_spring"),
        &mut config.spring,
        spring_default,
        |ui, s| {
            STIFFNESS.slider(ui, "k", &mut s.0);
            ANCHOR.drag(ui, t.get("param_anchor"), &mut s.1);
        },
    );
    term(
        ui,
        t.get("term_ground"),
        &mut config.ground,
        RESTITUTION.default,
        |ui, e| {
            RESTITUTION.slider(ui, t.get("param_restitution"), e);
        },
    );
}

fn emitter_controls(ui: &mut egui::Ui, t: Text, config: &mut Config) {
    ui.label(RichText::new(t.get("emitter_title")).strong());
    ui.horizontal_wrapped(|ui| {
        for (shape, key) in [
            (EmitterShape::Point, "emitter_point"),
            (EmitterShape::Box, "emitter_box"),
            (EmitterShape::Sphere, "emitter_sphere"),
        ] {
            ui.selectable_value(&mut config.emitter_shape, shape, t.get(key));
        }
    });
    EMIT_CENTER.drag(ui, t.get("param_center"), &mut config.emitter_center);
    if config.emitter_shape != EmitterShape::Point {
        EMIT_SIZE.slider(ui, t.get("param_size"), &mut config.emitter_size);
    }
    EMIT_SPEED.slider(ui, t.get("param_speed"), &mut config.emitter_speed);
    EMIT_DIRECTION.drag(ui, t.get("param_direction"), &mut config.emitter_direction);
    EMIT_SPREAD.slider(ui, t.get("param_spread"), &mut config.emitter_spread);
    LIFETIME.slider(ui, t.get("param_lifetime"), &mut config.lifetime);
}
