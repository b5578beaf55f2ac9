//! How the interface looks: a dark and a light theme for everyone, a presenter look for the
//! projector (light, larger text, stronger contrast), and the text scale. Every text colour
//! the panel uses is in a [`Palette`], so its contrast can be checked (WCAG 2.x) in tests.

use egui::{Color32, FontFamily, FontId, Stroke, TextStyle, Visuals};

/// The theme the student chose.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ThemeChoice {
    #[default]
    Dark,
    Light,
}

impl ThemeChoice {
    /// The word kept on the device.
    pub fn code(self) -> &'static str {
        match self {
            Self::Dark => "dark",
            Self::Light => "light",
        }
    }

    pub fn from_code(code: &str) -> Option<Self> {
        match code.trim() {
            "dark" => Some(Self::Dark),
            "light" => Some(Self::Light),
            _ => None,
        }
    }
}

/// Which palette is in use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LookKind {
    #[default]
    Dark,
    Light,
    /// Light, larger text, every text colour at least 7:1 against its background.
    Presenter,
}

/// The whole look: theme, presenter mode and the student's text scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    pub theme: ThemeChoice,
    pub presenter: bool,
    /// Multiplies every text size (Ctrl + / Ctrl −), [`TEXT_SCALE_MIN`]…[`TEXT_SCALE_MAX`].
    pub text_scale: f32,
}

impl Default for Look {
    fn default() -> Self {
        Self {
            theme: ThemeChoice::Dark,
            presenter: false,
            text_scale: 1.0,
        }
    }
}

/// The text scale's limits and step.
pub const TEXT_SCALE_MIN: f32 = 0.8;
pub const TEXT_SCALE_MAX: f32 = 2.0;
pub const TEXT_SCALE_STEP: f32 = 0.1;
/// Presenter mode's text, relative to the usual size.
pub const PRESENTER_TEXT: f32 = 2.0;

impl Look {
    pub fn kind(self) -> LookKind {
        match (self.presenter, self.theme) {
            (true, _) => LookKind::Presenter,
            (false, ThemeChoice::Dark) => LookKind::Dark,
            (false, ThemeChoice::Light) => LookKind::Light,
        }
    }

    /// The palette of this look.
    pub fn palette(self) -> &'static Palette {
        palette_of(self.kind())
    }

    /// Text sizes are multiplied by this.
    pub fn text_factor(self) -> f32 {
        let scale = clamp_text_scale(self.text_scale);
        if self.presenter {
            PRESENTER_TEXT * scale.max(1.0)
        } else {
            scale
        }
    }
}

/// A text scale kept within its limits and on its steps (NaN → 1).
pub fn clamp_text_scale(scale: f32) -> f32 {
    if !scale.is_finite() {
        return 1.0;
    }
    let stepped = (scale / TEXT_SCALE_STEP).round() * TEXT_SCALE_STEP;
    stepped.clamp(TEXT_SCALE_MIN, TEXT_SCALE_MAX)
}

/// The colours of the panel. Text colours are named for what they mean; each one is used
/// on the backgrounds listed by [`Palette::text_pairs`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    pub panel: Color32,
    pub window: Color32,
    /// Striped rows, the background of grids.
    pub faint: Color32,
    /// Text fields, code.
    pub extreme: Color32,
    pub button: Color32,
    pub button_hover: Color32,
    pub selection: Color32,
    pub text: Color32,
    /// Strong text (headings, names).
    pub strong: Color32,
    /// Hints, symbolic cells, "step 2 / 3".
    pub secondary: Color32,
    pub warning: Color32,
    pub info: Color32,
    /// A right answer.
    pub right: Color32,
    pub link: Color32,
    /// Background of a matrix cell that changed since the previous step, and its text.
    pub changed: Color32,
    pub changed_text: Color32,
    /// A factor already applied, and its text.
    pub applied: Color32,
    pub applied_text: Color32,
    /// A wrong matrix cell in an exercise, and its text.
    pub wrong_cell: Color32,
    pub wrong_cell_text: Color32,
    /// Behind a label or title drawn over a 3D view, and its text.
    pub chip: Color32,
    pub chip_text: Color32,
    /// The 3D views' background (sRGB), where the look sets one.
    pub view_background: Option<[f32; 3]>,
}

