//! The serialized FMU state, format 4: its framing (magic, format, GUID, payload, CRC-32 over
//! everything before it) and the field-by-field check of a decoded unit state against one the
//! unit made itself, so that no accepted state can make a later call index out of bounds,
//! loop for long or compute with a non-finite number.
//!
//! Layout (integers little-endian): `SFFMUST\0`, format (u32), GUID length (u32), GUID, payload
//! length (u64), payload (postcard), CRC-32 (u32, IEEE) of all the bytes before it.

use serde::Serialize;
use serde_value::Value;

/// The first 8 bytes of every serialized state.
const MAGIC: &[u8; 8] = b"SFFMUST\0";
/// 2: the controller memory holds the commanded velocity of the `model` gamma mode.
/// 3: String values.
/// 4: a CRC-32 over the whole blob, and every field checked against the unit on decoding.
pub const FORMAT: u32 = 4;
/// Longest GUID quoted in a refusal (a braced UUID has 38 characters).
const LONGEST_QUOTED_GUID: usize = 40;

/// Frames `payload` for the unit with `guid`.
pub fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    let guid = guid.as_bytes();
    let mut bytes = Vec::with_capacity(MAGIC.len() + 4 + 4 + guid.len() + 8 + payload.len() + 4);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT.to_le_bytes());
    bytes.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    bytes.extend_from_slice(guid);
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(payload);
    let checksum = crc32fast::hash(&bytes);
    bytes.extend_from_slice(&checksum.to_le_bytes());
    bytes
}

/// Takes `count` bytes off the front of `bytes`.
fn take<'a>(bytes: &mut &'a [u8], count: usize, what: &str) -> Result<&'a [u8], String> {
    if bytes.len() < count {
        return Err(format!("the serialized state is truncated in its {what}"));
    }
    let (head, tail) = bytes.split_at(count);
    *bytes = tail;
    Ok(head)
}

fn le_u32(bytes: &[u8]) -> u32 {
    u32::from_le_bytes(bytes.try_into().unwrap_or_default())
}

/// The payload of a serialized state of the unit with `guid`, after checking the magic, the
/// format, the checksum, the GUID and the lengths. Messages quote nothing of the blob but
/// numbers and a GUID that is short and printable.
pub fn open<'a>(bytes: &'a [u8], guid: &str) -> Result<&'a [u8], String> {
    let mut rest = bytes;
    if take(&mut rest, MAGIC.len(), "header")? != MAGIC {
        return Err("the data is not a serialized softfinger FMU state".into());
    }
    let format = le_u32(take(&mut rest, 4, "format")?);
    if format != FORMAT {
        return Err(format!(
            "serialized state format {format} is not the supported {FORMAT}"
        ));
    }
    let Some(body_length) = bytes.len().checked_sub(4) else {
        return Err("the serialized state is truncated in its checksum".into());
    };
    if body_length < MAGIC.len() + 4 {
        return Err("the serialized state is truncated in its checksum".into());
    }
    let (body, checksum) = bytes.split_at(body_length);
    if crc32fast::hash(body) != le_u32(checksum) {
        return Err(format!(
            "the serialized state is damaged: its CRC-32 does not match its {} bytes",
            bytes.len()
        ));
    }
    let mut rest = &body[MAGIC.len() + 4..];
    let guid_length = le_u32(take(&mut rest, 4, "GUID length")?) as usize;
    let found = take(&mut rest, guid_length, "GUID")?;
    if found != guid.as_bytes() {
        let quoted = std::str::from_utf8(found)
            .ok()
            .filter(|text| {
                text.len() <= LONGEST_QUOTED_GUID && text.bytes().all(|b| b.is_ascii_graphic())
            })
            .map_or_else(
                || format!("a {guid_length}-byte GUID"),
                |text| format!("GUID {text}"),
            );
        return Err(format!(
            "the serialized state belongs to {quoted}, not to this unit's {guid}"
        ));
    }
    let payload_length = u64::from_le_bytes(
        take(&mut rest, 8, "payload length")?
            .try_into()
            .unwrap_or_default(),
    );
    let payload_length = usize::try_from(payload_length).map_err(|_| {
        format!("the serialized state's payload length {payload_length} is too large")
    })?;
    let payload = take(&mut rest, payload_length, "payload")?;
    if !rest.is_empty() {
        return Err(format!(
            "the serialized state has {} bytes after its payload",
            rest.len()
        ));
    }
    Ok(payload)
}

/// Checks `candidate`, a decoded state, against `reference`, a state the unit made for the
/// same model: every struct has the same fields, every sequence (vector, matrix, per-finger
/// list) the same length, every integer the same value except the `counters` (by field name,
/// below their exclusive bound), every text and enumeration variant the same, an optional part
/// only where the reference has it, and every floating-point number is finite.
pub fn conform<T: Serialize>(
    reference: &T,
    candidate: &T,
    counters: &[(&str, u64)],
) -> Result<(), String> {
    let describe =
        |error: serde_value::SerializerError| format!("cannot inspect the state: {error}");
    let reference = serde_value::to_value(reference).map_err(describe)?;
    let candidate = serde_value::to_value(candidate).map_err(describe)?;
    compare(&reference, &candidate, &mut Vec::new(), counters)
}

/// An integer value of any width.
fn integer(value: &Value) -> Option<i128> {
    Some(match *value {
        Value::U8(v) => v.into(),
        Value::U16(v) => v.into(),
        Value::U32(v) => v.into(),
        Value::U64(v) => v.into(),
        Value::I8(v) => v.into(),
        Value::I16(v) => v.into(),
        Value::I32(v) => v.into(),
        Value::I64(v) => v.into(),
        _ => return None,
    })
}

