//! The keyboard shortcuts: what they ask the editor to do in this frame, as [`Action`]s.

use super::action::Action;
use super::files::Purpose;
use super::{EditorApp, tools};

/// The moves the arrow keys pressed in this frame ask for, meters: one `step` each, ten with
/// Shift (no other modifier).
fn arrow_moves(ctx: &egui::Context, step: f64) -> Vec<[f64; 2]> {
    use egui::Key;
    let mut out = Vec::new();
    for (k, d) in [
        (Key::ArrowLeft, [-1.0, 0.0]),
        (Key::ArrowRight, [1.0, 0.0]),
        (Key::ArrowUp, [0.0, 1.0]),
        (Key::ArrowDown, [0.0, -1.0]),
    ] {
        let f = ctx.input(|i| {
            if !i.key_pressed(k) {
                None
            } else if i.modifiers.is_none() {
                Some(step)
            } else if i.modifiers.shift_only() {
                Some(10.0 * step)
            } else {
                None
            }
        });
        if let Some(f) = f {
            out.push([d[0] * f, d[1] * f]);
        }
    }
    out
}

impl EditorApp {
    /// What the keyboard shortcuts ask for in this frame.
    pub(super) fn shortcuts(&self, ctx: &egui::Context) -> Vec<Action> {
        use egui::{Key, KeyboardShortcut, Modifiers};
        let sc = |m: Modifiers, k: Key| KeyboardShortcut::new(m, k);
        let cmd_shift = Modifiers::COMMAND | Modifiers::SHIFT;
        let (redo, undo, redo_y, save_as, save, open, new) = ctx.input_mut(|i| {
            let redo = i.consume_shortcut(&sc(cmd_shift, Key::Z));
            let undo = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::Z));
            let redo_y = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::Y));
            let save_as = i.consume_shortcut(&sc(cmd_shift, Key::S));
            let save = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::S));
            let open = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::O));
            let new = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::N));
            (redo, undo, redo_y, save_as, save, open, new)
        });
        let mut out = Vec::new();
        // A dialog waiting for its answer takes no shortcuts (the recovery offer among them:
        // an edit made under it would be overwritten by Restore).
        if self.shell.chooser.is_some()
            || self.shell.pending.is_some()
            || self.shell.recover.is_some()
        {
            return out;
        }
        let demonstrating = self.edit.demonstrating();
        if redo || redo_y {
            if !demonstrating {
                out.push(Action::Redo);
            }
        } else if undo {
            out.push(if demonstrating {
                Action::DemoUndo
            } else {
                Action::Undo
            });
        }
        if save_as {
            out.push(Action::Choose(Purpose::SaveAs));
        } else if save {
            out.push(Action::Save);
        }
        if open {
            out.push(Action::Choose(Purpose::Open));
        }
        if new {
            out.push(Action::New);
        }
        if ctx.egui_wants_keyboard_input() {
            return out;
        }
        let (duplicate, select_all) = ctx.input_mut(|i| {
            (
                i.consume_shortcut(&sc(Modifiers::COMMAND, Key::D)),
                i.consume_shortcut(&sc(Modifiers::COMMAND, Key::A)),
            )
        });
        let any = !self.edit.selection.is_empty() && !demonstrating;
        if duplicate && any {
            out.push(Action::Duplicate);
        }
        if select_all {
            out.push(Action::SelectAll);
        }
        ctx.input(|i| {
            for e in &i.events {
                match e {
                    egui::Event::Copy if any => out.push(Action::Copy),
                    egui::Event::Cut if any => out.push(Action::Cut),
                    egui::Event::Paste(text) if !demonstrating => {
                        out.push(Action::Paste(text.clone()))
                    }
                    _ => {}
                }
            }
        });
        let moves = arrow_moves(ctx, self.edit.canvas.step.max(1e-3));
        if demonstrating {
            out.extend(moves.into_iter().map(Action::DemoDrive));
        } else if any {
            out.extend(moves.into_iter().map(Action::Nudge));
        }
        let plain = |i: &egui::InputState, k: Key| i.key_pressed(k) && i.modifiers.is_none();
        for t in tools::Tool::ALL {
            if ctx.input(|i| plain(i, t.key())) {
                out.push(Action::Tool(t));
            }
        }
        if ctx.input(|i| plain(i, Key::F)) {
            out.push(Action::Fit);
        }
        if ctx.input(|i| plain(i, Key::Delete) || plain(i, Key::Backspace)) && any {
            out.push(Action::DeleteSelection);
        }
        if ctx.input(|i| plain(i, Key::Escape)) {
            out.push(Action::StopShowing);
        }
        out
    }
}