impl Palette {
    /// Every (text, background) pair the interface paints, with a name for test messages.
    pub fn text_pairs(&self) -> Vec<(String, Color32, Color32)> {
        let mut pairs = Vec::new();
        let texts = [
            ("text", self.text),
            ("strong", self.strong),
            ("secondary", self.secondary),
            ("warning", self.warning),
            ("info", self.info),
            ("right", self.right),
            ("link", self.link),
        ];
        let backgrounds = [
            ("panel", self.panel),
            ("window", self.window),
            ("faint", self.faint),
            ("extreme", self.extreme),
        ];
        for (text_name, text) in texts {
            for (bg_name, bg) in backgrounds {
                pairs.push((format!("{text_name} on {bg_name}"), text, bg));
            }
        }
        pairs.push(("text on button".to_owned(), self.text, self.button));
        pairs.push((
            "text on hovered button".to_owned(),
            self.text,
            self.button_hover,
        ));
        pairs.push(("text on selection".to_owned(), self.text, self.selection));
        pairs.push(("changed cell".to_owned(), self.changed_text, self.changed));
        pairs.push(("applied factor".to_owned(), self.applied_text, self.applied));
        pairs.push((
            "wrong cell".to_owned(),
            self.wrong_cell_text,
            self.wrong_cell,
        ));
        pairs.push(("label chip".to_owned(), self.chip_text, self.chip));
        pairs
    }
}

/// The dark theme.
pub const DARK: Palette = Palette {
    panel: Color32::from_rgb(30, 31, 34),
    window: Color32::from_rgb(38, 40, 44),
    faint: Color32::from_rgb(44, 46, 51),
    extreme: Color32::from_rgb(18, 19, 22),
    button: Color32::from_rgb(58, 61, 68),
    button_hover: Color32::from_rgb(74, 78, 87),
    selection: Color32::from_rgb(30, 80, 140),
    text: Color32::from_rgb(232, 233, 236),
    strong: Color32::from_rgb(255, 255, 255),
    secondary: Color32::from_rgb(184, 188, 196),
    warning: Color32::from_rgb(255, 190, 90),
    info: Color32::from_rgb(150, 200, 255),
    right: Color32::from_rgb(120, 220, 140),
    link: Color32::from_rgb(140, 190, 255),
    changed: Color32::from_rgb(120, 90, 20),
    changed_text: Color32::WHITE,
    applied: Color32::from_rgb(40, 95, 70),
    applied_text: Color32::WHITE,
    wrong_cell: Color32::from_rgb(110, 40, 40),
    wrong_cell_text: Color32::WHITE,
    chip: Color32::from_rgb(20, 22, 26),
    chip_text: Color32::WHITE,
    view_background: None,
};

/// The light theme.
pub const LIGHT: Palette = Palette {
    panel: Color32::from_rgb(248, 248, 249),
    window: Color32::from_rgb(255, 255, 255),
    faint: Color32::from_rgb(238, 238, 241),
    extreme: Color32::from_rgb(255, 255, 255),
    button: Color32::from_rgb(226, 227, 232),
    button_hover: Color32::from_rgb(208, 210, 218),
    selection: Color32::from_rgb(176, 206, 245),
    text: Color32::from_rgb(20, 20, 22),
    strong: Color32::from_rgb(0, 0, 0),
    secondary: Color32::from_rgb(61, 64, 72),
    warning: Color32::from_rgb(122, 62, 0),
    info: Color32::from_rgb(10, 68, 136),
    right: Color32::from_rgb(11, 90, 34),
    link: Color32::from_rgb(10, 68, 150),
    changed: Color32::from_rgb(255, 217, 138),
    changed_text: Color32::from_rgb(0, 0, 0),
    applied: Color32::from_rgb(191, 230, 207),
    applied_text: Color32::from_rgb(0, 0, 0),
    wrong_cell: Color32::from_rgb(246, 196, 196),
    wrong_cell_text: Color32::from_rgb(0, 0, 0),
    chip: Color32::from_rgb(20, 22, 26),
    chip_text: Color32::WHITE,
    view_background: None,
};

