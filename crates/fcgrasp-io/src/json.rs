//! JSON helpers shared by the readers and the documents: numbers and descriptions of values
//! for error messages, the syntax error with its place, and the pretty printing of documents.

use std::borrow::Cow;
use std::cell::RefCell;
use std::collections::HashSet;

use serde::de::{DeserializeSeed, Deserializer, Error as _, MapAccess, SeqAccess, Visitor};
use serde::Serialize;
use serde_json::Value;

/// A JSON syntax error: serde_json's message (which ends with the line and column) and the place.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("invalid JSON: {message}")]
pub struct JsonSyntaxError {
    pub message: String,
    /// 1-based line of the error.
    pub line: usize,
    /// 1-based column of the error.
    pub column: usize,
}

impl From<serde_json::Error> for JsonSyntaxError {
    fn from(err: serde_json::Error) -> JsonSyntaxError {
        JsonSyntaxError {
            message: err.to_string(),
            line: err.line(),
            column: err.column(),
        }
    }
}

/// A key given twice in one JSON object (serde_json would keep the last value silently).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the key \"{key}\" is given twice in one object (at line {line} column {column})")]
pub struct DuplicateKeyError {
    pub key: String,
    /// 1-based line of the second occurrence.
    pub line: usize,
    /// 1-based column just after the second occurrence.
    pub column: usize,
}

/// Why a text is no JSON a reader takes: a syntax error, or a key given twice in one object.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum JsonError {
    #[error(transparent)]
    Syntax(#[from] JsonSyntaxError),
    #[error(transparent)]
    DuplicateKey(#[from] DuplicateKeyError),
}

impl From<serde_json::Error> for JsonError {
    fn from(err: serde_json::Error) -> JsonError {
        JsonError::Syntax(err.into())
    }
}

/// The first key given twice in one object of `text`, at any depth. Syntax errors are left to
/// the parse that follows (`Ok`).
pub(crate) fn check_duplicate_keys(text: &str) -> Result<(), JsonError> {
    let found = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(text);
    match KeyCheck(&found).deserialize(&mut de) {
        Ok(()) => Ok(()),
        Err(e) => match found.take() {
            Some(key) => Err(JsonError::DuplicateKey(DuplicateKeyError {
                key,
                line: e.line(),
                column: e.column(),
            })),
            None => Ok(()),
        },
    }
}

/// Walks a JSON value; the first duplicate key goes into the cell (and stops the walk).
#[derive(Clone, Copy)]
struct KeyCheck<'a>(&'a RefCell<Option<String>>);

impl<'de> DeserializeSeed<'de> for KeyCheck<'_> {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<(), D::Error> {
        deserializer.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for KeyCheck<'_> {
    type Value = ();

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a JSON value")
    }

    fn visit_bool<E>(self, _: bool) -> Result<(), E> {
        Ok(())
    }

    fn visit_i64<E>(self, _: i64) -> Result<(), E> {
        Ok(())
    }

    fn visit_u64<E>(self, _: u64) -> Result<(), E> {
        Ok(())
    }

    fn visit_f64<E>(self, _: f64) -> Result<(), E> {
        Ok(())
    }

    fn visit_str<E>(self, _: &str) -> Result<(), E> {
        Ok(())
    }

    fn visit_unit<E>(self) -> Result<(), E> {
        Ok(())
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        while seq.next_element_seed(self)?.is_some() {}
        Ok(())
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        // Most objects here are small, and numbers (arbitrary_precision) are one-key maps: the
        // set is only built from the second key on.
        let mut first: Option<Cow<'de, str>> = None;
        let mut seen: HashSet<Cow<'de, str>> = HashSet::new();
        while let Some(key) = map.next_key_seed(KeySeed)? {
            let repeated = if first.is_none() && seen.is_empty() {
                first = Some(key.clone());
                false
            } else {
                seen.extend(first.take());
                !seen.insert(key.clone())
            };
            if repeated {
                *self.0.borrow_mut() = Some(key.to_string());
                return Err(A::Error::custom(format!("duplicate key \"{key}\"")));
            }
            map.next_value_seed(self)?;
        }
        Ok(())
    }
}

/// Skips the next value of `map`, failing on a key given twice in any object inside it.
pub(crate) fn skip_value_checked<'de, A: MapAccess<'de>>(map: &mut A) -> Result<(), A::Error> {
    let found = RefCell::new(None);
    map.next_value_seed(KeyCheck(&found))
}

/// An object key, borrowed from the text where it has no escapes.
pub(crate) struct KeySeed;

impl<'de> DeserializeSeed<'de> for KeySeed {
    type Value = Cow<'de, str>;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<Cow<'de, str>, D::Error> {
        deserializer.deserialize_str(self)
    }
}

