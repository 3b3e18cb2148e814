//! The protobuf wire format of the controller channels, both ways: the schemas generated from
//! a component's variable table and the encoder that writes them ([`crate::record`]), and the
//! decoder that reads any such message back by the descriptor stored in the file
//! ([`crate::read`]). Reals travel as their IEEE-754 bits, so a round trip is exact.

use std::collections::HashMap;

use isoswarm_core::component::{Causality, Component, ValueType, VariableTable};
use prost::Message as _;
use prost_types::field_descriptor_proto::{Label, Type};
use prost_types::{
    DescriptorProto, FieldDescriptorProto, FieldOptions, FileDescriptorProto, FileDescriptorSet,
};

use crate::read::Values;
use crate::record::{RecordError, schema_names};

// ---------------------------------------------------------------------------------------------
// Schemas and encoding

/// One field of a generated message.
#[derive(Debug, Clone)]
pub(crate) struct PlanField {
    /// Index of the variable in the table (`None` for a hand-written field).
    var: Option<usize>,
    vr: u32,
    number: u32,
    ty: ValueType,
    array: bool,
}

/// The protobuf field name of a variable: dots become underscores.
pub fn field_name(variable: &str) -> String {
    variable.replace('.', "_")
}

pub(crate) fn valid_ident(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_')
        && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
}

/// Builds the message plan and its `FileDescriptorSet` for the variables of `causalities`.
pub(crate) fn generate(
    table: &VariableTable,
    causalities: &[Causality],
    message: &'static str,
) -> Result<(Vec<PlanField>, Vec<u8>), RecordError> {
    let mut plan = Vec::new();
    let mut fields = vec![field_proto("t", 1, ValueType::Real, false)];
    let mut names = vec!["t".to_string()];
    for (i, v) in table.variables().iter().enumerate() {
        if !causalities.contains(&v.causality) {
            continue;
        }
        let name = field_name(&v.name);
        if !valid_ident(&name) {
            return Err(RecordError::Schema {
                message,
                reason: format!("variable '{}' gives field name '{name}'", v.name),
            });
        }
        if names.contains(&name) {
            return Err(RecordError::Schema {
                message,
                reason: format!("variable '{}' collides with another field '{name}'", v.name),
            });
        }
        let number = plan.len() as u32 + 2;
        fields.push(field_proto(&name, number, v.value_type, v.is_array()));
        names.push(name);
        plan.push(PlanField {
            var: Some(i),
            vr: v.value_reference,
            number,
            ty: v.value_type,
            array: v.is_array(),
        });
    }
    Ok((plan, descriptor_set(message, fields)))
}

pub(crate) fn field_proto(
    name: &str,
    number: u32,
    ty: ValueType,
    repeated: bool,
) -> FieldDescriptorProto {
    let t = match ty {
        ValueType::Real => Type::Double,
        ValueType::Integer => Type::Sint64,
        ValueType::Boolean => Type::Bool,
    };
    FieldDescriptorProto {
        name: Some(name.to_string()),
        number: Some(number as i32),
        label: Some(if repeated {
            Label::Repeated
        } else {
            Label::Optional
        } as i32),
        r#type: Some(t as i32),
        json_name: Some(name.to_string()),
        options: repeated.then(|| FieldOptions {
            packed: Some(true),
            ..Default::default()
        }),
        ..Default::default()
    }
}

/// A `FileDescriptorSet` holding one proto3 file with one message named `full_name`.
pub(crate) fn descriptor_set(full_name: &str, fields: Vec<FieldDescriptorProto>) -> Vec<u8> {
    let (package, name) = full_name.rsplit_once('.').unwrap_or(("", full_name));
    let file = FileDescriptorProto {
        name: Some(format!("{}.proto", full_name.replace('.', "/"))),
        package: Some(package.to_string()),
        message_type: vec![DescriptorProto {
            name: Some(name.to_string()),
            field: fields,
            ..Default::default()
        }],
        syntax: Some("proto3".to_string()),
        ..Default::default()
    };
    FileDescriptorSet { file: vec![file] }.encode_to_vec()
}

#[inline]
pub(crate) fn put_varint(buf: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        buf.push((v as u8) | 0x80);
        v >>= 7;
    }
    buf.push(v as u8);
}

#[inline]
pub(crate) fn varint_len(v: u64) -> usize {
    (64 - (v | 1).leading_zeros() as usize).div_ceil(7)
}

#[inline]
pub(crate) fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

pub(crate) const WIRE_VARINT: u32 = 0;
pub(crate) const WIRE_I64: u32 = 1;
pub(crate) const WIRE_LEN: u32 = 2;

