//! Feedforward correction allocates nothing per cycle: what does not change between cycles
//! (contact locations, travel costs, working buffers) is made once per task. Counted with a
//! global allocator that counts only the test thread's allocations, in a file of its own so that
//! no other test allocates meanwhile.
#![cfg(not(target_arch = "wasm32"))]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use glam::DVec2;
use reach::model::body::DEFAULT_START;
use reach::model::cost::CostParams;
use reach::model::knowledge::PostureSource;
use reach::model::planning::{Correction, Planner};
use reach::model::{Body, ContactPoint, KnowledgeBase};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Whether this thread's allocations are counted: only the test's own, so that the test
    /// harness's threads (its timer, its output) cannot add to the count.
    static COUNTED: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTED.try_with(Cell::get).unwrap_or(false) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

#[test]
fn a_plan_allocates_the_same_whether_it_takes_one_cycle_or_twenty() {
    let body = Body::default();
    let kb = KnowledgeBase::random(&body, 600, &mut PostureSource::new(1)).unwrap();
    let params = CostParams::default();
    let mut planner = Planner::new(&body, &kb, &DEFAULT_START, ContactPoint::Fingertip, &params);
    let mut allocations_for = |target: DVec2| {
        COUNTED.with(|c| c.set(true));
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        // Eq. 12's cycles alone: instance generation, which follows a miss, allocates the list
        // of the postures it keeps.
        let plan = planner.plan_unobstructed(target, &Correction::default().as_printed());
        let allocated = ALLOCATIONS.load(Ordering::SeqCst) - before;
        COUNTED.with(|c| c.set(false));
        (allocated, plan.cycles())
    };
    let (one, one_cycles) = allocations_for(DVec2::new(60.0, 45.0));
    let (many, many_cycles) = allocations_for(DVec2::new(200.0, 0.0));
    assert_eq!((one_cycles, many_cycles), (1, 20));
    assert_eq!(one, many, "{one} allocations for 1 cycle, {many} for 20");
    assert!(one <= 1, "only the history is allocated: {one}");
}
