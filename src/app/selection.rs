//! The editor's selection: an ordered set of parts of the puzzle. The last one added is the
//! primary selection, the one the properties panel shows and the handles belong to.

use super::tools::Selection;

/// A set of selected parts, each at most once, in the order they were selected.
///
/// Invariant: no duplicates; [`Selected::primary`] is the last element.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Selected {
    items: Vec<Selection>,
}

impl Selected {
    /// Nothing selected.
    pub fn none() -> Self {
        Self::default()
    }

    /// Exactly `s` selected (nothing for `None`).
    pub fn only(s: Option<Selection>) -> Self {
        Self {
            items: s.into_iter().collect(),
        }
    }

    /// The given parts, duplicates dropped, the last one primary.
    pub fn of(parts: impl IntoIterator<Item = Selection>) -> Self {
        let mut out = Self::none();
        for s in parts {
            out.add(s);
        }
        out
    }

    /// The primary selection: the one selected last.
    pub fn primary(&self) -> Option<Selection> {
        self.items.last().copied()
    }

    /// Every selected part, in selection order.
    pub fn items(&self) -> &[Selection] {
        &self.items
    }

    pub fn len(&self) -> usize {
        self.items.len()
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    pub fn contains(&self, s: Selection) -> bool {
        self.items.contains(&s)
    }

    /// Adds `s` (or makes it primary when it is already selected).
    pub fn add(&mut self, s: Selection) {
        self.items.retain(|&t| t != s);
        self.items.push(s);
    }

    /// Adds `s` when it is not selected, removes it when it is (shift-click).
    pub fn toggle(&mut self, s: Selection) {
        if self.contains(s) {
            self.items.retain(|&t| t != s);
        } else {
            self.items.push(s);
        }
    }

    /// Drops parts that `keep` rejects (for instance parts that no longer exist).
    pub fn retain(&mut self, keep: impl Fn(Selection) -> bool) {
        self.items.retain(|&s| keep(s));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_selected_part_is_primary_and_toggle_removes_it() {
        let mut s = Selected::of([Selection::Wall(0), Selection::Object(1), Selection::Wall(0)]);
        assert_eq!(s.items(), &[Selection::Object(1), Selection::Wall(0)]);
        assert_eq!(s.primary(), Some(Selection::Wall(0)));
        s.toggle(Selection::Wall(0));
        assert_eq!(s.primary(), Some(Selection::Object(1)));
        s.toggle(Selection::Agent);
        assert_eq!(s.len(), 2);
        assert!(s.contains(Selection::Agent));
        assert_eq!(Selected::only(None), Selected::none());
    }
}