#[inline]
pub(crate) fn put_tag(buf: &mut Vec<u8>, number: u32, wire: u32) {
    put_varint(buf, u64::from((number << 3) | wire));
}

pub(crate) fn put_double(buf: &mut Vec<u8>, number: u32, v: f64) {
    put_tag(buf, number, WIRE_I64);
    buf.extend_from_slice(&v.to_le_bytes());
}

pub(crate) fn put_doubles(buf: &mut Vec<u8>, number: u32, vs: &[f64]) {
    if vs.is_empty() {
        return;
    }
    put_tag(buf, number, WIRE_LEN);
    put_varint(buf, 8 * vs.len() as u64);
    for v in vs {
        buf.extend_from_slice(&v.to_le_bytes());
    }
}

pub(crate) fn put_sint64s(buf: &mut Vec<u8>, number: u32, vs: &[i64]) {
    if vs.is_empty() {
        return;
    }
    put_tag(buf, number, WIRE_LEN);
    let len: usize = vs.iter().map(|&v| varint_len(zigzag(v))).sum();
    put_varint(buf, len as u64);
    for &v in vs {
        put_varint(buf, zigzag(v));
    }
}

pub(crate) fn put_bools(buf: &mut Vec<u8>, number: u32, vs: &[bool]) {
    if vs.is_empty() {
        return;
    }
    put_tag(buf, number, WIRE_LEN);
    put_varint(buf, vs.len() as u64);
    buf.extend(vs.iter().map(|&b| b as u8));
}

/// Reusable scratch for reading a component's variables.
#[derive(Debug, Default)]
pub(crate) struct Scratch {
    reals: Vec<f64>,
    ints: Vec<i64>,
    bools: Vec<bool>,
}

/// Appends the fields of `plan` read from component `c` to `buf`.
pub(crate) fn encode_vars<C: Component + ?Sized>(
    buf: &mut Vec<u8>,
    plan: &[PlanField],
    c: &C,
    s: &mut Scratch,
    topic: &'static str,
) -> Result<(), RecordError> {
    let err = |source| RecordError::Component { topic, source };
    for f in plan {
        let len = match f.var {
            Some(i) => c.table().variables()[i].len(),
            None => 0,
        };
        match f.ty {
            ValueType::Real => {
                s.reals.resize(len, 0.0);
                c.get_real(f.vr, 0, &mut s.reals).map_err(err)?;
                if f.array {
                    put_doubles(buf, f.number, &s.reals);
                } else if let Some(&v) = s.reals.first() {
                    put_double(buf, f.number, v);
                }
            }
            ValueType::Integer => {
                s.ints.resize(len, 0);
                c.get_integer(f.vr, 0, &mut s.ints).map_err(err)?;
                if f.array {
                    put_sint64s(buf, f.number, &s.ints);
                } else if let Some(&v) = s.ints.first() {
                    put_tag(buf, f.number, WIRE_VARINT);
                    put_varint(buf, zigzag(v));
                }
            }
            ValueType::Boolean => {
                s.bools.resize(len, false);
                c.get_boolean(f.vr, 0, &mut s.bools).map_err(err)?;
                if f.array {
                    put_bools(buf, f.number, &s.bools);
                } else if let Some(&v) = s.bools.first() {
                    put_tag(buf, f.number, WIRE_VARINT);
                    put_varint(buf, v as u64);
                }
            }
        }
    }
    Ok(())
}

/// The fixed `isoswarm.TruthPoses` descriptor: t, x, y, theta, vx, vy (double), active (bool).
pub(crate) fn truth_descriptor() -> Vec<u8> {
    let mut fields = vec![field_proto("t", 1, ValueType::Real, false)];
    for (i, n) in ["x", "y", "theta", "vx", "vy"].iter().enumerate() {
        fields.push(field_proto(n, i as u32 + 2, ValueType::Real, true));
    }
    fields.push(field_proto("active", 7, ValueType::Boolean, true));
    descriptor_set(schema_names::TRUTH, fields)
}

/// The names of `isoswarm.StepMetrics`' real fields after `t` and `robots`, numbered from 3.
pub(crate) const METRICS_REALS: [&str; 5] = [
    "energy",
    "lyapunov",
    "mean_distance",
    "max_distance",
    "fraction_within",
];

pub(crate) fn metrics_descriptor() -> Vec<u8> {
    let mut fields = vec![
        field_proto("t", 1, ValueType::Real, false),
        field_proto("robots", 2, ValueType::Integer, false),
    ];
    for (i, n) in METRICS_REALS.iter().enumerate() {
        fields.push(field_proto(n, i as u32 + 3, ValueType::Real, false));
    }
    descriptor_set(schema_names::METRICS, fields)
}

