//! Ctrl-C: a long `solve` stops within milliseconds (the search polls the flag inside its
//! queries) instead of dying, so that its recording is finished and its file complete.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

/// Exit code after an interruption (128 + SIGINT, as shells report it).
pub const EXIT_INTERRUPTED: u8 = 130;

/// The flag a Ctrl-C sets. The handler is installed on first use; a second Ctrl-C ends the
/// process at once.
pub fn flag() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| {
        let f = Arc::new(AtomicBool::new(false));
        let g = f.clone();
        let _ = ctrlc::set_handler(move || {
            if g.swap(true, Ordering::Relaxed) {
                std::process::exit(i32::from(EXIT_INTERRUPTED));
            }
            err!("stopping (Ctrl-C again to quit now)");
        });
        f
    })
    .clone()
}