/// The presenter look: the light theme on white, pure black text, light 3D views.
pub const PRESENTER: Palette = Palette {
    panel: Color32::from_rgb(255, 255, 255),
    window: Color32::from_rgb(255, 255, 255),
    faint: Color32::from_rgb(242, 242, 244),
    extreme: Color32::from_rgb(255, 255, 255),
    button: Color32::from_rgb(232, 233, 238),
    button_hover: Color32::from_rgb(214, 216, 224),
    selection: Color32::from_rgb(190, 215, 248),
    text: Color32::from_rgb(0, 0, 0),
    strong: Color32::from_rgb(0, 0, 0),
    secondary: Color32::from_rgb(52, 55, 62),
    warning: Color32::from_rgb(110, 54, 0),
    info: Color32::from_rgb(8, 58, 120),
    right: Color32::from_rgb(10, 80, 30),
    link: Color32::from_rgb(8, 58, 130),
    changed: Color32::from_rgb(255, 217, 138),
    changed_text: Color32::from_rgb(0, 0, 0),
    applied: Color32::from_rgb(191, 230, 207),
    applied_text: Color32::from_rgb(0, 0, 0),
    wrong_cell: Color32::from_rgb(246, 196, 196),
    wrong_cell_text: Color32::from_rgb(0, 0, 0),
    chip: Color32::from_rgb(255, 255, 255),
    chip_text: Color32::from_rgb(0, 0, 0),
    view_background: Some([0.93, 0.94, 0.96]),
};

pub fn palette_of(kind: LookKind) -> &'static Palette {
    match kind {
        LookKind::Dark => &DARK,
        LookKind::Light => &LIGHT,
        LookKind::Presenter => &PRESENTER,
    }
}

/// The smallest contrast a look's text must have against its backgrounds.
pub fn required_contrast(kind: LookKind) -> f32 {
    match kind {
        LookKind::Presenter => 7.0,
        LookKind::Dark | LookKind::Light => 4.5,
    }
}

/// WCAG 2.x relative luminance of an sRGB colour (alpha ignored).
pub fn relative_luminance(color: Color32) -> f32 {
    let channel = |c: u8| {
        let c = f32::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * channel(color.r()) + 0.7152 * channel(color.g()) + 0.0722 * channel(color.b())
}

/// WCAG 2.x contrast ratio (1…21) of two colours.
pub fn contrast_ratio(a: Color32, b: Color32) -> f32 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    let (light, dark) = if la >= lb { (la, lb) } else { (lb, la) };
    (light + 0.05) / (dark + 0.05)
}

/// `color` moved towards black or white (whichever is further from `background`) until it
/// reaches `need`:1 against it: a label keeps its hue's meaning and stays readable.
pub fn readable_on(color: Color32, background: Color32, need: f32) -> Color32 {
    let target = if relative_luminance(background) > 0.18 {
        Color32::BLACK
    } else {
        Color32::WHITE
    };
    let mut t = 0.0_f32;
    let mut out = color;
    while contrast_ratio(out, background) < need && t < 1.0 {
        t = (t + 0.1).min(1.0);
        out = lerp_color(color, target, t);
    }
    out
}

fn lerp_color(a: Color32, b: Color32, t: f32) -> Color32 {
    let mix = |x: u8, y: u8| (f32::from(x) + (f32::from(y) - f32::from(x)) * t).round() as u8;
    Color32::from_rgb(mix(a.r(), b.r()), mix(a.g(), b.g()), mix(a.b(), b.b()))
}

