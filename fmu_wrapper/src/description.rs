//! `modelDescription.xml`, generated from the component's variable table (FMI 2.0 and 3.0).
//!
//! FMI 2 has only scalars: every array element becomes a `ScalarVariable` with a 1-based
//! structured name (`x[1]`, `x[2]`, …) and value reference `1 + flat index` (see
//! [`VariableTable::flat`]). FMI 3 keeps arrays whole, each `<Dimension>` referring to the
//! structural parameter (`robots`) that sets it. Value reference 0 is `time` in both.

use std::collections::BTreeSet;
use std::fmt::Write;

use isoswarm_core::component::{Causality, ValueType, Variable, VariableTable};

use crate::config::{FmiVersion, FmuConfig};

/// Communication step the description proposes (s): the controller's 10 Hz.
pub const DEFAULT_STEP: f64 = 0.1;

/// `&`, `<`, `>`, `"` and `'` escaped for an XML attribute.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}

fn fnv1a(seed: u64, bytes: &[u8]) -> u64 {
    let mut h = seed;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The FMU's GUID (FMI 2) / instantiation token (FMI 3): a hash of the model, the standard and
/// every variable's name, reference, causality, variability, type and size, so that a binary
/// refuses a description it does not match.
pub fn guid(config: &FmuConfig, version: FmiVersion, table: &VariableTable) -> String {
    let mut s = format!(
        "{}|{version:?}|{}|{}|{}",
        config.model.identifier(),
        config.robots,
        config.max_neighbours,
        config.shapes.join(",")
    );
    for v in table.variables() {
        let _ = write!(
            s,
            "|{}:{}:{}:{}:{}:{:?}",
            v.name,
            v.value_reference,
            v.causality.as_str(),
            v.variability.as_str(),
            v.value_type.as_str(),
            v.dims
        );
    }
    let a = fnv1a(0xcbf2_9ce4_8422_2325, s.as_bytes());
    let b = fnv1a(0x6c62_272e_07bb_0142, s.as_bytes());
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

fn base_unit(unit: &str) -> &'static str {
    match unit {
        "m" => r#"m="1""#,
        "m/s" => r#"m="1" s="-1""#,
        "m/s2" => r#"m="1" s="-2""#,
        "m2/s2" => r#"m="2" s="-2""#,
        "rad" => r#"rad="1""#,
        "rad/s" => r#"rad="1" s="-1""#,
        "s" => r#"s="1""#,
        "1/s" => r#"s="-1""#,
        "1/s2" => r#"s="-2""#,
        _ => "",
    }
}

fn units(table: &VariableTable) -> BTreeSet<&str> {
    table
        .variables()
        .iter()
        .filter_map(|v| v.unit.as_deref())
        .chain(["s"])
        .collect()
}

fn unit_definitions(table: &VariableTable) -> String {
    let mut o = String::from("  <UnitDefinitions>\n");
    for u in units(table) {
        let _ = writeln!(
            o,
            "    <Unit name=\"{}\"><BaseUnit {}/></Unit>",
            escape(u),
            base_unit(u)
        );
    }
    o.push_str("  </UnitDefinitions>\n");
    o
}

fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else if v.is_nan() {
        "NaN".into()
    } else if v > 0.0 {
        "INF".into()
    } else {
        "-INF".into()
    }
}

fn start_text(v: &Variable) -> String {
    match v.value_type {
        ValueType::Real => number(v.start),
        ValueType::Integer => format!("{}", v.start as i64),
        ValueType::Boolean => (if v.start != 0.0 { "true" } else { "false" }).into(),
    }
}

/// Whether the variable carries a start value (FMI: not outputs, not `calculated`).
fn has_start(v: &Variable) -> bool {
    v.causality != Causality::Output
}

fn causality_fmi2(c: Causality) -> &'static str {
    match c {
        Causality::StructuralParameter => "parameter",
        c => c.as_str(),
    }
}

