//! Copying matrices and chains out of the app: LaTeX, GLSL, WGSL, glam, legacy OpenGL, JSON.
//!
//! Every format states its memory order: GLSL, WGSL, glam and `glMultMatrixf` take columns;
//! LaTeX and JSON are written row by row, as on the blackboard.

use glam::Mat4;

use crate::math::rows_of;

/// A target format for copying a matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Latex,
    Glsl,
    Wgsl,
    Glam,
    LegacyGl,
    Json,
}

impl Format {
    pub const ALL: [Format; 6] = [
        Format::Latex,
        Format::Glsl,
        Format::Wgsl,
        Format::Glam,
        Format::LegacyGl,
        Format::Json,
    ];

    /// Menu label.
    pub fn label(self) -> &'static str {
        match self {
            Format::Latex => "LaTeX",
            Format::Glsl => "GLSL (mat4)",
            Format::Wgsl => "WGSL (mat4x4<f32>)",
            Format::Glam => "Rust (glam)",
            Format::LegacyGl => "OpenGL (glMultMatrixf)",
            Format::Json => "JSON",
        }
    }
}

/// A named matrix to export.
pub struct Named<'a> {
    pub name: &'a str,
    pub matrix: Mat4,
}

/// A float literal that every target language accepts (`1.0`, `-0.25`, `1e-7`).
pub fn float_literal(v: f32) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// A LaTeX-friendly number: integers without a decimal point.
fn latex_number(v: f32) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    if v.fract() == 0.0 && v.abs() < 1e7 {
        format!("{}", v as i64)
    } else {
        let s = format!("{v}");
        s.replace('e', "\\times 10^{") + if s.contains('e') { "}" } else { "" }
    }
}

/// The non-ASCII symbols the lessons' names use, as identifier text and as LaTeX.
const SYMBOLS: [(char, &str, &str); 12] = [
    ('−', "neg", "-"),
    ('θ', "theta", "\\theta "),
    ('φ', "phi", "\\varphi "),
    ('ψ', "psi", "\\psi "),
    ('α', "alpha", "\\alpha "),
    ('·', "_", " \\cdot "),
    ('×', "_", " \\times "),
    ('÷', "_", " \\div "),
    ('°', "deg", "^{\\circ}"),
    ('ᵀ', "T", "^{T}"),
    ('⁻', "neg", "^{-}"),
    ('¹', "1", "^{1}"),
];

/// An identifier that is valid in GLSL/WGSL/Rust made from a display name
/// (`T(−L)` → `T_negL`, `R_y(θ)` → `R_y_theta`).
pub fn identifier(name: &str) -> String {
    let mut id = String::new();
    for c in name.replace("⁻¹", "inv").chars() {
        match SYMBOLS.iter().find(|(symbol, _, _)| *symbol == c) {
            Some((_, text, _)) => id.push_str(text),
            None if c == '-' => id.push_str("neg"),
            None if c.is_ascii_alphanumeric() => id.push(c),
            None => id.push('_'),
        }
    }
    while id.contains("__") {
        id = id.replace("__", "_");
    }
    let id = id.trim_matches('_').to_owned();
    if id.is_empty() || id.starts_with(|c: char| c.is_ascii_digit()) {
        format!("m_{id}")
    } else {
        id
    }
}

