//! The canvas's pointer (mouse, pen and touch alike, through pointer events), wheel and keys,
//! as messages.

use std::rc::Rc;

use glam::DVec2;
use web_sys::{HtmlCanvasElement, KeyboardEvent, PointerEvent, WheelEvent};

use super::dom;
use super::inbox::Inbox;
use super::state::Msg;

/// Listens to the canvas for the life of the page; `uses_key` says whether a key is the
/// canvas's (then the browser's own use of it is prevented).
pub fn attach(canvas: &HtmlCanvasElement, inbox: &Rc<Inbox>, uses_key: Rc<dyn Fn(&str) -> bool>) {
    let send = |msg: fn(&PointerEvent) -> Option<Msg>| {
        let inbox = Rc::clone(inbox);
        move |e: PointerEvent| {
            if let Some(m) = msg(&e) {
                inbox.send(m);
            }
        }
    };
    let target = canvas.clone();
    let down = send(|e| Some(Msg::PointerDown(at(e.offset_x(), e.offset_y()))));
    dom::listen(canvas, "pointerdown", move |e: PointerEvent| {
        let _ = target.set_pointer_capture(e.pointer_id());
        e.prevent_default();
        down(e);
    });
    dom::listen(
        canvas,
        "pointermove",
        send(|e| (e.buttons() != 0).then(|| Msg::PointerMove(at(e.offset_x(), e.offset_y())))),
    );
    for event in ["pointerup", "pointercancel"] {
        dom::listen(canvas, event, send(|_| Some(Msg::PointerUp)));
    }
    let i = Rc::clone(inbox);
    dom::listen(canvas, "wheel", move |e: WheelEvent| {
        e.prevent_default();
        i.send(Msg::Wheel {
            factor: (-e.delta_y() * 0.0015).exp(),
            at: at(e.offset_x(), e.offset_y()),
        });
    });
    for (event, focused) in [("focus", true), ("blur", false)] {
        let i = Rc::clone(inbox);
        dom::listen(canvas, event, move |_: web_sys::FocusEvent| {
            i.send(Msg::CanvasFocus(focused))
        });
    }
    let i = Rc::clone(inbox);
    dom::listen(canvas, "keydown", move |e: KeyboardEvent| {
        if uses_key(&e.key()) {
            e.prevent_default();
        }
        i.send(Msg::Key {
            key: e.key(),
            shift: e.shift_key(),
        });
    });
}

/// A pointer's position in the canvas, in physical pixels.
fn at(x: i32, y: i32) -> DVec2 {
    DVec2::new(f64::from(x), f64::from(y)) * dom::pixel_ratio()
}