// ---------------------------------------------------------------------------------------------
// Decoding by descriptor

#[derive(Debug, Clone)]
pub(crate) struct FieldDesc {
    pub(crate) name: String,
    pub(crate) ty: ValueType,
    /// Wire representation.
    pub(crate) kind: Kind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Kind {
    Double,
    Float,
    Varint,
    ZigZag,
    Bool,
}

#[derive(Debug, Clone)]
pub(crate) struct ProtoDecoder {
    pub(crate) fields: Vec<FieldDesc>,
    by_number: HashMap<u32, usize>,
}

pub(crate) fn field_kind(f: &FieldDescriptorProto) -> Option<(ValueType, Kind)> {
    Some(match f.r#type() {
        Type::Double => (ValueType::Real, Kind::Double),
        Type::Float => (ValueType::Real, Kind::Float),
        Type::Sint64 | Type::Sint32 => (ValueType::Integer, Kind::ZigZag),
        Type::Int64 | Type::Int32 | Type::Uint64 | Type::Uint32 => {
            (ValueType::Integer, Kind::Varint)
        }
        Type::Bool => (ValueType::Boolean, Kind::Bool),
        _ => return None,
    })
}

impl ProtoDecoder {
    /// The decoder of message `full_name` in a serialised `FileDescriptorSet`.
    pub(crate) fn from_schema(data: &[u8], full_name: &str) -> Result<Self, String> {
        let set = FileDescriptorSet::decode(data)
            .map_err(|e| format!("schema is not a protobuf FileDescriptorSet: {e}"))?;
        let msg = set
            .file
            .iter()
            .flat_map(|f| {
                let pkg = f.package().to_string();
                f.message_type.iter().map(move |m| (pkg.clone(), m))
            })
            .find(|(pkg, m)| {
                let n = if pkg.is_empty() {
                    m.name().to_string()
                } else {
                    format!("{pkg}.{}", m.name())
                };
                n == full_name
            })
            .map(|(_, m)| m)
            .ok_or_else(|| format!("the schema's descriptors define no message {full_name}"))?;
        let mut fields = Vec::new();
        let mut by_number = HashMap::new();
        for f in &msg.field {
            let Some((ty, kind)) = field_kind(f) else {
                continue; // unsupported types are skipped on the wire
            };
            by_number.insert(f.number() as u32, fields.len());
            fields.push(FieldDesc {
                name: f.name().to_string(),
                ty,
                kind,
            });
        }
        Ok(Self { fields, by_number })
    }

    pub(crate) fn index(&self, name: &str) -> Option<usize> {
        self.fields.iter().position(|f| f.name == name)
    }

    /// Checks that field `name` exists with type `ty`.
    pub(crate) fn require(&self, name: &str, ty: ValueType) -> Result<(), String> {
        match self.index(name) {
            None => Err(format!("schema has no field '{name}'")),
            Some(i) if self.fields[i].ty != ty => Err(format!(
                "field '{name}' is {}, expected {}",
                self.fields[i].ty.as_str(),
                ty.as_str()
            )),
            Some(_) => Ok(()),
        }
    }

    /// Decodes one message into values per field, in schema order.
    pub(crate) fn decode(&self, mut data: &[u8]) -> Result<Vec<Values>, String> {
        let mut out: Vec<Values> = self.fields.iter().map(|f| Values::empty(f.ty)).collect();
        while !data.is_empty() {
            let tag = varint(&mut data)?;
            let (number, wire) = ((tag >> 3) as u32, (tag & 7) as u32);
            let Some(&i) = self.by_number.get(&number) else {
                skip(&mut data, wire, number)?;
                continue;
            };
            let kind = self.fields[i].kind;
            let name = &self.fields[i].name;
            match wire {
                2 => {
                    let len = varint(&mut data)? as usize;
                    if len > data.len() {
                        return Err(format!("field '{name}' runs past the end of the message"));
                    }
                    let (mut packed, rest) = data.split_at(len);
                    data = rest;
                    while !packed.is_empty() {
                        push_one(&mut out[i], kind, &mut packed, name)?;
                    }
                }
                0 | 1 | 5 => {
                    let expected = match kind {
                        Kind::Double => 1,
                        Kind::Float => 5,
                        _ => 0,
                    };
                    if wire != expected {
                        return Err(format!("field '{name}' has wire type {wire}"));
                    }
                    push_one(&mut out[i], kind, &mut data, name)?;
                }
                _ => return Err(format!("field '{name}' has wire type {wire}")),
            }
        }
        Ok(out)
    }
}

