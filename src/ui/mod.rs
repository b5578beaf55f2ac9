//! The widgets every lesson's panel is made of: matrices, chains, the vertex tracker and
//! the 3D views. They read a [`crate::report::Report`] and never compute matrices themselves.

pub mod chain;
pub mod glossary;
pub mod matrix_view;
pub mod prose;
pub mod tree;
pub mod vertex;
pub mod viewport;

/// Colours of the panel (the views have their own fixed palette).
pub mod palette {
    use egui::Color32;
    /// Background of a matrix cell that changed since the previous step.
    pub const CHANGED: Color32 = Color32::from_rgb(120, 90, 20);
    /// A factor that is already applied.
    pub const APPLIED: Color32 = Color32::from_rgb(40, 95, 70);
    pub const WARNING: Color32 = Color32::from_rgb(255, 190, 90);
    pub const INFO: Color32 = Color32::from_rgb(150, 200, 255);
    /// A right answer.
    pub const RIGHT: Color32 = Color32::from_rgb(120, 220, 140);
    /// The background of a wrong matrix cell in an exercise.
    pub const WRONG_CELL: Color32 = Color32::from_rgb(110, 40, 40);
    /// Secondary text: hints about a widget, a kind's name.
    pub const SECONDARY: Color32 = Color32::from_rgb(170, 175, 185);
}

/// egui's bundled fonts, with Hack as a fallback for proportional text too, so that arrows
/// and symbols (◀ ▶ ▾ ‖ ⇤ →) render everywhere without fetching any font.
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        if !family.iter().any(|f| f == "Hack") {
            family.push("Hack".to_owned());
        }
    }
    ctx.set_fonts(fonts);
}
