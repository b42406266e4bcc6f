//! Fields of a configuration by their path in the preset file (`controller.k`,
//! `controller.lambda[3]`, `gait.step_length_m`), as `gaitlab sweep` and `gaitlab tune`
//! set them: the configuration is serialized to a TOML table ([`to_table`]), the
//! field at the path set ([`set`]: every element of an array without an index, one
//! element with `[i]`), and the table deserialized back ([`from_table`]), so every
//! numeric field of [`Config`] can be set without a list of them here.

use crate::error::StudyError;
use gaitlab_sim::Config;

/// A numeric field of the configuration found by its path ([`resolve`]).
#[derive(Clone, Debug, PartialEq)]
pub struct FieldPath {
    tables: Vec<String>,
    field: String,
    index: Option<usize>,
    integer: bool,
}

impl FieldPath {
    /// Whether the field takes whole numbers only (`simulation.steps`).
    pub fn is_integer(&self) -> bool {
        self.integer
    }

    /// The values the path sets in `table`: one for a number or `NAME[i]`, every
    /// element for an array without an index.
    pub fn values(&self, table: &toml::Table) -> Vec<f64> {
        let mut t = table;
        for p in &self.tables {
            t = match t.get(p) {
                Some(toml::Value::Table(inner)) => inner,
                _ => return Vec::new(),
            };
        }
        let number = |v: &toml::Value| match v {
            toml::Value::Float(f) => Some(*f),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
        match (t.get(&self.field), self.index) {
            (Some(toml::Value::Array(a)), Some(i)) => {
                a.get(i).and_then(number).into_iter().collect()
            }
            (Some(toml::Value::Array(a)), None) => a.iter().filter_map(number).collect(),
            (Some(v), _) => number(v).into_iter().collect(),
            (None, _) => Vec::new(),
        }
    }
}

/// Every leaf of a TOML table (a value that is not a table) with its dotted path
/// (`controller.kp`, `plant.payload_kg`), in the table's order.
pub fn leaves(table: &toml::Table) -> Vec<(String, &toml::Value)> {
    fn walk<'t>(t: &'t toml::Table, prefix: &str, out: &mut Vec<(String, &'t toml::Value)>) {
        for (k, v) in t {
            let path = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                toml::Value::Table(t) => walk(t, &path, out),
                v => out.push((path, v)),
            }
        }
    }
    let mut out = Vec::new();
    walk(table, "", &mut out);
    out
}

/// Every numeric path of a configuration (arrays by their name; `NAME[i]` sets one
/// element), sorted.
pub fn numeric_keys(config: &Config) -> Vec<String> {
    let table = to_table(config);
    let mut out: Vec<String> = leaves(&table)
        .into_iter()
        .filter(|(_, v)| match v {
            toml::Value::Array(a) => !a.is_empty() && a.iter().all(is_number),
            v => is_number(v),
        })
        .map(|(path, _)| path)
        .collect();
    out.sort();
    out
}

fn is_number(v: &toml::Value) -> bool {
    matches!(v, toml::Value::Float(_) | toml::Value::Integer(_))
}

/// The configuration as a TOML table, to set fields in by path.
#[expect(
    clippy::expect_used,
    reason = "every field of a Config is a number, a bool, an enum or an array of them: TOML holds them all"
)]
pub fn to_table(config: &Config) -> toml::Table {
    let mut table = match toml::Value::try_from(config).expect("a Config always serializes") {
        toml::Value::Table(t) => t,
        _ => unreachable!("a Config serializes to a table"),
    };
    // the keys a file leaves out at their defaults, so that every key can be set
    for (name, defaults) in Config::unwritten_defaults() {
        let toml::Value::Table(defaults) = defaults else {
            continue;
        };
        let slot = table
            .entry(name)
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if let toml::Value::Table(t) = slot {
            for (k, v) in defaults {
                t.entry(k).or_insert(v);
            }
        }
    }
    table
}

/// Levenshtein distance, by characters.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let up = row[j + 1];
            row[j + 1] = (diag + usize::from(ca != cb)).min(up + 1).min(row[j] + 1);
            diag = up;
        }
    }
    row[b.len()]
}