/// `plant.z.data[3]`.
fn path_text(path: &[String]) -> String {
    let mut text = String::new();
    for part in path {
        if !(text.is_empty() || part.starts_with('[')) {
            text.push('.');
        }
        text.push_str(part);
    }
    if text.is_empty() {
        "the state".into()
    } else {
        text
    }
}

/// The field name a value sits under: the last part of the path that is not an index.
fn field_name(path: &[String]) -> &str {
    path.iter()
        .rev()
        .find(|part| !part.starts_with('['))
        .map_or("", String::as_str)
}

fn compare(
    reference: &Value,
    candidate: &Value,
    path: &mut Vec<String>,
    counters: &[(&str, u64)],
) -> Result<(), String> {
    match (reference, candidate) {
        (Value::Map(expected), Value::Map(found)) => {
            if !expected.keys().eq(found.keys()) {
                return Err(format!(
                    "{} has other fields than the unit's",
                    path_text(path)
                ));
            }
            for ((key, expected), found) in expected.iter().zip(found.values()) {
                path.push(match key {
                    Value::String(name) => name.clone(),
                    other => format!("[{}]", integer(other).unwrap_or_default()),
                });
                compare(expected, found, path, counters)?;
                path.pop();
            }
            Ok(())
        }
        (Value::Seq(expected), Value::Seq(found)) => {
            if expected.len() != found.len() {
                return Err(format!(
                    "{} has {} elements, the unit's {}",
                    path_text(path),
                    found.len(),
                    expected.len()
                ));
            }
            for (index, (expected, found)) in expected.iter().zip(found).enumerate() {
                path.push(format!("[{index}]"));
                compare(expected, found, path, counters)?;
                path.pop();
            }
            Ok(())
        }
        (Value::F64(_), Value::F64(value)) if value.is_finite() => Ok(()),
        (Value::F32(_), Value::F32(value)) if value.is_finite() => Ok(()),
        (Value::F64(_), Value::F64(value)) => {
            Err(format!("{} is {value}: must be finite", path_text(path)))
        }
        (Value::F32(_), Value::F32(value)) => {
            Err(format!("{} is {value}: must be finite", path_text(path)))
        }
        (Value::Bool(_), Value::Bool(_)) => Ok(()),
        (Value::Option(_), Value::Option(None)) => Ok(()),
        (Value::Option(Some(expected)), Value::Option(Some(found))) => {
            compare(expected, found, path, counters)
        }
        (Value::Newtype(expected), Value::Newtype(found)) => {
            compare(expected, found, path, counters)
        }
        _ => match (integer(reference), integer(candidate)) {
            (Some(expected), Some(found)) if expected == found => Ok(()),
            (Some(_), Some(found)) => {
                let name = field_name(path);
                match counters.iter().find(|(counter, _)| *counter == name) {
                    Some(&(_, bound)) if (0..i128::from(bound)).contains(&found) => Ok(()),
                    Some(&(_, bound)) => Err(format!(
                        "{} = {found}: must be below {bound}",
                        path_text(path)
                    )),
                    None => Err(format!(
                        "{} = {found} differs from the unit's",
                        path_text(path)
                    )),
                }
            }
            _ if reference == candidate => Ok(()),
            _ => Err(format!("{} differs from the unit's", path_text(path))),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Example {
        values: Vec<f64>,
        dimension: usize,
        events: u64,
        memory: Option<[f64; 2]>,
    }

    fn example() -> Example {
        Example {
            values: vec![1.0, 2.0],
            dimension: 2,
            events: 0,
            memory: Some([0.0, 0.0]),
        }
    }

    #[test]
    fn a_sealed_state_opens_and_every_damage_is_named() {
        let guid = "{0123}";
        let sealed = seal(guid, b"payload");
        assert_eq!(open(&sealed, guid).unwrap(), b"payload");
        let mut flipped = sealed.clone();
        flipped[25] ^= 0x01;
        assert!(open(&flipped, guid).unwrap_err().contains("CRC-32"));
        assert!(open(&sealed[..sealed.len() - 1], guid).is_err());
        assert!(open(&sealed, "{other}")
            .unwrap_err()
            .contains("GUID {0123}"));
        // A foreign blob whose GUID is not printable is described, not quoted.
        let foreign = seal("\u{1}\u{2}garbage", b"x");
        let message = open(&foreign, guid).unwrap_err();
        assert!(message.contains("a 9-byte GUID"), "{message}");
        assert!(message.chars().all(|c| !c.is_control()), "{message}");
    }

    #[test]
    fn conformance_names_the_field_that_does_not_fit() {
        let reference = example();
        let counters = [("events", 10)];
        assert_eq!(conform(&reference, &example(), &counters), Ok(()));
        type Damage = fn(&mut Example);
        let cases: [(Damage, &str); 5] = [
            (
                |e| e.values.push(3.0),
                "values has 3 elements, the unit's 2",
            ),
            (|e| e.values[1] = f64::NAN, "values[1] is NaN"),
            (|e| e.dimension = 3, "dimension = 3 differs"),
            (|e| e.events = 10, "events = 10: must be below 10"),
            (
                |e| e.memory = Some([0.0, f64::INFINITY]),
                "memory[1] is inf",
            ),
        ];
        for (damage, expected) in cases {
            let mut candidate = example();
            damage(&mut candidate);
            let message = conform(&reference, &candidate, &counters).unwrap_err();
            assert!(message.contains(expected), "{message} lacks {expected}");
        }
        let mut fewer = example();
        fewer.events = 9;
        fewer.memory = None;
        assert_eq!(conform(&reference, &fewer, &counters), Ok(()));
        let unset = Example {
            memory: None,
            ..example()
        };
        assert!(conform(&unset, &example(), &counters).is_err());
    }
}
