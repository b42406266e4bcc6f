//! How a fuzzed preset file is made: a base preset, edits to its values, damage to its bytes.

use super::*;

/// A place in a TOML document.
#[derive(Clone, Debug, PartialEq)]
enum Seg {
    Key(String),
    At(usize),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Scalar,
    Array,
    Table,
}

/// Every node below `v`, with its path and kind.
fn nodes(v: &Value, path: &mut Vec<Seg>, out: &mut Vec<(Vec<Seg>, Kind)>) {
    match v {
        Value::Table(t) => {
            for (k, child) in t {
                path.push(Seg::Key(k.clone()));
                out.push((path.clone(), kind_of(child)));
                nodes(child, path, out);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, child) in a.iter().enumerate() {
                path.push(Seg::At(i));
                out.push((path.clone(), kind_of(child)));
                nodes(child, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

fn kind_of(v: &Value) -> Kind {
    match v {
        Value::Table(_) => Kind::Table,
        Value::Array(_) => Kind::Array,
        _ => Kind::Scalar,
    }
}

fn node_mut<'a>(v: &'a mut Value, path: &[Seg]) -> Option<&'a mut Value> {
    let mut v = v;
    for seg in path {
        v = match (seg, v) {
            (Seg::Key(k), Value::Table(t)) => t.get_mut(k)?,
            (Seg::At(i), Value::Array(a)) => a.get_mut(*i)?,
            _ => return None,
        };
    }
    Some(v)
}

/// One change to a preset's values.
#[derive(Clone, Debug)]
enum Edit {
    /// Replace a value (a number, an array item, a table…) by another, of any type.
    Set(Index, Value),
    /// Multiply a number by a factor (near-valid values, and huge or tiny ones).
    Scale(Index, f64),
    /// Remove a key or an array item (missing keys, arrays of the wrong length).
    Remove(Index),
    /// Add a key no table has.
    Unknown(Index, String, Value),
}

/// One change to the file's bytes.
#[derive(Clone, Debug)]
enum Damage {
    /// Cut the file short.
    Truncate(Index),
    /// Insert bytes: TOML punctuation, bytes that are not UTF-8, control bytes.
    Insert(Index, Vec<u8>),
    /// Drop a line.
    DeleteLine(Index),
    /// Say a line twice (a duplicate key or table).
    DuplicateLine(Index),
    /// Overwrite a byte.
    Overwrite(Index, u8),
    /// Replace the next number by this literal (huge integers, overflowing floats…).
    Number(Index, &'static str),
}

/// A preset file: a base (a preset as shipped, or every field of it written out), its
/// values edited, its bytes damaged.
#[derive(Clone, Debug)]
pub(super) struct PresetCase {
    base: usize,
    edits: Vec<Edit>,
    damage: Vec<Damage>,
}

const SPECIAL: [f64; 22] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    -1.0,
    -1e-3,
    1e308,
    -1e308,
    1e-308,
    -1e-308,
    5e-324,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    f64::EPSILON,
    1e10,
    1e-10,
    1e6,
    1e-6,
    0.5,
    2.0,
];

fn float() -> BoxedStrategy<f64> {
    prop_oneof![
        4 => prop::sample::select(SPECIAL.to_vec()),
        1 => any::<f64>(),
        2 => -1e3f64..1e3,
    ]
    .boxed()
}

fn value() -> BoxedStrategy<Value> {
    let ints = prop_oneof![
        prop::sample::select(vec![
            0i64,
            -1,
            1,
            2,
            5,
            1_000_000,
            1_000_001,
            10_000_000,
            i64::MAX,
            i64::MIN
        ]),
        any::<i64>(),
    ];
    let strings = prop::sample::select(vec![
        "",
        "ctc",
        "smc-sign",
        "smc-boundary-layer",
        "rk4",
        "semi-implicit-euler",
        "pid",
        "1.0",
        "inf",
        "é",
        "\u{0}",
        "\u{202e}",
    ]);
    prop_oneof![
        6 => float().prop_map(Value::Float),
        2 => ints.prop_map(Value::Integer),
        1 => any::<bool>().prop_map(Value::Boolean),
        1 => strings.prop_map(|s| Value::String(s.to_string())),
        1 => prop::collection::vec(float(), 0..8)
            .prop_map(|v| Value::Array(v.into_iter().map(Value::Float).collect())),
        1 => prop::collection::vec(any::<bool>(), 0..8)
            .prop_map(|v| Value::Array(v.into_iter().map(Value::Boolean).collect())),
        1 => Just(Value::Table(Default::default())),
    ]
    .boxed()
}

fn edit() -> BoxedStrategy<Edit> {
    let factor = prop::sample::select(vec![
        0.0, -1.0, 1e-300, 1e-6, 1e-3, 0.1, 0.5, 0.9, 0.99, 1.01, 1.1, 2.0, 10.0, 1e3, 1e6, 1e300,
    ]);
    let key = prop::sample::select(vec![
        "x",
        "dt",
        "step_lenght_m",
        "kp ",
        "gravity",
        "mass_kg",
        "é",
        "a.b",
    ]);
    prop_oneof![
        4 => (any::<Index>(), value()).prop_map(|(i, v)| Edit::Set(i, v)),
        5 => (any::<Index>(), factor).prop_map(|(i, f)| Edit::Scale(i, f)),
        1 => any::<Index>().prop_map(Edit::Remove),
        1 => (any::<Index>(), key, value()).prop_map(|(i, k, v)| Edit::Unknown(i, k.into(), v)),
    ]
    .boxed()
}

fn damage() -> BoxedStrategy<Damage> {
    let bytes = prop_oneof![
        prop::sample::select(vec![
            b"\xff".to_vec(),
            b"\xc3".to_vec(),
            b"\xe2\x82".to_vec(),
            b"\xed\xa0\x80".to_vec(),
            b"\xf4\x90\x80\x80".to_vec(),
            b"\x00".to_vec(),
            b"\r".to_vec(),
            b"[".to_vec(),
            b"]".to_vec(),
            b"[[".to_vec(),
            b"=".to_vec(),
            b"\"".to_vec(),
            b"'''".to_vec(),
            b"{".to_vec(),
            b"}".to_vec(),
            b",".to_vec(),
            b"\n".to_vec(),
            b"#".to_vec(),
            b"\n[gait]\n".to_vec(),
            b"\nx = 1\n".to_vec(),
        ]),
        prop::collection::vec(any::<u8>(), 1..6),
    ];
    let number = prop::sample::select(vec![
        "99999999999999999999",
        "-99999999999999999999",
        "1e999",
        "-1e999",
        "0x7fffffffffffffffff",
        "1_000",
        "1__0",
        "nan",
        "-inf",
        "+",
        ".",
        "1e",
        "0b102",
        "1979-05-27T07:32:00Z",
    ]);
    prop_oneof![
        1 => any::<Index>().prop_map(Damage::Truncate),
        3 => (any::<Index>(), bytes).prop_map(|(i, b)| Damage::Insert(i, b)),
        1 => any::<Index>().prop_map(Damage::DeleteLine),
        1 => any::<Index>().prop_map(Damage::DuplicateLine),
        1 => (any::<Index>(), any::<u8>()).prop_map(|(i, b)| Damage::Overwrite(i, b)),
        2 => (any::<Index>(), number).prop_map(|(i, n)| Damage::Number(i, n)),
    ]
    .boxed()
}

/// The bases: each preset as shipped (comments, inline tables), then each with every
/// field written out.
fn base_text(base: usize) -> (String, bool) {
    static FULL: OnceLock<Vec<String>> = OnceLock::new();
    let full = FULL.get_or_init(|| {
        PRESETS
            .iter()
            .map(|(name, _)| Config::preset(name).unwrap().to_toml_string())
            .collect()
    });
    let k = base % PRESETS.len();
    if base < PRESETS.len() {
        (PRESETS[k].1.to_string(), true)
    } else {
        (full[k].clone(), false)
    }
}

const BASES: usize = 2 * PRESETS.len();

fn apply_edit(doc: &mut Value, e: &Edit) {
    let mut all = Vec::new();
    nodes(doc, &mut Vec::new(), &mut all);
    let pick = |i: &Index, want: &dyn Fn(Kind) -> bool| {
        let these: Vec<_> = all.iter().filter(|(_, k)| want(*k)).collect();
        (!these.is_empty()).then(|| these[i.index(these.len())].0.clone())
    };
    match e {
        Edit::Set(i, v) => {
            if let Some(p) = pick(i, &|k| k == Kind::Scalar || k == Kind::Array)
                && let Some(n) = node_mut(doc, &p)
            {
                *n = v.clone();
            }
        }
        Edit::Scale(i, f) => {
            if let Some(p) = pick(i, &|k| k == Kind::Scalar)
                && let Some(n) = node_mut(doc, &p)
            {
                match n {
                    Value::Float(x) => *x *= f,
                    Value::Integer(x) => {
                        *x = ((*x as f64) * f).clamp(i64::MIN as f64, i64::MAX as f64) as i64
                    }
                    _ => {}
                }
            }
        }
        Edit::Remove(i) => {
            if let Some(p) = pick(i, &|_| true) {
                let (last, parent) = p.split_last().unwrap();
                match (last, node_mut(doc, parent)) {
                    (Seg::Key(k), Some(Value::Table(t))) => {
                        t.remove(k);
                    }
                    (Seg::At(i), Some(Value::Array(a))) => {
                        a.remove(*i);
                    }
                    _ => {}
                }
            }
        }
        Edit::Unknown(i, key, v) => {
            let tables = pick(i, &|k| k == Kind::Table).unwrap_or_default();
            if let Some(Value::Table(t)) = node_mut(doc, &tables) {
                t.insert(key.clone(), v.clone());
            }
        }
    }
}

fn apply_damage(bytes: &mut Vec<u8>, d: &Damage) {
    let at = |i: &Index, len: usize| i.index(len + 1);
    let lines = |b: &[u8]| -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut start = 0;
        for (k, &c) in b.iter().enumerate() {
            if c == b'\n' {
                out.push((start, k + 1));
                start = k + 1;
            }
        }
        if start < b.len() {
            out.push((start, b.len()));
        }
        out
    };
    match d {
        Damage::Truncate(i) => bytes.truncate(at(i, bytes.len())),
        Damage::Insert(i, b) => {
            let k = at(i, bytes.len());
            bytes.splice(k..k, b.iter().copied());
        }
        Damage::DeleteLine(i) | Damage::DuplicateLine(i) => {
            let ls = lines(bytes);
            if ls.is_empty() {
                return;
            }
            let (s, e) = ls[i.index(ls.len())];
            if matches!(d, Damage::DeleteLine(_)) {
                bytes.drain(s..e);
            } else {
                let line = bytes[s..e].to_vec();
                bytes.splice(e..e, line);
            }
        }
        Damage::Overwrite(i, b) => {
            if !bytes.is_empty() {
                let k = i.index(bytes.len());
                bytes[k] = *b;
            }
        }
        Damage::Number(i, lit) => {
            let k = at(i, bytes.len());
            let Some(s) = (k..bytes.len())
                .chain(0..k)
                .find(|&j| bytes[j].is_ascii_digit())
            else {
                return;
            };
            let mut s = s;
            while s > 0 && matches!(bytes[s - 1], b'-' | b'+' | b'.') {
                s -= 1;
            }
            let mut e = s;
            while e < bytes.len()
                && (bytes[e].is_ascii_alphanumeric()
                    || matches!(bytes[e], b'-' | b'+' | b'.' | b'_'))
            {
                e += 1;
            }
            bytes.splice(s..e, lit.bytes());
        }
    }
}

/// The file's bytes.
pub(super) fn render(case: &PresetCase) -> Vec<u8> {
    let (text, raw) = base_text(case.base);
    let text = if case.edits.is_empty() && raw {
        text
    } else {
        let mut doc = Value::Table(toml::from_str(&text).unwrap());
        for e in &case.edits {
            apply_edit(&mut doc, e);
        }
        match &doc {
            Value::Table(t) => toml::to_string(t).unwrap_or(text),
            _ => text,
        }
    };
    let mut bytes = text.into_bytes();
    for d in &case.damage {
        apply_damage(&mut bytes, d);
    }
    bytes
}

/// Presets with extreme values in valid shape.
pub(super) fn value_cases() -> impl Strategy<Value = PresetCase> {
    (0..BASES, prop::collection::vec(edit(), 1..5)).prop_map(|(base, edits)| PresetCase {
        base,
        edits,
        damage: Vec::new(),
    })
}

/// Presets with a few edits and broken bytes.
pub(super) fn byte_cases() -> impl Strategy<Value = PresetCase> {
    (
        0..BASES,
        prop::collection::vec(edit(), 0..2),
        prop::collection::vec(damage(), 1..4),
    )
        .prop_map(|(base, edits, damage)| PresetCase {
            base,
            edits,
            damage,
        })
}