/// Why sweeping or tuning `key` changes nothing: it is a controller gain that the
/// configuration's law does not read ([`gaitlab_sim::ControllerKind::gains`]). The
/// message names the law and the gains it reads. None for any other key.
pub fn unused_gain(config: &Config, key: &str) -> Option<String> {
    let field = key.strip_prefix("controller.")?.split('[').next()?;
    let kind = config.controller.kind;
    let read = kind.gains();
    let is_gain = gaitlab_sim::ControllerKind::ALL
        .iter()
        .any(|k| k.gains().contains(&field));
    if !is_gain || read.contains(&field) {
        return None;
    }
    let reads: Vec<String> = read.iter().map(|g| format!("controller.{g}")).collect();
    Some(format!(
        "{} does not read controller.{field}: every value gives the same motion and torques \
         (it reads {})",
        kind.label(),
        reads.join(", ")
    ))
}

/// The valid keys closest to `key` (at most 6), for messages: those that contain it
/// first, then by edit distance (of the whole path, or of the field's name), those in
/// the same table before others.
pub fn close_keys(config: &Config, key: &str) -> Vec<String> {
    let base = key.split('[').next().unwrap_or(key);
    let (table, name) = base.rsplit_once('.').unwrap_or(("", base));
    let mut keys: Vec<(usize, bool, String)> = numeric_keys(config)
        .into_iter()
        .map(|k| {
            let (t, last) = k.rsplit_once('.').unwrap_or(("", &k));
            let d = if k.contains(base) || (!name.is_empty() && last.starts_with(name)) {
                0
            } else {
                distance(base, &k).min(distance(name, last) + 2)
            };
            (d, t != table, k)
        })
        .collect();
    keys.sort();
    keys.into_iter().take(6).map(|(_, _, k)| k).collect()
}

/// Finds `key` (`controller.k`, `controller.lambda[3]`) in `table`, the TOML of
/// `config`: an unknown or non-numeric key is refused with the closest valid keys.
pub fn resolve(table: &toml::Table, config: &Config, key: &str) -> Result<FieldPath, StudyError> {
    resolve_text(table, config, key).map_err(StudyError::Key)
}

fn resolve_text(table: &toml::Table, config: &Config, key: &str) -> Result<FieldPath, String> {
    let unknown = |why: &str| {
        format!(
            "{why}; close valid keys: {} (an array without [i] sets every element)",
            close_keys(config, key).join(", ")
        )
    };
    let (path, index) = match key.split_once('[') {
        Some((path, rest)) => {
            let i = rest
                .strip_suffix(']')
                .and_then(|i| i.parse::<usize>().ok())
                .ok_or_else(|| {
                    format!("'{key}': an index must be [i] with i a whole number, at the end")
                })?;
            (path, Some(i))
        }
        None => (key, None),
    };
    let mut parts: Vec<String> = path.split('.').map(str::to_string).collect();
    let field = parts.pop().unwrap_or_default();
    let mut t = table;
    for p in &parts {
        match t.get(p) {
            Some(toml::Value::Table(inner)) => t = inner,
            _ => return Err(unknown(&format!("unknown key '{key}'"))),
        }
    }
    let not_numeric = || unknown(&format!("'{key}' is not a numeric field"));
    let integer = match t.get(&field) {
        None => return Err(unknown(&format!("unknown key '{key}'"))),
        Some(v @ (toml::Value::Float(_) | toml::Value::Integer(_))) => {
            if index.is_some() {
                return Err(format!(
                    "'{key}': {path} is a single number, not an array; drop the [i]"
                ));
            }
            matches!(v, toml::Value::Integer(_))
        }
        Some(toml::Value::Array(a)) if !a.is_empty() && a.iter().all(is_number) => {
            if let Some(i) = index
                && i >= a.len()
            {
                return Err(format!(
                    "'{key}': {path} has {} elements, [0] to [{}]",
                    a.len(),
                    a.len() - 1
                ));
            }
            a.iter().all(|v| matches!(v, toml::Value::Integer(_)))
        }
        Some(_) => return Err(not_numeric()),
    };
    Ok(FieldPath {
        tables: parts,
        field,
        index,
        integer,
    })
}

