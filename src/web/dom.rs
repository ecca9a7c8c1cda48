//! Small helpers over web-sys: finding and making elements, and listening to events for the
//! life of the page.

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Document, Element, HtmlElement};

/// The page's document.
pub fn document() -> Document {
    web_sys::window()
        .and_then(|w| w.document())
        .expect("Reach runs in a page with a document")
}

/// The element with `id`, as `T`.
pub fn by_id<T: JsCast>(id: &str) -> Result<T, String> {
    document()
        .get_element_by_id(id)
        .and_then(|e| e.dyn_into::<T>().ok())
        .ok_or_else(|| format!("the page has no element \"{id}\" of the expected kind"))
}

/// A new `tag` element with `attributes` and, if given, text.
pub fn element(tag: &str, attributes: &[(&str, &str)], text: Option<&str>) -> Element {
    let e = document().create_element(tag).expect("creating an element");
    for (name, value) in attributes {
        e.set_attribute(name, value).expect("setting an attribute");
    }
    if let Some(text) = text {
        e.set_text_content(Some(text));
    }
    e
}

/// A new `tag` element as `T` (an input, a select, a button…).
pub fn typed<T: JsCast>(tag: &str, attributes: &[(&str, &str)], text: Option<&str>) -> T {
    element(tag, attributes, text)
        .dyn_into::<T>()
        .unwrap_or_else(|_| panic!("a <{tag}> is of the expected type"))
}

/// Appends `child` to `parent`.
pub fn append(parent: &Element, child: &Element) {
    parent.append_child(child).expect("appending an element");
}

/// Calls `handler` on every `event` at `target`, for the life of the page.
pub fn listen<E: JsCast + 'static>(
    target: &web_sys::EventTarget,
    event: &str,
    handler: impl FnMut(E) + 'static,
) {
    let mut handler = handler;
    let closure = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        if let Ok(e) = e.dyn_into::<E>() {
            handler(e);
        }
    });
    target
        .add_event_listener_with_callback(event, closure.as_ref().unchecked_ref())
        .expect("adding an event listener");
    closure.forget();
}

/// The device pixel ratio (physical pixels per CSS pixel).
pub fn pixel_ratio() -> f64 {
    web_sys::window().map_or(1.0, |w| w.device_pixel_ratio())
}

/// The element's displayed size in physical pixels.
pub fn physical_size(element: &HtmlElement) -> (u32, u32) {
    let rect = element.get_bounding_client_rect();
    let ratio = pixel_ratio();
    (
        (rect.width() * ratio).round().max(1.0) as u32,
        (rect.height() * ratio).round().max(1.0) as u32,
    )
}

/// Offers `contents` as a file called `name` to download.
pub fn download(name: &str, mime: &str, contents: &str) -> Result<(), String> {
    let parts = js_sys::Array::of1(&JsValue::from_str(contents));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
        .map_err(|_| "the browser could not make the file")?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)
        .map_err(|_| "the browser could not offer the file")?;
    download_url(name, &url);
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

/// Offers the resource at `url` as a file called `name`.
pub fn download_url(name: &str, url: &str) {
    let a: web_sys::HtmlAnchorElement = typed("a", &[("href", url), ("download", name)], None);
    a.click();
}

/// Sets a number input's value, only if it differs: writing the same value still costs the
/// browser a repaint of the control.
pub fn set_number(input: &web_sys::HtmlInputElement, value: f64) {
    if input.value_as_number() != value {
        input.set_value_as_number(value);
    }
}

/// Sets an element's text, only if it differs.
pub fn set_text(element: &Element, text: &str) {
    if element.text_content().as_deref() != Some(text) {
        element.set_text_content(Some(text));
    }
}

/// Milliseconds since the page opened: the stepped work's budget and the drawing worker's
/// pacing run on it.
pub fn now() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// Sets an element's attribute, only if it differs (a write costs the browser a style check
/// even when the value is the same).
pub fn set_attribute(element: &Element, name: &str, value: &str) {
    if element.get_attribute(name).as_deref() != Some(value) {
        let _ = element.set_attribute(name, value);
    }
}

/// Selects `value` in a select, only if it is not selected already.
pub fn set_choice(select: &web_sys::HtmlSelectElement, value: &str) {
    if select.value() != value {
        select.set_value(value);
    }
}

/// Checks or unchecks a checkbox, only if that changes it.
pub fn set_checked(input: &web_sys::HtmlInputElement, checked: bool) {
    if input.checked() != checked {
        input.set_checked(checked);
    }
}
