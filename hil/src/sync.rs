//! The lock of the HIL layer's and the FMU library's shared lists and flags, which survives a
//! panicking holder: what they hold (senders, plain numbers, lists) stays consistent when a
//! holder panics, and the safe stop must still get through.

use std::sync::{Mutex, MutexGuard, PoisonError};

/// Locks `mutex`, taking over what a holder that panicked left.
pub fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    mutex.lock().unwrap_or_else(PoisonError::into_inner)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lock_poisoned_by_a_panicking_holder_is_still_usable() {
        let mutex = Mutex::new(vec![1]);
        let poisoned = std::panic::catch_unwind(|| {
            let mut guard = mutex.lock().unwrap();
            guard.push(2);
            panic!("the holder panics");
        });
        assert!(poisoned.is_err() && mutex.is_poisoned());
        lock(&mutex).push(3);
        assert_eq!(*lock(&mutex), [1, 2, 3]);
    }
}