/// egui's visuals for a look: its palette in every widget state.
pub fn visuals(look: Look) -> Visuals {
    let p = look.palette();
    let mut v = match look.kind() {
        LookKind::Dark => Visuals::dark(),
        LookKind::Light | LookKind::Presenter => Visuals::light(),
    };
    // Each glyph at one horizontal position instead of four: sharper text, and a quarter of
    // the glyphs to rasterize when a page first shows (egui's own note: binning blurs).
    v.text_options.subpixel_binning = false;
    // No hinting: hinting runs each glyph's TrueType program in skrifa's interpreter (and
    // the font's set-up program again at each change of size), the largest part of putting
    // a glyph in the atlas. Unhinted text is a shade softer on a 1× screen; the first frame
    // comes about 3 % sooner on a machine without a GPU.
    v.text_options.font_hinting = false;
    v.override_text_color = None;
    v.weak_text_color = Some(p.secondary);
    v.hyperlink_color = p.link;
    v.panel_fill = p.panel;
    v.window_fill = p.window;
    v.faint_bg_color = p.faint;
    v.extreme_bg_color = p.extreme;
    v.text_edit_bg_color = Some(p.extreme);
    v.code_bg_color = p.faint;
    v.warn_fg_color = p.warning;
    v.error_fg_color = p.warning;
    v.selection.bg_fill = p.selection;
    v.selection.stroke = Stroke::new(1.0, p.text);
    v.widgets.noninteractive.fg_stroke = Stroke::new(1.0, p.text);
    v.widgets.noninteractive.bg_fill = p.panel;
    for (state, fill) in [
        (&mut v.widgets.inactive, p.button),
        (&mut v.widgets.hovered, p.button_hover),
        (&mut v.widgets.active, p.button_hover),
        (&mut v.widgets.open, p.button_hover),
    ] {
        state.fg_stroke = Stroke::new(state.fg_stroke.width.max(1.0), p.text);
        state.weak_bg_fill = fill;
        state.bg_fill = fill;
    }
    if look.presenter {
        // Lines and frames strong enough to see from the back of a room.
        v.widgets.noninteractive.bg_stroke = Stroke::new(1.5, p.secondary);
        v.widgets.inactive.bg_stroke = Stroke::new(1.5, p.secondary);
    }
    v
}

/// egui's default text sizes (points), which the look multiplies.
const BASE_SIZES: [(TextStyle, f32, FontFamily); 5] = [
    (TextStyle::Small, 10.0, FontFamily::Proportional),
    (TextStyle::Body, 12.5, FontFamily::Proportional),
    (TextStyle::Monospace, 12.0, FontFamily::Monospace),
    (TextStyle::Button, 12.5, FontFamily::Proportional),
    (TextStyle::Heading, 18.0, FontFamily::Proportional),
];

/// Applies a look to the whole interface: visuals, text sizes, and the palette widgets read
/// through [`super::palette::of`].
pub fn apply(ctx: &egui::Context, look: Look) {
    let factor = look.text_factor();
    ctx.set_visuals_of(egui::Theme::Dark, visuals(look));
    ctx.set_visuals_of(egui::Theme::Light, visuals(look));
    ctx.set_theme(match look.kind() {
        LookKind::Dark => egui::Theme::Dark,
        LookKind::Light | LookKind::Presenter => egui::Theme::Light,
    });
    ctx.all_styles_mut(|style| {
        for (text_style, size, family) in BASE_SIZES.iter().cloned() {
            style
                .text_styles
                .insert(text_style, FontId::new(size * factor, family));
        }
        // Buttons and fields grow with the text.
        style.spacing.interact_size.y = 18.0 * factor;
        style.spacing.button_padding = egui::vec2(4.0 * factor, 1.0 * factor);
    });
    ctx.data_mut(|d| d.insert_temp(egui::Id::unique(LOOK_ID), look));
}

const LOOK_ID: &str = "lousa.look";

