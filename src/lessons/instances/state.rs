//! The lesson's parameters, its link (keys in README.md; the table's rows are `i1` … `i8`),
//! what `settle` guarantees, and the handles: a row's to move and select it, the chassis'.

use glam::Vec3;

use super::math::{Instance, Symbol, SYMBOLS};
use super::Instances;
use crate::lesson::fields::{Fields, State, TextValue};
use crate::lesson::params::{
    Animated, Choice, Flag, Int, List, OrbitParams, Scalar, TextParam, Vector3, XYZ,
};
use crate::url_state::{format_number, Expected};

/// At most this many rows in the table (`i1` … `i8`).
pub(super) const MAX_ROWS: usize = 8;
pub(super) const SCALE: Vector3 = Vector3 {
    key: "s",
    names: XYZ,
    min: 0.05,
    max: 10.0,
    default: Vec3::ONE,
    step: 0.01,
    unit: "",
};
pub(super) const ROTATION: Vector3 = Vector3 {
    key: "r",
    names: XYZ,
    min: -180.0,
    max: 180.0,
    default: Vec3::ZERO,
    step: 0.5,
    unit: "°",
};
pub(super) const TRANSLATION: Vector3 = Vector3 {
    key: "t",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::ZERO,
    step: 0.01,
    unit: "",
};
/// The selected row, counted from 1 in the link.
const SEL: Int = Int {
    key: "sel",
    min: 1,
    max: MAX_ROWS,
    default: 1,
};
/// The car's wheel angle θ (moved by less than a step while the car drives).
pub(super) const ANGLE: Animated = Animated(Scalar::degrees("angle", -36000.0, 36000.0, 0.0, 0.1));
pub(super) const SPEED: Scalar = Scalar {
    key: "speed",
    min: -720.0,
    max: 720.0,
    default: 90.0,
    step: 1.0,
    unit: "°/s",
};
/// The wheels' radius.
pub(super) const RADIUS: Scalar = Scalar::hundredths("r", 0.2, 1.0, 0.45);
/// Where the car starts along x.
pub(super) const START: Scalar = Scalar::hundredths("x0", -8.0, 8.0, -3.0);
/// How far the chassis alone was dragged in the flat list.
pub(super) const OFFSET: Scalar = Scalar::hundredths("dx", -8.0, 8.0, 0.0);
/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams =
    OrbitParams::world(Vec3::new(0.0, 1.0, 0.0), 30.0, 25.0, 13.0);

pub(super) const HANDLE_CHASSIS: u32 = 1;
/// Row i (0-based) has handle `HANDLE_ROW + i`.
const HANDLE_ROW: u32 = 100;

/// Which half of the lesson is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    Table,
    Car,
}

/// How the car is described.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    /// A tree: the car node carries the chassis and the wheels.
    Tree,
    /// A flat list of draw calls, each with its own world matrix.
    Flat,
}

/// Which half of the lesson is shown.
pub(super) const PART: Choice<Part> = Choice {
    key: "part",
    options: &[("table", Part::Table), ("car", Part::Car)],
    default: Part::Table,
};
/// How the car is described.
pub(super) const MODEL: Choice<Model> = Choice {
    key: "model",
    options: &[("tree", Model::Tree), ("flat", Model::Flat)],
    default: Model::Tree,
};
/// The car drives.
pub(super) const PLAY: Flag = Flag::new("play", false);
/// The selected row's surface probe: a normal turned by M and by (M⁻¹)^T.
pub(super) const NORMALS: Flag = Flag::new("normals", false);
/// The table's rows, `i1` … `i8`; `i1=none` is an emptied table (no `i…` key at all means
/// the default table).
const ROWS: List = List {
    key: "i",
    max: MAX_ROWS,
    empty: "none",
    kinds: &[],
};
/// A row: `symbol,s_x,s_y,s_z,θ_x,θ_y,θ_z,d_x,d_y,d_z` under the row's own key.
const ROW: TextParam = TextParam { key: "" };

/// One row of the table.
pub(super) fn row(symbol: Symbol, s: [f32; 3], r: [f32; 3], t: [f32; 3]) -> Instance {
    Instance {
        symbol,
        scale: Vec3::from(s),
        rotation_deg: Vec3::from(r),
        translation: Vec3::from(t),
    }
}

/// A small table with a vase: a top, four legs, a sphere.
pub(super) fn default_rows() -> Vec<Instance> {
    let leg = |x: f32, z: f32| {
        row(
            Symbol::Cylinder,
            [0.2, 1.5, 0.2],
            [0.0, 0.0, 0.0],
            [x, 0.75, z],
        )
    };
    vec![
        row(
            Symbol::Cube,
            [3.0, 0.2, 2.0],
            [0.0, 0.0, 0.0],
            [0.0, 1.6, 0.0],
        ),
        leg(1.3, 0.8),
        leg(-1.3, 0.8),
        leg(1.3, -0.8),
        leg(-1.3, -0.8),
        row(
            Symbol::Cone,
            [0.35, 0.8, 0.35],
            [0.0, 0.0, 0.0],
            [0.6, 1.7, 0.2],
        ),
        row(
            Symbol::Sphere,
            [0.3, 0.3, 0.3],
            [0.0, 0.0, 0.0],
            [-0.7, 2.0, -0.2],
        ),
    ]
}

/// The handle of row `index` (0-based).
pub(super) fn row_handle(index: usize) -> u32 {
    HANDLE_ROW + (index % MAX_ROWS) as u32
}

