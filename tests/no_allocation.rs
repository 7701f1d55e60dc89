//! Nothing allocates inside a step: a counting global allocator around 800 control periods.
//! This file holds a single test so that no other test allocates while it counts.

use softfinger::{ClosedLoop, ContactLaw, GammaMode, Parameters};

#[path = "support/counting_allocator.rs"]
mod counting_allocator;
use counting_allocator::allocations_on_this_thread;

#[test]
fn control_periods_do_not_allocate() {
    for mode in GammaMode::ALL {
        let mut parameters = Parameters::paper_case_a();
        parameters.controller.gamma_mode = mode;
        let closed_loop = ClosedLoop::new(&parameters, ContactLaw::Unilateral).unwrap();
        let mut data = closed_loop.initial_data();
        let before = allocations_on_this_thread();
        for _ in 0..800 {
            closed_loop.step(&mut data);
        }
        // Contact events (the delayed mode loses contact) and partial steps as well.
        closed_loop.advance_to(&mut data, 1.6011).unwrap();
        let after = allocations_on_this_thread();
        assert_eq!(
            after - before,
            0,
            "{mode:?} allocated {} times",
            after - before
        );
    }
}
