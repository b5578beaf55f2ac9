//! Lesson prose with a tiny markup: `## ` headings, `- ` bullets, blank lines between
//! paragraphs, `*word*` in italics.

use egui::RichText;

/// One block of lesson text.
#[derive(Debug, PartialEq)]
pub enum Block<'a> {
    Heading(&'a str),
    Paragraph(String),
    Bullet(&'a str),
}

/// Splits prose into blocks.
pub fn blocks(text: &str) -> Vec<Block<'_>> {
    let mut out = Vec::new();
    let mut paragraph: Vec<&str> = Vec::new();
    let flush = |paragraph: &mut Vec<&str>, out: &mut Vec<Block>| {
        if !paragraph.is_empty() {
            out.push(Block::Paragraph(paragraph.join(" ")));
            paragraph.clear();
        }
    };
    for line in text.lines().map(str::trim) {
        if line.is_empty() {
            flush(&mut paragraph, &mut out);
        } else if let Some(heading) = line.strip_prefix("## ") {
            flush(&mut paragraph, &mut out);
            out.push(Block::Heading(heading));
        } else if let Some(item) = line.strip_prefix("- ") {
            flush(&mut paragraph, &mut out);
            out.push(Block::Bullet(item));
        } else {
            paragraph.push(line);
        }
    }
    flush(&mut paragraph, &mut out);
    out
}

fn rich_line(ui: &mut egui::Ui, text: &str) {
    // `*x*` spans in italics, the rest plain, wrapped as one paragraph.
    let mut job = egui::text::LayoutJob::default();
    let style = ui.style();
    let body = egui::TextStyle::Body.resolve(style);
    let color = ui.visuals().text_color();
    for (i, part) in text.split('*').enumerate() {
        let format = egui::TextFormat {
            font_id: body.clone(),
            color,
            italics: i % 2 == 1,
            ..Default::default()
        };
        job.append(part, 0.0, format);
    }
    job.wrap.max_width = ui.available_width();
    ui.label(job);
}

/// Shows prose.
pub fn show(ui: &mut egui::Ui, text: &str) {
    for block in blocks(text) {
        match block {
            Block::Heading(h) => {
                ui.add_space(6.0);
                ui.label(RichText::new(h).heading().size(17.0));
            }
            Block::Paragraph(p) => rich_line(ui, &p),
            Block::Bullet(item) => {
                ui.horizontal_wrapped(|ui| {
                    ui.label("•");
                    rich_line(ui, item);
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_splits_into_blocks() {
        let b = blocks("## Title\nfirst line\nsecond\n\n- item\nafter");
        assert_eq!(
            b,
            vec![
                Block::Heading("Title"),
                Block::Paragraph("first line second".into()),
                Block::Bullet("item"),
                Block::Paragraph("after".into()),
            ]
        );
    }
}