/// Which row `handle` is, if it is a row's.
pub(super) fn row_of_handle(handle: u32) -> Option<usize> {
    handle
        .checked_sub(HANDLE_ROW)
        .map(|i| i as usize)
        .filter(|i| *i < MAX_ROWS)
}

impl State for Instances {
    fn fields(&mut self, f: &mut dyn Fields) {
        PART.visit(f, &mut self.part);
        ROWS.visit(f, &mut self.rows, Instance::default_row, |row, f| {
            ROW.visit(f, row);
        });
        // The link counts rows from 1.
        let mut selected = self.selected + 1;
        SEL.visit(f, &mut selected);
        self.selected = selected.saturating_sub(1);
        NORMALS.visit(f, &mut self.normals);
        ANGLE.visit(f, &mut self.wheel_angle_deg);
        SPEED.visit(f, &mut self.speed_deg_s);
        PLAY.visit(f, &mut self.playing);
        RADIUS.visit(f, &mut self.wheel_radius);
        MODEL.visit(f, &mut self.model);
        START.visit(f, &mut self.start_x);
        OFFSET.visit(f, &mut self.chassis_offset);
        CAMERA.visit(f, &mut self.camera);
    }

    /// At most `MAX_ROWS` rows, each within its limits and on its steps; a selected row
    /// that exists (row 1 when the table is empty); the car's values within their limits
    /// (the wheel angle not rounded: a slow car turns its wheels by less than a step per
    /// frame, and the link rounds when it is written).
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        self.selected = self.selected.min(self.rows.len().saturating_sub(1));
    }
}

impl Instances {}

impl Instance {
    /// A unit cube at the origin (a row before the link's text is read into it).
    fn default_row() -> Self {
        row(Symbol::Cube, [1.0; 3], [0.0; 3], [0.0; 3])
    }
}

/// A row in a link: `symbol,s_x,s_y,s_z,θ_x,θ_y,θ_z,d_x,d_y,d_z`.
impl TextValue for Instance {
    fn parse(&mut self, text: &str) -> Result<(), Expected> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        let symbol = parts
            .first()
            .and_then(|name| SYMBOLS.iter().find(|(n, _)| n.eq_ignore_ascii_case(name)))
            .map(|(_, s)| *s);
        let numbers: Option<Vec<f32>> = parts
            .iter()
            .skip(1)
            .map(|p| p.parse::<f32>().ok().filter(|v| v.is_finite()))
            .collect();
        let (Some(symbol), Some(n)) = (symbol, numbers.filter(|n| n.len() == 9)) else {
            return Err(Expected::OneOf(vec![
                "<cube|cylinder|sphere|cone>,s,s,s,θ,θ,θ,d,d,d",
            ]));
        };
        let v = |i: usize| Vec3::new(n[i], n[i + 1], n[i + 2]);
        let (s, rot, t) = (v(0), v(3), v(6));
        let inside = |v: Vec3, p: &Vector3| v.min_element() >= p.min && v.max_element() <= p.max;
        if !(inside(s, &SCALE) && inside(rot, &ROTATION) && inside(t, &TRANSLATION)) {
            return Err(Expected::OneOf(vec![
                "scale 0.05…10, angles −180…180, translation −10…10",
            ]));
        }
        *self = Self {
            symbol,
            scale: s,
            rotation_deg: rot,
            translation: t,
        };
        Ok(())
    }

    fn format(&self) -> String {
        let numbers: Vec<String> = [self.scale, self.rotation_deg, self.translation]
            .iter()
            .flat_map(|v| [v.x, v.y, v.z])
            .map(format_number)
            .collect();
        format!("{},{}", self.symbol.name(), numbers.join(","))
    }

    fn settle(&mut self) {
        self.scale = SCALE.settle(self.scale);
        self.rotation_deg = ROTATION.settle(self.rotation_deg);
        self.translation = TRANSLATION.settle(self.translation);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::prelude::*;

    #[test]
    fn a_full_link_reads_back_as_written() {
        let link = "part=car&i1=cube,3,0.2,2,0,15,0,0,1.6,0&i2=cone,0.35,0.8,0.35,10,0,-20,0.6,1.7,0.2&sel=2&normals=0&angle=720&speed=120&play=0&r=0.5&model=flat&x0=-2&dx=1.5&yaw=10&pitch=20&dist=15";
        let mut lesson = Instances::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn an_emptied_table_round_trips_as_i1_none() {
        let mut lesson = Instances::default();
        lesson.rows.clear();
        lesson.settle();
        let link = lesson.state_query();
        assert!(link.contains("i1=none"), "{link}");
        let mut reopened = Instances::default();
        assert!(reopened.load_state(&link).is_empty());
        assert!(reopened.rows.is_empty());
        assert_eq!(reopened.state_query(), link);
    }

    #[test]
    fn bad_rows_are_reported_and_skipped() {
        let mut lesson = Instances::default();
        let warnings = lesson.load_state("i1=cube,1,1,1,0,0,0,0,0,0&i2=teapot,1,1,1,0,0,0,0,0,0&i3=cube,1,2&i4=cube,0,1,1,0,0,0,0,0,0");
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert_eq!(lesson.rows.len(), 1);
    }

    #[test]
    fn a_rows_handle_selects_and_moves_that_row() {
        let mut lesson = Instances::default();
        lesson.pick_handle(row_handle(2));
        assert!(lesson.state_query().contains("sel=3&"));
        lesson.drag_handle(row_handle(4), Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(lesson.rows[4].translation, Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(lesson.selected, 4);
        // A handle past the rows moves nothing, and the selection stays on a row.
        lesson.pick_handle(row_handle(7));
        assert_eq!(lesson.selected, lesson.rows.len() - 1);
    }
}
