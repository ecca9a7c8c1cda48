//! The messages between the page and its drawing worker are plain JavaScript objects; these
//! build and read them.

use wasm_bindgen::JsValue;

/// An object with the given fields.
pub fn object(fields: &[(&str, JsValue)]) -> JsValue {
    let object = js_sys::Object::new();
    for (name, value) in fields {
        let _ = js_sys::Reflect::set(&object, &(*name).into(), value);
    }
    object.into()
}

/// `message`'s field `name` (undefined when it has none).
pub fn field(message: &JsValue, name: &str) -> JsValue {
    js_sys::Reflect::get(message, &name.into()).unwrap_or(JsValue::UNDEFINED)
}
