//! Copy, cut and paste of the selection through the system clipboard, as puzzle TOML (see
//! [`super::group`]). Pasted parts land centered on the pointer when it is over the canvas,
//! else two grid steps beside where they were copied from.

use super::EditorApp;
use super::group;
use crate::puzzle::Puzzle;

/// The center of the parts' bounding box, meters; `None` when there are no parts.
fn middle(part: &Puzzle) -> Option<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = Vec::new();
    for b in part
        .walls
        .iter()
        .map(|w| w.shape)
        .chain(part.objects.iter().map(|o| o.shape))
    {
        pts.extend(super::tools::corners(&b));
    }
    pts.extend(part.hum_subgoals.iter().map(|h| h.position));
    let first = *pts.first()?;
    let (lo, hi) = pts.iter().fold((first, first), |(lo, hi), q| {
        (
            [lo[0].min(q[0]), lo[1].min(q[1])],
            [hi[0].max(q[0]), hi[1].max(q[1])],
        )
    });
    Some([(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0])
}

impl EditorApp {
    /// Puts the selection on the clipboard; whether there was anything to copy.
    pub(super) fn copy(&mut self) -> bool {
        let sel = &self.edit.selection;
        match group::to_clipboard(self.edit.doc.puzzle(), sel) {
            Some(text) => {
                if let Some(ctx) = &self.shell.ctx {
                    ctx.copy_text(text);
                }
                self.shell.notice = Some(format!("copied {} parts", sel.len()));
                true
            }
            None => false,
        }
    }

    /// Adds the parts in clipboard `text` to the puzzle (one undo step) and selects them; text
    /// that is not puzzle TOML is an error naming its line and field.
    pub(super) fn paste(&mut self, text: &str) {
        let part = match group::from_clipboard(text) {
            Ok(p) => p,
            Err(e) => {
                self.shell.error = Some(format!("cannot paste: {e}"));
                return;
            }
        };
        let Some(mid) = middle(&part) else {
            self.shell.notice =
                Some("the clipboard holds no walls, objects or Hum subgoals".into());
            return;
        };
        let canvas = &self.edit.canvas;
        let offset = match canvas.cursor {
            Some(c) => {
                let c = canvas.snapped(c);
                let m = canvas.snapped(mid);
                [c[0] - m[0], c[1] - m[1]]
            }
            None => {
                let step = canvas.step.max(0.01);
                [2.0 * step, -2.0 * step]
            }
        };
        let mut added = super::selection::Selected::none();
        self.edit
            .doc
            .edit(|p| added = group::paste(p, &part, offset));
        self.shell.notice = Some(format!("pasted {} parts", added.len()));
        self.edit.selection = added;
    }
}
