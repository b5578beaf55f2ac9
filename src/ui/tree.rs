//! A hierarchy drawn as a tree: nodes as clickable boxes, parents above children.

use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};

/// One node to draw: its label, depth, and index of its parent (None for the root).
pub struct TreeNode<'a> {
    pub label: &'a str,
    pub parent: Option<usize>,
}

/// Draws the tree; returns the index of a clicked node. `selected` is highlighted.
pub fn tree_view(
    ui: &mut egui::Ui,
    id: &str,
    nodes: &[TreeNode],
    selected: Option<usize>,
) -> Option<usize> {
    // Depths and, per depth, the order of the nodes.
    let depth = |mut i: usize| {
        let mut d = 0;
        while let Some(p) = nodes.get(i).and_then(|n| n.parent) {
            d += 1;
            i = p;
        }
        d
    };
    let depths: Vec<usize> = (0..nodes.len()).map(depth).collect();
    let rows = depths.iter().max().map_or(0, |d| d + 1);
    let row_height = 46.0;
    let width = ui.available_width().max(160.0);
    let (rect, _) =
        ui.allocate_exact_size(Vec2::new(width, rows as f32 * row_height), Sense::hover());
    let mut positions = vec![Pos2::ZERO; nodes.len()];
    for row in 0..rows {
        let in_row: Vec<usize> = (0..nodes.len()).filter(|&i| depths[i] == row).collect();
        for (k, &i) in in_row.iter().enumerate() {
            let x = rect.left() + width * (k as f32 + 0.5) / in_row.len() as f32;
            positions[i] = Pos2::new(x, rect.top() + row_height * (row as f32 + 0.5));
        }
    }
    let painter = ui.painter_at(rect);
    for (i, node) in nodes.iter().enumerate() {
        if let Some(parent) = node.parent {
            painter.line_segment(
                [
                    positions[parent] + Vec2::new(0.0, 12.0),
                    positions[i] - Vec2::new(0.0, 12.0),
                ],
                Stroke::new(1.5, Color32::GRAY),
            );
        }
    }
    let mut clicked = None;
    let font = egui::FontId::proportional(13.0);
    for (i, node) in nodes.iter().enumerate() {
        let galley = painter.layout_no_wrap(node.label.to_owned(), font.clone(), Color32::WHITE);
        let box_rect = Rect::from_center_size(positions[i], galley.size() + Vec2::new(14.0, 8.0));
        let response = ui.interact(box_rect, ui.scope_id().with((id, i)), Sense::click());
        response.widget_info(|| {
            egui::WidgetInfo::selected(egui::Role::Button, true, selected == Some(i), node.label)
        });
        let fill = if selected == Some(i) {
            Color32::from_rgb(40, 95, 70)
        } else if response.hovered() {
            Color32::from_gray(80)
        } else {
            Color32::from_gray(55)
        };
        painter.rect_filled(box_rect, 5.0, fill);
        painter.galley(box_rect.min + Vec2::new(7.0, 4.0), galley, Color32::WHITE);
        if response.clicked() {
            clicked = Some(i);
        }
    }
    clicked
}