impl<'de> Visitor<'de> for KeySeed {
    type Value = Cow<'de, str>;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("an object key")
    }

    fn visit_borrowed_str<E>(self, key: &'de str) -> Result<Cow<'de, str>, E> {
        Ok(Cow::Borrowed(key))
    }

    fn visit_str<E>(self, key: &str) -> Result<Cow<'de, str>, E> {
        Ok(Cow::Owned(key.to_string()))
    }
}

/// The message of the error `parse` gives for `text` (for the tests of the readers).
#[cfg(test)]
pub(crate) fn error_text<T: std::fmt::Debug, E: std::fmt::Display>(
    parse: fn(&str) -> Result<T, E>,
    text: &str,
) -> String {
    parse(text).unwrap_err().to_string()
}

/// The value of a JSON number as an f64; numbers beyond the f64 range (e.g. `1e999`) become
/// ±∞, which the checks of the library then report with their place.
pub(crate) fn as_number(value: &Value) -> Option<f64> {
    match value {
        Value::Number(n) => Some(
            n.as_f64()
                .unwrap_or_else(|| n.to_string().parse().unwrap_or(f64::NAN)),
        ),
        _ => None,
    }
}

/// A short description of a JSON value for error messages.
pub(crate) fn describe(value: &Value) -> String {
    match value {
        Value::Null => "null".to_string(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) if s.chars().count() <= 20 => format!("the string {s:?}"),
        Value::String(_) => "a string".to_string(),
        Value::Array(items) => match items.len() {
            0 => "an empty list".to_string(),
            1 => "a list of 1 value".to_string(),
            n => format!("a list of {n} values"),
        },
        Value::Object(_) => "an object".to_string(),
    }
}

/// Puts every JSON list of plain numbers (such as a point `[x, y]`) of pretty-printed JSON on one
/// line: `[\n    1.5,\n    2\n  ]` becomes `[1.5, 2]`. Text inside strings is left alone.
pub fn compact_number_lists(pretty: &str) -> String {
    let bytes = pretty.as_bytes();
    let mut out = String::with_capacity(pretty.len());
    let mut i = 0;
    let mut in_string = false;
    while i < bytes.len() {
        let c = bytes[i];
        if in_string {
            if c == b'\\' {
                out.push_str(&pretty[i..i + 2]);
                i += 2;
                continue;
            }
            in_string = c != b'"';
        } else if c == b'"' {
            in_string = true;
        } else if c == b'[' {
            // A list of numbers only: no nested list, object or string before its end.
            if let Some(len) = pretty[i + 1..].find([']', '[', '{', '"']) {
                let inner = &pretty[i + 1..i + 1 + len];
                if bytes[i + 1 + len] == b']' && !inner.trim().is_empty() {
                    let items: Vec<&str> = inner.split(',').map(str::trim).collect();
                    out.push('[');
                    out.push_str(&items.join(", "));
                    out.push(']');
                    i += len + 2;
                    continue;
                }
            }
        }
        // Copy one whole UTF-8 character.
        let width = pretty[i..].chars().next().map_or(1, char::len_utf8);
        out.push_str(&pretty[i..i + width]);
        i += width;
    }
    out
}

/// A document as fcgrasp writes it: pretty JSON with number lists on one line, and a final
/// newline.
pub fn json_text(doc: &impl Serialize) -> String {
    let pretty =
        serde_json::to_string_pretty(doc).expect("plain structs of numbers and strings serialise");
    let mut s = compact_number_lists(&pretty);
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_lists_go_on_one_line() {
        let doc = serde_json::json!({"point": [1.5, -2], "region": [[0, 0], [1, 1e-7]], "notes": ["a [1,\n 2] \"q\" μ"], "empty": []});
        let pretty = serde_json::to_string_pretty(&doc).unwrap();
        let compact = compact_number_lists(&pretty);
        assert!(compact.contains("\"point\": [1.5, -2]"), "{compact}");
        assert!(compact.contains("[0, 0],"), "{compact}");
        let back: serde_json::Value = serde_json::from_str(&compact).unwrap();
        assert_eq!(back, doc);
    }

    #[test]
    fn json_errors_keep_line_and_column() {
        let err = serde_json::from_str::<Value>("{\n  \"outer\": [1,]\n}").unwrap_err();
        let err = JsonSyntaxError::from(err);
        let msg = err.to_string();
        assert!(msg.starts_with("invalid JSON: "), "{msg}");
        assert!(msg.ends_with("at line 2 column 15"), "{msg}");
        assert_eq!((err.line, err.column), (2, 15));
    }
}
