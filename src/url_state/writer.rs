//! Writing a state query: each key in a fixed order, numbers on their step.

use glam::{Vec3, Vec4};

use super::format_number;

/// Writes a state query in a fixed key order.
#[derive(Default)]
pub struct StateWriter {
    parts: Vec<String>,
}

impl StateWriter {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn scalar(&mut self, key: &str, value: f32) -> &mut Self {
        self.parts.push(format!("{key}={}", format_number(value)));
        self
    }

    pub fn vec3(&mut self, key: &str, value: Vec3) -> &mut Self {
        self.parts.push(format!(
            "{key}={},{},{}",
            format_number(value.x),
            format_number(value.y),
            format_number(value.z)
        ));
        self
    }

    /// Four numbers, or three where the fourth is `implied_w` (a point's w = 1).
    pub fn vec4(&mut self, key: &str, value: Vec4, implied_w: Option<f32>) -> &mut Self {
        let shown = if implied_w == Some(value.w) { 3 } else { 4 };
        let text: Vec<String> = value.to_array()[..shown]
            .iter()
            .map(|v| format_number(*v))
            .collect();
        self.parts.push(format!("{key}={}", text.join(",")));
        self
    }

    pub fn int(&mut self, key: &str, value: i32) -> &mut Self {
        self.parts.push(format!("{key}={value}"));
        self
    }

    pub fn choice(&mut self, key: &str, name: &str) -> &mut Self {
        self.parts.push(format!("{key}={name}"));
        self
    }

    /// The name of `value` among `options` (the list [`StateReader::choice`] reads with);
    /// nothing when it is not listed, so the reader falls back to its default.
    pub fn option<T: PartialEq>(
        &mut self,
        key: &str,
        options: &[(&'static str, T)],
        value: &T,
    ) -> &mut Self {
        if let Some((name, _)) = options.iter().find(|(_, v)| v == value) {
            self.choice(key, name);
        }
        self
    }

    pub fn boolean(&mut self, key: &str, value: bool) -> &mut Self {
        self.parts.push(format!("{key}={}", u8::from(value)));
        self
    }

    pub fn finish(&self) -> String {
        self.parts.join("&")
    }
}

/// Rounds a value to `step` (e.g. 0.001) so that links stay short and read back exactly.
pub fn snap(value: f32, step: f32) -> f32 {
    let snapped = (value / step).round() * step;
    // Re-parse the short form so that the stored value is exactly what a link would give.
    let text = format!("{:.*}", decimals_for(step), snapped);
    let v = text.parse::<f32>().unwrap_or(snapped);
    if v == 0.0 {
        0.0
    } else {
        v
    }
}

/// How many decimals a step needs (0.01 → 2).
pub fn decimals_for(step: f32) -> usize {
    let mut decimals = 0;
    let mut s = step;
    while s < 0.999 && decimals < 6 {
        s *= 10.0;
        decimals += 1;
    }
    decimals
}
