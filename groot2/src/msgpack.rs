//! JSON to MessagePack, as nlohmann's `json::to_msgpack` writes it (the
//! encoding BT.CPP's blackboard reply uses): the smallest form of each
//! integer, a float as 32 bits when that loses nothing, keys in order.

use serde_json::Value;

/// `value` as MessagePack.
pub(crate) fn encode(value: &Value, out: &mut Vec<u8>) {
    match value {
        Value::Null => out.push(0xc0),
        Value::Bool(b) => out.push(if *b { 0xc3 } else { 0xc2 }),
        Value::Number(n) => {
            if let Some(u) = n.as_u64() {
                unsigned(u, out);
            } else if let Some(i) = n.as_i64() {
                signed(i, out);
            } else {
                let f = n.as_f64().unwrap_or(0.0);
                let narrow = f as f32;
                if f64::from(narrow) == f {
                    out.push(0xca);
                    out.extend_from_slice(&narrow.to_be_bytes());
                } else {
                    out.push(0xcb);
                    out.extend_from_slice(&f.to_be_bytes());
                }
            }
        }
        Value::String(s) => {
            let len = s.len();
            if len <= 31 {
                out.push(0xa0 | len as u8);
            } else {
                sized(len, [0xd9, 0xda, 0xdb], out);
            }
            out.extend_from_slice(s.as_bytes());
        }
        Value::Array(items) => {
            container(items.len(), [0x90, 0xdc, 0xdd], out);
            for item in items {
                encode(item, out);
            }
        }
        Value::Object(map) => {
            container(map.len(), [0x80, 0xde, 0xdf], out);
            // nlohmann's objects are sorted by key; serde_json's are too,
            // unless some crate turns on its `preserve_order`.
            let mut entries: Vec<_> = map.iter().collect();
            entries.sort_unstable_by(|a, b| a.0.cmp(b.0));
            for (k, v) in entries {
                encode(&Value::String(k.clone()), out);
                encode(v, out);
            }
        }
    }
}

/// Writes the marker for a length of 8, 16 or 32 bits, and the length.
fn sized(len: usize, markers: [u8; 3], out: &mut Vec<u8>) {
    if len <= 0xff {
        out.push(markers[0]);
        out.push(len as u8);
    } else if len <= 0xffff {
        out.push(markers[1]);
        out.extend_from_slice(&(len as u16).to_be_bytes());
    } else {
        out.push(markers[2]);
        out.extend_from_slice(&(len as u32).to_be_bytes());
    }
}

/// An array's or map's head: up to 15 items in the marker, then a 16- or
/// 32-bit count (MessagePack has no 8-bit one for them).
fn container(len: usize, markers: [u8; 3], out: &mut Vec<u8>) {
    if len <= 15 {
        out.push(markers[0] | len as u8);
    } else if len <= 0xffff {
        out.push(markers[1]);
        out.extend_from_slice(&(len as u16).to_be_bytes());
    } else {
        out.push(markers[2]);
        out.extend_from_slice(&(len as u32).to_be_bytes());
    }
}

fn unsigned(u: u64, out: &mut Vec<u8>) {
    if u < 128 {
        out.push(u as u8);
    } else if u <= 0xff {
        out.extend_from_slice(&[0xcc, u as u8]);
    } else if u <= 0xffff {
        out.push(0xcd);
        out.extend_from_slice(&(u as u16).to_be_bytes());
    } else if u <= 0xffff_ffff {
        out.push(0xce);
        out.extend_from_slice(&(u as u32).to_be_bytes());
    } else {
        out.push(0xcf);
        out.extend_from_slice(&u.to_be_bytes());
    }
}

fn signed(i: i64, out: &mut Vec<u8>) {
    if i >= 0 {
        unsigned(i as u64, out);
    } else if i >= -32 {
        out.push(i as i8 as u8);
    } else if i >= i64::from(i8::MIN) {
        out.extend_from_slice(&[0xd0, i as i8 as u8]);
    } else if i >= i64::from(i16::MIN) {
        out.push(0xd1);
        out.extend_from_slice(&(i as i16).to_be_bytes());
    } else if i >= i64::from(i32::MIN) {
        out.push(0xd2);
        out.extend_from_slice(&(i as i32).to_be_bytes());
    } else {
        out.push(0xd3);
        out.extend_from_slice(&i.to_be_bytes());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn mp(v: Value) -> Vec<u8> {
        let mut out = Vec::new();
        encode(&v, &mut out);
        out
    }

    #[test]
    fn scalars_take_their_smallest_form() {
        assert_eq!(mp(json!(null)), [0xc0]);
        assert_eq!(mp(json!(true)), [0xc3]);
        assert_eq!(mp(json!(127)), [0x7f]);
        assert_eq!(mp(json!(200)), [0xcc, 200]);
        assert_eq!(mp(json!(300)), [0xcd, 0x01, 0x2c]);
        assert_eq!(mp(json!(70000)), [0xce, 0, 1, 0x11, 0x70]);
        assert_eq!(mp(json!(-1)), [0xff]);
        assert_eq!(mp(json!(-33)), [0xd0, 0xdf]);
        assert_eq!(mp(json!(-200)), [0xd1, 0xff, 0x38]);
        // 0.5 is exact in 32 bits; 0.1 is not.
        assert_eq!(mp(json!(0.5)), [0xca, 0x3f, 0, 0, 0]);
        assert_eq!(mp(json!(0.1))[0], 0xcb);
        assert_eq!(mp(json!("ab")), [0xa2, b'a', b'b']);
        let long = "x".repeat(40);
        assert_eq!(mp(json!(long))[..2], [0xd9, 40]);
    }

    #[test]
    fn containers_count_their_items() {
        assert_eq!(mp(json!({"a": [1, 2]})), [0x81, 0xa1, b'a', 0x92, 1, 2]);
        let big: Vec<u8> = mp(json!(vec![0; 20]));
        assert_eq!(big[..3], [0xdc, 0, 20]);
        assert_eq!(big.len(), 23);
        let wide: serde_json::Map<String, Value> =
            (0..16).map(|i| (format!("k{i:02}"), json!(i))).collect();
        let bytes = mp(Value::Object(wide));
        assert_eq!(bytes[..3], [0xde, 0, 16]);
    }
}