fn latex_matrix(m: &Mat4) -> String {
    let rows: Vec<String> = rows_of(m)
        .iter()
        .map(|row| {
            row.iter()
                .map(|v| latex_number(*v))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        rows.join(" \\\\ ")
    )
}

fn columns(m: &Mat4) -> Vec<String> {
    m.to_cols_array_2d()
        .iter()
        .map(|col| {
            col.iter()
                .map(|v| float_literal(*v))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect()
}

/// One matrix in the given format.
pub fn matrix(format: Format, named: &Named) -> String {
    matrix_as(format, named, &identifier(named.name))
}

/// One matrix in the given format, declared as `id` in the languages that declare it.
fn matrix_as(format: Format, named: &Named, id: &str) -> String {
    let m = &named.matrix;
    match format {
        Format::Latex => format!("{} = {}", latex_name(named.name), latex_matrix(m)),
        Format::Glsl => {
            let cols = columns(m)
                .iter()
                .map(|c| format!("    {c}"))
                .collect::<Vec<_>>()
                .join(",\n");
            format!("// column-major: each line is one column\nmat4 {id} = mat4(\n{cols}\n);")
        }
        Format::Wgsl => {
            let cols = columns(m)
                .iter()
                .map(|c| format!("    vec4<f32>({c})"))
                .collect::<Vec<_>>()
                .join(",\n");
            format!(
                "// column-major: each vec4 is one column\nconst {id} = mat4x4<f32>(\n{cols}\n);"
            )
        }
        Format::Glam => {
            let cols = columns(m)
                .iter()
                .map(|c| format!("    [{c}]"))
                .collect::<Vec<_>>()
                .join(",\n");
            format!(
                "// column-major: each array is one column\nlet {} = glam::Mat4::from_cols_array_2d(&[\n{cols},\n]);",
                id.to_lowercase()
            )
        }
        Format::LegacyGl => {
            let values = m
                .to_cols_array()
                .iter()
                .map(|v| format!("{}f", float_literal(*v)))
                .collect::<Vec<_>>();
            let lines = values
                .chunks(4)
                .map(|c| format!("    {}", c.join(", ")))
                .collect::<Vec<_>>()
                .join(",\n");
            format!(
                "/* column-major, as glMultMatrixf expects */\nconst GLfloat {id}[16] = {{\n{lines}\n}};\nglMultMatrixf({id});"
            )
        }
        Format::Json => serde_json::to_string_pretty(&serde_json::json!({
            "name": named.name,
            "rows": rows_of(m),
        }))
        .unwrap_or_default(),
    }
}

fn latex_name(name: &str) -> String {
    // `T(-L)` and friends read well in math mode as they are: escape the few specials, spell
    // the lessons' symbols as LaTeX, and wrap anything else non-ASCII in \text{} (pdfLaTeX).
    let mut out = String::new();
    // `M⁻¹` is one superscript, not two.
    for c in name.replace("⁻¹", "^{-1}").chars() {
        match SYMBOLS.iter().find(|(symbol, _, _)| *symbol == c) {
            Some((_, _, latex)) => out.push_str(latex),
            None if c == '_' || c == '#' => {
                out.push('\\');
                out.push(c);
            }
            None if c.is_ascii() => out.push(c),
            None => {
                out.push_str("\\text{");
                out.push(c);
                out.push('}');
            }
        }
    }
    out
}

/// Identifiers for a chain's factors and product, made unique with `_2`, `_3`… where two
/// names would otherwise give the same identifier.
fn unique_identifiers<'a>(names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut taken: Vec<String> = Vec::new();
    for name in names {
        let base = identifier(name);
        let mut id = base.clone();
        let mut k = 2;
        // Case-insensitively: the Rust export lower-cases its names.
        while taken.iter().any(|t| t.eq_ignore_ascii_case(&id)) {
            id = format!("{base}_{k}");
            k += 1;
        }
        taken.push(id);
    }
    taken
}

/// A chain `A · B · C = P`: the factors and their product in the given format.
pub fn chain(format: Format, factors: &[Named], product: &Named) -> String {
    match format {
        Format::Latex => {
            let lhs = factors.iter().map(|f| latex_matrix(&f.matrix)).collect::<Vec<_>>();
            let names = factors.iter().map(|f| latex_name(f.name)).collect::<Vec<_>>();
            format!(
                "{} = {} \\cdot {{}} = {}",
                names.join(" \\cdot "),
                lhs.join(" \\cdot "),
                latex_matrix(&product.matrix)
            )
            .replace(" \\cdot {} =", " =")
        }
        Format::Json => serde_json::to_string_pretty(&serde_json::json!({
            "factors": factors.iter().map(|f| serde_json::json!({"name": f.name, "rows": rows_of(&f.matrix)})).collect::<Vec<_>>(),
            "product": {"name": product.name, "rows": rows_of(&product.matrix)},
        }))
        .unwrap_or_default(),
        Format::LegacyGl => {
            // The fixed-function way: multiply the factors in the order written.
            let mut out = String::from("/* glMultMatrixf post-multiplies: call the factors left to right */\nglMatrixMode(GL_MODELVIEW);\n");
            let ids = unique_identifiers(factors.iter().map(|f| f.name));
            for (f, id) in factors.iter().zip(&ids) {
                out.push_str(&matrix_as(format, f, id));
                out.push('\n');
            }
            out
        }
        Format::Glsl | Format::Wgsl | Format::Glam => {
            let mut ids = unique_identifiers(
                factors
                    .iter()
                    .map(|f| f.name)
                    .chain(std::iter::once(product.name)),
            );
            let product_id = ids.pop().unwrap_or_default();
            let mut out = String::new();
            for (f, id) in factors.iter().zip(&ids) {
                out.push_str(&matrix_as(format, f, id));
                out.push_str("\n\n");
            }
            let product = match format {
                Format::Glsl => format!("mat4 {product_id} = {};", ids.join(" * ")),
                Format::Wgsl => format!("const {product_id} = {};", ids.join(" * ")),
                _ => format!(
                    "let {} = {};",
                    product_id.to_lowercase(),
                    ids.iter().map(|i| i.to_lowercase()).collect::<Vec<_>>().join(" * ")
                ),
            };
            out + &product
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::mat4_from_rows;

    fn sample() -> Mat4 {
        mat4_from_rows([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, -0.5, 0.0],
        ])
    }

    #[test]
    fn glsl_and_gl_are_column_major() {
        let named = Named {
            name: "M",
            matrix: sample(),
        };
        let glsl = matrix(Format::Glsl, &named);
        // Third column is (0, 0, 1, -0.5): the 1/d entry sits in column 3, row 4.
        assert!(glsl.contains("0.0, 0.0, 1.0, -0.5"), "{glsl}");
        let gl = matrix(Format::LegacyGl, &named);
        assert!(gl.contains("0.0f, 0.0f, 1.0f, -0.5f"), "{gl}");
        assert!(gl.contains("glMultMatrixf(M);"));
    }

    #[test]
    fn latex_and_json_are_row_major() {
        let named = Named {
            name: "M",
            matrix: sample(),
        };
        let tex = matrix(Format::Latex, &named);
        assert!(tex.ends_with("0 & 0 & -0.5 & 0 \\end{bmatrix}"), "{tex}");
        let json: serde_json::Value =
            serde_json::from_str(&matrix(Format::Json, &named)).expect("valid json");
        assert_eq!(json["rows"][3][2], -0.5);
    }

    #[test]
    fn wgsl_and_glam_parse_back_to_the_same_matrix() {
        let m = Mat4::from_cols_array(&[
            0.1, 2.0, -3.5, 1e-7, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
        ]);
        let text = matrix(
            Format::Glam,
            &Named {
                name: "P",
                matrix: m,
            },
        );
        let numbers: Vec<f32> = text
            .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
            .filter(|s| s.parse::<f32>().is_ok() && (s.contains('.') || s.contains('e')))
            .map(|s| s.parse().unwrap_or(f32::NAN))
            .collect();
        assert_eq!(numbers, m.to_cols_array().to_vec(), "{text}");
        let wgsl = matrix(
            Format::Wgsl,
            &Named {
                name: "P",
                matrix: m,
            },
        );
        assert!(wgsl.contains("vec4<f32>(0.1, 2.0, -3.5, 1e-7)"), "{wgsl}");
    }

    #[test]
    fn chains_name_their_product() {
        let a = Named {
            name: "T(L)",
            matrix: Mat4::IDENTITY,
        };
        let b = Named {
            name: "M",
            matrix: sample(),
        };
        let p = Named {
            name: "P",
            matrix: sample(),
        };
        assert!(chain(Format::Glsl, &[a, b], &p).ends_with("mat4 P = T_L * M;"));
        assert_eq!(identifier("T(-L)"), "T_negL");
        assert_eq!(identifier("T(−L)"), "T_negL");
        assert_eq!(identifier("R_y(θ)"), "R_y_theta");
        assert_eq!(identifier("H(θ, φ)"), "H_theta_phi");
        assert_eq!(identifier("T(L)"), "T_L");
        assert_eq!(identifier("3x"), "m_3x");
        assert_eq!(float_literal(-0.0), "0.0");
        assert_eq!(float_literal(2.0), "2.0");
    }

    #[test]
    fn chains_with_the_lessons_symbols_export_distinct_names_and_plain_latex() {
        let names = ["T(L)", "M", "T(−L)"];
        let factors: Vec<Named> = names
            .iter()
            .map(|name| Named {
                name,
                matrix: sample(),
            })
            .collect();
        let product = Named {
            name: "S",
            matrix: sample(),
        };
        let glsl = chain(Format::Glsl, &factors, &product);
        assert!(glsl.contains("mat4 T_L = "), "{glsl}");
        assert!(glsl.contains("mat4 T_negL = "), "{glsl}");
        assert!(glsl.ends_with("mat4 S = T_L * M * T_negL;"), "{glsl}");
        let glam = chain(Format::Glam, &factors, &product);
        assert!(glam.ends_with("let s = t_l * m * t_negl;"), "{glam}");
        // Two names that would give one identifier are told apart.
        let twins = [
            Named {
                name: "R(θ)",
                matrix: sample(),
            },
            Named {
                name: "R_theta",
                matrix: sample(),
            },
        ];
        let wgsl = chain(Format::Wgsl, &twins, &product);
        assert!(wgsl.ends_with("const S = R_theta * R_theta_2;"), "{wgsl}");
        // LaTeX (pdfLaTeX) gets ASCII only: − as -, θ as \theta.
        let latex = chain(Format::Latex, &factors, &product);
        assert!(latex.is_ascii(), "{latex}");
        assert!(
            latex.starts_with("T(L) \\cdot M \\cdot T(-L) = "),
            "{latex}"
        );
        let theta = matrix(Format::Latex, &twins[0]);
        assert!(theta.starts_with("R(\\theta ) = "), "{theta}");
        // The normal matrix's name: one superscript −1 (LaTeX rejects a double one).
        assert_eq!(latex_name("(M⁻¹)^T"), "(M^{-1})^T");
        assert_eq!(identifier("(M⁻¹)ᵀ"), "Minv_T");
    }
}