pub(crate) fn varint(data: &mut &[u8]) -> Result<u64, String> {
    let mut v = 0u64;
    for k in 0..10 {
        let Some((&b, rest)) = data.split_first() else {
            return Err("message ends inside a varint".into());
        };
        *data = rest;
        v |= u64::from(b & 0x7f) << (7 * k);
        if b < 0x80 {
            return Ok(v);
        }
    }
    Err("varint longer than 10 bytes".into())
}

pub(crate) fn take<'a>(data: &mut &'a [u8], n: usize, what: &str) -> Result<&'a [u8], String> {
    if data.len() < n {
        return Err(format!("message ends inside {what}"));
    }
    let (a, b) = data.split_at(n);
    *data = b;
    Ok(a)
}

pub(crate) fn skip(data: &mut &[u8], wire: u32, number: u32) -> Result<(), String> {
    match wire {
        0 => varint(data).map(|_| ()),
        1 => take(data, 8, "a fixed64").map(|_| ()),
        2 => {
            let n = varint(data)? as usize;
            take(data, n, "a length-delimited field").map(|_| ())
        }
        5 => take(data, 4, "a fixed32").map(|_| ()),
        _ => Err(format!("unknown field {number} has wire type {wire}")),
    }
}

pub(crate) fn push_one(
    out: &mut Values,
    kind: Kind,
    data: &mut &[u8],
    name: &str,
) -> Result<(), String> {
    match (out, kind) {
        (Values::Real(v), Kind::Double) => {
            let b = take(data, 8, name)?;
            v.push(f64::from_le_bytes(b.try_into().expect("8 bytes")));
        }
        (Values::Real(v), Kind::Float) => {
            let b = take(data, 4, name)?;
            v.push(f64::from(f32::from_le_bytes(
                b.try_into().expect("4 bytes"),
            )));
        }
        (Values::Integer(v), Kind::ZigZag) => {
            let u = varint(data)?;
            v.push(((u >> 1) as i64) ^ -((u & 1) as i64));
        }
        (Values::Integer(v), Kind::Varint) => v.push(varint(data)? as i64),
        (Values::Boolean(v), Kind::Bool) => v.push(varint(data)? != 0),
        _ => unreachable!("field kinds match their value type"),
    }
    Ok(())
}

pub(crate) fn take_reals(fields: &mut [Values], dec: &ProtoDecoder, name: &str) -> Vec<f64> {
    match dec
        .index(name)
        .map(|i| std::mem::replace(&mut fields[i], Values::Real(vec![])))
    {
        Some(Values::Real(v)) => v,
        _ => Vec::new(),
    }
}

pub(crate) fn take_ints(fields: &mut [Values], dec: &ProtoDecoder, name: &str) -> Vec<i64> {
    match dec
        .index(name)
        .map(|i| std::mem::replace(&mut fields[i], Values::Real(vec![])))
    {
        Some(Values::Integer(v)) => v,
        _ => Vec::new(),
    }
}

pub(crate) fn take_bools(fields: &mut [Values], dec: &ProtoDecoder, name: &str) -> Vec<bool> {
    match dec
        .index(name)
        .map(|i| std::mem::replace(&mut fields[i], Values::Real(vec![])))
    {
        Some(Values::Boolean(v)) => v,
        _ => Vec::new(),
    }
}

pub(crate) fn scalar_real(
    fields: &mut [Values],
    dec: &ProtoDecoder,
    name: &str,
    default: f64,
) -> f64 {
    take_reals(fields, dec, name)
        .last()
        .copied()
        .unwrap_or(default)
}

/// Fields every controller channel must have: (field, type).
pub(crate) const INPUT_FIELDS: &[(&str, ValueType)] = &[
    ("t", ValueType::Real),
    ("active", ValueType::Boolean),
    ("x", ValueType::Real),
    ("y", ValueType::Real),
    ("theta", ValueType::Real),
    ("vx", ValueType::Real),
    ("vy", ValueType::Real),
    ("omega", ValueType::Real),
    ("neighbour_count", ValueType::Integer),
    ("neighbour_dx", ValueType::Real),
    ("neighbour_dy", ValueType::Real),
];

pub(crate) const OUTPUT_FIELDS: &[(&str, ValueType)] = &[
    ("t", ValueType::Real),
    ("ax", ValueType::Real),
    ("ay", ValueType::Real),
    ("v_cmd", ValueType::Real),
    ("omega_cmd", ValueType::Real),
    ("wheel_left", ValueType::Real),
    ("wheel_right", ValueType::Real),
    ("f", ValueType::Real),
    ("grad_norm", ValueType::Real),
    ("trapped", ValueType::Boolean),
];
