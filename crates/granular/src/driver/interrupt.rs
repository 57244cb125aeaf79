//! SIGINT and SIGTERM during any command that runs scenes: the first sets a flag that the run loop polls (it writes a
//! checkpoint and exits with 128 + the signal number); a second one exits at once, losing nothing already written
//! because every output is written to a temporary file and renamed.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// The number of the first signal received, 0 before any.
static SIGNAL: AtomicUsize = AtomicUsize::new(0);
/// Set by the first signal: arms the immediate exit on the second.
static ARMED: AtomicBool = AtomicBool::new(false);

/// Events between two polls of the flag: about 50 ms of a run at 10⁶ events/s.
pub const POLL_EVENTS: u64 = 1 << 16;

/// Install the handlers (once per process; later calls add nothing).
pub fn install() -> std::io::Result<()> {
    static INSTALLED: AtomicBool = AtomicBool::new(false);
    if INSTALLED.swap(true, Ordering::SeqCst) {
        return Ok(());
    }
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // Registration order matters: the exit must see ARMED as it was before this signal.
        signal_hook::flag::register_conditional_shutdown(signal, 128 + signal, &ARMED)?;
        signal_hook::flag::register_usize(signal, &SIGNAL, signal as usize)?;
        signal_hook::flag::register(signal, &ARMED)?;
    }
    Ok(())
}

/// The signal that asked the run to stop, if one did.
pub fn requested() -> Option<i32> {
    match SIGNAL.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s as i32),
    }
}

/// The conventional name of a termination signal.
pub fn name(signal: i32) -> &'static str {
    match signal {
        signal_hook::consts::SIGINT => "SIGINT",
        signal_hook::consts::SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}
