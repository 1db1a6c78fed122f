//! Trials run in parallel in waves of at most so many at once, so that what they hold together
//! stays within a budget on a machine of any thread count (`budget::trials_at_once`). Each
//! trial draws from its own stream, so the results are the same in waves or not.

use rayon::prelude::*;

/// `f` of every item, in parallel with at most `at_once` running together, in item order.
pub fn map_in_waves<I, T, F>(items: &[I], at_once: usize, f: F) -> Vec<T>
where
    I: Sync,
    T: Send,
    F: Fn(&I) -> T + Sync,
{
    let mut out = Vec::with_capacity(items.len());
    for wave in items.chunks(at_once.max(1)) {
        out.par_extend(wave.par_iter().map(&f));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn no_more_than_a_wave_runs_at_once_and_the_order_holds() {
        let running = AtomicUsize::new(0);
        let most = AtomicUsize::new(0);
        let items: Vec<usize> = (0..23).collect();
        let out = map_in_waves(&items, 3, |&i| {
            let now = running.fetch_add(1, Ordering::SeqCst) + 1;
            most.fetch_max(now, Ordering::SeqCst);
            std::thread::sleep(std::time::Duration::from_millis(2));
            running.fetch_sub(1, Ordering::SeqCst);
            i * 2
        });
        assert_eq!(out, items.iter().map(|i| i * 2).collect::<Vec<_>>());
        assert!(most.load(Ordering::SeqCst) <= 3);
    }
}
