//! Waiting for a child process that might never end, for the tests whose failure would be a
//! hang: they fail with `what` after `limit` instead.

use std::process::{Child, ExitStatus};
use std::time::{Duration, Instant};

pub fn wait_at_most(child: &mut Child, limit: Duration, what: &str) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            return status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("{what} (still running after {} s)", limit.as_secs());
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}
