//! JSON documents of result structs.

/// Serialise `value` as pretty JSON. Non-finite floats have no JSON form; serde_json writes them
/// as `null`, which is how this crate represents "not available".
pub fn to_json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string_pretty(value).expect("result structs always serialise")
}
