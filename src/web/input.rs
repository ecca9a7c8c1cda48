//! The canvas's pointer (mouse, pen and touch alike, through pointer events), wheel and keys.

use std::cell::RefCell;
use std::rc::Rc;

use glam::DVec2;
use web_sys::{KeyboardEvent, PointerEvent, WheelEvent};

use super::app::App;
use super::dom;

/// Listens to the canvas for the life of the page.
pub fn attach(app: &Rc<RefCell<App>>) {
    let canvas = app.borrow().page.canvas.clone();
    let at = |x: i32, y: i32| DVec2::new(f64::from(x), f64::from(y)) * dom::pixel_ratio();

    let a = Rc::clone(app);
    let target = canvas.clone();
    dom::listen(&canvas, "pointerdown", move |e: PointerEvent| {
        let _ = target.set_pointer_capture(e.pointer_id());
        let _ = target.focus();
        a.borrow_mut().press(at(e.offset_x(), e.offset_y()));
        e.prevent_default();
    });
    let a = Rc::clone(app);
    dom::listen(&canvas, "pointermove", move |e: PointerEvent| {
        if e.buttons() != 0 {
            a.borrow_mut().move_to(at(e.offset_x(), e.offset_y()));
        }
    });
    for event in ["pointerup", "pointercancel"] {
        let a = Rc::clone(app);
        dom::listen(&canvas, event, move |_: PointerEvent| {
            a.borrow_mut().release()
        });
    }
    let a = Rc::clone(app);
    dom::listen(&canvas, "wheel", move |e: WheelEvent| {
        let factor = (-e.delta_y() * 0.0015).exp();
        a.borrow_mut().zoom(factor, at(e.offset_x(), e.offset_y()));
        e.prevent_default();
    });
    for (event, focused) in [("focus", true), ("blur", false)] {
        let a = Rc::clone(app);
        dom::listen(&canvas, event, move |_: web_sys::FocusEvent| {
            a.borrow_mut().set_canvas_focused(focused)
        });
    }
    let a = Rc::clone(app);
    dom::listen(&canvas, "keydown", move |e: KeyboardEvent| {
        if a.borrow_mut().key(&e.key(), e.shift_key()) {
            e.prevent_default();
        }
    });
}