/// Sets the field at `path` (every element of an array without an index) to `v`.
pub fn set(table: &mut toml::Table, path: &FieldPath, v: f64) {
    let mut t = table;
    for p in &path.tables {
        t = match t.get_mut(p) {
            Some(toml::Value::Table(inner)) => inner,
            _ => unreachable!("resolved"),
        };
    }
    let value = if path.integer {
        toml::Value::Integer(v as i64)
    } else {
        toml::Value::Float(v)
    };
    match (t.get_mut(&path.field), path.index) {
        (Some(toml::Value::Array(a)), Some(i)) => a[i] = value,
        (Some(toml::Value::Array(a)), None) => a.iter_mut().for_each(|e| *e = value.clone()),
        (Some(slot), _) => *slot = value,
        (None, _) => unreachable!("resolved"),
    }
}

/// The configuration a table describes (not yet validated); the message is toml's.
pub fn from_table(table: toml::Table) -> Result<Config, StudyError> {
    from_table_text(table).map_err(StudyError::Config)
}

fn from_table_text(table: toml::Table) -> Result<Config, String> {
    toml::Value::Table(table)
        .try_into::<Config>()
        .map_err(|e| e.message().trim().to_string())
}

/// A numeric field of a [`Config`], borrowed to be set.
enum Slot<'a> {
    Real(&'a mut f64),
    Reals(&'a mut [f64]),
    Count(&'a mut usize),
    Count32(&'a mut u32),
    Count64(&'a mut u64),
}

/// The field of `config` at the dotted key `key`, for the numeric keys of the preset
/// file ([`numeric_keys`]; a test holds the two lists equal).
fn slot<'a>(config: &'a mut Config, key: &str) -> Option<Slot<'a>> {
    use Slot::{Count, Count32, Count64, Real, Reals};
    let c = config;
    let link = |name: &str| match name {
        "shank" => Some(0),
        "thigh" => Some(1),
        "torso" => Some(2),
        _ => None,
    };
    if let Some(rest) = key.strip_prefix("model.") {
        if rest == "gravity_mps2" {
            return Some(Real(&mut c.model.gravity_mps2));
        }
        let (name, field) = rest.split_once('.')?;
        let l = match link(name)? {
            0 => &mut c.model.shank,
            1 => &mut c.model.thigh,
            _ => &mut c.model.torso,
        };
        return Some(Real(match field {
            "mass_kg" => &mut l.mass_kg,
            "length_m" => &mut l.length_m,
            "com_m" => &mut l.com_m,
            "inertia_kgm2" => &mut l.inertia_kgm2,
            _ => return None,
        }));
    }
    Some(match key {
        "gait.step_length_m" => Real(&mut c.gait.step_length_m),
        "gait.step_period_s" => Real(&mut c.gait.step_period_s),
        "gait.max_clearance_m" => Real(&mut c.gait.max_clearance_m),
        "gait.max_clearance_time_s" => Real(&mut c.gait.max_clearance_time_s),
        "gait.max_clearance_x_m" => Real(&mut c.gait.max_clearance_x_m),
        "gait.hip_half_travel_m" => Real(&mut c.gait.hip_half_travel_m),
        "gait.hip_height_m" => Real(&mut c.gait.hip_height_m),
        "controller.kp" => Reals(&mut c.controller.kp),
        "controller.kd" => Reals(&mut c.controller.kd),
        "controller.lambda" => Reals(&mut c.controller.lambda),
        "controller.k" => Reals(&mut c.controller.k),
        "controller.phi" => Reals(&mut c.controller.phi),
        "controller.damping" => Reals(&mut c.controller.damping),
        "controller.adaptation_gain" => Reals(&mut c.controller.adaptation_gain),
        "controller.robust_k" => Reals(&mut c.controller.robust_k),
        "controller.estimate_min_ratio" => Real(&mut c.controller.estimate_min_ratio),
        "controller.estimate_max_ratio" => Real(&mut c.controller.estimate_max_ratio),
        "disturbance.amplitude_nm" => Real(&mut c.disturbance.amplitude_nm),
        "disturbance.frequency_hz" => Real(&mut c.disturbance.frequency_hz),
        "plant.payload_kg" => Real(&mut c.plant.payload_kg),
        "plant.payload_height_m" => Real(&mut c.plant.payload_height_m),
        "plant.mass_error_pct" => Reals(&mut c.plant.mass_error_pct),
        "plant.inertia_error_pct" => Reals(&mut c.plant.inertia_error_pct),
        "plant.viscous_friction_nms" => Reals(&mut c.plant.viscous_friction_nms),
        "plant.coulomb_friction_nm" => Reals(&mut c.plant.coulomb_friction_nm),
        "controller.rate_hz" => Real(&mut c.controller.rate_hz),
        "controller.delay_s" => Real(&mut c.controller.delay_s),
        "actuators.torque_limit_nm" => Reals(&mut c.actuators.torque_limit_nm),
        "actuators.bandwidth_hz" => Real(&mut c.actuators.bandwidth_hz),
        "actuators.gear_ratio" => Reals(&mut c.actuators.gear_ratio),
        "actuators.rotor_inertia_kgm2" => Reals(&mut c.actuators.rotor_inertia_kgm2),
        "actuators.max_speed_radps" => Reals(&mut c.actuators.max_speed_radps),
        "actuators.continuous_torque_nm" => Reals(&mut c.actuators.continuous_torque_nm),
        "sensors.encoder_counts_per_rev" => Count32(&mut c.sensors.encoder_counts_per_rev),
        "sensors.noise_deg" => Real(&mut c.sensors.noise_deg),
        "sensors.seed" => Count64(&mut c.sensors.seed),
        "sensors.velocity_cutoff_hz" => Real(&mut c.sensors.velocity_cutoff_hz),
        "simulation.dt_s" => Real(&mut c.simulation.dt_s),
        "simulation.steps" => Count(&mut c.simulation.steps),
        "simulation.initial_q_deg" => Reals(&mut c.simulation.initial_q_deg),
        "simulation.initial_q_dot_radps" => Reals(&mut c.simulation.initial_q_dot_radps),
        "simulation.max_joint_speed_radps" => Real(&mut c.simulation.max_joint_speed_radps),
        "feasibility.friction_coefficient" => Real(&mut c.feasibility.friction_coefficient),
        "feasibility.heel_m" => Real(&mut c.feasibility.heel_m),
        "feasibility.toe_m" => Real(&mut c.feasibility.toe_m),
        _ => return None,
    })
}

/// Sets the field at `path` to `v` on `config` itself, as [`set`] sets it in the
/// configuration's table and [`from_table`] reads it back (a whole number for an
/// integer field, every element of an array without an index); false, with `config`
/// unchanged, where the path is not a typed field or the value is one the table would
/// refuse (a negative count), so that the caller goes by the table and its message.
pub fn set_field(config: &mut Config, path: &FieldPath, v: f64) -> bool {
    let key = if path.tables.is_empty() {
        path.field.clone()
    } else {
        format!("{}.{}", path.tables.join("."), path.field)
    };
    match (slot(config, &key), path.index) {
        (Some(Slot::Real(x)), None) if !path.integer => *x = v,
        (Some(Slot::Reals(a)), None) if !path.integer => a.fill(v),
        (Some(Slot::Reals(a)), Some(i)) if !path.integer && i < a.len() => a[i] = v,
        (Some(Slot::Count(n)), None) if path.integer && v as i64 >= 0 => *n = v as i64 as usize,
        (Some(Slot::Count32(n)), None)
            if path.integer && (0..=i64::from(u32::MAX)).contains(&(v as i64)) =>
        {
            *n = v as i64 as u32
        }
        (Some(Slot::Count64(n)), None) if path.integer && v as i64 >= 0 => *n = v as i64 as u64,
        _ => return false,
    }
    true
}

/// `base` with each field of `values` set, as `from_table` of `table` (the base's,
/// [`to_table`]) with each set would give it: on the configuration itself where every
/// path is a typed field ([`set_field`]: no table is cloned or read back), by the table
/// otherwise.
pub fn with_fields<'a>(
    base: &Config,
    table: &toml::Table,
    values: impl IntoIterator<Item = (&'a FieldPath, f64)> + Clone,
) -> Result<Config, String> {
    let mut c = base.clone();
    if values
        .clone()
        .into_iter()
        .all(|(p, v)| set_field(&mut c, p, v))
    {
        return Ok(c);
    }
    let mut t = table.clone();
    for (p, v) in values {
        set(&mut t, p, v);
    }
    from_table_text(t)
}