/// The look last applied to `ctx` (the default one before any).
pub fn current(ctx: &egui::Context) -> Look {
    ctx.data(|d| d.get_temp(egui::Id::unique(LOOK_ID)))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(kind: LookKind) {
        let palette = palette_of(kind);
        let need = required_contrast(kind);
        for (name, text, background) in palette.text_pairs() {
            let ratio = contrast_ratio(text, background);
            assert!(
                ratio >= need,
                "{kind:?}: {name} is {ratio:.2}:1 ({text:?} on {background:?}), needs {need}:1"
            );
        }
    }

    #[test]
    fn every_text_colour_is_readable_in_every_look() {
        check(LookKind::Dark);
        check(LookKind::Light);
        check(LookKind::Presenter);
    }

    #[test]
    fn the_visuals_use_the_palette_s_checked_colours() {
        for look in [
            Look::default(),
            Look {
                theme: ThemeChoice::Light,
                ..Look::default()
            },
            Look {
                presenter: true,
                ..Look::default()
            },
        ] {
            let v = visuals(look);
            let p = look.palette();
            let need = required_contrast(look.kind());
            for (name, fg, bg) in [
                (
                    "label",
                    v.widgets.noninteractive.fg_stroke.color,
                    v.panel_fill,
                ),
                ("weak", v.weak_text_color(), v.panel_fill),
                ("weak in a window", v.weak_text_color(), v.window_fill),
                (
                    "button",
                    v.widgets.inactive.fg_stroke.color,
                    v.widgets.inactive.weak_bg_fill,
                ),
                (
                    "hovered",
                    v.widgets.hovered.fg_stroke.color,
                    v.widgets.hovered.weak_bg_fill,
                ),
                (
                    "field",
                    v.widgets.inactive.fg_stroke.color,
                    v.extreme_bg_color,
                ),
                (
                    "striped",
                    v.widgets.noninteractive.fg_stroke.color,
                    v.faint_bg_color,
                ),
                ("link", v.hyperlink_color, v.panel_fill),
            ] {
                let ratio = contrast_ratio(fg, bg);
                assert!(ratio >= need, "{look:?}: {name} {ratio:.2}:1");
            }
            assert_eq!(v.panel_fill, p.panel);
        }
    }

    #[test]
    fn the_contrast_formula_matches_wcag_s_examples() {
        assert!((contrast_ratio(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 0.01);
        // The complaint: #5f5f5f on #1b1b1b is 2.7:1, #8c8c8c on #1b1b1b 5.0:1.
        let grey = contrast_ratio(Color32::from_gray(0x5f), Color32::from_gray(0x1b));
        assert!((grey - 2.7).abs() < 0.1, "{grey}");
        assert!(contrast_ratio(Color32::from_gray(0x5f), Color32::from_gray(0x1b)) < 4.5);
    }

    #[test]
    fn a_label_colour_is_made_readable_on_its_chip() {
        for chip in [DARK.chip, PRESENTER.chip] {
            for color in [
                Color32::YELLOW,
                Color32::WHITE,
                Color32::from_rgb(40, 90, 220),
            ] {
                let out = readable_on(color, chip, 4.5);
                assert!(
                    contrast_ratio(out, chip) >= 4.5,
                    "{color:?} on {chip:?} -> {out:?}"
                );
            }
        }
        // Already readable: unchanged.
        assert_eq!(readable_on(Color32::WHITE, DARK.chip, 4.5), Color32::WHITE);
    }

    #[test]
    fn text_scale_stays_on_its_steps_and_presenter_text_is_twice_as_big() {
        assert_eq!(clamp_text_scale(f32::NAN), 1.0);
        assert_eq!(clamp_text_scale(9.0), TEXT_SCALE_MAX);
        assert_eq!(clamp_text_scale(0.1), TEXT_SCALE_MIN);
        assert!((clamp_text_scale(1.23) - 1.2).abs() < 1e-6);
        let presenter = Look {
            presenter: true,
            ..Look::default()
        };
        assert!(presenter.text_factor() >= 2.0);
        assert_eq!(ThemeChoice::from_code("light"), Some(ThemeChoice::Light));
        assert_eq!(ThemeChoice::from_code("x"), None);
    }
}