/// 1-based structured element names of a variable, in flat order.
pub fn element_names(v: &Variable) -> Vec<String> {
    if v.dims.is_empty() {
        return vec![v.name.clone()];
    }
    let mut out = Vec::with_capacity(v.len());
    let mut idx = vec![0usize; v.dims.len()];
    for _ in 0..v.len() {
        let parts: Vec<String> = idx.iter().map(|i| (i + 1).to_string()).collect();
        out.push(format!("{}[{}]", v.name, parts.join(",")));
        for d in (0..idx.len()).rev() {
            idx[d] += 1;
            if idx[d] < v.dims[d] {
                break;
            }
            idx[d] = 0;
        }
    }
    out
}

fn header(version: &str, config: &FmuConfig, token_attr: &str, token: &str) -> String {
    let id = config.model.identifier();
    let what = match config.model {
        crate::config::ModelKind::Controller => "swarm controller (poses in, wheel commands out)",
        crate::config::ModelKind::Swarm => "swarm of ER1 robots with their controller",
    };
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <fmiModelDescription fmiVersion=\"{version}\" modelName=\"{id}\" {token_attr}=\"{token}\" \
         description=\"isoswarm {what}, {} robots: Chaimowicz, Michael, Kumar, Controlling Swarms \
         of Robots Using Interpolated Implicit Functions\" generationTool=\"isoswarm-fmu {}\" \
         variableNamingConvention=\"structured\"{}>\n",
        config.robots,
        env!("CARGO_PKG_VERSION"),
        if version == "2.0" {
            " numberOfEventIndicators=\"0\""
        } else {
            ""
        }
    )
}

fn default_experiment() -> String {
    format!("  <DefaultExperiment startTime=\"0\" stopTime=\"60\" stepSize=\"{DEFAULT_STEP}\"/>\n")
}

/// The FMI 2.0 co-simulation `modelDescription.xml`.
pub fn fmi2(config: &FmuConfig, table: &VariableTable) -> String {
    let id = config.model.identifier();
    let mut o = header(
        "2.0",
        config,
        "guid",
        &guid(config, FmiVersion::Fmi2, table),
    );
    let _ = writeln!(
        o,
        "  <CoSimulation modelIdentifier=\"{id}\" canHandleVariableCommunicationStepSize=\"true\" \
         canInterpolateInputs=\"false\" canRunAsynchronuously=\"false\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" \
         canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" \
         providesDirectionalDerivative=\"false\"/>"
    );
    o.push_str(&unit_definitions(table));
    o.push_str(&default_experiment());
    o.push_str("  <ModelVariables>\n");
    o.push_str(
        "    <ScalarVariable name=\"time\" valueReference=\"0\" causality=\"independent\" \
         variability=\"continuous\" description=\"simulation time\"><Real unit=\"s\"/></ScalarVariable>\n",
    );
    let flat = table.flat();
    let mut index = 1usize;
    let mut outputs = Vec::new();
    for (vi, v) in table.variables().iter().enumerate() {
        let ty = match v.value_type {
            ValueType::Real => "Real",
            ValueType::Integer => "Integer",
            ValueType::Boolean => "Boolean",
        };
        let mut attrs = String::new();
        if let (ValueType::Real, Some(u)) = (v.value_type, &v.unit) {
            let _ = write!(attrs, " unit=\"{}\"", escape(u));
        }
        if has_start(v) {
            let _ = write!(attrs, " start=\"{}\"", start_text(v));
        }
        for (e, name) in element_names(v).into_iter().enumerate() {
            index += 1;
            if v.causality == Causality::Output {
                outputs.push(index);
            }
            let _ = writeln!(
                o,
                "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" \
                 causality=\"{}\" variability=\"{}\"><{ty}{attrs}/></ScalarVariable>",
                escape(&name),
                1 + flat[vi] + e,
                escape(&v.description),
                causality_fmi2(v.causality),
                v.variability.as_str(),
            );
        }
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for i in &outputs {
        let _ = writeln!(o, "      <Unknown index=\"{i}\"/>");
    }
    o.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for i in &outputs {
        let _ = writeln!(o, "      <Unknown index=\"{i}\"/>");
    }
    o.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    o
}

/// FMI 3 element name of a variable's type.
pub fn fmi3_type(v: &Variable) -> &'static str {
    match (v.value_type, v.causality) {
        (ValueType::Real, _) => "Float64",
        (ValueType::Integer, Causality::StructuralParameter) => "UInt64",
        (ValueType::Integer, _) => "Int64",
        (ValueType::Boolean, _) => "Boolean",
    }
}

