//! Where the page's listeners leave their messages: each listener only sends a [`Msg`]; the
//! shell's pump, woken by the send, drains the inbox one message at a time. A send from inside
//! the pump (an event that an effect dispatched) only queues, so nothing is ever borrowed twice.

use std::cell::{OnceCell, RefCell};
use std::collections::VecDeque;

use super::state::Msg;

/// The page's messages waiting for the pump.
#[derive(Default)]
pub struct Inbox {
    queue: RefCell<VecDeque<Msg>>,
    pump: OnceCell<Box<dyn Fn()>>,
}

impl Inbox {
    /// Leaves `msg` and wakes the pump.
    pub fn send(&self, msg: Msg) {
        self.queue.borrow_mut().push_back(msg);
        if let Some(pump) = self.pump.get() {
            pump();
        }
    }

    /// The next message, if any (the borrow ends before the message is handled).
    pub fn next(&self) -> Option<Msg> {
        self.queue.borrow_mut().pop_front()
    }

    /// Sets what a send wakes, once.
    pub fn wake_with(&self, pump: Box<dyn Fn()>) {
        let _ = self.pump.set(pump);
    }
}
