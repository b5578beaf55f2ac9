//! The code behind each picture: the lecture's OpenGL 1.x calls and the WebGL2 + GLSL ES 3.00
//! that draw a lesson's current state, with every number the lesson's own.
//!
//! Each lesson writes its listings in its `code.rs` ([`crate::lesson::Code`]) from the same
//! values its report and scene use; the parts every lesson shares are here: the world view's
//! camera as OpenGL calls ([`gl`]), the uniform uploads, shaders and draw calls of a scene
//! ([`webgl2`]), and the standalone page that runs that WebGL2 code ([`page`]).

pub mod gl;
pub mod listing;
pub mod page;
pub mod webgl2;

pub use self::listing::{Bound, Line, Listing, Number, Piece, Writer};

use crate::i18n::Language;

/// Which code a listing is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Flavor {
    /// OpenGL 1.x, the lecture's API (C).
    Gl,
    /// WebGL2 (JavaScript) with GLSL ES 3.00 shaders.
    WebGl2,
}

impl Flavor {
    pub const ALL: [Flavor; 2] = [Flavor::Gl, Flavor::WebGl2];

    /// The name links and the command line use (`code=gl`, `--flavor webgl2`).
    pub fn key(self) -> &'static str {
        match self {
            Flavor::Gl => "gl",
            Flavor::WebGl2 => "webgl2",
        }
    }

    /// The flavour a link or the command line names.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|f| f.key().eq_ignore_ascii_case(key.trim()))
    }

    /// Its label in the panel.
    pub fn label(self) -> &'static str {
        match self {
            Flavor::Gl => "OpenGL 1.x",
            Flavor::WebGl2 => "WebGL2 + GLSL",
        }
    }
}

/// The world view among a lesson's views (the first view when none is called so).
pub fn world_view(views: Vec<crate::scene::View>) -> Option<crate::scene::View> {
    let at = views
        .iter()
        .position(|v| v.id == crate::scene::WORLD_VIEW)
        .unwrap_or(0);
    views.into_iter().nth(at)
}

/// A vector parameter's three components as numbers bound to its `key`.
pub fn vector_param(v: glam::Vec3, decimals: usize, key: &str) -> Vec<Piece> {
    let components = v.to_array().into_iter().enumerate();
    listing::separated(components.map(|(i, c)| listing::param(c, decimals, key, Some(i))))
}

/// A lesson's listing of `flavor`: its `code_title` text, `header` (the lines both flavours start with: the
/// lesson's parameters, what its matrices are), then for OpenGL `gl_body` (the lecture's
/// calls; it gets the world view, whose camera [`gl::world_camera`] writes), for WebGL2
/// the shared shaders and `drawScene` of the world view.
pub fn lesson_listing(
    lesson: &(impl crate::lesson::Lesson + ?Sized),
    flavor: Flavor,
    lang: Language,
    aspect: f32,
    header: &dyn Fn(&mut Writer, Flavor),
    gl_body: &dyn Fn(&mut Writer, &crate::scene::View),
) -> Listing {
    let Some(view) = world_view(lesson.views(lang)) else {
        return Listing::default();
    };
    // The lesson's one-line title of its code, then its header.
    let title = lesson.text(lang).get("code_title").to_owned();
    let header = |w: &mut Writer, flavor: Flavor| {
        w.comment(title.clone());
        header(w, flavor);
    };
    match flavor {
        Flavor::Gl => {
            let mut w = Writer::default();
            header(&mut w, flavor);
            w.blank();
            gl_body(&mut w, &view);
            w.finish()
        }
        Flavor::WebGl2 => {
            let scene = lesson.scene(lang);
            webgl2::listing(lang, |w| header(w, flavor), &scene, &view, aspect)
        }
    }
}

/// `const GLfloat name = value;` (OpenGL) or `const name = value;` (JavaScript), with a
/// comment.
pub fn declare(w: &mut Writer, flavor: Flavor, name: &str, value: Vec<Piece>, comment: &str) {
    let kind = match flavor {
        Flavor::Gl => "const GLfloat",
        Flavor::WebGl2 => "const",
    };
    let array = value
        .iter()
        .filter(|p| matches!(p, Piece::Number(_)))
        .count()
        > 1;
    let mut pieces = vec![listing::code(match (flavor, array) {
        (Flavor::Gl, true) => format!("{kind} {name}[] = {{ "),
        (Flavor::WebGl2, true) => format!("{kind} {name} = [ "),
        _ => format!("{kind} {name} = "),
    })];
    pieces.extend(value);
    pieces.push(listing::code(match (flavor, array) {
        (Flavor::Gl, true) => " };",
        (Flavor::WebGl2, true) => " ];",
        _ => ";",
    }));
    w.commented(pieces, comment);
}

/// [`declare`] of the parameter `name` (its value bound to its key), with the lesson's
/// catalog text `code_<name>` as the comment.
pub fn declare_param(
    w: &mut Writer,
    flavor: Flavor,
    t: crate::i18n::Text,
    name: &str,
    value: Vec<Piece>,
) {
    declare(w, flavor, name, value, t.get(&format!("code_{name}")));
}

/// [`declare_param`] of a number.
pub fn declare_scalar(
    w: &mut Writer,
    flavor: Flavor,
    t: crate::i18n::Text,
    (name, value, decimals): (&str, f32, usize),
    key: &str,
) {
    declare_param(
        w,
        flavor,
        t,
        name,
        vec![listing::param(value, decimals, key, None)],
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flavours_read_back_from_their_keys() {
        for flavor in Flavor::ALL {
            assert_eq!(Flavor::from_key(flavor.key()), Some(flavor));
        }
        assert_eq!(Flavor::from_key(" WebGL2 "), Some(Flavor::WebGl2));
        assert_eq!(Flavor::from_key("vulkan"), None);
    }
}