/// The FMI 3.0 co-simulation `modelDescription.xml`.
pub fn fmi3(config: &FmuConfig, table: &VariableTable) -> String {
    let id = config.model.identifier();
    let mut o = header(
        "3.0",
        config,
        "instantiationToken",
        &guid(config, FmiVersion::Fmi3, table),
    );
    let _ = writeln!(
        o,
        "  <CoSimulation modelIdentifier=\"{id}\" canHandleVariableCommunicationStepSize=\"true\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" \
         canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"false\" \
         providesAdjointDerivatives=\"false\" hasEventMode=\"false\" \
         providesIntermediateUpdate=\"false\"/>"
    );
    o.push_str(&unit_definitions(table));
    // Units reach FMI 3 variables through one declared Float64 type per unit (the type carries
    // the unit), which every FMI 3 reader understands.
    o.push_str("  <TypeDefinitions>\n");
    for u in units(table) {
        let _ = writeln!(
            o,
            "    <Float64Type name=\"{}\" unit=\"{}\"/>",
            escape(u),
            escape(u)
        );
    }
    o.push_str("  </TypeDefinitions>\n");
    o.push_str(&default_experiment());
    o.push_str("  <ModelVariables>\n");
    o.push_str(
        "    <Float64 name=\"time\" valueReference=\"0\" causality=\"independent\" \
         variability=\"continuous\" description=\"simulation time\" declaredType=\"s\"/>\n",
    );
    let mut outputs = Vec::new();
    for v in table.variables() {
        let ty = fmi3_type(v);
        let mut attrs = String::new();
        if let (ValueType::Real, Some(u)) = (v.value_type, &v.unit) {
            let _ = write!(attrs, " declaredType=\"{}\"", escape(u));
        }
        if has_start(v) {
            let one = start_text(v);
            let all = vec![one; v.len().max(1)].join(" ");
            let _ = write!(attrs, " start=\"{all}\"");
        }
        if v.causality == Causality::Output {
            outputs.push(v.value_reference);
        }
        let _ = write!(
            o,
            "    <{ty} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" \
             variability=\"{}\"{attrs}",
            escape(&v.name),
            v.value_reference,
            escape(&v.description),
            v.causality.as_str(),
            v.variability.as_str(),
        );
        if v.dims.is_empty() {
            o.push_str("/>\n");
            continue;
        }
        o.push('>');
        for (d, n) in v.dims.iter().enumerate() {
            let by = v
                .dim_names
                .get(d)
                .and_then(|name| table.by_name(name))
                .filter(|s| s.causality == Causality::StructuralParameter);
            match by {
                Some(s) => {
                    let _ = write!(o, "<Dimension valueReference=\"{}\"/>", s.value_reference);
                }
                None => {
                    let _ = write!(o, "<Dimension start=\"{n}\"/>");
                }
            }
        }
        let _ = writeln!(o, "</{ty}>");
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for vr in &outputs {
        let _ = writeln!(o, "    <Output valueReference=\"{vr}\"/>");
    }
    for vr in &outputs {
        let _ = writeln!(o, "    <InitialUnknown valueReference=\"{vr}\"/>");
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    o
}

/// The description for `version`.
pub fn model_description(config: &FmuConfig, version: FmiVersion, table: &VariableTable) -> String {
    match version {
        FmiVersion::Fmi2 => fmi2(config, table),
        FmiVersion::Fmi3 => fmi3(config, table),
    }
}
