//! A panic hook that shows the panic in the page's status line as well as in the console, so a
//! failure is never a silent, dead canvas. After a panic the page's state may be half-updated,
//! so the page stops drawing and the message stays.

use std::sync::atomic::{AtomicBool, Ordering};

use web_sys::HtmlElement;

static PANICKED: AtomicBool = AtomicBool::new(false);

/// Routes every later panic to `status` and to `console.error`, as one line.
pub fn install(status: HtmlElement) {
    std::panic::set_hook(Box::new(move |info| {
        PANICKED.store(true, Ordering::SeqCst);
        let what = info.payload_as_str().unwrap_or("no message");
        let place = info
            .location()
            .map(|l| format!(", at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let message =
            format!("Reach stopped because of an internal error ({what}{place}). Reload the page.");
        status.set_text_content(Some(&message));
        let _ = status.class_list().add_1("error");
        web_sys::console::error_1(&message.into());
    }));
}

/// Whether a panic has happened in this page.
pub fn happened() -> bool {
    PANICKED.load(Ordering::SeqCst)
}
