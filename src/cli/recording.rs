//! The binary's side of `--rerun`: a recorder when one was asked for, and a clear error when
//! this build has no Rerun support (built without the `rerun` feature).

use std::path::Path;

use subgoal::puzzle::Puzzle;
use subgoal::search::{Method, Node, SearchEvent, Status};

#[cfg(feature = "rerun")]
pub type Rec = Option<(subgoal::recording::Recorder, std::path::PathBuf)>;
/// No recorder: this build has no Rerun support.
#[cfg(not(feature = "rerun"))]
pub struct Rec;

/// A recorder writing to `path`, if given.
#[cfg(feature = "rerun")]
pub fn start(path: Option<&Path>, puzzle: &Puzzle, method: Option<Method>) -> anyhow::Result<Rec> {
    Ok(match path {
        Some(p) => Some((
            subgoal::recording::Recorder::create(p, puzzle, method)?,
            p.to_path_buf(),
        )),
        None => None,
    })
}

#[cfg(not(feature = "rerun"))]
pub fn start(
    path: Option<&Path>,
    _puzzle: &Puzzle,
    _method: Option<Method>,
) -> anyhow::Result<Rec> {
    if path.is_some() {
        anyhow::bail!(
            "this build of subgoal has no Rerun support: build it with the `rerun` feature"
        );
    }
    Ok(Rec)
}

/// Records one search event.
#[cfg(feature = "rerun")]
pub fn event(rec: &mut Rec, e: &SearchEvent, nodes: &[Node]) -> anyhow::Result<()> {
    if let Some((r, _)) = rec {
        r.on_event(e, nodes)?;
    }
    Ok(())
}

#[cfg(not(feature = "rerun"))]
pub fn event(_rec: &mut Rec, _e: &SearchEvent, _nodes: &[Node]) -> anyhow::Result<()> {
    Ok(())
}

/// Ends the recording (whatever the search's outcome) and says where it is.
#[cfg(feature = "rerun")]
pub fn finish(rec: &mut Rec, nodes: &[Node], status: &Status) -> anyhow::Result<()> {
    if let Some((r, p)) = rec {
        r.finish(nodes, status)?;
        err!("wrote {}", p.display());
    }
    Ok(())
}

#[cfg(not(feature = "rerun"))]
pub fn finish(_rec: &mut Rec, _nodes: &[Node], _status: &Status) -> anyhow::Result<()> {
    Ok(())
}
