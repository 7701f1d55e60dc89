//! A global allocator that counts allocations, for the tests that check that a step allocates
//! nothing (the core's and the HIL layer's). A test file that includes it must hold a single
//! test, so that no other test allocates while it counts; a test of code that runs on its own
//! thread counts that thread's alone, as the test harness's threads allocate now and then.
// Unsafe code allowed: a GlobalAlloc (an unsafe trait) that forwards to the system allocator.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct CountingAllocator;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Const-initialised without a destructor: reading it from the allocator cannot allocate.
    static THIS_THREAD: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    THIS_THREAD.with(|count| count.set(count.get() + 1));
}

// SAFETY: forwards every call unchanged to the system allocator.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's layout, as GlobalAlloc::alloc requires, passed on unchanged.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        // SAFETY: a block this allocator (the system's) gave out, with its layout.
        unsafe { System.dealloc(pointer, layout) }
    }
    unsafe fn realloc(&self, pointer: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        count();
        // SAFETY: a block this allocator (the system's) gave out, with its layout.
        unsafe { System.realloc(pointer, layout, size) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Allocations (and reallocations) since the process started, on every thread: for code
/// that runs work on threads of its own (the HIL layer's).
#[allow(dead_code)]
pub fn allocations() -> usize {
    ALLOCATIONS.load(Ordering::SeqCst)
}

/// Allocations (and reallocations) on the calling thread since it started: for code that
/// runs on the test's thread alone, so that the test harness's own threads do not count.
#[allow(dead_code)]
pub fn allocations_on_this_thread() -> usize {
    THIS_THREAD.with(Cell::get)
}
