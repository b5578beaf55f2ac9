//! Content below the fold in the first frame, laid out from the second frame on.
//!
//! On a slow device (a software rasterizer, an old phone) most of the first frame's CPU time
//! is text: laying it out and rasterizing its glyphs. What starts below the visible part of
//! a scroll area cannot be seen in that frame, so it waits one frame; the space it takes
//! meanwhile keeps the scroll area scrollable (and its "more below" hint shown).

/// Runs `add` unless this is the first frame and `ui`'s cursor is below what its clip rect
/// shows; then it reserves a screenful of space instead and asks for the next frame. "The
/// first frame" is all of its passes: one may be discarded (a grid's sizing pass), and the
/// next one then paints it.
pub fn unless_unseen_at_start(ui: &mut egui::Ui, add: impl FnOnce(&mut egui::Ui)) {
    if is_unseen_at_start(ui) {
        ui.allocate_space(egui::vec2(
            ui.available_width(),
            ui.clip_rect().height().max(1.0),
        ));
        ui.ctx().request_repaint();
    } else {
        add(ui);
    }
}

fn is_unseen_at_start(ui: &egui::Ui) -> bool {
    ui.ctx().cumulative_frame_nr() == 0 && ui.cursor().top() >= ui.clip_rect().bottom()
}
