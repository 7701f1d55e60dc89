//! Nothing allocates inside a step: a counting global allocator around 800 control periods.
//! This file holds a single test so that no other test allocates while it counts.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use softfinger::{ClosedLoop, ContactLaw, GammaMode, Parameters};

struct CountingAllocator;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call unchanged to the system allocator.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        unsafe { System.dealloc(pointer, layout) }
    }
    unsafe fn realloc(&self, pointer: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(pointer, layout, size) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn control_periods_do_not_allocate() {
    for mode in GammaMode::ALL {
        let mut parameters = Parameters::paper_case_a();
        parameters.controller.gamma_mode = mode;
        let closed_loop = ClosedLoop::new(&parameters, ContactLaw::Unilateral).unwrap();
        let mut data = closed_loop.initial_data();
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        for _ in 0..800 {
            closed_loop.step(&mut data);
        }
        // Contact events (the delayed mode loses contact) and partial steps as well.
        closed_loop.advance_to(&mut data, 1.6011).unwrap();
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(
            after - before,
            0,
            "{mode:?} allocated {} times",
            after - before
        );
    }
}
